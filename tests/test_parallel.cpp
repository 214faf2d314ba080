// Run under mpirun -np 2: the same sintering packing on 2 ranks (newton on and
// off) and on 1 rank (a communicator of rank 0 alone) gives the same trajectory
// and the same compute neck/radius values; contacts across rank boundaries and
// periodic images are counted once.

#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

struct Result {
  std::vector<double> x, radius;
  double neck[5];
  double grown = 0.0;
};

// positions and compute neck/radius of a finished run
Result collect(LAMMPS_NS::LAMMPS *lmp)
{
  Result r;
  r.x = gather(lmp, "x", 3);
  r.radius = gather(lmp, "radius", 1);
  for (int k = 0; k < 5; k++) r.neck[k] = eval(lmp, "c_neck[" + std::to_string(k + 1) + "]");
  return r;
}

Result run_packing(MPI_Comm comm, const std::string &newton, const std::string &procs,
                   const std::string &temperature)
{
  auto *lmp = open_lammps(comm);
  const auto p = packing(newton, procs, 6, 3, "20 1", true, temperature);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 1000");
  Result r = collect(lmp);
  delete lmp;
  return r;
}

int world_rank()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

// sinter, and sinter/wlf with temperatures T_ref +- 8 K across the box: contacts
// with ghost atoms need the ghosts' temperatures (fix heat/flow sends them)
TEST(Parallel, TwoRanksMatchOneRank)
{
  int nprocs;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 2) << "run with mpirun -np 2";

  for (const std::string temperature : {"", "400+8*sin(2*PI*(x+y)/11.7)"}) {
    const std::string model = temperature.empty() ? "sinter" : "sinter/wlf";
    const Result on2 = run_packing(MPI_COMM_WORLD, "on", "2 1 1", temperature);
    const Result off2 = run_packing(MPI_COMM_WORLD, "off", "1 2 1", temperature);

    MPI_Comm self;
    MPI_Comm_split(MPI_COMM_WORLD, world_rank(), 0, &self);
    const Result on1 = run_packing(self, "on", "1 1 1", temperature);
    MPI_Comm_free(&self);

    EXPECT_GT(on1.neck[2], 200.0);    // contacts
    EXPECT_GT(on1.neck[3], 0.05);     // mean delta_p / r_p: sintered
    for (const Result *r : {&on2, &off2}) {
      const double periodic[3] = {6 * 1.95, 6 * 1.95, 0.0};
      report(model + (r == &on2 ? ", 2 ranks newton on" : ", 2 ranks newton off") +
                 " vs 1 rank: max position difference",
             max_distance(r->x, on1.x, periodic));
      EXPECT_LT(max_distance(r->x, on1.x, periodic), 1e-10) << model;
      EXPECT_EQ(r->neck[2], on1.neck[2]) << model;
      for (int k : {0, 1, 3, 4})
        EXPECT_NEAR(r->neck[k], on1.neck[k], 1e-10 * on1.neck[k]) << model << " " << k;
    }
  }
}

// RUN(comm, newton, procs) on 2 ranks (newton on and off) and on 1 rank: the same
// positions (1e-10) and contacts; returns the 1-rank result
template <class Run> Result expect_two_ranks_match_one(Run run, const std::string &label)
{
  const Result on2 = run(MPI_COMM_WORLD, "on", "2 1 1");
  const Result off2 = run(MPI_COMM_WORLD, "off", "1 2 1");
  MPI_Comm self;
  MPI_Comm_split(MPI_COMM_WORLD, world_rank(), 0, &self);
  const Result on1 = run(self, "on", "1 1 1");
  MPI_Comm_free(&self);
  const double periodic[3] = {6 * 1.95, 6 * 1.95, 0.0};
  for (const Result *r : {&on2, &off2}) {
    const double d = max_distance(r->x, on1.x, periodic);
    report(label + (r == &on2 ? ", newton on" : ", newton off") +
               ": 2 ranks vs 1 rank, max position difference",
           d);
    EXPECT_LT(d, 1e-10) << label;
    EXPECT_EQ(r->neck[2], on1.neck[2]) << label;
    double dr = 0.0;
    for (size_t i = 0; i < on1.radius.size(); i++)
      dr = std::max(dr, std::fabs(r->radius[i] - on1.radius[i]));
    EXPECT_LT(dr, 1e-12) << label << ": radii";
  }
  return on1;
}

