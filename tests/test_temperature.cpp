// sinter/wlf: sintering whose time scale follows the WLF shift of the melt
// viscosity at the contact temperature, checked against
// - sinter itself at T = T_ref (a_T = 1), on the serial packing;
// - the closed form delta_p / r_p = (t / (tau_s a_T))^(1/n) of a free pair at a
//   constant temperature, and at two different temperatures (the contact's is
//   their mean), for a pair and for a sphere on a wall at another temperature;
// - a quadrature of u = int dt / (tau_s a_T(T(t))) for a free pair heated at a
//   constant rate through T_ref - C2, where sintering starts;
// - bad input: no temperature, NaN or negative temperatures, coefficients.
// The reference WLF factor is written out here, not taken from the model.
//
// Units as in test_sintering.cpp: r = 1, m = 1, k1 = 100, f_a = 1; temperatures in K.

#include "lammps_fixture.h"

#include "atom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

constexpr double T_REF = 400.0, C1 = 4.0, C2 = 60.0;    // = WLF_PACKING
constexpr double K1 = 100.0, KCRIT = 1000.0, KC = 50.0, PHI = 0.5, FA = 1.0, ETA = 5.0;
constexpr double DT = 0.005;

// 1 / a_T: log10 a_T = -C1 (T - T_ref) / (C2 + T - T_ref); no sintering at T <= T_ref - C2
double speedup(double T)
{
  const double dT = T - T_REF;
  return (C2 + dT > 0.0) ? std::pow(10.0, C1 * dT / (C2 + dT)) : 0.0;
}

std::string law(double tau_s, double n, double eta = ETA)
{
  return sinter_model(K1, eta, KCRIT, KC, PHI, 1.0, FA, num(tau_s), n, WLF_PACKING);
}

struct FreePair {
  double Ti, Tj;        // initial temperatures of atoms 1 and 2
  double rate = 0.0;    // heating rate dT/dt (K/s) of both atoms
  double tau_s, n, t_end;
  int nsamples = 20;
};

struct Sample {
  double t, dp;
};

// two spheres of radius 1 touching at the equilibrium overlap f_a / k1, at rest,
// temperatures held (heat none: no conduction) or raised at a constant rate by a
// constant heat input Q = m c_p dT/dt (fix add/heat, integrated by fix heat/flow)
std::vector<Sample> run_pair(const FreePair &c)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-4 6 -4 4 -4 4"));
  cmds(lmp,
       {TEMPERATURE_PROPERTY, "create_atoms 1 single 0 0 0",
        "create_atoms 1 single " + num(2.0 - FA / K1) + " 0 0", "set type 1 diameter 2.0",
        "set type 1 density " + num(3.0 / (4.0 * M_PI)), "velocity all set 0 0 0",
        "set atom 1 temperature " + num(c.Ti), "set atom 2 temperature " + num(c.Tj),
        "pair_style granular", "pair_coeff * * " + law(c.tau_s, c.n) + " heat none",
        "neighbor 0.5 bin", "fix 1 all nve/sphere", "fix heat all heat/flow constant 1",
        "timestep " + num(DT), "compute pl all pair/local p13 p15",
        "compute pr all reduce max c_pl[1] c_pl[2] inputs local",
        "thermo_style custom step c_pr[1]", "thermo 1000000000"});
  if (c.rate != 0.0)
    cmds(lmp, {"variable q atom mass*" + num(c.rate), "fix ramp all add/heat constant v_q"});
  std::vector<Sample> out;
  const long chunk = std::lround(c.t_end / DT) / c.nsamples;
  for (int k = 0; k < c.nsamples; k++) {
    cmd(lmp, "run " + std::to_string(chunk) + " post no");
    out.push_back({eval(lmp, "time"), eval(lmp, "c_pr[1]")});
  }
  delete lmp;
  return out;
}

// ---------------------------------------------------------------------------
// at T_ref, sinter/wlf is sinter

