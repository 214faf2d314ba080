// Run under mpirun -np 2 or -np 4: the same sintering packing on all ranks (2 ranks:
// grids 2x1x1 and 1x2x1; 4 ranks: 2x2x1 and 4x1x1; newton on and off) and on 1 rank
// (a communicator of each rank alone) gives the same trajectory and the same compute
// neck/radius values, for every normal style of the family and fix sinter/grow; a
// restart written on 1 rank and continued on all (and back) is one run; contacts
// across rank boundaries and periodic images are counted once; compute neck/radius
// (which brings the ghost atoms up to date after a box change) leaves the trajectory
// as it is.

#include "lammps_fixture.h"

#include "error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

struct Result {
  std::vector<double> x, radius;
  double neck[6];
  double grown = 0.0;
};

// positions and compute neck/radius of a finished run
Result collect(LAMMPS_NS::LAMMPS *lmp)
{
  Result r;
  r.x = gather(lmp, "x", 3);
  r.radius = gather(lmp, "radius", 1);
  for (int k = 0; k < 6; k++) r.neck[k] = eval(lmp, "c_neck[" + std::to_string(k + 1) + "]");
  return r;
}

int world_rank()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

int world_size()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

const double PERIODIC[3] = {6 * 1.95, 6 * 1.95, 0.0};

// newton setting and processor grid of the runs on all ranks
std::vector<std::pair<std::string, std::string>> grids()
{
  if (world_size() == 4)
    return {{"on", "2 2 1"}, {"off", "2 2 1"}, {"on", "4 1 1"}, {"off", "4 1 1"}};
  return {{"on", "2 1 1"}, {"off", "1 2 1"}};
}

// each rank alone
MPI_Comm self_comm()
{
  MPI_Comm self;
  MPI_Comm_split(MPI_COMM_WORLD, world_rank(), 0, &self);
  return self;
}

void expect_same(const Result &r, const Result &on1, const std::string &label)
{
  const double d = max_distance(r.x, on1.x, PERIODIC);
  report(label + ": max position difference", d);
  EXPECT_LT(d, 1e-10) << label;
  EXPECT_EQ(r.neck[2], on1.neck[2]) << label;
  for (int k : {0, 1, 3, 4, 5}) EXPECT_NEAR(r.neck[k], on1.neck[k], 1e-10 * on1.neck[k]) << label;
  double dr = 0.0;
  for (size_t i = 0; i < on1.radius.size(); i++)
    dr = std::max(dr, std::fabs(r.radius[i] - on1.radius[i]));
  EXPECT_LT(dr, 1e-12) << label << ": radii";
}

// RUN(comm, newton, procs) on all ranks (every grid) and on 1 rank: the same positions
// (1e-10), radii and contacts; returns the 1-rank result
template <class Run> Result expect_ranks_match_one(Run run, const std::string &label)
{
  std::vector<Result> all;
  for (const auto &g : grids()) all.push_back(run(MPI_COMM_WORLD, g.first, g.second));
  MPI_Comm self = self_comm();
  const Result on1 = run(self, "on", "1 1 1");
  MPI_Comm_free(&self);
  for (size_t k = 0; k < all.size(); k++)
    expect_same(all[k], on1,
                label + ", newton " + grids()[k].first + ", grid " + grids()[k].second + ": " +
                    std::to_string(world_size()) + " ranks vs 1");
  return on1;
}

// the packing of a normal style of the family, run for 1000 steps
Result run_family(const std::string &style, MPI_Comm comm, const std::string &newton,
                  const std::string &procs)
{
  auto *lmp = open_lammps(comm);
  const auto p = family_packing(style, newton, procs, 6, 3);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 1000");
  Result r = collect(lmp);
  if (style.find("/combined") != std::string::npos) r.grown = eval(lmp, "f_grow[2]");
  delete lmp;
  return r;
}

