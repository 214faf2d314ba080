// The sinter model inside LAMMPS: bad input, restarts, newton on/off,
// switching sintering off, single() and compute pair/local, mixing, and
// extreme states.

#include "lammps_fixture.h"

#include "exceptions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

using namespace sinter_test;

namespace {

const std::string GOOD = "1000 5 10000 500 0.2 1 1 100 1";    // k1 eta kcrit kc phi psi fa tau_s n
const std::string REST = " damping velocity tangential linear_history 500 0.5 0.3";

std::vector<std::string> two_atoms()
{
  auto c = closed_box("-3 5 -3 3 -3 3", 2);
  c.insert(c.end(),
           {"create_atoms 1 single 0 0 0", "create_atoms 2 single 1.999 0 0",
            "set group all diameter 2.0", "set group all density 1.0", "pair_style granular"});
  return c;
}

// the serial tests' packing: 5 x 5 x 4 spheres
Packing serial_packing(const std::string &newton)
{
  return packing(newton, "1 1 1", 5, 4);
}

const double PERIODIC[3] = {5 * 1.95, 5 * 1.95, 0.0};    // the packing's periodic box

// the screen output of a command
std::string screen_of(LAMMPS_NS::LAMMPS *lmp, const std::string &command)
{
  ::testing::internal::CaptureStdout();
  lmp->screen = stdout;
  cmd(lmp, command);
  lmp->screen = nullptr;
  return ::testing::internal::GetCapturedStdout();
}

// ---------------------------------------------------------------------------
// bad input ends in an ERROR naming the problem

struct BadInput {
  std::string coeffs, message;
};

class Errors : public ::testing::TestWithParam<BadInput> {};

TEST_P(Errors, PairCoeff)
{
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  const std::string err = error_of(lmp, "pair_coeff * * sinter " + GetParam().coeffs + REST);
  EXPECT_NE(err.find(GetParam().message), std::string::npos) << GetParam().coeffs << ": " << err;
  delete lmp;
}

TEST_P(Errors, WallGran)
{
  if (GetParam().message.rfind("Illegal pair_coeff", 0) == 0) GTEST_SKIP() << "pair_coeff only";
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  cmd(lmp, "pair_coeff * * sinter " + GOOD + REST);
  const std::string err = error_of(
      lmp, "fix w all wall/gran granular sinter " + GetParam().coeffs + REST + " zplane -3 NULL");
  EXPECT_NE(err.find(GetParam().message), std::string::npos) << GetParam().coeffs << ": " << err;
  delete lmp;
}

INSTANTIATE_TEST_SUITE_P(
    Sinter, Errors,
    ::testing::Values(
        BadInput{"-1 5 10000 500 0.2 1 1 100 1", "k1 = -1"},
        BadInput{"0 5 10000 500 0.2 1 1 100 1", "k1 = 0"},
        BadInput{"1000 -5 10000 500 0.2 1 1 100 1", "eta_n0 = -5"},
        BadInput{"1000 5 999 500 0.2 1 1 100 1", "kcrit = 999"},
        BadInput{"1000 5 10000 -1 0.2 1 1 100 1", "kc = -1"},
        BadInput{"1000 5 10000 500 0 1 1 100 1", "phi = 0"},
        BadInput{"1000 5 10000 500 1 1 1 100 1", "phi = 1"},
        BadInput{"1000 5 10000 500 1.5 1 1 100 1", "phi = 1.5"},
        BadInput{"1000 5 10000 500 0.2 -0.5 1 100 1", "psi = -0.5"},
        BadInput{"1000 5 10000 500 0.2 1 0 100 1", "fa = 0"},
        BadInput{"1000 5 10000 500 0.2 1 -2 100 1", "fa = -2"},
        BadInput{"1000 5 10000 500 0.2 1 1 0 1", "tau_s = 0"},
        BadInput{"1000 5 10000 500 0.2 1 1 -5 1", "tau_s = -5"},
        BadInput{"1000 5 10000 500 0.2 1 1 100 0", "n = 0"},
        BadInput{"1000 5 10000 500 0.2 1 1 100 -3", "n = -3"},
        BadInput{"1000 5 10000 500 0.2 1 1 abc 1", "Coefficient 8 of granular sinter"},
        BadInput{"1000 5 10000 500 0.2 1 1 100", "Coefficient 9 of granular sinter"},
        BadInput{"1000 5 10000 500 0.2 1 1 100 1 7", "Illegal pair_coeff command 7"}));

TEST(ErrorsMore, TooFewAtTheEnd)
{
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  EXPECT_THROW(cmd(lmp, "pair_coeff * * sinter 1000 5 10000"), LAMMPS_NS::LAMMPSException);
  delete lmp;
}

TEST(ErrorsMore, MixingDifferentExponents)
{
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  cmd(lmp, "pair_coeff 1 1 sinter 1000 5 10000 500 0.2 1 1 100 1" + REST);
  cmd(lmp, "pair_coeff 2 2 sinter 1000 5 10000 500 0.2 1 1 100 3" + REST);
  cmd(lmp, "fix 1 all nve/sphere");
  const std::string err = error_of(lmp, "run 0");
  EXPECT_NE(err.find("Cannot mix sinter"), std::string::npos) << err;
  delete lmp;
}

// runs of 2 steps at each time step in turn: whether each printed the time-step WARNING
// of normal model LAW, against WARNS
void expect_timestep_warnings(LAMMPS_NS::LAMMPS *lmp, const std::string &law,
                              const std::vector<std::pair<std::string, bool>> &cases)
{
  for (const auto &c : cases) {
    cmd(lmp, "timestep " + c.first);
    const std::string out = screen_of(lmp, "run 2 post no");
    EXPECT_EQ(out.find("too large for " + law + " normal model") != std::string::npos, c.second)
        << law << ", dt " << c.first << ": " << out;
  }
}

// m_eff = 2.09 kg, kcrit = 1e4 N/m: t_c = 0.0454 s; dt = 0.012 gives 3.8 steps, fewer than
// the 4 that warn, 0.011 gives 4.1. A small enough time step is quiet; a new too large
// one warns again
TEST(ErrorsMore, TimestepWarning)
{
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  cmd(lmp, "pair_coeff * * sinter " + GOOD + REST);
  cmd(lmp, "fix 1 all nve/sphere");
  expect_timestep_warnings(lmp, "sinter", {{"0.012", true}, {"0.011", false}, {"1e-3", false}, {"0.02", true}});
  delete lmp;
}

// sinter/glass checks the time step against its own stiffness 2 E* a, which grows with
// the neck: m_eff = 2.09, a = 0.032 (delta = 0.001), E* = 1709: 2 E* a = 108, t_c = 0.44 (4 steps: dt = 0.11)
TEST(ErrorsMore, GlassTimestepWarning)
{
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  cmd(lmp, "pair_coeff * * sinter " + GOOD + REST);
  cmd(lmp, "fix 1 all nve/sphere");
  cmd(lmp, "timestep 1e-4");
  cmd(lmp, "run 10 post no");
  cmd(lmp, "pair_coeff * * sinter/glass 3000 0.5 0.35 40 100 1 0" + REST);
  expect_timestep_warnings(lmp, "sinter/glass", {{"0.12", true}, {"0.1", false}, {"1e-4", false}, {"0.15", true}});
  delete lmp;
}

TEST(ErrorsMore, NeckRadiusNeedsGranular)
{
  auto *lmp = open_lammps();
  cmds(lmp,
       {"units si", "atom_style sphere", "region box block -3 5 -3 3 -3 3", "create_box 1 box",
        "create_atoms 1 single 0 0 0", "pair_style zero 3.0", "pair_coeff * *",
        "compute neck all neck/radius", "thermo_style custom step c_neck"});
  const std::string err = error_of(lmp, "run 0");
  EXPECT_NE(err.find("requires pair_style granular"), std::string::npos) << err;
  EXPECT_THROW(cmd(lmp, "compute n2 all neck/radius extra"), LAMMPS_NS::LAMMPSException);
  delete lmp;
}

// ---------------------------------------------------------------------------
// mixing: geometric means as for LAMMPS's other models; NULL tau_s wins

TEST(Mixing, GeometricMeans)
{
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  cmd(lmp, "pair_coeff 1 1 sinter 1000 4 10000 400 0.2 1 1 100 1" + REST);
  cmd(lmp, "pair_coeff 2 2 sinter 4000 16 40000 100 0.2 1 4 400 1" + REST);
  cmds(lmp,
       {"fix 1 all nve/sphere", "timestep 1e-4", "compute pl all pair/local p14",
        "compute k all reduce max c_pl inputs local", "thermo_style custom step c_k", "run 0"});
  // elastic contact at delta = 0.001 < delta_y: k = k1 = sqrt(1000 * 4000)
  EXPECT_NEAR(eval(lmp, "c_k"), 2000.0, 1e-9);
  delete lmp;
}

// ---------------------------------------------------------------------------
// single() reports delta_p, k and the neck radius without changing history

TEST(Single, ReportsHistoryWithoutChangingIt)
{
  std::vector<double> with, without;
  for (int use_single : {0, 1}) {
    auto *lmp = open_lammps();
    cmds(lmp, two_atoms());
    cmds(lmp,
         {"pair_coeff * * sinter 1000 5 10000 500 0.2 1 1 100 1" + REST, "fix 1 all nve/sphere",
          "timestep 1e-3", "thermo_style custom step", "thermo 1000"});
    if (use_single)
      cmds(lmp,
           {"compute pl all pair/local p13 p14 p15",
            "compute r all reduce max c_pl[1] c_pl[2] c_pl[3] inputs local",
            "thermo_style custom step c_r[1] c_r[2] c_r[3]", "thermo 1"});
    cmd(lmp, "run 500");
    auto x = gather(lmp, "x", 3);
    if (use_single) {
      with = x;
      const double dp = eval(lmp, "c_r[1]"), k = eval(lmp, "c_r[2]"), neck = eval(lmp, "c_r[3]");
      const double d = x[3] - x[0];
      EXPECT_GT(dp, 0.0);
      // k(delta_p) of the linear law: k1 + (kcrit - k1) delta_p / (phi r_p), r_p = 1
      EXPECT_NEAR(k, 1000.0 + 9000.0 * dp / 0.2, 1e-9 * k);
      EXPECT_NEAR(neck, lens_radius(1.0, 1.0, d), 1e-12);
      // run 0 and single() do not advance the history
      cmd(lmp, "run 0");
      EXPECT_DOUBLE_EQ(eval(lmp, "c_r[1]"), dp);
    } else {
      without = x;
    }
    delete lmp;
  }
  EXPECT_EQ(with, without);
}

// ---------------------------------------------------------------------------
// sintering switched off between runs by re-issuing pair_coeff with tau_s NULL

TEST(StopSintering, PairCoeffWithNullTauKeepsHistory)
{
  auto *lmp = open_lammps();
  cmds(lmp, two_atoms());
  // tau_s = 1000: approach speed 1e-3, damping force 5e-3 f_a
  cmds(lmp,
       {"pair_coeff * * sinter 1000 5 10000 500 0.2 1 1 1000 1" + REST, "fix 1 all nve/sphere",
        "timestep 1e-3", "compute pl all pair/local p13",
        "compute r all reduce max c_pl inputs local", "compute neck all neck/radius",
        "thermo_style custom step c_r c_neck[3]", "thermo 100", "run 2000"});
  const double dp_sintered = eval(lmp, "c_r");
  EXPECT_NEAR(dp_sintered, 2.0 / 1000.0, 0.01 * 2.0 / 1000.0);    // r_p t / tau_s
  cmd(lmp, "pair_coeff * * sinter 1000 5 10000 500 0.2 1 1 NULL 1" + REST);
  cmd(lmp, "run 2000");
  EXPECT_EQ(eval(lmp, "c_neck[3]"), 1.0);
  EXPECT_NEAR(eval(lmp, "c_r"), dp_sintered, 1e-12);
  // and on again
  cmd(lmp, "pair_coeff * * sinter 1000 5 10000 500 0.2 1 1 1000 1" + REST);
  cmd(lmp, "run 1000");
  EXPECT_NEAR(eval(lmp, "c_r"), 3.0 / 1000.0, 0.01 * 3.0 / 1000.0);
  delete lmp;
}

// walls: a re-issued fix starts with fresh history, so sintering of wall
// contacts is switched off through a restart file (doc/gran_sub_mod_sinter.rst)
TEST(StopSintering, WallThroughRestartKeepsHistory)
{
  const std::string file = "sinter_stop_wall.restart";
  const std::string law = "sinter 1000 10 10000 500 0.2 1 1 {} 1" + REST;
  auto wall_fix = [&](const std::string &tau) {
    std::string l = law;
    l.replace(l.find("{}"), 2, tau);
    return "fix w all wall/gran granular " + l + " zplane -3 NULL contacts";
  };
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 3 -3 3 -3 3"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 -2.0005", "set group all diameter 2.0",
        "set group all density 1.0", "pair_style granular",
        "pair_coeff * * sinter 1000 5 10000 500 0.2 1 1 1000 1" + REST, wall_fix("1000"),
        "fix 1 all nve/sphere", "timestep 1e-3", "compute wr all reduce max f_w[9] f_w[1]",
        "thermo_style custom step c_wr[1] c_wr[2]", "thermo 100", "run 2000"});
  // wall delta_p is half the mirror pair's: r_p t / tau_s / 2 with r_p = 1
  const double dp = eval(lmp, "c_wr[1]");
  EXPECT_NEAR(dp, 0.5 * 2.0 / 1000.0, 0.01 * 0.5 * 2.0 / 1000.0);
  cmd(lmp, "write_restart " + file);
  delete lmp;

  lmp = open_lammps();
  cmds(lmp,
       {"read_restart " + file, "pair_coeff * * sinter 1000 5 10000 500 0.2 1 1 NULL 1" + REST,
        wall_fix("NULL"), "fix 1 all nve/sphere", "compute wr all reduce max f_w[9] f_w[1]",
        "thermo_style custom step c_wr[1] c_wr[2]", "thermo 100", "run 2000"});
  EXPECT_EQ(eval(lmp, "c_wr[2]"), 1.0);    // still in contact
  EXPECT_NEAR(eval(lmp, "c_wr[1]"), dp, 1e-12);
  delete lmp;
  std::remove(file.c_str());
}

