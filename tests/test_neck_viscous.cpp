// The viscous resistance of hot necks (tangential and rolling neck/viscous,
// doc/gran_sub_mod_neck_viscous.rst): Maxwell elements whose dashpots are
// beta_t eta x and beta_r eta x^3 / R_eff^2, with eta = f_a tau_s / (pi r_p^2)
// the viscosity the viscous law implies and x the neck radius.
//
// Closed forms: two spheres held at a fixed overlap (no time integration, so the
// neck radius and the viscosity stay constant) sheared or rolled at a constant
// relative velocity v: the Maxwell element's force is c v (1 - exp(-t / tau)),
// tau = c / k, plus the damping term gamma v; a sphere on a wall is its mirror
// pair. Then: the stiff limit stays stable where an explicit dashpot of the same
// coefficient explodes, a run split by a restart file is one run, and bad input
// ends in an ERROR.

#include "lammps_fixture.h"

#include "atom.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace sinter_test;

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double FA = 1.0, TAU_S = 20.0, DT = 1e-3;
// sinter k1 eta_n0 kcrit kc phi psi f_a tau_s n, with the damping given
std::string law(double eta_n0)
{
  return "sinter 1000 " + num(eta_n0) + " 10000 500 0.2 1 " + num(FA) + " " + num(TAU_S) +
      " 1 damping velocity";
}

// eta the viscous law implies for two spheres of r_p = 2 R_eff (f_a = 3 pi gamma
// R_eff, tau_s = 2 eta r_p / (3 gamma))
double melt_viscosity(double rp)
{
  const double gamma = FA / (3.0 * PI * 0.5 * rp);
  return 3.0 * gamma * TAU_S / (2.0 * rp);
}

struct Sample {
  double f[3], torque[3];
};

// the runs of the list, force and torque of atom 1 after each; closes LAMMPS
std::vector<Sample> run_and_sample(LAMMPS_NS::LAMMPS *lmp, const std::vector<int> &runs)
{
  std::vector<Sample> out;
  for (int n : runs) {
    cmd(lmp, "run " + std::to_string(n) + " post no");
    const auto f = gather(lmp, "f", 3), t = gather(lmp, "torque", 3);
    out.push_back({{f[0], f[1], f[2]}, {t[0], t[1], t[2]}});
  }
  delete lmp;
  return out;
}

// two unit spheres at distance 1.9 with `models` after the normal law, atom 2
// given velocity VEL and each spin OMEGA1, OMEGA2; no integration: the geometry
// stays. Returns force and torque of atom 1 after each run of the list.
std::vector<Sample> held_pair(const std::string &models, const std::string &vel,
                              const std::string &omega1, const std::string &omega2,
                              const std::vector<int> &runs, double eta_n0 = 0.0)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0", "create_atoms 1 single 1.9 0 0", "set type 1 diameter 2.0",
        "set type 1 density 1.0", "velocity all set 0 0 0", "set atom 2 " + vel,
        "set atom 1 omega " + omega1, "set atom 2 omega " + omega2, "pair_style granular",
        "pair_coeff * * " + law(eta_n0) + " " + models, "neighbor 0.5 bin", "timestep " + num(DT),
        "thermo_modify lost ignore"});
  return run_and_sample(lmp, runs);
}

// a unit sphere 0.95 above the wall z = 0 (the mirror pair of held_pair), with the
// wall's `models`, velocity and spin; force and torque after each run
std::vector<Sample> held_on_wall(const std::string &models, const std::string &vel,
                                 const std::string &omega, const std::vector<int> &runs)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 3 -3 3 -0.5 3"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0.95", "set type 1 diameter 2.0", "set type 1 density 1.0",
        "velocity all set 0 0 0", "set atom 1 " + vel, "set atom 1 omega " + omega,
        "pair_style granular", "pair_coeff * * " + law(0) + " tangential linear_nohistory 0 0",
        "fix wall all wall/gran granular " + law(0) + " " + models + " zplane 0.0 NULL",
        "neighbor 0.5 bin", "timestep " + num(DT)});
  return run_and_sample(lmp, runs);
}

