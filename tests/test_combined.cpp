// Surface forces together with viscous flow (sinter/combined, sinter/wlf/combined)
// and particles that grow at constant volume (fix sinter/grow). Checked against
// - the free pair at rest (f_ep = f_a): x = delta_p / r_p follows
//   dx/dt = 1/tau_s + x^(1-n_a) / (n_a tau_a), in closed form for n_a = 3 and by
//   quadrature for n_a = 3/2;
// - the limits: no adhesion-driven law (tau_a NULL) is sinter, no viscous law
//   (tau_s NULL) is sinter with (tau_a, n_a); sinter/wlf/combined shifts both laws;
// - two equal spheres with growth: Pokluda's modified Frenkel curve, integrated
//   here from its own equation; the volume of every sphere in a packing (pair,
//   wall and periodic caps from the positions, by the textbook cap formula);
// - a wall contact = the mirror pair; restart = split run; neighbour lists rebuilt
//   for growth alone give the run of a large skin.
//
// Units: r = 1, density 1 (m_eff ~ 2.1), k1 = 100 (t_c ~ 0.45), dt = 0.005, tau >> t_c.

#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

const double K1 = 100.0, KCRIT = 1000.0, KC = 50.0, PHI = 0.5, FA = 1.0, ETA = 3.0, DT = 0.005;

// sinter/combined words: tau_s n (viscous law), then tau_a n_a growth
std::string combined(const std::string &tau_s, double n, const std::string &tau_a, double n_a,
                     int growth, double eta = ETA, const std::string &name = "sinter/combined",
                     const std::string &wlf = "")
{
  return name + " " + num(K1) + " " + num(eta) + " " + num(KCRIT) + " " + num(KC) + " " + num(PHI) +
      " 1 " + num(FA) + " " + tau_s + " " + num(n) + wlf + " " + tau_a + " " + num(n_a) + " " +
      std::to_string(growth) + " damping velocity tangential linear_nohistory 0 0";
}

std::string sinter(const std::string &tau_s, double n)
{
  return "sinter " + num(K1) + " " + num(ETA) + " " + num(KCRIT) + " " + num(KC) + " " + num(PHI) +
      " 1 " + num(FA) + " " + tau_s + " " + num(n) +
      " damping velocity tangential linear_nohistory 0 0";
}

struct Sample {
  double t, dp, a;    // time, delta_p of the contact, radius of atom 1
  std::vector<double> x;
};

// two spheres of radius 1 touching at the overlap fa / k1, at rest, with the pair law
// `words`; grow: fix sinter/grow; temperature: sinter/wlf's per-atom temperature
std::vector<Sample> pair_run(const std::string &words, double t_end, int nsamples,
                             bool grow = false, const std::string &temperature = "")
{
  std::vector<std::string> extra;
  if (grow) extra.push_back("fix grow all sinter/grow");
  std::vector<Sample> out;
  for (const auto &s :
       free_pair_run(1.0, 1.0, 2.0 - FA / K1, words, t_end, nsamples, temperature, extra))
    out.push_back({s.t, s.dp, s.radius[0], s.x});
  return out;
}

// t(x) of the free pair, x = delta_p / r_p: in u = x^n_a,
// t = integral_0^(x^n_a) du / (n_a u^(1 - 1/n_a) / tau_s + 1 / tau_a) (Simpson)
double quadrature_time(double x, double tau_s, double tau_a, double n_a)
{
  const int N = 20000;
  const double U = pow(x, n_a), h = U / N;
  auto f = [&](double u) {
    return 1.0 / (n_a * pow(u, 1.0 - 1.0 / n_a) / tau_s + 1.0 / tau_a);
  };
  double s = f(0.0) + f(U);
  for (int i = 1; i < N; i++) s += (i % 2 ? 4.0 : 2.0) * f(i * h);
  return s * h / 3.0;
}

// n_a = 3: dx/dt = B + A / x^2, A = 1/(3 tau_a), B = 1/tau_s:
// t = x / B - sqrt(A) / B^(3/2) atan(x sqrt(B / A))
double closed_form_time(double x, double tau_s, double tau_a)
{
  const double A = 1.0 / (3.0 * tau_a), B = 1.0 / tau_s;
  return x / B - sqrt(A) / pow(B, 1.5) * atan(x * sqrt(B / A));
}