// ---------------------------------------------------------------------------
// newton on and off give the same trajectory

TEST(Consistency, NewtonOnOff)
{
  std::vector<double> x[2];
  double neck[2], contacts[2];
  int idx = 0;
  for (const char *newton : {"on", "off"}) {
    auto *lmp = open_lammps();
    const auto p = serial_packing(newton);
    cmds(lmp, p.system);
    cmds(lmp, p.dynamics);
    cmd(lmp, "run 1000");
    x[idx] = gather(lmp, "x", 3);
    neck[idx] = eval(lmp, "c_neck[1]");
    contacts[idx] = eval(lmp, "c_neck[3]");
    idx++;
    delete lmp;
  }
  EXPECT_GT(contacts[0], 100.0);
  EXPECT_EQ(contacts[0], contacts[1]);
  EXPECT_NEAR(neck[0], neck[1], 1e-10 * neck[0]);
  report("newton on vs off: max position difference", max_distance(x[0], x[1], PERIODIC));
  EXPECT_LT(max_distance(x[0], x[1], PERIODIC), 1e-10);
}

// ---------------------------------------------------------------------------
// a run split in two, or continued from write_restart / read_restart, is one run

// Both runs are separate lmp processes, as users run them: LAMMPS 4 Jul 2026
// names the pair's history fix after a process-wide pair instance counter, so
// a restart file written and read by two instances in one process (library
// use) does not hand the contact history over.
struct RunOutput {
  std::vector<double> x;
  double neck, contacts, dp;
};