// every style: contacts with ghost atoms need the ghosts' temperatures (/wlf: fix
// heat/flow sends them) and radii (fix sinter/grow sends them)
TEST(Parallel, EveryStyleOnAllRanksMatchesOneRank)
{
  ASSERT_TRUE(world_size() == 2 || world_size() == 4) << "run with mpirun -np 2 or 4";
  for (const std::string style :
       {"sinter", "sinter/wlf", "sinter/size", "sinter/wlf/size", "sinter/combined",
        "sinter/wlf/combined", "sinter/size/combined", "sinter/wlf/size/combined"}) {
    const Result on1 = expect_ranks_match_one(
        [&](MPI_Comm comm, const std::string &newton, const std::string &procs) {
          return run_family(style, comm, newton, procs);
        },
        style);
    EXPECT_GT(on1.neck[2], 100.0) << style;    // contacts
    EXPECT_GT(on1.neck[3], 0.05) << style;     // mean delta_p / r_p: sintered
    if (style.find("/combined") != std::string::npos) EXPECT_GT(on1.grown, 1.005) << style;
  }
}

// the volume rule (fix sinter/grow volume): the fractions of ghost atoms reach the
// contacts of every rank; FULL is chosen so that part of the packing fills its cells
// during the run, and their contacts stop
TEST(Parallel, VolumeRuleOnAllRanksMatchesOneRank)
{
  const std::string full = "0.6";
  std::vector<double> share, top;
  auto run = [&](MPI_Comm comm, const std::string &newton, const std::string &procs) {
    auto *lmp = open_lammps(comm);
    auto p = family_packing("sinter/combined", newton, procs, 6, 3);
    for (auto &line : p.dynamics)
      if (line.rfind("fix grow ", 0) == 0) line += " volume 50 full " + full;
    cmds(lmp, p.system);
    cmds(lmp, p.dynamics);
    cmd(lmp, "run 1000");
    Result r = collect(lmp);
    share.push_back(eval(lmp, "f_grow[5]"));
    top.push_back(eval(lmp, "f_grow[4]"));
    r.grown = top.back();
    delete lmp;
    return r;
  };
  const Result on1 = expect_ranks_match_one(run, "sinter/combined, volume rule");
  // the cells cut at sub-domain faces across the non-periodic direction, too
  const std::string zgrid = "1 1 " + std::to_string(world_size());
  expect_same(run(MPI_COMM_WORLD, "on", zgrid), on1,
              "sinter/combined, volume rule, grid " + zgrid + " vs 1 rank");
  report("share of full particles at the end (1 rank)", share.back());
  report("largest V0 / V_cell at the end (1 rank)", on1.grown);
  EXPECT_GT(share.back(), 0.05);
  EXPECT_LT(share.back(), 0.95);
  for (double s : share) EXPECT_EQ(s, share.back());
  EXPECT_GT(on1.grown, 0.5) << "largest V0 / V_cell";
  for (double t : top) EXPECT_NEAR(t, top.back(), 1e-12) << "largest V0 / V_cell";
}