const std::vector<int> RUNS = {20, 80, 400};    // ends at 20, 100, 500 steps
double steps_at(size_t k)
{
  double s = 0;
  for (size_t i = 0; i <= k; i++) s += RUNS[i];
  return s;
}

}    // namespace

// sliding: f_y = c v (1 - exp(-t/tau)) + gamma v, c = beta_t eta x, tau = c / k_t;
// k_t = 100: dt / tau = 0.016 (the step's exponential), k_t = 10: 0.0016 (its series)
TEST(NeckViscous, ShearedPairIsTheMaxwellClosedForm)
{
  const double beta = PI, v = 0.01;
  const double x = lens_radius(1, 1, 1.9), eta = melt_viscosity(1.0), c = beta * eta * x;
  for (const auto &[kt, xt] : {std::pair{100.0, 0.0}, {100.0, 0.5}, {10.0, 0.0}}) {
    const double eta_n0 = 4.0, gamma = xt * eta_n0;
    const auto s = held_pair("tangential neck/viscous " + num(kt) + " " + num(xt) + " " + num(beta),
                             "vy " + num(v), "0 0 0", "0 0 0", RUNS, eta_n0);
    for (size_t k = 0; k < RUNS.size(); k++) {
      const double t = steps_at(k) * DT;
      const double ref = c * v * (1.0 - exp(-t * kt / c)) + gamma * v;
      report("sheared pair, dt/tau = " + num(DT * kt / c) + ", t/tau = " + num(t * kt / c) +
                 ", x_gamma_t " + num(xt) + ": f / closed form - 1",
             s[k].f[1] / ref - 1);
      EXPECT_NEAR(s[k].f[1] / ref, 1.0, 1e-10) << "t = " << t << " xt = " << xt;
      EXPECT_NEAR(s[k].f[2], 0.0, 1e-15);
    }
    // after 8 relaxation times the neck flows: f = (beta_t eta x + gamma) v
    if (kt == 100.0) EXPECT_NEAR(s.back().f[1] / ((c + gamma) * v), 1.0, 1e-3);
  }
}

// rolling: equal and opposite spins (no sliding), M = beta_r eta x^3 (w1 - w2)
// (1 - exp(-t/tau)), tau = c_r / k_r = beta_r eta / (4/3 E*)
TEST(NeckViscous, RolledPairIsTheMaxwellClosedForm)
{
  const double estar = 50, beta = 3 * PI / 4, w = 0.02;
  const double x = lens_radius(1, 1, 1.9), eta = melt_viscosity(1.0);
  const double tau = beta * eta / (4.0 / 3.0 * estar);
  const auto s = held_pair("tangential neck/viscous 100 0 3.14 rolling neck/viscous " + num(estar) +
                               " 0 " + num(beta),
                           "vy 0", "0 0 " + num(w), "0 0 " + num(-w), RUNS);
  for (size_t k = 0; k < RUNS.size(); k++) {
    const double t = steps_at(k) * DT;
    const double ref = -beta * eta * x * x * x * 2 * w * (1.0 - exp(-t / tau));
    report("rolled pair, t/tau = " + num(t / tau) + ": torque / closed form - 1",
           s[k].torque[2] / ref - 1);
    EXPECT_NEAR(s[k].torque[2] / ref, 1.0, 1e-10) << "t = " << t;
    EXPECT_EQ(s[k].f[1], 0.0);    // no sliding, no tangential force
  }
}