RunOutput run_lmp(const std::string &name, const std::vector<std::string> &lines)
{
  const std::string input = name + ".in", dump = name + ".dump", vals = name + ".vals";
  {
    std::ofstream in(input);
    for (const auto &l : lines) in << l << "\n";
    in << "write_dump all custom " << dump << " id x y z modify sort id format float %.17g\n";
    in << "print \"$(c_neck[1]:%.17g) $(c_neck[3]:%.17g) $(c_neck[4]:%.17g)\" file " << vals
       << "\n";
  }
  const std::string command = std::string(LMP_BINARY) + " -in " + input + " -log none -screen none";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  RunOutput out{};
  std::ifstream v(vals);
  v >> out.neck >> out.contacts >> out.dp;
  std::ifstream d(dump);
  std::string line;
  for (int k = 0; k < 9 && std::getline(d, line); k++) {}    // dump header
  double id, xyz[3];
  while (d >> id >> xyz[0] >> xyz[1] >> xyz[2]) out.x.insert(out.x.end(), xyz, xyz + 3);
  for (const auto &f : {input, dump, vals}) std::remove(f.c_str());
  return out;
}

// One run of 1000 steps, the same split in two runs of 500, and 500 steps
// written to a restart file and continued from it by another process give the
// same trajectory, sintering on (n = 1 and 3), with wall contacts and contacts
// across the periodic boundaries. Two things have to hold for that:
// - the setup of the second run recomputes the forces from the stored history,
//   so the step's force must be the force of the delta_p it stores;
// - the write_restart command between runs must not scramble the history of
//   contacts with ghost atoms (cmake/patches/03-neigh-history-write-restart-between-runs.patch).
// The packing is relaxed under a viscous drag first. Without velocity damping in
// the contact laws (damped = false) all three agree to 1e-8. With it, the setup of
// a run recomputes velocity-dependent forces at the full-step velocities instead
// of the half-step ones of the step before, which LAMMPS does for every such
// force (its hooke model too) and which this lively packing amplifies to 1e-7
// (on the quasi-static layer: 1e-11 m = 1e-5 r for hooke and sinter alike,
// examples/layer/README.md); the restarted run must then still equal the split
// run exactly.
struct SplitCase {
  const char *tau_n;    // "tau_s n"
  bool damped;
  const char *temperature;    // "": sinter; else sinter/wlf at this per-atom temperature
};

