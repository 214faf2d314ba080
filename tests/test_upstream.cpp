// Reproducers of the LAMMPS bugs that cmake/patches fixes, one TEST per patch
// (cmake/patches/README.md). Each passes on the staged, patched LAMMPS and fails
// on LAMMPS as released (a build with -DSINTER_PATCH_LAMMPS=OFF). Only LAMMPS's
// own granular models are used (hooke, hertz, linear_history, rolling sds, heat
// none), so that the tests read as bug reports against LAMMPS.
//
// Two of the bugs read memory that nothing initialised; whatever the heap held
// decides what happens then. To make them show every time, the objects of the
// class in question are allocated filled with the byte 0x40 (a double of such
// bytes is 32.5), as glibc's MALLOC_PERTURB_ does for all allocations: this file
// replaces the global operator new, which fills an allocation of exactly the
// size given to a PoisonNew guard while the guard lives.

#include "lammps_fixture.h"

#include "atom.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "modify.h"
#include "granular_model.h"
#include "pair.h"
#include "pair_granular.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

using namespace sinter_test;

// ---------------------------------------------------------------------------
// operator new with poisoning (paired with malloc/free, also under ASan)

namespace {
std::size_t poison_size = 0;           // an allocation of this size is poisoned
constexpr unsigned char POISON = 0x40;    // double 0x4040404040404040 = 32.50...
}    // namespace

