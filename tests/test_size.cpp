// Size-dependent contacts in one atom type (sinter/size, sinter/wlf/size,
// sinter/glass/size): a contact of r_p = 2 R_eff has f_a (r_p / r_ref) and
// tau_s (r_p / r_ref). Checked on unequal pairs against
// - the closed form of a free pair at rest, delta_p / r_p = t / tau_c and
//   delta - delta_p = f_a,c / k(delta_p), with tau_c, f_a,c of its own r_p;
// - sinter (sinter/wlf) given those scaled coefficients by hand: the same
//   trajectory to round-off;
// - a wall contact (r_p = r of the sphere) and the switch to the glassy state,
//   whose force stays that of the sintered neck.
//
// Units: m_eff ~ 0.1-0.3, k1 = 100 (t_c ~ 0.1-0.2), tau_s >> t_c.

#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

using namespace sinter_test;

namespace {

const double K1 = 100.0, KCRIT = 1000.0, KC = 50.0, PHI = 0.5, FA = 1.0, ETA = 3.0;
const double R_REF = 1.0;

// sinter words (name "sinter", "sinter/size", ...) with fa, tau_s and an optional tail
std::string law(const std::string &name, double fa, double tau, const std::string &tail = "")
{
  return name + " " + num(K1) + " " + num(ETA) + " " + num(KCRIT) + " " + num(KC) + " " + num(PHI) +
      " 1 " + num(fa) + " " + num(tau) + " 1" + tail +
      " damping velocity tangential linear_nohistory 0 0";
}

double stiffness(double dp, double rp)
{
  return std::min(KCRIT, K1 + (KCRIT - K1) * dp / (PHI * rp));
}

struct Run {
  double t, dp, delta;
  std::vector<double> x;
};

// spheres of radii r1, r2 touching at the overlap fa_c / k1 of their contact, at
// rest, with the pair law `words`; samples of time, delta_p, overlap and positions
std::vector<Run> pair_run(double r1, double r2, const std::string &words, double fa_c, double t_end,
                          int nsamples, const std::string &extra = "")
{
  std::vector<Run> out;
  for (const auto &s : free_pair_run(r1, r2, r1 + r2 - fa_c / K1, words, t_end, nsamples, extra))
    out.push_back({s.t, s.dp, r1 + r2 - (s.x[3] - s.x[0]), s.x});
  return out;
}

}    // namespace

TEST(SizeScaling, UnequalFreePairsFollowTheirOwnClosedForm)
{
  const double tau_ref = 5000.0;
  double worst = 0.0;
  for (double r2 : {0.5, 1.0, 2.0}) {
    const double r1 = 1.0, rp = 2.0 * r1 * r2 / (r1 + r2);
    const double fa_c = FA * rp / R_REF, tau_c = tau_ref * rp / R_REF;
    const auto runs =
        pair_run(r1, r2, law("sinter/size", FA, tau_ref, " " + num(R_REF)), fa_c, 0.1 * tau_c, 10);
    for (const auto &s : runs) {
      const double expected = rp * s.t / tau_c;    // delta_p = r_p t / tau_c
      EXPECT_NEAR(s.dp, expected, 0.01 * expected) << "r2 = " << r2 << " t = " << s.t;
      worst = std::max(worst, std::fabs(s.dp / expected - 1));
      // at rest the elastic part carries the contact's own f_a
      const double elastic = fa_c / stiffness(s.dp, rp);
      EXPECT_NEAR(s.delta - s.dp, elastic, 0.01 * elastic) << "r2 = " << r2 << " t = " << s.t;
    }
  }
  report("unequal pairs: max relative deviation of delta_p from r_p t / tau_c", worst);
}

// the variant is sinter with the coefficients of the contact's r_p: same trajectory
TEST(SizeScaling, EqualsSinterWithTheContactsCoefficients)
{
  const double r1 = 1.0, r2 = 0.4, rp = 2.0 * r1 * r2 / (r1 + r2), s = rp / 0.7;
  const double tau = 3000.0;
  for (bool wlf : {false, true}) {
    const std::string tail = wlf ? " 400 4 60" : "";
    const std::string temp = wlf ? "410" : "";
    const auto a =
        pair_run(r1, r2, law(wlf ? "sinter/wlf/size" : "sinter/size", FA, tau, tail + " 0.7"),
                 FA * s, 300.0, 3, temp);
    const auto b = pair_run(r1, r2, law(wlf ? "sinter/wlf" : "sinter", FA * s, tau * s, tail),
                            FA * s, 300.0, 3, temp);
    double dmax = 0.0;
    for (size_t i = 0; i < a.size(); i++) {
      dmax = std::max(dmax, std::fabs(a[i].dp / b[i].dp - 1));
      for (int k = 0; k < 6; k++) EXPECT_NEAR(a[i].x[k], b[i].x[k], 1e-12);
    }
    report(std::string(wlf ? "sinter/wlf/size" : "sinter/size") +
               " vs scaled coefficients: max relative difference of delta_p",
           dmax);
    EXPECT_LT(dmax, 1e-10);
    EXPECT_GT(a.back().dp, 0.0);
  }
}