class SplitRun : public ::testing::TestWithParam<SplitCase> {};

TEST_P(SplitRun, EqualsOneRunAndRestartedRun)
{
  const std::string tau_n = GetParam().tau_n;
  const bool damped = GetParam().damped;
  const std::string temperature = GetParam().temperature;
  const std::string what = "tau_s n = " + tau_n + (damped ? ", damped" : "") +
      (temperature.empty() ? "" : ", sinter/wlf at T = " + temperature) + ": ";
  const std::string file = "sinter_restart_test.restart";
  const auto p = packing("on", "1 1 1", 5, 4, tau_n, damped, temperature);
  auto one = p.system;
  one.insert(one.end(), p.dynamics.begin(), p.dynamics.end());
  one.insert(one.end(), {"fix drag all viscous 5", "run 1000", "unfix drag"});
  auto split = one;
  one.push_back("run 1000");
  split.insert(split.end(), {"run 500", "write_restart " + file, "run 500"});
  const auto single = run_lmp("run_single", one);
  const auto twice = run_lmp("run_split", split);

  // the restarted script re-defines what a restart file does not hold (fixes,
  // computes, neighbor settings), but neither pair_style nor its coefficients
  auto continued = p.dynamics;
  continued.insert(continued.begin(), p.restored.begin(), p.restored.end());
  continued.insert(continued.begin(), "read_restart " + file);
  continued.push_back("run 500");
  const auto rest = run_lmp("run_restarted", continued);
  std::remove(file.c_str());

  ASSERT_EQ(single.x.size(), 3u * 100u);    // 5 x 5 x 4 lattice sites
  ASSERT_EQ(twice.x.size(), single.x.size());
  ASSERT_EQ(rest.x.size(), single.x.size());
  EXPECT_GT(single.contacts, 200.0);
  report(what + "mean delta_p / r_p", single.dp);
  EXPECT_GT(single.dp, 0.01) << "the packing must sinter";
  EXPECT_LT(single.dp, 0.25) << "and not be fully sintered (phi = 0.3)";
  const double d_split = max_distance(single.x, twice.x, PERIODIC);
  const double d_rest = max_distance(single.x, rest.x, PERIODIC);
  report(what + "split vs one run, max position difference", d_split);
  report(what + "restarted vs one run, max position difference", d_rest);
  report(what + "restarted vs split run, max position difference",
         max_distance(twice.x, rest.x, PERIODIC));

  // restart = split run exactly, damped or not
  EXPECT_EQ(rest.contacts, twice.contacts);
  EXPECT_NEAR(rest.neck, twice.neck, 1e-10 * twice.neck);
  EXPECT_NEAR(rest.dp, twice.dp, 1e-10 * twice.dp);
  EXPECT_LT(max_distance(twice.x, rest.x, PERIODIC), 1e-12) << "restart = split run exactly";
  if (damped) return;

  // = one run, where no velocity-dependent force is recomputed at a run's setup
  for (const auto *other : {&twice, &rest}) {
    EXPECT_EQ(other->contacts, single.contacts);
    EXPECT_NEAR(other->neck, single.neck, 1e-8 * single.neck);
    EXPECT_NEAR(other->dp, single.dp, 1e-8 * single.dp);
  }
  EXPECT_LT(d_split, 1e-8);    // measured: 3e-14 (n = 1), 1e-9 (n = 3)
  EXPECT_LT(d_rest, 1e-8);
}