// the volume two caps share (fix sinter/grow shared yes) with ghost atoms and periodic
// images: a periodic lattice 7 x 7 x 7 of spacing 1.62 of spheres of diameter 2,
// displaced at random and held in place (the radii alone evolve, a Jacobi sweep per
// step), whose radii grow past the cells' edges (1.146), where their caps overlap
TEST(Parallel, SharedCapVolumesOnAllRanksMatchOneRank)
{
  const double s = 1.62, period = 7 * s;
  // shared yes: the pairs of caps; all: every order where three caps meet (the caps of a
  // cell's three faces at one corner meet pairwise along its edges)
  for (const std::string shared : {"yes", "all"}) {
    auto run = [&](MPI_Comm comm, const std::string &newton, const std::string &procs) {
      auto *lmp = open_lammps(comm);
      std::vector<std::string> c = {"units si",
                                    "atom_style sphere",
                                    "newton " + newton,
                                    "boundary p p p",
                                    "processors " + procs,
                                    "comm_modify vel yes",
                                    "region box block 0 " + num(period) + " 0 " + num(period) +
                                        " 0 " + num(period),
                                    "create_box 1 box"};
      for (int k = 0; k < 7; k++)
        for (int j = 0; j < 7; j++)
          for (int i = 0; i < 7; i++)
            c.push_back("create_atoms 1 single " + num(s * i) + " " + num(s * j) + " " +
                        num(s * k) + " units box");
      const std::string law = "sinter/combined 100 5 1000 50 0.3 1 1 20 1 30 3 1 damping velocity "
                              "tangential linear_history 40 0.5 0.5";
      c.insert(c.end(),
               {"displace_atoms all random 0.02 0.02 0.02 4271 units box",
                "set group all diameter 2.0", "set group all density 1.0", "pair_style granular",
                "pair_coeff * * " + law, "neighbor 1.0 bin", "timestep 0.001",
                "fix grow all sinter/grow shared " + shared, "compute neck all neck/radius",
                "run 300"});
      cmds(lmp, c);
      Result r = collect(lmp);
      r.grown = eval(lmp, "f_grow[2]");
      delete lmp;
      return r;
    };
    const Result on1 = expect_ranks_match_one(run, "shared cap volumes, shared " + shared);
    report("shared cap volumes, shared " + shared + ": largest a/a0 (1 rank)", on1.grown);
    EXPECT_GT(on1.grown, s / sqrt(2.0)) << "grown past the cells' edges";
  }
}

// hot necks that flow (tangential and rolling neck/viscous) in place of the friction
TEST(Parallel, ViscousNecksOnAllRanksMatchOneRank)
{
  for (const std::string style : {"sinter", "sinter/wlf/size/combined"}) {
    const Result on1 = expect_ranks_match_one(
        [&](MPI_Comm comm, const std::string &newton, const std::string &procs) {
          auto *lmp = open_lammps(comm);
          auto p = family_packing(style, newton, procs, 6, 3);
          replace_tangential(p, packing_friction(), VISCOUS_NECKS);
          cmds(lmp, p.system);
          cmds(lmp, p.dynamics);
          cmd(lmp, "run 1000");
          Result r = collect(lmp);
          delete lmp;
          return r;
        },
        style + " with neck/viscous");
    EXPECT_GT(on1.neck[2], 100.0) << style;
  }
}

// the run of 2 x 500 steps split by a restart file: the first half on FIRST, the
// second on SECOND (each rank alone, or all ranks); the file of a 1-rank half is rank
// 0's, read by all
Result run_restarted(const std::string &style, bool first_alone, bool second_alone)
{
  const auto p = family_packing(style, "on", first_alone ? "1 1 1" : grids()[0].second, 6, 3);
  const std::string file = "parallel_restart_" + std::to_string(world_rank()) + ".restart";
  const std::string file0 = "parallel_restart_0.restart";
  MPI_Comm self = self_comm();
  auto *lmp = open_lammps(first_alone ? self : MPI_COMM_WORLD);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 500");
  cmd(lmp, "write_restart " + (first_alone ? file : file0));
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  lmp = open_lammps(second_alone ? self : MPI_COMM_WORLD);
  if (!second_alone) cmd(lmp, "processors " + grids()[0].second);
  cmd(lmp, "read_restart " + file0);
  cmds(lmp, p.restored);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 500");
  Result r = collect(lmp);
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  std::remove(file.c_str());
  MPI_Comm_free(&self);
  return r;
}