void *operator new(std::size_t n)
{
  void *p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  if (n == poison_size) std::memset(p, POISON, n);
  return p;
}
void *operator new(std::size_t n, const std::nothrow_t &) noexcept
{
  return std::malloc(n ? n : 1);
}
void operator delete(void *p) noexcept
{
  std::free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete(void *p, const std::nothrow_t &) noexcept
{
  std::free(p);
}

namespace {

#ifdef SINTER_PRISTINE_LAMMPS
const bool pristine_note = [] {
  std::printf("[ pristine ] LAMMPS staged without cmake/patches (SINTER_PATCH_LAMMPS=OFF): "
              "each test reproduces its bug and is expected to FAIL\n");
  return true;
}();
#endif

// while it lives, objects of `size` bytes are allocated filled with POISON
struct PoisonNew {
  explicit PoisonNew(std::size_t size) { poison_size = size; }
  ~PoisonNew() { poison_size = 0; }
  PoisonNew(const PoisonNew &) = delete;
  PoisonNew &operator=(const PoisonNew &) = delete;
};

const std::string HERTZ = "hertz 1000 50 damping velocity tangential linear_nohistory 0 0.5";
const std::string SPRING = "hertz 1000 50 damping velocity tangential linear_history 800 0 0.5";
const std::string ROLLING = " rolling sds 1000 0 0.3";

// ---------------------------------------------------------------------------
// lmp runs in their own processes (restart files between two of them)

// runs `lines` with build/lmp; returns the log's text
std::string run_lmp(const std::string &name, const std::vector<std::string> &lines)
{
  const std::string input = name + ".in", log = name + ".log";
  {
    std::ofstream in(input);
    for (const auto &l : lines) in << l << "\n";
  }
  const std::string command =
      std::string(LMP_BINARY) + " -in " + input + " -log " + log + " -screen none -nocite";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(input.c_str());
  std::remove(log.c_str());
  return text.str();
}

// per-atom columns of a "write_dump ... custom id ..." file, ordered by ID
std::vector<double> dump_values(const std::string &file)
{
  std::ifstream in(file);
  std::string line;
  for (int k = 0; k < 9 && std::getline(in, line); k++) {}    // header
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  std::remove(file.c_str());
  return v;
}

double max_abs_difference(const std::vector<double> &a, const std::vector<double> &b,
                          int ncols, int first, int last)
{
  double m = 0.0;
  for (size_t i = 0; i < a.size(); i++) {
    const int c = static_cast<int>(i % ncols);
    if (c >= first && c <= last) m = std::max(m, std::fabs(a[i] - b[i]));
  }
  return m;
}

double max_abs(const std::vector<double> &a, int ncols, int first, int last)
{
  return max_abs_difference(a, std::vector<double>(a.size(), 0.0), ncols, first, last);
}

// 64 overlapping spheres (radius 1, density 1) on a lattice of spacing 1.9 in a
// periodic box (contacts across all faces), with random velocities of up to
// `spread` in each direction about a common `drift` (m/s, the same in x, y, z)
const double PERIOD[3] = {7.6, 7.6, 7.6};

std::vector<std::string> lattice(const std::string &model, double drift = 0.0,
                                 double spread = 0.3)
{
  const std::string v = num(drift) + "+" + num(spread) + "*random(-1,1,";
  return {"units si",
          "atom_style sphere",
          "boundary p p p",
          "comm_modify vel yes",
          "region box block -0.95 6.65 -0.95 6.65 -0.95 6.65 units box",
          "create_box 1 box",
          "lattice sc 1.9",
          "create_atoms 1 box",
          "set group all diameter 2.0",
          "set group all density 1.0",
          "displace_atoms all random 0.05 0.05 0.05 3481 units box",
          "variable vx atom " + v + "1157)",
          "variable vy atom " + v + "2267)",
          "variable vz atom " + v + "3371)",
          "velocity all set v_vx v_vy v_vz",
          "pair_style granular",
          "pair_coeff * * " + model,
          "fix 1 all nve/sphere",
          "timestep 0.005",
          "neighbor 0.3 bin"};
}

}    // namespace

// ---------------------------------------------------------------------------
// 01-pair-granular-cutoff-read-restart.patch

TEST(Upstream, PairGranularCutoffAfterReadRestart)
{
  const std::string file = "upstream_cutoff.restart";
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-5 5 -5 5 -5 5"));
  cmds(lmp, {"create_atoms 1 single 0 0 0", "create_atoms 1 single 1.9 0 0",
             "set group all diameter 2.0", "set group all density 1.0", "pair_style granular",
             "pair_coeff * * " + HERTZ, "neighbor 0.3 bin", "run 0 post no"});
  const double cut = lmp->force->pair->cutforce;
  EXPECT_EQ(cut, 2.0);    // the sum of the radii
  cmd(lmp, "write_restart " + file);
  delete lmp;

  lmp = open_lammps();
  {
    PoisonNew poison(sizeof(LAMMPS_NS::PairGranular));
    cmd(lmp, "read_restart " + file);
  }
  cmds(lmp, {"neighbor 0.3 bin", "run 0 post no"});
  EXPECT_EQ(lmp->force->pair->cutforce, cut) << "pair cutoff after read_restart";
  delete lmp;
  std::remove(file.c_str());
}

// ---------------------------------------------------------------------------
// 02-granular-coefficient-not-a-number.patch

TEST(Upstream, CoefficientNotANumberIsNamed)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-5 5 -5 5 -5 5"));
  cmds(lmp, {"create_atoms 1 single 0 0 0", "set group all diameter 2.0", "pair_style granular"});
  // hertz takes 2 coefficients: the keyword after one of them is read as the second
  const std::string pair =
      error_of(lmp, "pair_coeff * * hertz 1000 damping velocity tangential linear_nohistory 0 0.5");
  EXPECT_NE(pair.find("Coefficient 2 of granular hertz model must be a number, not 'damping'"),
            std::string::npos)
      << pair;
  const std::string wall = error_of(lmp,
      "fix w all wall/gran granular hertz 1000 50 damping velocity tangential linear_nohistory "
      "0 x zplane -5 NULL");
  EXPECT_NE(wall.find("Coefficient 2 of granular linear_nohistory model must be a number, not 'x'"),
            std::string::npos)
      << wall;
  delete lmp;
}