// mean delta_p / r_p at the end: 0.20 (n = 1) and 0.13 (n = 3), below phi = 0.3;
// sinter/wlf: temperatures T_ref +- 8 K across the box (sintering 0.24 to 3 times as
// fast as at T_ref), so that contacts at different temperatures cross the
// periodic boundary and the restart must restore the per-atom temperatures. At a
// uniform 400 K, sinter/wlf gives sinter's figures to the last digit. Undamped,
// n = 3 is chaotic in this packing: split vs one run is 1.2e-9 for tau_s = 2000
// and 2e-6 for 4000, sinter and sinter/wlf alike, and 4e-6 with the temperature
// field; sinter/wlf n = 3 is therefore checked damped (restart = split run exactly)
INSTANTIATE_TEST_SUITE_P(Sintering, SplitRun,
                         ::testing::Values(SplitCase{"20 1", false, ""},
                                           SplitCase{"2000 3", false, ""},
                                           SplitCase{"20 1", true, ""},
                                           SplitCase{"40 1", false, "400+8*sin(2*PI*x/9.75)"},
                                           SplitCase{"2000 3", true, "400+8*sin(2*PI*x/9.75)"}));

// ---------------------------------------------------------------------------
// extreme states stay finite

bool all_finite(const std::vector<double> &v)
{
  for (double a : v)
    if (!std::isfinite(a)) return false;
  return true;
}

