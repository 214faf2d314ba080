// Sintering of two free spheres and of a sphere on a wall, against the closed
// form delta_p / r_p = (t / tau_s)^(1/n) of the paper's eq. 4 at f_ep = f_a,
// Frenkel's neck x / r = sqrt(t / tau_s) (with the exact lens terms) and the
// mirror-plane rule delta_wall(t) = delta_pair(t) / 2.
//
// Units: r = 1, m = 1 (m_eff = 1/2), k1 = 100: collision time t_c ~ 0.22,
// damping time ~ 0.05; tau_s is chosen so that the damping force on the slow
// approach, gamma d(delta)/dt, stays below 1e-3 f_a in the compared range.

#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

struct Params {
  double k1 = 100.0, kcrit = 1000.0, kc = 50.0, phi = 0.5, psi = 1.0, fa = 1.0;
  double eta = 5.0;    // normal damping gamma (pair)
  double dt = 0.005;
  double stiffness_scale = 1.0;    // 4 halves the collision time
};

struct Sample {
  double t, dp, neck_pair, neck_compute, x1, x2;
};

// k(delta_p) of the linear (psi = 1) law, for the elastic part of the overlap
double stiffness(const Params &s, double dp, double rp)
{
  const double k1 = s.k1 * s.stiffness_scale, kcrit = s.kcrit * s.stiffness_scale;
  return std::min(kcrit, k1 + (kcrit - k1) * dp / (s.phi * rp));
}

// two spheres of radius 1 touching at the equilibrium overlap fa / k1, at rest;
// returns samples of delta_p, the neck radius from single() and compute neck/radius
std::vector<Sample> free_pair(const Params &s, double tau_s, double n, double t_end, int nsamples)
{
  const double sc = s.stiffness_scale;
  const double delta0 = s.fa / (s.k1 * sc);
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-4 6 -4 4 -4 4"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0", "create_atoms 1 single " + num(2.0 - delta0) + " 0 0",
        "set type 1 diameter 2.0", "set type 1 density " + num(3.0 / (4.0 * M_PI)),
        "velocity all set 0 0 0", "pair_style granular",
        "pair_coeff * * " +
            sinter_model(s.k1 * sc, s.eta * std::sqrt(sc), s.kcrit * sc, s.kc * sc, s.phi, s.psi,
                         s.fa, num(tau_s), n),
        "neighbor 0.5 bin", "fix 1 all nve/sphere", "timestep " + num(s.dt / std::sqrt(sc)),
        "compute pl all pair/local p13 p14 p15",
        "compute pr all reduce max c_pl[1] c_pl[3] inputs local", "compute neck all neck/radius",
        "thermo_style custom step c_pr[1] c_pr[2] c_neck", "thermo 1000000000"});
  std::vector<Sample> out;
  const double dt = s.dt / std::sqrt(sc);
  const long nsteps = std::lround(t_end / dt);
  for (int k = 1; k <= nsamples; k++) {
    const long chunk = nsteps / nsamples;
    cmd(lmp, "run " + std::to_string(chunk) + " post no");
    const auto x = gather(lmp, "x", 3);
    out.push_back({eval(lmp, "time"), eval(lmp, "c_pr[1]"), eval(lmp, "c_pr[2]"),
                   eval(lmp, "c_neck"), x[0], x[3]});
  }
  delete lmp;
  return out;
}

TEST(Sintering, ViscousPairFollowsFrenkel)
{
  Params s;
  const double tau_s = 5000.0, rp = 1.0;
  const auto samples = free_pair(s, tau_s, 1.0, 0.1 * tau_s, 20);
  double dmax = 0.0;
  for (const auto &p : samples) dmax = std::max(dmax, std::fabs(p.dp / (p.t / tau_s) - 1));
  report("n = 1: max relative deviation of delta_p/r_p from t/tau_s", dmax);
  for (const auto &p : samples) {
    const double expected = p.t / tau_s;    // delta_p / r_p = t / tau_s
    EXPECT_NEAR(p.dp / rp, expected, 0.01 * expected) << "t = " << p.t;

    // neck radius: the lens of the current overlap, from single() and the compute
    const double d = p.x2 - p.x1;
    const double lens = lens_radius(1.0, 1.0, d);
    EXPECT_NEAR(p.neck_pair, lens, 1e-9 * lens);
    EXPECT_NEAR(p.neck_compute, lens, 1e-9 * lens);

    // Frenkel: x^2 / r^2 = delta / r - delta^2 / (4 r^2), delta = delta_p + f_a / k
    const double delta = expected * rp + s.fa / stiffness(s, expected * rp, rp);
    const double frenkel = std::sqrt(delta - 0.25 * delta * delta);
    EXPECT_NEAR(p.neck_compute, frenkel, 0.01 * frenkel) << "t = " << p.t;
  }
}