TEST(Parallel, RestartAcrossRankCountsIsOneRun)
{
  for (const std::string style : {"sinter", "sinter/wlf/size/combined"}) {
    // the one run: 1 rank, 2 x 500 steps in one process
    MPI_Comm self = self_comm();
    auto *lmp = open_lammps(self);
    const auto p = family_packing(style, "on", "1 1 1", 6, 3);
    cmds(lmp, p.system);
    cmds(lmp, p.dynamics);
    cmd(lmp, "run 500");
    cmd(lmp, "run 500");
    const Result one = collect(lmp);
    delete lmp;
    MPI_Comm_free(&self);
    const std::string n = std::to_string(world_size());
    expect_same(run_restarted(style, true, false), one, style + ": restart 1 rank -> " + n);
    expect_same(run_restarted(style, false, true), one, style + ": restart " + n + " ranks -> 1");
  }
}

// compute neck/radius evaluated on every step (it brings the ghost atoms up to date
// after fix press/berendsen rescaled the box) and only at the end: the same
// trajectory, bit for bit, with radii that grow
TEST(Parallel, NeckRadiusLeavesTheTrajectoryAsItIs)
{
  std::vector<Result> r;
  double lx = 0.0;
  for (const std::string every : {"1", "1000"}) {
    auto *lmp = open_lammps();
    const auto p = family_packing("sinter/combined", "on", grids()[0].second, 6, 3);
    cmds(lmp, p.system);
    cmds(lmp, p.dynamics);
    cmds(lmp,
         {"fix press all press/berendsen x 0 0 0.5 y 0 0 0.5 couple xy modulus 500",
          "thermo " + every, "run 1000"});
    r.push_back(collect(lmp));
    lx = eval(lmp, "lx");
    delete lmp;
  }
  report("box length after fix press/berendsen / before - 1", lx / PERIODIC[0] - 1);
  EXPECT_NE(lx, PERIODIC[0]);    // the box changed: the compute brought the ghosts up to date
  EXPECT_EQ(r[0].x, r[1].x);
  EXPECT_EQ(r[0].radius, r[1].radius);
}

// the sintered packing (sinter, or sinter/size) cooled: written to a restart file,
// read back with sinter/glass (or sinter/glass/size), mindlin and rolling neck (more
// history values than the file: the added ones start at zero), pressed down by a body
// force so that necks flatten and break
Result run_glass(const std::string &sintered, const std::string &glass, MPI_Comm comm,
                 const std::string &newton, const std::string &procs)
{
  const auto p = family_packing(sintered, newton, procs, 6, 3);
  int me, n;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &n);
  const std::string file = "parallel_glass_" + newton + std::to_string(n) + "_" +
      std::to_string(n == 1 ? world_rank() : 0) + ".restart";
  auto *lmp = open_lammps(comm);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 1000");
  cmd(lmp, "write_restart " + file);
  delete lmp;
  const std::string law = glass + " damping viscoelastic tangential mindlin NULL 0.5 0.5";
  lmp = open_lammps(comm);
  cmds(lmp,
       {"read_restart " + file, "pair_coeff * * " + law + " rolling neck NULL 0.5",
        "fix wall all wall/gran granular " + law + " zplane -0.95 " + num(1.95 * 3 + 0.9),
        "fix 1 all nve/sphere", "fix load all addforce 0 0 -20", "timestep 0.002",
        "neighbor 0.3 bin", "compute neck all neck/radius", "thermo_style custom step c_neck[*]",
        "thermo 100", "run 1500"});
  Result r = collect(lmp);
  delete lmp;
  MPI_Barrier(comm);
  if (me == 0) std::remove(file.c_str());
  return r;
}

TEST(Parallel, CooledPackingOnAllRanksMatchesOneRank)
{
  for (const auto &styles : {std::pair<std::string, std::string>{"sinter",
                                                                 "sinter/glass 3000 80 "
                                                                 "0.35 40 100 1 0"},
                             {"sinter/size", "sinter/glass/size 3000 80 0.35 40 100 1 0 1.0"}}) {
    const Result on1 = expect_ranks_match_one(
        [&](MPI_Comm comm, const std::string &newton, const std::string &procs) {
          return run_glass(styles.first, styles.second, comm, newton, procs);
        },
        styles.second.substr(0, styles.second.find(' ')) + " + rolling neck");
    EXPECT_GT(on1.neck[2], 100.0);
  }
}