TEST(Extremes, DeepOverlapBreakReformUnequalWall)
{
  for (double psi : {1.0, 0.5, 0.0, 2.0}) {
    for (double n : {1.0, 3.0, 2.5}) {
      auto *lmp = open_lammps();
      const std::string law = "sinter 1000 5 10000 500 0.2 " + num(psi) + " 1 1 " + num(n) +
          " damping velocity tangential linear_history 500 0.5 0.3 rolling sds 500 5 0.1 twisting "
          "marshall";
      cmds(lmp,
           {"units si", "atom_style sphere", "boundary m m m", "comm_modify vel yes",
            "region box block -4 6 -4 4 -3 5", "create_box 1 box",
            // deep overlap past the fully sintered limit
            "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.8 0 0",
            // a tiny sphere deep inside a large one (radius ratio 100)
            "create_atoms 1 single 3 0 0", "create_atoms 1 single 3.9 0 0",
            // on the wall
            "create_atoms 1 single -2 2 -1.9", "set atom 1*3 diameter 2.0",
            "set atom 4 diameter 0.02", "set atom 5 diameter 2.0", "set group all density 1.0",
            "velocity all set 0 0 0", "pair_style granular", "pair_coeff * * " + law,
            "fix w all wall/gran granular " + law + " zplane -3 NULL", "fix 1 all nve/sphere",
            "timestep 1e-4", "thermo 1000"});
      cmd(lmp, "run 2000");
      // pull the deep pair apart (contact breaks) and push it back (re-forms)
      cmd(lmp, "velocity all set 0 0 0");
      cmd(lmp, "set atom 2 x 2.5");
      cmd(lmp, "run 100");
      cmd(lmp, "set atom 2 x 1.9");
      cmd(lmp, "run 2000");
      for (const char *q : {"x", "v", "f", "omega"})
        EXPECT_TRUE(all_finite(gather(lmp, q, 3))) << q << " psi " << psi << " n " << n;
      delete lmp;
    }
  }
}

}    // namespace