TEST(Sintering, SurfacePairFollowsCubeRoot)
{
  Params s;
  const double tau_s = 1.0e6, rp = 1.0;
  const auto samples = free_pair(s, tau_s, 3.0, 1.0e-3 * tau_s, 20);
  int compared = 0;
  double dmax = 0.0;
  for (const auto &p : samples)
    if (std::cbrt(p.t / tau_s) >= 0.05)
      dmax = std::max(dmax, std::fabs(p.dp / std::cbrt(p.t / tau_s) - 1));
  report("n = 3: max relative deviation of delta_p/r_p from (t/tau_s)^(1/3)", dmax);
  for (const auto &p : samples) {
    const double expected = std::cbrt(p.t / tau_s);
    if (expected < 0.05) continue;    // damping of the fast start (d delta/dt ~ delta^-2)
    EXPECT_NEAR(p.dp / rp, expected, 0.01 * expected) << "t = " << p.t;
    compared++;
  }
  EXPECT_GE(compared, 15);
}

// halving the collision time (stiffnesses x4, damping x2 for the same damping
// ratio, time step / 2) leaves the sintering curves unchanged
TEST(Sintering, IndependentOfCollisionTime)
{
  for (double n : {1.0, 3.0}) {
    Params a, b;
    b.stiffness_scale = 4.0;
    const double tau_s = (n == 1.0) ? 5000.0 : 1.0e6;
    const double t_end = (n == 1.0) ? 0.1 * tau_s : 1.0e-3 * tau_s;
    const auto sa = free_pair(a, tau_s, n, t_end, 10);
    const auto sb = free_pair(b, tau_s, n, t_end, 10);
    ASSERT_EQ(sa.size(), sb.size());
    double dmax = 0.0;
    for (size_t i = 2; i < sa.size(); i++)
      dmax = std::max(dmax, std::fabs(sb[i].dp / sa[i].dp - 1));
    report("n = " + num(n) + ": t_c halved, max relative change of delta_p", dmax);
    for (size_t i = 2; i < sa.size(); i++) {
      EXPECT_NEAR(sa[i].t, sb[i].t, 1e-9 * sa[i].t);
      EXPECT_NEAR(sb[i].dp, sa[i].dp, 2e-3 * sa[i].dp) << "n = " << n << " t = " << sa[i].t;
    }
  }
}

// a sphere on a fix wall/gran plane is the sphere and its mirror image: same law
// words, twice the pair's velocity-damping coefficient; delta_wall = delta_pair / 2
TEST(Sintering, WallIsMirrorPlane)
{
  Params s;
  const double tau_s = 5000.0, n = 1.0, t_end = 0.1 * tau_s;
  const auto pair = free_pair(s, tau_s, n, t_end, 10);

  for (const char *style : {"wall/gran", "wall/gran/region"}) {
    auto *lmp = open_lammps();
    const double delta0 = 0.5 * s.fa / s.k1;
    const std::string wall = std::string(style) == "wall/gran" ? " zplane 0.0 NULL contacts"
                                                               : " region floor contacts";
    cmds(lmp, closed_box("-4 4 -4 4 0 6"));
    cmds(lmp,
         {"create_atoms 1 single 0 0 " + num(1.0 - delta0), "set type 1 diameter 2.0",
          "set type 1 density " + num(3.0 / (4.0 * M_PI)), "velocity all set 0 0 0",
          "pair_style granular",
          "pair_coeff * * " +
              sinter_model(s.k1, s.eta, s.kcrit, s.kc, s.phi, s.psi, s.fa, num(tau_s), n),
          "region floor plane 0 0 0 0 0 1 side in",
          "fix w all " + std::string(style) + " granular " +
              sinter_model(s.k1, 2.0 * s.eta, s.kcrit, s.kc, s.phi, s.psi, s.fa, num(tau_s), n) +
              wall,
          "fix 1 all nve/sphere", "timestep " + num(s.dt),
          "compute wr all reduce max f_w[9] f_w[11]", "thermo_style custom step c_wr[1] c_wr[2]",
          "thermo 1000000000"});
    const long chunk = std::lround(t_end / s.dt) / 10;
    for (size_t k = 0; k < pair.size(); k++) {
      cmd(lmp, "run " + std::to_string(chunk) + " post no");
      const auto x = gather(lmp, "x", 3);
      const double delta_wall = 1.0 - x[2];
      const double delta_pair = 2.0 - (pair[k].x2 - pair[k].x1);
      EXPECT_NEAR(delta_wall, 0.5 * delta_pair, 1e-6 * delta_pair) << style << " chunk " << k;
      EXPECT_NEAR(eval(lmp, "c_wr[1]"), 0.5 * pair[k].dp, 1e-6 * pair[k].dp);
      // same neck radius as the pair: sphere meets plane at sqrt(2 r delta - delta^2)
      EXPECT_NEAR(eval(lmp, "c_wr[2]"), pair[k].neck_pair, 1e-6 * pair[k].neck_pair);
    }
    delete lmp;
  }
}

}    // namespace