TEST(Temperature, AtReferenceEqualsSinter)
{
  std::vector<std::vector<double>> x;
  std::vector<double> dp;
  for (const std::string temperature : {std::string(), WLF_T_REF}) {
    const auto p = packing("on", "1 1 1", 5, 4, "20 1", true, temperature);
    auto *lmp = open_lammps();
    cmds(lmp, p.system);
    cmds(lmp, p.dynamics);
    cmd(lmp, "run 2000");
    x.push_back(gather(lmp, "x", 3));
    dp.push_back(eval(lmp, "c_neck[4]"));
    delete lmp;
  }
  const double periodic[3] = {5 * 1.95, 5 * 1.95, 0.0};
  report("sinter/wlf at T_ref vs sinter: max position difference",
         max_distance(x[0], x[1], periodic));
  EXPECT_GT(dp[0], 0.05) << "the packing must sinter";
  EXPECT_LT(max_distance(x[0], x[1], periodic), 1e-13);
  EXPECT_NEAR(dp[1], dp[0], 1e-13 * dp[0]);
}

// ---------------------------------------------------------------------------
// constant temperatures: delta_p / r_p = (t / (tau_s a_T))^(1/n), r_p = 1

struct Constant {
  double Ti, Tj, n;
};

class ConstantTemperature : public ::testing::TestWithParam<Constant> {};

TEST_P(ConstantTemperature, FreePairFollowsShiftedClosedForm)
{
  const auto c = GetParam();
  const double tau_s = (c.n == 1.0) ? 5000.0 : 1.0e6;
  const double Tc = 0.5 * (c.Ti + c.Tj);    // the documented contact temperature
  const double tau = tau_s / speedup(Tc);
  const double t_end = (c.n == 1.0) ? 0.1 * tau : 1.0e-3 * tau;
  const auto samples = run_pair({c.Ti, c.Tj, 0.0, tau_s, c.n, t_end});
  double dmax = 0.0;
  int compared = 0;
  for (const auto &s : samples) {
    const double expected = std::pow(s.t / tau, 1.0 / c.n);
    if (expected < 0.05 && c.n != 1.0) continue;    // the damped fast start of n = 3
    dmax = std::max(dmax, std::fabs(s.dp / expected - 1.0));
    EXPECT_NEAR(s.dp, expected, 0.005 * expected) << "t = " << s.t;
    compared++;
  }
  EXPECT_GE(compared, 15);
  report("T_i T_j = " + num(c.Ti) + " " + num(c.Tj) + ", n = " + num(c.n) +
             ": max relative deviation from (t/(tau_s a_T))^(1/n)",
         dmax);
  if (c.Ti != c.Tj) {
    // the rate of the mean temperature, not the mean of the two rates
    const double tau_mean_rate = tau_s / (0.5 * (speedup(c.Ti) + speedup(c.Tj)));
    const double alt = std::pow(samples.back().t / tau_mean_rate, 1.0 / c.n);
    EXPECT_GT(std::fabs(alt / samples.back().dp - 1.0), 0.1) << "the test must tell them apart";
  }
}

// a_T = 0.22 (T_ref + 10 K: 4.6 times faster), 4.6 (T_ref - 10 K), and two
// atoms 20 K apart whose mean is T_ref + 5 K
INSTANTIATE_TEST_SUITE_P(WLF, ConstantTemperature,
                         ::testing::Values(Constant{410, 410, 1}, Constant{390, 390, 1},
                                           Constant{410, 410, 3}, Constant{415, 395, 1},
                                           Constant{395, 415, 1}, Constant{415, 395, 3}));