// a sphere on a wall is its mirror pair: sliding at v against the wall is the pair
// sliding at 2 v (and the wall's spring k_t twice the pair's, as its damping);
// rolling at w on the wall is the pair spinning at +-w (E*_wall = 2 E*; spin about
// an axis in the contact plane)
TEST(NeckViscous, WallIsTheMirrorPair)
{
  const double kt = 100, beta = PI, v = 0.01, estar = 50, beta_r = 2.0, w = 0.02;
  const auto pair = held_pair("tangential neck/viscous " + num(kt) + " 0 " + num(beta),
                              "vy " + num(2 * v), "0 0 0", "0 0 0", RUNS);
  const auto wall = held_on_wall("tangential neck/viscous " + num(2 * kt) + " 0 " + num(beta),
                                 "vy " + num(-v), "0 0 0", RUNS);
  const double x = lens_radius(1, 1, 1.9), c = beta * melt_viscosity(1.0) * x;
  for (size_t k = 0; k < RUNS.size(); k++) {
    const double t = steps_at(k) * DT;
    const double ref = 2 * c * v * (1.0 - exp(-t * kt / c));
    report("wall sliding: f / mirror pair's - 1", wall[k].f[1] / pair[k].f[1] - 1);
    EXPECT_NEAR(wall[k].f[1] / pair[k].f[1], 1.0, 1e-12);
    EXPECT_NEAR(wall[k].f[1] / ref, 1.0, 1e-10);
  }
  const std::string roll = " rolling neck/viscous ";
  const auto rpair =
      held_pair("tangential neck/viscous 100 0 3.14" + roll + num(estar) + " 0 " + num(beta_r),
                "vy 0", "0 0 " + num(w), "0 0 " + num(-w), RUNS);
  // the sphere rolls without sliding: v_y = -R w for the spin w about x
  const auto rwall = held_on_wall("tangential neck/viscous 200 0 3.14" + roll + num(2 * estar) +
                                      " 0 " + num(beta_r),
                                  "vy " + num(-w), num(w) + " 0 0", RUNS);
  for (size_t k = 0; k < RUNS.size(); k++) {
    // the pair rolls about z (its normal is x), the sphere on the wall about x
    report("wall rolling: torque / mirror pair's - 1", rwall[k].torque[0] / rpair[k].torque[2] - 1);
    EXPECT_NEAR(rwall[k].torque[0] / rpair[k].torque[2], 1.0, 1e-12);
    EXPECT_NE(rpair[k].torque[2], 0.0);
  }
}

// eta follows the viscous law's rate: sinter/wlf at T: tau_s a_T, so c / a_T; the
// /size variants: f_a and tau_s of r_ref scaled by r_p / r_ref each, eta = f_a tau_s /
// (pi r_ref^2) for every size
TEST(NeckViscous, ViscosityFollowsTheLawsRate)
{
  const double kt = 100, beta = PI, v = 0.01, x = lens_radius(1, 1, 1.9);
  const std::string base = "1000 0 10000 500 0.2 1 1 20 1";
  const std::string tangential = " damping velocity tangential neck/viscous 100 0 " + num(beta);
  struct Variant {
    std::string words;
    double eta;
  };
  const double inv_shift = pow(10.0, 4.0 * 10.0 / (60.0 + 10.0));    // T - T_ref = 10 K
  for (const Variant &c :
       {Variant{"sinter/wlf " + base + " 400 4 60" + tangential + " heat none",
                melt_viscosity(1.0) / inv_shift},
        Variant{"sinter/size " + base + " 2.0" + tangential, FA * TAU_S / (PI * 4.0)}}) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
    cmds(lmp,
         {TEMPERATURE_PROPERTY, "create_atoms 1 single 0 0 0", "create_atoms 1 single 1.9 0 0",
          "set type 1 diameter 2.0", "set type 1 density 1.0", "set type 1 temperature 410",
          "velocity all set 0 0 0", "set atom 2 vy " + num(v), "pair_style granular",
          "pair_coeff * * " + c.words, "neighbor 0.5 bin", "timestep " + num(DT),
          "run 100 post no"});
    const double cc = beta * c.eta * x, t = 100 * DT;
    const double ref = cc * v * (1.0 - exp(-t * kt / cc));
    const double f = gather(lmp, "f", 3)[1];
    report(c.words.substr(0, c.words.find(' ')) + ": f / closed form - 1", f / ref - 1);
    EXPECT_NEAR(f / ref, 1.0, 1e-10) << c.words;
    delete lmp;
  }
}