// x of a time from t(x), increasing: bisection
double invert(const std::function<double(double)> &time_of, double t)
{
  double lo = 0.0, hi = PHI;
  for (int i = 0; i < 100; i++) {
    const double mid = 0.5 * (lo + hi);
    (time_of(mid) < t ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Pokluda, Bellehumeur, Vlachopoulos (1997): theta of time t, and a/a0 of theta
double pokluda_theta(double t, double tau)
{
  auto rate = [tau](double s) {    // d(theta^2)/dt
    if (s <= 0.0) return 1.0 / tau;
    const double th = sqrt(s), c = cos(th), sn = sin(th);
    return 2.0 * th * pow(2.0, -5.0 / 3.0) * c * sn * cbrt(2.0 - c) /
        (tau * (1.0 - c) * cbrt(1.0 + c));
  };
  const int N = 4000;
  const double h = t / N;
  double s = 0.0;
  for (int i = 0; i < N; i++) {
    const double k1 = rate(s), k2 = rate(s + 0.5 * h * k1), k3 = rate(s + 0.5 * h * k2),
                 k4 = rate(s + h * k3);
    s += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
  }
  return sqrt(s);
}

double pokluda_radius(double theta)
{
  const double c = cos(theta);
  return cbrt(4.0 / ((1.0 + c) * (1.0 + c) * (2.0 - c)));
}

// neck radius of two equal spheres of radius a at overlap d (the plastic neck at delta_p)
double equal_neck(double a, double d)
{
  return lens_radius(a, a, 2.0 * a - d);
}

}    // namespace

TEST(Combined, FreePairFollowsBothLawsAtOnce)
{
  const double tau_s = 5000.0, tau_a = 2.0e5;
  for (double n_a : {3.0, 1.5}) {
    const double ta = (n_a == 3.0) ? tau_a : 2.0e4;
    const auto runs = pair_run(combined(num(tau_s), 1, num(ta), n_a, 0), 0.2 * tau_s, 10);
    double worst = 0.0;
    for (const auto &s : runs) {
      // two spheres of radius 1: r_p = 2 R_eff = 1, x = delta_p
      const double xe = invert(
          [&](double v) {
            return n_a == 3.0 ? closed_form_time(v, tau_s, ta) : quadrature_time(v, tau_s, ta, n_a);
          },
          s.t);
      EXPECT_NEAR(s.dp, xe, 2e-3 * xe) << "n_a = " << n_a << " t = " << s.t;
      worst = std::max(worst, std::fabs(s.dp / xe - 1));
      // faster than either law alone
      EXPECT_GT(s.dp, s.t / tau_s);
      EXPECT_GT(s.dp, pow(s.t / ta, 1.0 / n_a));
    }
    report("free pair, n_a = " + num(n_a) + ": max relative deviation of delta_p/r_p from " +
               (n_a == 3.0 ? "the closed form" : "quadrature"),
           worst);
  }
}

// the closed form and the quadrature are one law: a check of the test's references
TEST(Combined, ClosedFormEqualsQuadrature)
{
  for (double x : {0.01, 0.05, 0.2, 0.45})
    EXPECT_NEAR(closed_form_time(x, 5000.0, 2.0e5), quadrature_time(x, 5000.0, 2.0e5, 3.0),
                1e-6 * closed_form_time(x, 5000.0, 2.0e5));
}

TEST(Combined, LimitsAreTheSinterLaws)
{
  // tau_a = NULL: sinter with (tau_s, n), bit for bit
  const auto a = pair_run(combined("4000", 1, "NULL", 3, 0), 400.0, 2);
  const auto b = pair_run(sinter("4000", 1), 400.0, 2);
  for (size_t i = 0; i < a.size(); i++)
    for (int k = 0; k < 6; k++) EXPECT_EQ(a[i].x[k], b[i].x[k]);
  // tau_s = NULL: sinter with (tau_a, n_a)
  for (double n_a : {3.0, 1.5}) {
    const auto c = pair_run(combined("NULL", 1, "30000", n_a, 0), 400.0, 2);
    const auto d = pair_run(sinter("30000", n_a), 400.0, 2);
    double dmax = 0.0;
    for (size_t i = 0; i < c.size(); i++) dmax = std::max(dmax, std::fabs(c[i].dp / d[i].dp - 1));
    report("tau_s = NULL, n_a = " + num(n_a) + " vs sinter with n = n_a: delta_p", dmax);
    EXPECT_LT(dmax, 1e-12);    // pow() for n_a = 1.5 as in sinter; n_a = 3: the same arithmetic
    EXPECT_GT(c.back().dp, 0.0);
  }
}

// sinter/wlf/combined at T = T_ref + 10 K: both laws run 1/a_T faster, as sinter/combined
// with both times multiplied by a_T
TEST(Combined, WlfShiftsBothLaws)
{
  const double aT = pow(10.0, -4.0 * 10.0 / (60.0 + 10.0));
  const auto a =
      pair_run(combined("4000", 1, "30000", 3, 0, ETA, "sinter/wlf/combined", " 400 4 60"), 300.0,
               3, false, "410");
  const auto b = pair_run(combined(num(4000 * aT), 1, num(30000 * aT), 3, 0), 300.0, 3);
  double dmax = 0.0;
  for (size_t i = 0; i < a.size(); i++) dmax = std::max(dmax, std::fabs(a[i].dp / b[i].dp - 1));
  report("sinter/wlf/combined vs shifted sinter/combined: delta_p", dmax);
  EXPECT_LT(dmax, 1e-10);
}

// sinter/size/combined, sinter/wlf/size/combined: a contact of r_p has f_a s, tau_s s
// and tau_a s^(2 n_a / 3), s = r_p / r_ref (the viscoelastic JKR neck: tau_a ~ r_p^(1/m),
// n_a = 3 / (2 m)); words of the /size form with r_ref and of the fixed form with the
// contact's own coefficients
std::string size_combined(const std::string &name, double fa, double tau_s, const std::string &mid,
                          double tau_a, double n_a)
{
  return name + " " + num(K1) + " " + num(ETA) + " " + num(KCRIT) + " " + num(KC) + " " + num(PHI) +
      " 1 " + num(fa) + " " + num(tau_s) + " 1" + mid + " " + num(tau_a) + " " + num(n_a) +
      " 0 damping velocity tangential linear_nohistory 0 0";
}

// the /size forms are the fixed forms given the coefficients of the contact's r_p
TEST(CombinedSize, EqualsCombinedWithTheContactsCoefficients)
{
  const double r_ref = 1.0, tau_s = 3000.0, tau_a = 30000.0;
  for (double r2 : {0.4, 4.0}) {
    const double r1 = 1.0, rp = 2.0 * r1 * r2 / (r1 + r2), s = rp / r_ref;
    for (double n_a : {3.0, 1.5, 2.0}) {
      for (bool wlf : {false, true}) {
        if (wlf && n_a != 3.0) continue;
        const std::string w = wlf ? " 400 4 60" : "", temp = wlf ? "410" : "";
        const std::string sized = wlf ? "sinter/wlf/size/combined" : "sinter/size/combined";
        const std::string fixed = wlf ? "sinter/wlf/combined" : "sinter/combined";
        const double d0 = r1 + r2 - FA * s / K1;
        const std::string mid = w + " " + num(r_ref);
        const auto a = free_pair_run(r1, r2, d0, size_combined(sized, FA, tau_s, mid, tau_a, n_a),
                                     300.0, 3, temp);
        const auto b = free_pair_run(
            r1, r2, d0,
            size_combined(fixed, FA * s, tau_s * s, w, tau_a * pow(s, 2.0 * n_a / 3.0), n_a), 300.0,
            3, temp);
        double dmax = 0.0;
        for (size_t i = 0; i < a.size(); i++) {
          dmax = std::max(dmax, std::fabs(a[i].dp / b[i].dp - 1));
          for (int k = 0; k < 6; k++)
            EXPECT_NEAR(a[i].x[k], b[i].x[k], 1e-12) << sized << " n_a = " << n_a;
        }
        char rp_text[16];
        snprintf(rp_text, sizeof(rp_text), "%.3g", s);
        report(sized + ", r_p/r_ref = " + rp_text + ", n_a = " + num(n_a) + " vs " + fixed +
                   " with tau_a (r_p/r_ref)^(2 n_a/3): delta_p",
               dmax);
        EXPECT_LT(dmax, 1e-10);
        EXPECT_GT(a.back().dp, 0.0);
      }
    }
  }
}

// the adhesion-driven law alone (tau_s NULL) on two contacts of r_p = 2/3 and 4/3:
// (delta_p / r_p)^n_a = t / tau_a(r_p), tau_a(r_p) = tau_a (r_p / r_ref)^(2 n_a / 3), so
// that the smaller contact runs u_a 2^(2 n_a / 3) times faster (4 for n_a = 3)
TEST(CombinedSize, AdhesionDrivenTimeScalesAsTheDerivedPower)
{
  const double r_ref = 1.0, tau_ref = 30000.0;
  for (double n_a : {3.0, 1.5}) {
    std::vector<std::vector<PairSample>> runs;
    std::vector<double> rps;
    double worst = 0.0;
    for (double r2 : {0.5, 2.0}) {
      const double r1 = 1.0, rp = 2.0 * r1 * r2 / (r1 + r2), s = rp / r_ref;
      const double tau_c = tau_ref * pow(s, 2.0 * n_a / 3.0);
      const std::string words = "sinter/size/combined " + num(K1) + " " + num(ETA) + " " +
          num(KCRIT) + " " + num(KC) + " " + num(PHI) + " 1 " + num(FA) + " NULL 1 " + num(r_ref) +
          " " + num(tau_ref) + " " + num(n_a) +
          " 0 damping velocity tangential linear_nohistory 0 0";
      runs.push_back(free_pair_run(r1, r2, r1 + r2 - FA * s / K1, words, 400.0, 4));
      rps.push_back(rp);
      for (const auto &p : runs.back()) {
        const double expected = rp * pow(p.t / tau_c, 1.0 / n_a);
        EXPECT_NEAR(p.dp, expected, 2e-3 * expected) << "n_a = " << n_a << " r_p = " << rp;
        worst = std::max(worst, std::fabs(p.dp / expected - 1));
        // the control: tau_a ~ r_p, the scaling of tau_s, misses it
        const double linear = rp * pow(p.t / (tau_ref * s), 1.0 / n_a);
        if (n_a != 1.5) EXPECT_GT(std::fabs(p.dp / linear - 1), 0.05);
      }
    }
    // u_a of the smaller contact over that of the larger: (r_p,2 / r_p,1)^(2 n_a / 3)
    const double ratio = pow(rps[1] / rps[0], 2.0 * n_a / 3.0);
    double dratio = 0.0;
    for (size_t i = 0; i < runs[0].size(); i++) {
      const double u0 = pow(runs[0][i].dp / rps[0], n_a), u1 = pow(runs[1][i].dp / rps[1], n_a);
      dratio = std::max(dratio, std::fabs(u0 / u1 / ratio - 1));
    }
    report("size/combined, tau_s NULL, n_a = " + num(n_a) +
               ": max relative deviation of delta_p from r_p (t / tau_a(r_p))^(1/n_a)",
           worst);
    report("size/combined, n_a = " + num(n_a) + ": u_a(r_p = 2/3) / u_a(r_p = 4/3) over " +
               num(ratio),
           dratio);
    EXPECT_LT(dratio, 6e-3);
  }
}

// two equal spheres, growth 1 and fix sinter/grow: the plastic neck follows Pokluda's
// modified Frenkel curve and the radius his a(theta); the controls show what each part does
TEST(Grow, TwoSpheresFollowModifiedFrenkel)
{
  const double tau = 5000.0;
  const double t_end = 0.3 * tau;    // x/a0 = 0.51
  struct Case {
    std::string label;
    int growth;
    bool grow;
  };
  for (const Case &c : {Case{"growth + Pokluda rate", 1, true},
                        Case{"growth, Frenkel rate", 0, true}, Case{"no growth", 0, false}}) {
    const auto runs = pair_run(combined(num(tau), 1, "NULL", 3, c.growth, 0.3), t_end, 30, c.grow);
    double worst = 0.0, worst_a = 0.0;
    for (const auto &s : runs) {
      const double theta = pokluda_theta(s.t, tau);
      const double am = pokluda_radius(theta), xm = am * sin(theta);
      const double x = equal_neck(s.a, s.dp);
      if (x < 0.05 || x > 0.5) continue;
      worst = std::max(worst, std::fabs(x / xm - 1));
      if (c.grow) worst_a = std::max(worst_a, std::fabs(s.a / am - 1));
    }
    report(c.label + ": max relative deviation of x/a0 from modified Frenkel (0.05 < x/a0 < 0.5)",
           worst);
    if (c.growth) {
      EXPECT_LT(worst, 0.01);
      // a / a0 - 1 reaches 4.4e-3; the elastic overlap f_a / k adds ~3 % to the caps
      report(c.label + ": max relative deviation of a/a0 from Pokluda's", worst_a);
      EXPECT_LT(worst_a, 3e-4);
    } else
      EXPECT_GT(worst, 0.02);    // each part alone misses the curve
  }
}

// every sphere of a sintered packing keeps its volume: sphere minus the caps of its
// pair (periodic images included) and base-wall contacts, by the textbook cap formula.
// The fix solves each radius with this step's positions, the neighbours' radii of the
// last step and the wall contact point of the last step: with those inputs the volume
// is exact; in the final state it is off by what one step's growth of the neighbours
// changes their caps
TEST(Grow, PackingConservesEachVolume)
{
  auto *lmp = open_lammps();
  const auto p = grown_packing("on", "1 1 1", 4, 2);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 1499");
  const auto x_prev = gather(lmp, "x", 3), r_prev = gather(lmp, "radius", 1);
  cmd(lmp, "run 1");
  const auto x = gather(lmp, "x", 3), r = gather(lmp, "radius", 1);
  const double L = p.period, zwall = -0.95;
  const int n = static_cast<int>(r.size());
  auto volume_error = [&](int i, const std::vector<double> &rj, bool lagged_wall, int &caps) {
    const double a = r[i];
    double V = 4.0 / 3.0 * M_PI * a * a * a;
    auto cap = [&](double h) {
      V -= M_PI * h * h * (3.0 * a - h) / 3.0;
      caps++;
    };
    for (int j = 0; j < n; j++)
      for (int sx = -1; sx <= 1; sx++)
        for (int sy = -1; sy <= 1; sy++) {
          if (j == i && sx == 0 && sy == 0) continue;
          const double dx = x[3 * j] + sx * L - x[3 * i], dy = x[3 * j + 1] + sy * L - x[3 * i + 1],
                       dz = x[3 * j + 2] - x[3 * i + 2];
          const double d = sqrt(dx * dx + dy * dy + dz * dz);
          const double other = (j == i) ? a : rj[j];
          if (d >= a + other) continue;
          cap((other * other - (a - d) * (a - d)) / (2.0 * d));    // cut by the radical plane
        }
    double dist = x[3 * i + 2] - zwall;
    if (lagged_wall) {
      double sx = x[3 * i] - x_prev[3 * i], sy = x[3 * i + 1] - x_prev[3 * i + 1];
      sx -= L * std::round(sx / L);    // the atom may have crossed the periodic boundary
      sy -= L * std::round(sy / L);
      dist = sqrt(dist * dist + sx * sx + sy * sy);
    }
    if (dist < a) cap(a - dist);
    return std::fabs(V / (4.0 / 3.0 * M_PI) - 1.0);
  };
  double exact = 0.0, state = 0.0, grown = 0.0, step = 0.0;
  int caps = 0, caps_state = 0;
  for (int i = 0; i < n; i++) {
    exact = std::max(exact, volume_error(i, r_prev, true, caps));
    state = std::max(state, volume_error(i, r, false, caps_state));
    grown = std::max(grown, r[i] - 1.0);
    step = std::max(step, r[i] - r_prev[i]);
  }
  report("packing: max relative volume error, with the inputs of the fix's solve", exact);
  report("packing: max relative volume error of the final state", state);
  report("packing: largest growth a/a0 - 1", grown);
  report("packing: largest growth in the last step", step);
  EXPECT_LT(exact, 1e-13);
  EXPECT_LT(state, 10.0 * step);    // ~ contacts x (x/a)^2 x one step's growth
  EXPECT_GT(grown, 0.005);
  EXPECT_GT(caps, 2 * n);
  EXPECT_GT(eval(lmp, "f_grow"), 1.0);
  delete lmp;
}

// a sphere on a wall grows as a sphere of the mirror pair: the same radius, the
// wall's overlap half the pair's
TEST(Grow, WallContactIsTheMirrorPair)
{
  const double tau = 5000.0;
  const auto pair = pair_run(combined(num(tau), 1, "30000", 3, 1), 1000.0, 4, true);
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-4 4 -4 4 -4 4"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 " + num(-3 + 1.0 - 0.5 * FA / K1), "set group all diameter 2.0",
        "set group all density 1.0", "velocity all set 0 0 0", "pair_style granular",
        "pair_coeff * * " + combined(num(tau), 1, "30000", 3, 1),
        "fix w all wall/gran granular " + combined(num(tau), 1, "30000", 3, 1, 2 * ETA) +
            " zplane -3 NULL contacts",
        "fix grow all sinter/grow wall w", "neighbor 0.5 bin", "fix 1 all nve/sphere",
        "timestep " + num(DT), "thermo_style custom step f_grow", "thermo 1000000000"});
  double worst = 0.0;
  for (const auto &s : pair) {
    cmd(lmp, "run " + std::to_string(std::lround(250.0 / DT)) + " post no");
    const double a = gather(lmp, "radius", 1)[0], z = gather(lmp, "x", 3)[2];
    const double dw = a - (z + 3.0), dpair = 2.0 * s.a - (s.x[3] - s.x[0]);
    EXPECT_NEAR(a, s.a, 1e-6 * (s.a - 1.0)) << "t = " << s.t;
    EXPECT_NEAR(dw, 0.5 * dpair, 1e-5 * dpair) << "t = " << s.t;
    worst = std::max(worst, std::fabs((a - 1.0) / (s.a - 1.0) - 1.0));
  }
  report("wall vs mirror pair: relative difference of the growth", worst);
  EXPECT_GT(pair.back().a, 1.0005);
  delete lmp;
}