// a contact too stiff for the time step on a rank other than 0: LAMMPS's own warning
// (counted, thermo_modify warn) on that rank, none on rank 0
TEST(Parallel, WarningOnAnotherRankIsLammpsWarning)
{
  auto *lmp = open_lammps();
  cmds(lmp,
       {"units si", "atom_style sphere", "boundary f f f", "comm_modify vel yes",
        "processors " + grids()[0].second, "region box block -4 6 -4 4 -4 4", "create_box 1 box",
        "create_atoms 1 single 3 2 0", "create_atoms 1 single 4.9 2 0", "set type 1 diameter 2.0",
        "set type 1 density 1.0", "pair_style granular",
        "pair_coeff * * " + sinter_model(1000, 0, 1e6, 500, 0.2, 1, 1.0, "NULL", 1),
        "neighbor 0.5 bin", "fix 1 all nve/sphere", "timestep 0.05", "run 1 post no"});
  const long mine = lmp->error->get_numwarn();
  long all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (world_rank() == 0) EXPECT_EQ(mine, 0);
  EXPECT_GE(all, 1);
  delete lmp;
}

// two spheres in a periodic box of length 3.9 touch twice (directly and
// through the boundary); one sphere in a box of 1.95 touches its own image:
// each contact is counted once, on any number of ranks, newton on or off, and
// so is its lens volume (the closed form)
TEST(Parallel, PeriodicImagesCountedOnce)
{
  for (const char *newton : {"on", "off"}) {
    for (int nranks : {1, world_size()}) {
      MPI_Comm comm = MPI_COMM_WORLD;
      MPI_Comm self = MPI_COMM_NULL;
      if (nranks == 1) {
        self = self_comm();
        comm = self;
      }
      const std::string procs = (nranks > 1) ? grids()[0].second : "1 1 1";
      for (int natoms : {2, 1}) {
        const double L = 1.95 * natoms;
        auto *lmp = open_lammps(comm);
        cmds(lmp,
             {"units si", "atom_style sphere", "newton " + std::string(newton), "boundary p f f",
              "processors " + procs, "comm_modify vel yes",
              "region box block 0 " + num(L) + " -3 3 -3 3", "create_box 1 box",
              "create_atoms 1 single 0.4 0 0"});
        if (natoms == 2) cmd(lmp, "create_atoms 1 single 2.35 0 0");
        cmds(lmp,
             {"set type 1 diameter 2.0", "set type 1 density 0.2387", "pair_style granular",
              "pair_coeff * * sinter 100 5 1000 50 0.3 1 1 20 1 damping velocity "
              "tangential linear_history 40 0.5 0.5",
              "fix 1 all nve/sphere", "timestep 0.005", "compute neck all neck/radius",
              "thermo_style custom step c_neck[*]", "run 0"});
        const double expected_neck = lens_radius(1.0, 1.0, 1.95);
        EXPECT_EQ(eval(lmp, "c_neck[3]"), natoms) << newton << " " << nranks << " ranks";
        EXPECT_NEAR(eval(lmp, "c_neck[1]"), expected_neck, 1e-12);
        EXPECT_NEAR(eval(lmp, "c_neck[5]"), 2.0, 1e-12);
        const double expected_lens = natoms * lens_volume_closed(1.0, 1.0, 1.95);
        EXPECT_NEAR(eval(lmp, "c_neck[6]"), expected_lens, 1e-12 * expected_lens)
            << newton << " " << nranks << " ranks";
        delete lmp;
      }
      if (self != MPI_COMM_NULL) MPI_Comm_free(&self);
    }
  }
}

}    // namespace