namespace {
// the fixture's packing (sintering, on a wall) with the tangential and rolling models
// NECKS; damped = false: no velocity damping
Packing viscous_packing(const std::string &necks = VISCOUS_NECKS, bool damped = true)
{
  Packing p = packing("on", "1 1 1", 4, 2, "20 1", damped);
  replace_tangential(p, packing_friction(damped), necks);
  return p;
}
}    // namespace

// the Maxwell element is stable for any viscosity: dashpots 1e4 times those above
// (c dt / m ~ 400) leave the packing at rest, where an explicit dashpot of the same
// coefficient (tangential linear_nohistory, Coulomb limit lifted) blows it apart
TEST(NeckViscous, StiffDashpotsStayStable)
{
  auto run = [](const std::string &necks) {
    auto *lmp = open_lammps();
    const Packing p = viscous_packing(necks);
    cmds(lmp, p.system);
    cmds(lmp, p.dynamics);
    cmds(lmp,
         {"thermo_modify lost ignore", "variable v atom sqrt(vx^2+vy^2+vz^2)",
          "compute vmax all reduce max v_v", "thermo_style custom step c_vmax atoms"});
    const std::string err = error_of(lmp, "run 2000 post no");
    const double vmax = err.empty() ? eval(lmp, "c_vmax") : INFINITY;
    const double atoms = err.empty() ? eval(lmp, "atoms") : 0;
    delete lmp;
    return std::make_pair(vmax, atoms);
  };
  // c_t = 3.14e4 eta x ~ 1e5 with eta = 20 / pi, x ~ 0.4; mass 1, dt 0.005
  const auto maxwell =
      run("tangential neck/viscous 40 0.5 3.14e4 rolling neck/viscous 500 0.3 2.36e4");
  report("stiff Maxwell necks: largest speed after 2000 steps", maxwell.first);
  EXPECT_EQ(maxwell.second, 32);
  EXPECT_LT(maxwell.first, 0.05);
  // the explicit dashpot: damping prefactor 5 (damping velocity), x_gamma_t = 2e4
  const auto explicit_dashpot = run("tangential linear_nohistory 2e4 1e9");
  report("explicit dashpot of the same size: largest speed", explicit_dashpot.first);
  EXPECT_TRUE(!(explicit_dashpot.first < 1.0) || explicit_dashpot.second < 32);
}

// the tangential and rolling displacements are contact history: a run split by a
// restart file is one run (without velocity damping: a run's set-up evaluates forces
// at full-step velocities, the steps at half-step ones). The rolling displacement
// is symmetric in i and j and is kept when the owner of a pair flips at a
// reneighbouring; the controls, LAMMPS's rolling sds and the elastic rolling neck,
// reverse it there (the tangential transfer factor -1) and a run split in two is not
// one run.
double split_run_difference(const std::string &necks, bool via_restart)
{
  const std::string file = "neck_viscous_restart.restart";
  const Packing p = viscous_packing(necks, false);
  auto *lmp = open_lammps();
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 800 post no");
  const auto x_one = gather(lmp, "x", 3), w_one = gather(lmp, "omega", 3);
  delete lmp;
  lmp = open_lammps();
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 400 post no");
  if (via_restart) {
    cmd(lmp, "write_restart " + file);
    delete lmp;
    lmp = open_lammps();
    cmd(lmp, "read_restart " + file);
    cmds(lmp, p.dynamics);
  }
  cmd(lmp, "run 400 post no");
  const auto x_two = gather(lmp, "x", 3), w_two = gather(lmp, "omega", 3);
  delete lmp;
  std::remove(file.c_str());
  const double periodic[3] = {p.period, p.period, 0.0};
  double dw = 0.0, spin = 0.0;
  for (size_t i = 0; i < w_one.size(); i++) {
    dw = std::max(dw, std::fabs(w_one[i] - w_two[i]));
    spin = std::max(spin, std::fabs(w_one[i]));
  }
  EXPECT_GT(spin, 1e-4) << necks;    // the necks did roll
  return std::max(max_distance(x_one, x_two, periodic), dw);
}