// relax T: a sphere held on a wall (distance 0.8, no time integration) approaches the
// radius whose volume less the wall's cap is that of its start, a* (bisection), as
// a* + (1 - a*) exp(-t / T) after each step; relax 0 (the default) is a* at once
TEST(Grow, RelaxApproachesTheRootExponentially)
{
  auto excess = [](double a) {
    const double h = a - 0.8;
    return a * a * a - 1.0 - 0.25 * h * h * (3.0 * a - h);
  };
  double lo = 1.0, hi = 1.5;
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  const double root = 0.5 * (lo + hi), T = 10 * DT;
  for (const double relax : {0.0, T}) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-4 4 -4 4 -4 4"));
    cmds(lmp, {"create_atoms 1 single 0 0 -2.2", "set group all diameter 2.0",
               "set group all density 1.0", "pair_style granular",
               "pair_coeff * * " + combined("5000", 1, "30000", 3, 1),
               "fix w all wall/gran granular " + combined("5000", 1, "30000", 3, 1, 2 * ETA) +
                   " zplane -3 NULL contacts",
               "fix grow all sinter/grow wall w relax " + num(relax), "neighbor 0.5 bin",
               "timestep " + num(DT), "thermo_style custom step f_grow", "thermo 1000000000"});
    double worst = 0.0;
    for (int n = 1; n <= 30; n++) {
      cmd(lmp, "run 1 post no");
      const double a = gather(lmp, "radius", 1)[0];
      const double expected =
          (relax > 0.0) ? root + (1.0 - root) * std::exp(-n * DT / relax) : root;
      worst = std::max(worst, std::fabs(a - expected));
      EXPECT_NEAR(a, expected, 1e-13) << "relax " << relax << ", step " << n;
    }
    report(std::string(relax > 0.0 ? "relax 10 dt" : "relax 0") + ": radius - closed form, over 30 steps",
           worst);
    delete lmp;
  }
}