// a sphere at T_i on a wall at T_w (fix wall/gran temperature): the contact is at
// (T_i + T_w) / 2, and delta_p of the wall contact is half the pair's
TEST(Temperature, WallContactAtMeanOfSphereAndWall)
{
  const double Ti = 415.0, Tw = 395.0, tau_s = 5000.0;
  const double tau = tau_s / speedup(0.5 * (Ti + Tw));
  const double t_end = 0.1 * tau;
  for (const char *wall_temperature : {"395", "v_Tw"}) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-4 4 -4 4 0 6"));
    cmds(lmp,
         {TEMPERATURE_PROPERTY, "create_atoms 1 single 0 0 " + num(1.0 - 0.5 * FA / K1),
          "set type 1 diameter 2.0", "set type 1 density " + num(3.0 / (4.0 * M_PI)),
          "velocity all set 0 0 0", "set atom 1 temperature " + num(Ti),
          "variable Tw equal " + num(Tw), "pair_style granular",
          "pair_coeff * * " + law(tau_s, 1.0) + " heat none",
          "fix w all wall/gran granular " + law(tau_s, 1.0, 2.0 * ETA) +
              " heat none zplane 0.0 NULL contacts temperature " + wall_temperature,
          "fix 1 all nve/sphere", "fix heat all heat/flow constant 1", "timestep " + num(DT),
          "compute wr all reduce max f_w[9]", "thermo_style custom step c_wr",
          "thermo 1000000000"});
    const long chunk = std::lround(t_end / DT) / 10;
    for (int k = 1; k <= 10; k++) {
      cmd(lmp, "run " + std::to_string(chunk) + " post no");
      const double expected = 0.5 * eval(lmp, "time") / tau;    // half the pair's delta_p
      EXPECT_NEAR(eval(lmp, "c_wr"), expected, 0.005 * expected) << wall_temperature;
    }
    delete lmp;
  }
}

// ---------------------------------------------------------------------------
// a linear ramp through T_ref - C2 = 340 K to 420 K: u(t) = int_0^t dt' / (tau_s
// a_T(T(t'))) by Simpson's rule, delta_p / r_p = u^(1/n)

double quadrature(double T0, double rate, double tau_s, double t)
{
  const int m = 20000;    // even
  const double h = t / m;
  double sum = speedup(T0) + speedup(T0 + rate * t);
  for (int i = 1; i < m; i++) sum += (i % 2 ? 4.0 : 2.0) * speedup(T0 + rate * i * h);
  return sum * h / 3.0 / tau_s;
}

TEST(Temperature, LinearRampFollowsQuadrature)
{
  const double T0 = 330.0, T1 = 420.0;
  for (double n : {1.0, 3.0}) {
    // at 420 K, sintering is 10 times as fast as at T_ref: tau_s is 4 times that of
    // the constant-temperature tests, so that the damping drag of the approach,
    // eta d(delta)/dt, stays below 0.3 % of f_a
    const double tau_s = (n == 1.0) ? 2.0e4 : 4.0e6;
    const double t_end = 2000.0, rate = (T1 - T0) / t_end;
    const auto samples = run_pair({T0, T0, rate, tau_s, n, t_end, 40});
    double dmax = 0.0;
    int compared = 0;
    for (const auto &s : samples) {
      const double T = T0 + rate * s.t;
      const double expected = std::pow(quadrature(T0, rate, tau_s, s.t), 1.0 / n);
      if (T <= T_REF - C2) EXPECT_EQ(s.dp, 0.0) << "no sintering at T = " << T;
      if (expected < 0.005) continue;    // not yet sintered: relative deviation meaningless
      dmax = std::max(dmax, std::fabs(s.dp / expected - 1.0));
      EXPECT_NEAR(s.dp, expected, 0.005 * expected) << "n = " << n << " T = " << T;
      compared++;
    }
    EXPECT_GE(compared, 8) << n;
    EXPECT_GT(samples.back().dp, 0.05) << "the ramp must sinter";
    report("ramp 330 -> 420 K, n = " + num(n) + ": max relative deviation from quadrature", dmax);
  }
}