// ---------------------------------------------------------------------------
// 03-neigh-history-write-restart-between-runs.patch

//
// The lattice drifts through the periodic box; seven runs of 100 steps, with a
// write_restart command after each of the first six, against the same runs
// without: whenever atoms have crossed the box faces or the borders of the
// ghost shell since the last neighbor list build, the command rebuilds the ghost
// atoms and the history copied out of the stale list goes to other pairs.

TEST(Upstream, WriteRestartBetweenRunsKeepsHistory)
{
  const std::string file = "upstream_between.restart";
  std::vector<double> x[2];
  for (int with_restart = 0; with_restart < 2; with_restart++) {
    auto *lmp = open_lammps();
    cmds(lmp, lattice("hooke 1000 0.5 tangential linear_history 800 0.5 0.5 damping mass_velocity",
                      0.6, 0.1));
    for (int k = 0; k < 6; k++) {
      cmd(lmp, "run 100 post no");
      if (with_restart) cmd(lmp, "write_restart " + file);
    }
    cmd(lmp, "run 100 post no");
    x[with_restart] = gather(lmp, "x", 3);
    delete lmp;
  }
  std::remove(file.c_str());
  ASSERT_EQ(x[0].size(), 3u * 64u);
  const double d = max_distance(x[0], x[1], PERIOD);
  report("runs with write_restart between them vs without: max position difference", d);
  EXPECT_EQ(d, 0.0) << "the write_restart commands changed the runs after them";
}

// ---------------------------------------------------------------------------
// 04-neigh-history-restart-other-history-size.patch
//
// Two lmp processes (as users run them): the first writes a restart file of the
// lattice in motion with `first` (loaded tangential springs: 3 history values
// per contact; with rolling: 6), the second reads it and defines `second`. The forces
// and torques of the setup of a run (run 0) depend on the stored history only:
// the second process must find the first one's, except for the rolling torque
// that is dropped with the rolling model (the added rolling spring starts at zero).

static void restart_with_other_history(const std::string &first, const std::string &second,
                                       const std::string &warning)
{
  const std::string file = "upstream_history.restart";
  const std::string dump = "write_dump all custom {} id fx fy fz tqx tqy tqz modify sort id "
                           "format float %.17g";
  auto dump_to = [&](const std::string &name) {
    std::string d = dump;
    d.replace(d.find("{}"), 2, name);
    return d;
  };
  auto lines = lattice(first);
  lines.insert(lines.end(), {"run 400", "run 0 post no", dump_to("upstream_before.dump"),
                             "write_restart " + file});
  run_lmp("upstream_write", lines);
  const auto log = run_lmp("upstream_read", {"read_restart " + file, "pair_coeff * * " + second,
                                             "fix 1 all nve/sphere", "neighbor 0.3 bin",
                                             "run 0 post no", dump_to("upstream_after.dump")});
  std::remove(file.c_str());
  const auto before = dump_values("upstream_before.dump");
  const auto after = dump_values("upstream_after.dump");
  ASSERT_EQ(before.size(), 7u * 64u);
  ASSERT_EQ(after.size(), before.size());
  report("forces before write_restart, max", max_abs(before, 7, 1, 3));
  const double df = max_abs_difference(before, after, 7, 1, 3);
  report("forces after read_restart - before, max", df);
  EXPECT_LT(df, 1e-9) << "contact history read from the wrong place";
  if (first.find("rolling") == std::string::npos) {
    const double dt = max_abs_difference(before, after, 7, 4, 6);
    report("torques after read_restart - before, max", dt);
    EXPECT_LT(dt, 1e-9);
  }
  EXPECT_NE(log.find(warning), std::string::npos) << "no WARNING: " << warning;
}