// restart: the radii are in the restart file, a0 in the fix's storage; a run split by
// write_restart / read_restart continues exactly; run 0 changes no radius
TEST(Grow, RestartContinuesTheRun)
{
  const auto p = grown_packing("on", "1 1 1", 4, 2);
  auto *lmp = open_lammps();
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 500");
  const auto r0 = gather(lmp, "radius", 1);
  cmd(lmp, "run 0 post no");
  EXPECT_EQ(gather(lmp, "radius", 1), r0);
  cmds(lmp, {"write_restart grow_restart.restart", "run 500"});
  const auto x_split = gather(lmp, "x", 3), r_split = gather(lmp, "radius", 1);
  delete lmp;
  lmp = open_lammps();
  cmd(lmp, "read_restart grow_restart.restart");
  cmds(lmp, p.dynamics);
  EXPECT_EQ(gather(lmp, "radius", 1), r0);
  cmd(lmp, "run 500");
  const auto x_rest = gather(lmp, "x", 3), r_rest = gather(lmp, "radius", 1);
  // a0 came back from the restart file: a fresh fix would take the grown radii as a0
  EXPECT_NEAR(eval(lmp, "f_grow[2]"), *std::max_element(r_rest.begin(), r_rest.end()), 1e-12);
  delete lmp;
  std::remove("grow_restart.restart");
  const double periodic[3] = {p.period, p.period, 0.0};
  const double d = max_distance(x_split, x_rest, periodic);
  double dr = 0.0;
  for (size_t i = 0; i < r_rest.size(); i++) dr = std::max(dr, std::fabs(r_rest[i] - r_split[i]));
  report("sinter/grow: restarted vs split run, max position difference", d);
  report("sinter/grow: restarted vs split run, max radius difference", dr);
  EXPECT_LT(d, 1e-12);
  EXPECT_LT(dr, 1e-12);
  EXPECT_GT(*std::max_element(r_rest.begin(), r_rest.end()), 1.005);
}