// below T_ref - C2 (and exactly there) nothing sinters; just above, very slowly
TEST(Temperature, NoSinteringAtOrBelowDivergence)
{
  for (double T : {200.0, 339.0, 340.0}) {
    const auto s = run_pair({T, T, 0.0, 1.0, 1.0, 5.0, 1});
    EXPECT_EQ(s.back().dp, 0.0) << T;
  }
  const auto s = run_pair({345.0, 345.0, 0.0, 1.0, 1.0, 5.0, 1});
  const double expected = 5.0 * speedup(345.0);    // 1e-44
  EXPECT_NEAR(s.back().dp, expected, 1e-3 * expected);
}

// ---------------------------------------------------------------------------
// bad input

std::vector<std::string> pair_setup(bool temperature = true)
{
  auto c = closed_box("-3 5 -3 3 -3 3", 2);
  if (temperature) c.push_back(TEMPERATURE_PROPERTY);
  c.insert(c.end(),
           {"create_atoms 1 single 0 0 0", "create_atoms 2 single 1.99 0 0",
            "set group all diameter 2.0", "set group all density 1.0", "pair_style granular",
            "fix 1 all nve/sphere", "timestep 0.001"});
  if (temperature)
    c.insert(c.end(), {"set group all temperature 400", "fix heat all heat/flow constant 1"});
  return c;
}

// the cases of a contact without a valid temperature: each run stops with an ERROR
struct NoTemperature {
  const char *name;
  bool property;                        // fix property/atom temperature heatflow defined
  std::vector<std::string> commands;    // after pair_setup()
  bool nan_atom1;                       // then set atom 1's temperature to NaN
  std::string message;
};

class TemperatureErrors : public ::testing::TestWithParam<NoTemperature> {};

TEST_P(TemperatureErrors, RunStops)
{
  const auto &c = GetParam();
  auto *lmp = open_lammps();
  cmds(lmp, pair_setup(c.property));
  cmds(lmp, c.commands);
  if (c.nan_atom1) {
    cmd(lmp, "run 0 post no");
    for (int i = 0; i < lmp->atom->nlocal; i++)
      if (lmp->atom->tag[i] == 1) lmp->atom->temperature[i] = std::nan("");
  }
  const std::string err = error_of(lmp, "run 10");
  EXPECT_NE(err.find(c.message), std::string::npos) << c.name << ": " << err;
  delete lmp;
}

const std::string PAIR_HEAT = "pair_coeff * * " + law(100.0, 1.0) + " heat none";

INSTANTIATE_TEST_SUITE_P(
    WLF, TemperatureErrors,
    ::testing::Values(
        NoTemperature{"no heat sub-model",
                      true,
                      {"pair_coeff * * " + law(100.0, 1.0)},
                      false,
                      "has no temperature: give a heat sub-model"},
        NoTemperature{
            "wall without heat sub-model",
            true,
            {PAIR_HEAT, "fix w all wall/gran granular " + law(100.0, 1.0) + " zplane -0.99 NULL"},
            false,
            "has no temperature"},
        NoTemperature{"atom style without temperature",
                      false,
                      {PAIR_HEAT},
                      false,
                      "requires atom style with temperature property"},
        // a heat sink of 1e6 W per kg takes the atoms below 0 K within a step
        NoTemperature{
            "negative temperature",
            true,
            {PAIR_HEAT, "variable q atom -mass*1e6", "fix sink all add/heat constant v_q"},
            false,
            "contact temperatures -"},
        NoTemperature{"NaN temperature", true, {PAIR_HEAT}, true, "contact temperatures nan"}));

struct BadCoeffs {
  std::string coeffs, message;
};

class WLFCoefficients : public ::testing::TestWithParam<BadCoeffs> {};