TEST(Upstream, RestartWithOtherHistorySize)
{
  // a rolling model added after read_restart: 3 values per contact in the file, 6 now
  restart_with_other_history(SPRING, SPRING + ROLLING,
                             "Restart file has 3 history values per contact, pair style granular "
                             "has 6: the first 3 are read, the others start at zero");
  // and dropped: 6 in the file, 3 now
  restart_with_other_history(SPRING + ROLLING, SPRING,
                             "Restart file has 6 history values per contact, pair style granular "
                             "has 3: the first 3 are read");
}

// ---------------------------------------------------------------------------
// 05-pair-granular-pair-coeff-history-size.patch

TEST(Upstream, PairCoeffChangingHistorySizeIsAnError)
{
  auto *lmp = open_lammps();
  cmds(lmp, lattice(SPRING));
  cmd(lmp, "run 100 post no");
  cmd(lmp, "pair_coeff * * " + SPRING + ROLLING);
  const std::string err = error_of(lmp, "run 0 post no");
  EXPECT_NE(err.find("pair_coeff changed the contact history from 3 to 6 values per contact"),
            std::string::npos)
      << "run 0 after the pair_coeff: \"" << err << "\"";
  delete lmp;
}

// ---------------------------------------------------------------------------
// 06-granular-heat-none-dq.patch
//
// Three spheres at 300 K, two in contact with each other, one on a wall, heat
// none for both contacts: no heat flows, fix heat/flow keeps every temperature.

TEST(Upstream, HeatNoneAddsNoHeatFlow)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-5 5 -5 5 -5 5"));
  cmds(lmp, {TEMPERATURE_PROPERTY, "create_atoms 1 single 0 0 0", "create_atoms 1 single 1.95 0 0",
             "create_atoms 1 single -3 0 -4.02", "set group all diameter 2.0",
             "set group all density 1.0", "set group all temperature 300", "pair_style granular"});
  {
    PoisonNew poison(sizeof(LAMMPS_NS::Granular_NS::GranularModel));
    cmds(lmp, {"pair_coeff * * " + HERTZ + " heat none",
               "fix wall all wall/gran granular " + HERTZ +
                   " heat none zplane -5 NULL temperature 300"});
  }
  cmds(lmp, {"fix 1 all nve/sphere", "fix heat all heat/flow constant 1", "timestep 0.001",
             "run 100 post no"});
  const auto t = gather(lmp, "temperature", 1);
  ASSERT_EQ(t.size(), 3u);
  for (int i = 0; i < 3; i++) EXPECT_EQ(t[i], 300.0) << "atom " << i + 1;
  delete lmp;
}

// ---------------------------------------------------------------------------
// 07-fix-wall-gran-contact-index.patch
//
// Two spheres, only the first (atom ID 1) on the wall: after a step the wall fix's
// model holds the index of that atom, the last one it evaluated in contact (not the
// last atom looped over), as pair granular and fix wall/gran/region set it for theirs.

TEST(Upstream, WallGranSetsTheContactAtom)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-5 5 -5 5 -5 5"));
  cmds(lmp, {"create_atoms 1 single 2.5 0 -4.02", "create_atoms 1 single 0 0 3",
             "set group all diameter 2.0", "set group all density 1.0", "pair_style granular",
             "pair_coeff * * " + HERTZ});
  {
    PoisonNew poison(sizeof(LAMMPS_NS::Granular_NS::GranularModel));
    cmd(lmp, "fix wall all wall/gran granular " + HERTZ + " zplane -5 NULL");
  }
  cmds(lmp, {"fix 1 all nve/sphere", "timestep 0.001", "run 1 post no"});
  auto *wall = dynamic_cast<LAMMPS_NS::FixWallGran *>(lmp->modify->get_fix_by_id("wall"));
  ASSERT_NE(wall, nullptr);
  ASSERT_EQ(lmp->atom->nlocal, 2);
  const int on_wall = (lmp->atom->tag[0] == 1) ? 0 : 1;    // the atom created first
  EXPECT_EQ(wall->model->i, on_wall) << "GranularModel::i of the wall contact";
  delete lmp;
}