// growth alone must rebuild the lists: atoms that do not move (no time integration),
// sphere B (r = 1) overlapping A and 0.005 away from C (r = 1.5), skin 0.004, so that
// the pair B-C is not in the list of the first build; B grows by ~0.009 in its first
// step, beyond half the skin: the forced rebuild finds B-C, and C grows through it
TEST(Grow, NeighbourListsFollowTheGrowth)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 8 -3 3 -3 3"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0", "create_atoms 1 single 1.6 0 0",
        "create_atoms 1 single 4.105 0 0", "set group all diameter 2.0", "set atom 3 diameter 3.0",
        "set group all density 1.0", "pair_style granular", "pair_coeff * * " + sinter("NULL", 1),
        "neighbor 0.004 bin", "neigh_modify every 1 delay 0 check yes", "fix grow all sinter/grow",
        "compute pl all pair/local dist", "compute np all reduce sum c_pl inputs local",
        "timestep " + num(DT), "thermo_style custom step f_grow[3] c_np", "thermo 1"});
  cmd(lmp, "run 6 post no");    // one run: its setup's build is the only unforced one
  const auto r = gather(lmp, "radius", 1);
  const double forced = eval(lmp, "f_grow[3]");
  report("sphere B: a/a0 - 1", r[1] - 1.0);
  report("rebuilds forced by growth", forced);
  report("sphere C after B reached it: a/a0 - 1", r[2] / 1.5 - 1.0);
  EXPECT_GT(r[1] - 1.0, 0.005);
  const double a3 = r[2];
  EXPECT_GE(forced, 1.0);
  EXPECT_GT(a3, 1.5);
  delete lmp;
}