TEST(NeckViscous, RestartIsOneRun)
{
  const std::string necks = "tangential neck/viscous 40 0 3.14 rolling neck/viscous 500 0 2.36";
  const double split = split_run_difference(necks, false);
  const double restarted = split_run_difference(necks, true);
  report("neck/viscous: run split in two vs one run, largest x or omega difference", split);
  report("neck/viscous: run split by a restart file vs one run", restarted);
  EXPECT_LT(split, 1e-12);
  EXPECT_LT(restarted, 1e-12);
  // the controls keep LAMMPS's -1: rolling sds and the elastic rolling neck (whose
  // shipped indentation figures were made so; doc/gran_sub_mod_sinter_glass.rst)
  for (const std::string rolling : {"rolling sds 500 0 0.5", "rolling neck 500 0"}) {
    const double reversed =
        split_run_difference("tangential neck/viscous 40 0 3.14 " + rolling, false);
    report("control, " + rolling + ": run split in two vs one run", reversed);
    EXPECT_GT(reversed, 1e-6) << rolling;
  }
}

// the frame follows the contact: after a shear, the pair's axis is turned by 30 degrees
// at rest (positions set between runs, the overlap kept): the tangential force keeps
// its length but for the relaxation of the steps, e^(-n dt / tau), and lies in the new
// tangent plane (a displacement projected without its length restored would lose
// cos 30 = 0.87 of it)
TEST(NeckViscous, DisplacementTurnsWithTheContact)
{
  const double kt = 100, beta = PI, d = 1.9;
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0", "create_atoms 1 single " + num(d) + " 0 0",
        "set type 1 diameter 2.0", "set type 1 density 1.0", "velocity all set 0 0 0",
        "set atom 2 vy 0.01", "pair_style granular",
        "pair_coeff * * " + law(0) + " tangential neck/viscous " + num(kt) + " 0 " + num(beta),
        "neighbor 0.5 bin", "timestep " + num(DT), "run 50 post no", "set atom 2 vy 0.0"});
  auto tangential = [&](const double n[3]) {
    const auto f = gather(lmp, "f", 3);
    const double fn = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
    return std::vector<double>{f[0] - fn * n[0], f[1] - fn * n[1], f[2] - fn * n[2]};
  };
  const double n0[3] = {-1, 0, 0};
  const auto t0 = tangential(n0);
  const double f0 = std::hypot(t0[0], t0[1], t0[2]);
  const double angle = PI / 6, n1[3] = {-cos(angle), -sin(angle), 0};
  cmds(lmp, {"set atom 2 x " + num(d * cos(angle)) + " y " + num(d * sin(angle)), "run 1 post no"});
  const auto t1 = tangential(n1);
  const double f1 = std::hypot(t1[0], t1[1], t1[2]);
  const double c = beta * melt_viscosity(1.0) * lens_radius(1, 1, d);
  const auto f = gather(lmp, "f", 3);
  const double fn1 = f[0] * n1[0] + f[1] * n1[1];
  report("turned contact: |f_t| / (|f_t| before e^(-dt/tau)) - 1",
         f1 / (f0 * exp(-DT * kt / c)) - 1);
  EXPECT_NEAR(f1 / (f0 * exp(-DT * kt / c)), 1.0, 1e-10);
  // the whole force is the normal force plus f_t in the new plane: f_t . n1 = 0
  EXPECT_NEAR((f[0] - fn1 * n1[0]) * n1[0] + (f[1] - fn1 * n1[1]) * n1[1], 0.0, 1e-15);
  EXPECT_GT(f0, 0.0);
  delete lmp;
}

