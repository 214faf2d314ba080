// compute indenter/force: the force the atoms exert on a granular wall, against
// the analytic Hertz force of a spherical indenter region, the sum of the wall
// fix's per-atom forces, across MPI ranks, and its error messages.

#include "lammps_fixture.h"

#include "exceptions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

const double K = 1000.0;    // hertz normal stiffness

std::vector<std::string> atoms_under_indenter(const std::string &procs, double depth)
{
  // atoms of radius 1 on a 4 x 4 grid at z = 0; an indenter sphere of radius 10
  // touching the middle of the grid from above at the given depth
  std::vector<std::string> l = {"units si",
                                "atom_style sphere",
                                "boundary f f f",
                                "processors " + procs,
                                "comm_modify vel yes",
                                "region box block -6 6 -6 6 -2 30",
                                "create_box 1 box"};
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++)
      l.push_back("create_atoms 1 single " + num(-3.3 + 2.2 * i) + " " + num(-3.3 + 2.2 * j) +
                  " 0");
  l.insert(l.end(),
           {"set type 1 diameter 2.0", "set type 1 density 1.0", "pair_style granular",
            "pair_coeff * * hooke 1000 0 tangential linear_nohistory 0 0",
            "region ball sphere 0 0 " + num(1.0 + 10.0 - depth) + " 10 side out",
            "fix w all wall/gran/region granular hertz " + num(K) +
                " 0 damping velocity tangential linear_nohistory 0 0 region ball contacts",
            "compute ind all indenter/force w", "compute fw all reduce sum f_w[2] f_w[3] f_w[4]",
            "thermo_style custom step c_ind c_ind[*] c_fw[*]", "run 0"});
  return l;
}

TEST(IndenterForce, HertzSphereOnAtoms)
{
  for (double depth : {-0.5, 0.15, 0.3}) {
    auto *lmp = open_lammps();
    cmds(lmp, atoms_under_indenter("* * *", depth));
    // the four middle atoms (at x, y = +-1.1) sit below the indenter's apex:
    // each at its distance from the sphere centre
    double expected = 0.0;
    int touching = 0;
    for (double x : {-1.1, 1.1})
      for (double y : {-1.1, 1.1}) {
        const double zc = 1.0 + 10.0 - depth;
        const double d = std::sqrt(x * x + y * y + zc * zc);
        const double delta = 1.0 + 10.0 - d;
        if (delta <= 0.0) continue;
        const double reff = 1.0 * 10.0 / 11.0;
        const double f = K * std::sqrt(delta * reff) * delta;    // LAMMPS hertz: k a delta
        expected += f * zc / d;                                  // z component on the sphere
        touching++;
      }
    EXPECT_NEAR(eval(lmp, "c_ind"), expected, 1e-12 * std::max(1.0, expected)) << depth;
    EXPECT_EQ(eval(lmp, "c_ind[3]"), eval(lmp, "c_ind"));
    EXPECT_EQ(eval(lmp, "c_ind[4]"), touching);
    EXPECT_NEAR(eval(lmp, "c_ind[1]"), 0.0, 1e-12 * std::max(1.0, expected));
    EXPECT_NEAR(eval(lmp, "c_ind[2]"), 0.0, 1e-12 * std::max(1.0, expected));
    // equal and opposite to the sum of the wall forces on the atoms
    for (int k = 1; k <= 3; k++)
      EXPECT_DOUBLE_EQ(eval(lmp, "c_ind[" + std::to_string(k) + "]"),
                       -eval(lmp, "c_fw[" + std::to_string(k) + "]"));
    if (depth > 0.0) EXPECT_GT(expected, 0.0);
    delete lmp;
  }
}

TEST(IndenterForce, Errors)
{
  auto *lmp = open_lammps();
  auto l = atoms_under_indenter("* * *", 0.1);
  l.resize(l.size() - 4);    // up to the wall fix, without it and the compute
  l.back() = "fix w all wall/gran/region granular hertz 1000 0 damping velocity tangential "
             "linear_nohistory 0 0 region ball";
  cmds(lmp, l);
  cmd(lmp, "fix 1 all nve/sphere");
  // LAMMPS initialises every compute at a run: one at a time
  const struct {
    const char *fix, *message;
  } cases[] = {{"nosuchfix", "fix ID nosuchfix does not exist"},
               {"1", "is of style nve/sphere, not wall/gran"},
               {"w", "add the 'contacts' keyword"}};
  for (const auto &c : cases) {
    cmd(lmp, std::string("compute ind all indenter/force ") + c.fix);
    cmd(lmp, "thermo_style custom step c_ind");
    std::string err;
    try {
      cmd(lmp, "run 0");
    } catch (LAMMPS_NS::LAMMPSException &e) {
      err = e.what();
    }
    EXPECT_NE(err.find(c.message), std::string::npos) << c.fix << ": " << err;
    cmd(lmp, "thermo_style custom step");
    cmd(lmp, "uncompute ind");
  }
  EXPECT_THROW(cmd(lmp, "compute d all indenter/force"), LAMMPS_NS::LAMMPSException);
  delete lmp;
}

}    // namespace