TEST(Combined, BadInputIsAnError)
{
  struct Bad {
    std::string words, expected;
  };
  for (const Bad &b :
       {Bad{combined("100", 1, "0", 3, 0), "tau_a = 0 must be > 0"},
        Bad{combined("100", 1, "-5", 3, 0), "tau_a = -5 must be > 0"},
        Bad{combined("100", 1, "100", 0, 0), "n_a = 0 must be > 0"},
        Bad{combined("100", 1, "100", 3, 2), "growth = 2 must be 0"},
        Bad{combined("100", 3, "100", 3, 1), "needs n = 1"},
        Bad{combined("100", 1, "100", 3, 0, ETA, "sinter/wlf/combined", " 400 4 0"), "C2 = 0"},
        Bad{"sinter/combined 100 3 1000 50 0.5 1 1 100 1 100 3 damping velocity",
            "sinter/combined"}}) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 3 -3 3 -3 3"));
    cmd(lmp, "pair_style granular");
    const std::string err = error_of(lmp, "pair_coeff * * " + b.words);
    EXPECT_NE(err.find(b.expected), std::string::npos) << b.words << ": " << err;
    delete lmp;
  }
}

TEST(Grow, BadInputIsAnError)
{
  struct Bad {
    std::vector<std::string> setup;
    std::string command, expected;
  };
  const std::string law = combined("100", 1, "NULL", 3, 1);
  const std::vector<std::string> ok = {"create_atoms 1 single 0 0 0", "set group all diameter 2",
                                       "set group all density 1",     "pair_style granular",
                                       "pair_coeff * * " + law,       "fix 1 all nve/sphere"};
  auto with = [&](std::vector<std::string> extra) {
    auto v = ok;
    v.insert(v.end(), extra.begin(), extra.end());
    return v;
  };
  for (const Bad &b : {
           Bad{ok, "fix g all sinter/grow speed 2", "Unknown fix sinter/grow keyword speed"},
           Bad{ok, "fix g all sinter/grow wall", "fix sinter/grow wall"},
           Bad{ok, "fix g all sinter/grow shared maybe", "shared maybe: expected yes, no or all"},
           Bad{ok, "fix g all sinter/grow shared", "fix sinter/grow shared"},
           Bad{ok, "fix g all sinter/grow relax -1", "relaxation time must be >= 0"},
           Bad{ok, "fix g all sinter/grow relax", "fix sinter/grow relax"},
           Bad{with({"fix g all sinter/grow wall nowall"}), "run 1",
               "wall fix ID nowall does not exist"},
           Bad{with({"fix g all sinter/grow wall 1"}), "run 1",
               "fix 1 is a nve/sphere, not a fix wall/gran"},
           Bad{with({"fix w all wall/gran granular " + law + " zplane -2.9 NULL",
                     "fix g all sinter/grow wall w"}),
               "run 1", "must have the contacts keyword"},
           Bad{with({"fix g all sinter/grow", "create_atoms 1 single 2 0 0"}), "run 1",
               "define it after the atoms are created"},
           Bad{{"create_atoms 1 single 0 0 0", "set group all diameter 2",
                "set group all density 1", "pair_style granular", "pair_coeff * * " + law,
                "fix g all sinter/grow", "pair_style zero 3", "pair_coeff * *"},
               "run 1",
               "requires pair_style granular"},
       }) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 3 -3 3 -3 3"));
    cmds(lmp, b.setup);
    const std::string err = error_of(lmp, b.command);
    EXPECT_NE(err.find(b.expected), std::string::npos) << b.command << ": " << err;
    delete lmp;
  }
  // no radius: atom_style atomic
  auto *lmp = open_lammps();
  cmds(lmp,
       {"units si", "atom_style atomic", "region box block -3 3 -3 3 -3 3", "create_box 1 box"});
  const std::string err = error_of(lmp, "fix g all sinter/grow");
  EXPECT_NE(err.find("requires atom attributes radius and rmass"), std::string::npos) << err;
  delete lmp;
}

// growth beyond half the neighbour cutoff in one run stops the run with a message
TEST(Grow, GrowthBeyondTheCutoffIsAnError)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-4 6 -4 4 -4 4"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0", "create_atoms 1 single 1.9 0 0",
        "set group all diameter 2.0", "set group all density 1.0", "pair_style granular",
        "pair_coeff * * " + combined("2", 1, "NULL", 3, 1), "neighbor 0.001 bin",
        "fix 1 all nve/sphere", "fix grow all sinter/grow", "timestep " + num(DT)});
  const std::string err = error_of(lmp, "run 20000");
  EXPECT_NE(err.find("beyond half the neighbour cutoff"), std::string::npos) << err;
  delete lmp;
}