// different materials: the 1-2 contact of pair_coeff 1 1 and 2 2 has the geometric
// means of k_t and beta_t, the closed form with those values
TEST(NeckViscous, MixedTypesTakeTheGeometricMeans)
{
  const double v = 0.01, x = lens_radius(1, 1, 1.9), eta = melt_viscosity(1.0);
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 5 -3 3 -3 3", 2));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0", "create_atoms 2 single 1.9 0 0",
        "set group all diameter 2.0", "set group all density 1.0", "velocity all set 0 0 0",
        "set atom 2 vy " + num(v), "pair_style granular",
        "pair_coeff 1 1 " + law(0) + " tangential neck/viscous 50 0 2.0",
        "pair_coeff 2 2 " + law(0) + " tangential neck/viscous 200 0 8.0", "neighbor 0.5 bin",
        "timestep " + num(DT), "run 100 post no"});
  const double kt = 100, c = 4.0 * eta * x, t = 100 * DT;
  const double ref = c * v * (1.0 - exp(-t * kt / c));
  const double f = gather(lmp, "f", 3)[1];
  report("mixed types: f / closed form with the geometric means - 1", f / ref - 1);
  EXPECT_NEAR(f / ref, 1.0, 1e-10);
  delete lmp;
}

TEST(NeckViscous, BadInputEndsInAnError)
{
  struct Bad {
    std::string words, message;
  };
  const std::string sinter = law(0);
  const std::vector<Bad> bad = {
      {sinter + " tangential neck/viscous 0 0 3.14", "k_t = 0 must be > 0"},
      {sinter + " tangential neck/viscous 40 -0.5 3.14", "x_gamma_t = -0.5 must be >= 0"},
      {sinter + " tangential neck/viscous 40 0 0", "beta_t = 0 must be > 0"},
      {sinter + " tangential neck/viscous 40 0 3.14 rolling neck/viscous 500 0 -2",
       "beta_r = -2 must be > 0"},
      {sinter + " tangential neck/viscous 40 0", "Insufficient arguments"},
      {sinter + " tangential neck/viscous NULL 0 3.14", "coefficient 1 cannot be NULL"},
      {sinter + " tangential neck/viscous 40 0 3.14 rolling neck/viscous 500 0 NULL",
       "beta_r cannot be NULL"},
      {sinter + " tangential neck/viscous 40 0 3.14 twisting marshall",
       "Twisting model marshall takes its limit"},
      {sinter + " tangential linear_history 40 0 0.3 rolling neck/viscous NULL 0 2",
       "E* = NULL needs a normal model with material properties"}};
  for (const Bad &b : bad) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
    cmds(lmp, {"create_atoms 1 single 0 0 0", "set type 1 diameter 2.0", "pair_style granular"});
    const std::string err = error_of(lmp, "pair_coeff * * " + b.words);
    EXPECT_NE(err.find(b.message), std::string::npos) << b.words << ": " << err;
    delete lmp;
  }
  // normal models without a viscous law
  const std::vector<std::string> no_viscosity = {
      "hooke 1000 0 damping viscoelastic tangential neck/viscous 40 0 3.14",
      "sinter 1000 0 10000 500 0.2 1 1 20 3 damping velocity tangential neck/viscous 40 0 3.14",
      "sinter 1000 0 10000 500 0.2 1 1 NULL 1 damping velocity tangential linear_history 40 0 "
      "0.3 rolling neck/viscous 500 0 2",
      "sinter/glass 3000 0 0.35 40 100 1 0 damping viscoelastic tangential neck/viscous 40 0 3.14"};
  for (const std::string &words : no_viscosity) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
    cmds(lmp,
         {"create_atoms 1 single 0 0 0", "create_atoms 1 single 1.9 0 0", "set type 1 diameter 2.0",
          "set type 1 density 1.0", "pair_style granular", "neighbor 0.5 bin"});
    std::string err = error_of(lmp, "pair_coeff * * " + words);
    if (err.empty()) err = error_of(lmp, "run 0 post no");
    EXPECT_NE(err.find("needs a normal model of the sinter family with a viscous law"),
              std::string::npos)
        << words << ": " << err;
    delete lmp;
  }
}