// the sintered packing cooled: written to a restart file, read back with sinter/glass,
// mindlin and rolling neck (more history values than the file: the added ones start at
// zero), pressed down by a body force so that necks flatten and break; 2 ranks = 1 rank
Result run_glass(MPI_Comm comm, const std::string &newton, const std::string &procs)
{
  const auto p = packing(newton, procs, 6, 3, "20 1", true);
  int me, n;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &n);
  int world;
  MPI_Comm_rank(MPI_COMM_WORLD, &world);
  const std::string file = "parallel_glass_" + newton + std::to_string(n) + "_" +
      std::to_string(n == 1 ? world : 0) + ".restart";
  auto *lmp = open_lammps(comm);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 1000");
  cmd(lmp, "write_restart " + file);
  delete lmp;
  const std::string glass = "sinter/glass 3000 80 0.35 40 100 1 damping viscoelastic "
                            "tangential mindlin NULL 0.5 0.5";
  lmp = open_lammps(comm);
  cmds(lmp,
       {"read_restart " + file, "pair_coeff * * " + glass + " rolling neck NULL 0.5",
        "fix wall all wall/gran granular " + glass + " zplane -0.95 " + num(1.95 * 3 + 0.9),
        "fix 1 all nve/sphere", "fix load all addforce 0 0 -20", "timestep 0.002",
        "neighbor 0.3 bin", "compute neck all neck/radius", "thermo_style custom step c_neck[*]",
        "thermo 100", "run 1500"});
  Result r = collect(lmp);
  delete lmp;
  MPI_Barrier(comm);
  if (me == 0) std::remove(file.c_str());
  return r;
}

TEST(Parallel, CooledPackingTwoRanksMatchOneRank)
{
  const Result on1 = expect_two_ranks_match_one(run_glass, "sinter/glass + rolling neck");
  EXPECT_GT(on1.neck[2], 200.0);
}

// a polydisperse packing (diameters 1.8-2.2 by atom ID) with sinter/size: f_a and
// tau_s of each contact from its own R_eff, on ranks that own either atom
Result run_sized(MPI_Comm comm, const std::string &newton, const std::string &procs)
{
  auto *lmp = open_lammps(comm);
  const auto p = packing(newton, procs, 6, 3, "20 1", true);
  cmds(lmp, p.system);
  const std::string law = "sinter/size 100 5 1000 50 0.3 1 1 20 1 1.0 damping velocity "
                          "tangential linear_history 40 0.5 0.5";
  cmds(lmp,
       {"variable d atom 1.8+0.04*((id*7)%11)", "set group all diameter v_d",
        "set group all density 0.2387", "pair_coeff * * " + law});
  for (const auto &c : p.dynamics)
    cmd(lmp,
        c.rfind("fix wall ", 0) == 0
            ? "fix wall all wall/gran granular " + law + " zplane -0.95 " + num(1.95 * 3 + 0.9)
            : c);
  cmd(lmp, "run 1000");
  Result r = collect(lmp);
  delete lmp;
  return r;
}

TEST(Parallel, SizeScaledPolydispersePackingTwoRanksMatchOneRank)
{
  const Result on1 = expect_two_ranks_match_one(run_sized, "sinter/size, polydisperse");
  EXPECT_GT(on1.neck[2], 100.0);
  EXPECT_GT(on1.neck[3], 0.05);
}

// two spheres in a periodic box of length 3.9 touch twice (directly and
// through the boundary); one sphere in a box of 1.95 touches its own image:
// each contact is counted once, on any number of ranks, newton on or off
TEST(Parallel, PeriodicImagesCountedOnce)
{
  for (const char *newton : {"on", "off"}) {
    for (int nranks : {1, 2}) {
      MPI_Comm comm = MPI_COMM_WORLD;
      MPI_Comm self = MPI_COMM_NULL;
      if (nranks == 1) {
        MPI_Comm_split(MPI_COMM_WORLD, world_rank(), 0, &self);
        comm = self;
      }
      const std::string procs = (nranks == 2) ? "2 1 1" : "1 1 1";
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
        delete lmp;
      }
      if (self != MPI_COMM_NULL) MPI_Comm_free(&self);
    }
  }
}

}    // namespace

// sinter/combined with fix sinter/grow: radii grow on the rank that owns the atom and
// reach the ghosts (periodic images and other ranks) before the forces
Result run_grown(MPI_Comm comm, const std::string &newton, const std::string &procs)
{
  auto *lmp = open_lammps(comm);
  const auto p = grown_packing(newton, procs, 6, 3);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmd(lmp, "run 1000");
  Result r = collect(lmp);
  r.grown = eval(lmp, "f_grow[2]");
  delete lmp;
  return r;
}

TEST(Parallel, GrowingPackingTwoRanksMatchOneRank)
{
  const Result on1 = expect_two_ranks_match_one(run_grown, "sinter/combined + sinter/grow");
  EXPECT_GT(on1.neck[2], 200.0);
  EXPECT_GT(on1.grown, 1.005);
}