// a sphere on a wall: r_p = its radius (the mirror pair of two such spheres)
TEST(SizeScaling, WallContactUsesTheSphereRadius)
{
  const double r = 0.5, tau_ref = 5000.0, tau_c = tau_ref * r / R_REF, fa_c = FA * r / R_REF;
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-4 4 -4 4 -4 4"));
  const double z0 = r - 0.5 * fa_c / K1;    // wall overlap half the pair's
  cmds(lmp,
       {"create_atoms 1 single 0 0 " + num(-3 + z0), "set atom 1 diameter " + num(2 * r),
        "set group all density 1.0", "velocity all set 0 0 0", "pair_style granular",
        "pair_coeff * * " + law("sinter/size", FA, tau_ref, " " + num(R_REF)),
        "fix w all wall/gran granular sinter/size " + num(K1) + " " + num(2 * ETA) + " " +
            num(KCRIT) + " " + num(KC) + " " + num(PHI) + " 1 " + num(FA) + " " + num(tau_ref) +
            " 1 " + num(R_REF) +
            " damping velocity tangential linear_nohistory 0 0 zplane -3 NULL contacts",
        "neighbor 0.5 bin", "fix 1 all nve/sphere", "timestep 0.005", "thermo 1000000000"});
  double worst = 0.0;
  for (int k = 1; k <= 5; k++) {
    cmd(lmp, "run " + std::to_string(std::lround(0.02 * tau_c / 0.005)) + " post no");
    const double t = eval(lmp, "time");
    const double delta_wall = r - (gather(lmp, "x", 3)[2] + 3.0);
    // mirror pair: delta_pair = 2 delta_wall = r_p t / tau_c + f_a,c / k
    const double dp = r * t / tau_c;
    const double expected = 0.5 * (dp + fa_c / stiffness(dp, r));
    EXPECT_NEAR(delta_wall, expected, 0.01 * expected) << "t = " << t;
    worst = std::max(worst, std::fabs(delta_wall / expected - 1));
  }
  report("wall: max relative deviation of the overlap from the mirror pair's closed form", worst);
  delete lmp;
}

// the glassy variant freezes the neck with the force of the sintered state, whose
// f_a is the contact's own: the force is continuous across the switch
TEST(SizeScaling, GlassSwitchKeepsTheForceOfTheScaledContact)
{
  const double r1 = 1.0, r2 = 0.5, rp = 2.0 * r1 * r2 / (r1 + r2);
  // sinter/size at the fixed overlap 0.1 (no integrator), then the glassy words:
  // the force before and after the switch
  auto switched = [&](const std::string &glass) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
    cmds(lmp,
         {"create_atoms 1 single 0 0 0", "create_atoms 1 single 1.4 0 0",
          "set atom 1 diameter " + num(2 * r1), "set atom 2 diameter " + num(2 * r2),
          "set group all density 1.0", "velocity all set 0 0 0", "pair_style granular",
          "pair_coeff * * " + law("sinter/size", FA, 100.0, " " + num(R_REF)), "neighbor 1.0 bin",
          "timestep 1e-4", "thermo 1", "run 1000 post no"});
    const double fs = -gather(lmp, "f", 3)[0];
    cmds(lmp,
         {"pair_coeff * * " + glass + " damping viscoelastic tangential linear_nohistory 0 0",
          "run 1 post no"});
    const double fg = -gather(lmp, "f", 3)[0];
    delete lmp;
    return std::make_pair(fs, fg);
  };
  const std::string glass = "3e4 0 0.35 400 1000 " + num(FA) + " 0";
  const auto scaled = switched("sinter/glass/size " + glass + " " + num(R_REF));
  report("sinter/glass/size: relative force change across the switch",
         scaled.second / scaled.first - 1);
  EXPECT_NEAR(scaled.second / scaled.first, 1.0, 1e-12) << scaled.first << " " << scaled.second;
  // the control: plain sinter/glass takes f_a as given, so that the frozen neck carries
  // f_a (1 - r_p / r_ref) = f_a / 3 more tension than the sintered contact did
  const auto plain = switched("sinter/glass " + glass);
  EXPECT_NEAR(plain.first, scaled.first, 1e-14 * std::fabs(scaled.first));
  EXPECT_NEAR(plain.second - plain.first, -FA * (1.0 - rp / R_REF), 1e-9);
}