TEST_P(WLFCoefficients, PairCoeffAndWall)
{
  const std::string rest = " damping velocity tangential linear_history 500 0.5 0.3 heat none";
  for (bool wall : {false, true}) {
    auto *lmp = open_lammps();
    cmds(lmp, pair_setup());
    std::string err;
    if (wall) {
      cmd(lmp, "pair_coeff * * " + law(100.0, 1.0) + " heat none");
      err = error_of(lmp,
                     "fix w all wall/gran granular sinter/wlf " + GetParam().coeffs + rest +
                         " zplane -3 NULL temperature 400");
    } else {
      err = error_of(lmp, "pair_coeff * * sinter/wlf " + GetParam().coeffs + rest);
    }
    EXPECT_NE(err.find(GetParam().message), std::string::npos)
        << (wall ? "wall: " : "pair: ") << GetParam().coeffs << ": " << err;
    delete lmp;
  }
}

INSTANTIATE_TEST_SUITE_P(
    WLF, WLFCoefficients,
    ::testing::Values(BadCoeffs{"1000 5 10000 500 0.2 1 1 100 1 0 4 60", "T_ref = 0 must be > 0"},
                      BadCoeffs{"1000 5 10000 500 0.2 1 1 100 1 -400 4 60", "T_ref = -400"},
                      BadCoeffs{"1000 5 10000 500 0.2 1 1 100 1 400 -4 60", "C1 = -4 must be >= 0"},
                      BadCoeffs{"1000 5 10000 500 0.2 1 1 100 1 400 4 0", "C2 = 0 must be > 0"},
                      BadCoeffs{"1000 5 10000 500 0.2 1 1 100 1 400 4 400",
                                "C2 = 400 must be > 0 and below"},
                      BadCoeffs{"1000 5 10000 500 0.2 1 1 100 1 400 4 nan",
                                "Coefficient 12 of granular sinter/wlf model must be a number"},
                      BadCoeffs{"-1 5 10000 500 0.2 1 1 100 1 400 4 60",
                                "Illegal sinter/wlf normal model: k1 = -1"},
                      BadCoeffs{"1000 5 10000 500 0.2 1 1 0 1 400 4 60", "tau_s = 0"},
                      BadCoeffs{"1000 5 10000 500 0.2 1 1 100 1 400 4",
                                "Coefficient 12 of granular sinter/wlf"}));

TEST(TemperatureMixing, DifferentWLFConstants)
{
  auto *lmp = open_lammps();
  cmds(lmp, pair_setup());
  cmd(lmp, "pair_coeff 1 1 " + law(100.0, 1.0) + " heat none");
  cmd(lmp,
      "pair_coeff 2 2 " + sinter_model(K1, ETA, KCRIT, KC, PHI, 1.0, FA, "100", 1.0, "410 4 60") +
          " heat none");
  const std::string err = error_of(lmp, "run 0");
  EXPECT_NE(err.find("Cannot mix sinter/wlf normal models with different T_ref"), std::string::npos)
      << err;
  delete lmp;
}

// mixing types with the same WLF constants gives the 1-2 contact exactly the
// coefficients of the explicit pair_coeff * *: the same trajectory to the last bit
TEST(TemperatureMixing, EqualConstantsMixToThemselves)
{
  std::vector<std::vector<double>> x;
  for (bool mixed : {false, true}) {
    auto *lmp = open_lammps();
    cmds(lmp, pair_setup());
    cmd(lmp, "set group all temperature 410");
    if (mixed)
      cmds(lmp,
           {"pair_coeff 1 1 " + law(100.0, 1.0) + " heat none",
            "pair_coeff 2 2 " + law(100.0, 1.0) + " heat none"});
    else
      cmd(lmp, "pair_coeff * * " + law(100.0, 1.0) + " heat none");
    cmd(lmp, "run 2000");
    x.push_back(gather(lmp, "x", 3));
    delete lmp;
  }
  EXPECT_GT(x[0][3] - x[0][0], 0.0);
  EXPECT_LT(x[0][3] - x[0][0], 1.99) << "the pair must sinter";
  EXPECT_EQ(x[0], x[1]);
}

}    // namespace