// a polydisperse packing: a run continued from a restart file = the run split in two
TEST(SizeScaling, RestartedPolydispersePackingContinuesTheRun)
{
  const std::string law = "sinter/size 100 5 1000 50 0.3 1 1 20 1 1.0 damping velocity "
                          "tangential linear_history 40 0.5 0.5";
  auto build = [&](LAMMPS_NS::LAMMPS *lmp) {
    const auto p = packing("on", "1 1 1", 4, 2, "20 1", true);
    cmds(lmp, p.system);
    cmds(lmp,
         {"variable d atom 1.8+0.04*((id*7)%11)", "set group all diameter v_d",
          "set group all density 0.2387", "pair_coeff * * " + law});
    return p;
  };
  // the packing's dynamics with the base wall of this law (defined once: a restarted
  // run hands the wall fix its contact history when it is defined)
  auto dynamics = [&](LAMMPS_NS::LAMMPS *lmp, const Packing &p) {
    for (const auto &c : p.dynamics)
      cmd(lmp,
          c.rfind("fix wall ", 0) == 0
              ? "fix wall all wall/gran granular " + law + " zplane -0.95 " + num(1.95 * 2 + 0.9)
              : c);
  };
  auto *lmp = open_lammps();
  auto p = build(lmp);
  dynamics(lmp, p);
  cmd(lmp, "run 800");
  const auto one = gather(lmp, "x", 3);
  delete lmp;

  lmp = open_lammps();
  p = build(lmp);
  dynamics(lmp, p);
  cmds(lmp, {"run 400", "write_restart size_restart.restart", "run 400"});
  const auto split = gather(lmp, "x", 3);
  delete lmp;
  lmp = open_lammps();
  cmd(lmp, "read_restart size_restart.restart");
  dynamics(lmp, p);
  cmd(lmp, "run 400");
  const auto restarted = gather(lmp, "x", 3);
  delete lmp;
  std::remove("size_restart.restart");
  // restart = split run exactly; both differ from the one run by the velocity-dependent
  // forces a run's setup recomputes (test_lammps_integration SplitRun: 1e-7 in such a
  // damped packing, for every model)
  const double periodic[3] = {4 * 1.95, 4 * 1.95, 0.0};
  const double d = max_distance(split, restarted, periodic);
  report("sinter/size: restarted run vs the split run, max position difference", d);
  EXPECT_LT(d, 1e-12);
  const double d1 = max_distance(one, restarted, periodic);
  report("sinter/size: restarted run vs one run, max position difference", d1);
  EXPECT_LT(d1, 1e-5);
}

TEST(SizeScaling, BadReferenceRadiusIsAnError)
{
  for (const std::string &words :
       {law("sinter/size", FA, 100.0, " 0"), law("sinter/size", FA, 100.0, " -1"),
        law("sinter/wlf/size", FA, 100.0, " 400 4 60 0"),
        std::string("sinter/glass/size 3e4 0 0.35 400 1000 1 0 -2 damping viscoelastic")}) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 3 -3 3 -3 3"));
    cmd(lmp, "pair_style granular");
    const std::string err = error_of(lmp, "pair_coeff * * " + words);
    EXPECT_NE(err.find("r_ref ="), std::string::npos) << words << ": " << err;
    EXPECT_NE(err.find("must be > 0"), std::string::npos) << words << ": " << err;
    delete lmp;
  }
  // one coefficient short: LAMMPS's own count check names the model
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 3 -3 3 -3 3"));
  cmd(lmp, "pair_style granular");
  const std::string err = error_of(lmp, "pair_coeff * * sinter/size 100 3 1000 50 0.5 1 1 100 1");
  EXPECT_FALSE(err.empty());
  EXPECT_NE(err.find("sinter/size"), std::string::npos) << err;
  delete lmp;
}
