// The fully sintered limit from volume (fix sinter/grow ... volume N): a contact
// sinters until one of its particles fills its radical Voronoi cell, instead of
// stopping at delta_p = phi r_p. Checked on a layer whose cells are known in closed
// form: four equal spheres on a square lattice of spacing L, periodic in x and y,
// between two walls at z = 0 and z = L (the box), so that every cell is the cube L^3
// and every sphere has four pair contacts (all between the two atom types of a
// checkerboard, so all mixed) and two wall contacts, each cutting a cap of height
// h = a - L/2:
// - the fraction V0 / V_cell the fix reports is 4/3 pi a0^3 / L^3, in units of 1 and of
//   micrometres (voro++ decides with absolute tolerances: the fix scales lengths);
// - not full (V0 / L^3 = 0.853): delta_p grows past phi r_p to the overlap, where the
//   elasto-plastic force vanishes: delta_p = 2 a - L for the pairs, a - L/2 per wall
//   overlap, with a the closed-form radius of a sphere with six caps of equal volume;
//   with the rule off the same contacts stop at phi r_p;
// - full (keyword full below 0.853): no contact sinters, pair or wall: the history is
//   that of the same run without a sintering law (tau_s NULL), bit for bit;
// - a run split in two, or continued from a restart file, between checks = one run; bad
//   input ends in an ERROR naming it;
// - the geometric test: two spheres in a closed box of 2 x 1 x 1, whose cells are the
//   boxes on either side of their radical plane, the first full once its cell lies
//   inside its sphere, below V0 / V_cell = 1.

#include "lammps_fixture.h"

#include "modify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

constexpr double L = 1.7;       // lattice spacing (a0 = 1)
constexpr double PHI = 0.3;     // phi of the laws
constexpr double DT = 0.005;    // 26 steps per collision at kcrit of type 2

// k1 eta kcrit kc phi psi fa tau_s n of the two atom types (mixed: geometric means)
std::string law(int type, const std::string &tau_s)
{
  const std::string c = (type == 1) ? "100 5 1000 50" : "150 6 1200 60";
  const std::string fa = (type == 1) ? "1" : "1.5";
  return "sinter " + c + " " + num(PHI) + " 1 " + fa + " " + tau_s +
         " 1 damping velocity tangential linear_nohistory 0 0";
}

// what the layer needs besides its atoms and pair coefficients (also after read_restart):
// the two walls, fix sinter/grow with GROW after "wall wlo wall whi", the integrator and
// the outputs of history()
std::vector<std::string> cube_layer_dynamics(const std::string &grow, const std::string &tau_s,
                                             double scale)
{
  const double l = L * scale;
  return {"fix wlo all wall/gran granular " + law(1, tau_s) + " zplane 0 NULL contacts",
          "fix whi all wall/gran granular " + law(1, tau_s) + " zplane NULL " + num(l) +
              " contacts",
          "fix grow all sinter/grow wall wlo wall whi " + grow,
          "neighbor " + num(0.5 * scale) + " bin", "fix 1 all nve/sphere", "timestep " + num(DT),
          "compute neck all neck/radius", "compute dp_lo all reduce max f_wlo[9]",
          "compute dp_hi all reduce max f_whi[9]", "compute pl all pair/local p13 cutoff radius",
          "compute dp all reduce max c_pl inputs local",
          "thermo_style custom step f_grow c_dp c_dp_lo c_dp_hi"};
}

// the layer in units of SCALE (1: a0 = 1; 1e-6: micrometres); grow: the fix sinter/grow
// command's keywords after "wall wlo wall whi"
LAMMPS_NS::LAMMPS *cube_layer(const std::string &grow, const std::string &tau_s = "20",
                              double scale = 1.0)
{
  auto *lmp = open_lammps();
  const double l = L * scale;
  cmds(lmp, {"units si", "atom_style sphere", "boundary p p f", "comm_modify vel yes",
             "region box block 0 " + num(2 * l) + " 0 " + num(2 * l) + " 0 " + num(l),
             "create_box 2 box"});
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      cmd(lmp, "create_atoms " + std::to_string(1 + (i + j) % 2) + " single " +
                   num((i + 0.5) * l) + " " + num((j + 0.5) * l) + " " + num(0.5 * l));
  cmds(lmp, {"set group all diameter " + num(2 * scale), "set group all density 1.0",
             "pair_style granular", "pair_coeff 1 1 " + law(1, tau_s),
             "pair_coeff 2 2 " + law(2, tau_s)});
  cmds(lmp, cube_layer_dynamics(grow, tau_s, scale));
  return lmp;
}

// radius of a sphere of volume 4/3 pi less six caps of height a - L/2 (bisection)
double six_cap_radius()
{
  auto excess = [](double a) {
    const double h = a - 0.5 * L;
    return a * a * a - 1.0 - 6.0 * 0.25 * h * h * (3.0 * a - h);
  };
  double lo = 1.0, hi = 0.5 * L * std::sqrt(2.0);    // caps of neighbouring faces apart
  for (int it = 0; it < 200; it++) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// the largest delta_p of the pair contacts and of each wall's (all equal by symmetry;
// the largest does not depend on the order of the contacts), and a / a0
struct History {
  double pair, wall_lo, wall_hi, radius;
};

History history(LAMMPS_NS::LAMMPS *lmp)
{
  return {eval(lmp, "c_dp"), eval(lmp, "c_dp_lo"), eval(lmp, "c_dp_hi"),
          eval(lmp, "f_grow")};
}

}    // namespace

TEST(VolumeRule, CellsOfTheCubeLayerAreItsCubes)
{
  const double closed = 4.0 / 3.0 * M_PI / (L * L * L);
  for (const double scale : {1.0, 1e-6}) {
    const std::string unit = (scale == 1.0) ? "1" : "1e-6";
    auto *lmp = cube_layer("volume 1", "20", scale);
    cmd(lmp, "run 0 post no");
    const double fraction = eval(lmp, "f_grow[4]");
    report("V0 / V_cell - 4/3 pi / L^3 at length unit " + unit, fraction - closed);
    EXPECT_NEAR(fraction, closed, 1e-12 * closed) << "length unit " << unit;
    EXPECT_EQ(eval(lmp, "f_grow[5]"), 0.0);
    delete lmp;
  }
}

// not full: every contact sinters to the overlap, past phi r_p; the rule off: phi r_p
TEST(VolumeRule, ContactsSinterPastPhiToTheOverlap)
{
  const double a = six_cap_radius();
  auto *lmp = cube_layer("volume 5");
  cmd(lmp, "run 400 post no");
  const History h = history(lmp);
  report("a / a0 - closed form (six caps)", h.radius - a);
  EXPECT_NEAR(h.radius, a, 1e-12);
  report("pair delta_p - (2 a - L)", h.pair - (2 * a - L));
  report("wall delta_p - (a - L/2), lower and upper wall",
         std::max(std::fabs(h.wall_lo - (a - 0.5 * L)), std::fabs(h.wall_hi - (a - 0.5 * L))));
  EXPECT_GT(h.pair, 1.3 * PHI * a) << "delta_p past phi r_p";
  EXPECT_NEAR(h.pair, 2 * a - L, 1e-10);
  EXPECT_NEAR(h.wall_lo, a - 0.5 * L, 1e-10);
  EXPECT_NEAR(h.wall_hi, a - 0.5 * L, 1e-10);
  EXPECT_EQ(eval(lmp, "f_grow[5]"), 0.0);
  delete lmp;

  lmp = cube_layer("");
  cmd(lmp, "run 400 post no");
  const History p = history(lmp);
  EXPECT_NEAR(p.pair, PHI * a, 1e-12) << "the rule off: phi r_p";
  EXPECT_NEAR(p.wall_lo, 0.5 * PHI * a, 1e-12) << "per wall overlap: half the mirror pair's";
  delete lmp;
}

// full (V0 / V_cell = 0.853 >= full 0.8): no contact sinters; = the law without
// sintering (tau_s NULL) bit for bit; full 0.9: sinters as with full 1
TEST(VolumeRule, FullParticlesStopTheirPairAndWallContacts)
{
  std::vector<History> runs;
  for (const std::string &c : {std::string("volume 5 full 0.8"), std::string("NULL")}) {
    auto *lmp = (c == "NULL") ? cube_layer("", "NULL") : cube_layer(c);
    cmd(lmp, "run 400 post no");
    runs.push_back(history(lmp));
    if (c != "NULL") EXPECT_EQ(eval(lmp, "f_grow[5]"), 1.0) << "all four full";
    delete lmp;
  }
  EXPECT_EQ(runs[0].pair, runs[1].pair);
  EXPECT_EQ(runs[0].wall_lo, runs[1].wall_lo);
  EXPECT_EQ(runs[0].wall_hi, runs[1].wall_hi);
  EXPECT_LT(runs[0].pair, 1.0001 * PHI * runs[0].radius) << "not sintered past phi r_p";

  auto *lmp = cube_layer("volume 5 full 0.9");
  cmd(lmp, "run 400 post no");
  EXPECT_NEAR(history(lmp).pair, 2 * six_cap_radius() - L, 1e-10);
  delete lmp;
}

// a run split in two, or continued from a restart file, between checks = one run: the
// checks stay at multiples of N (the fractions of the last one are in the restart file)
TEST(VolumeRule, RunSplitOrRestartedIsOneRun)
{
  auto *one = cube_layer("volume 3");
  cmd(one, "run 12 post no");
  auto *split = cube_layer("volume 3");
  cmds(split, {"run 7 post no", "run 5 post no"});
  auto *first = cube_layer("volume 3");
  cmds(first, {"run 7 post no", "write_restart volume_rule.restart"});
  delete first;
  auto *restarted = open_lammps();
  cmds(restarted, {"read_restart volume_rule.restart", "comm_modify vel yes"});
  cmds(restarted, cube_layer_dynamics("volume 3", "20", 1.0));
  cmd(restarted, "run 5 post no");
  const History a = history(one);
  for (auto *lmp : {split, restarted}) {
    const History b = history(lmp);
    report("split or restarted - one run: pair delta_p", b.pair - a.pair);
    EXPECT_EQ(a.pair, b.pair);
    EXPECT_EQ(a.wall_lo, b.wall_lo);
    EXPECT_EQ(a.radius, b.radius);
  }
  EXPECT_GT(a.pair, 1.01 * PHI * a.radius) << "still sintering at step 12";
  EXPECT_LT(a.pair, 0.999 * (2 * a.radius - L));
  delete one;
  delete split;
  delete restarted;
  std::remove("volume_rule.restart");
}

// atom 1 at (0.5, 0.5, 0.5) with V0 = 0.8 (fix sinter/grow of group one), atom 2 at
// (1.5, 0.5, 0.5) of radius 1 (not in the group), no integrator; atom 1 then set to
// radius A. Its cell is the box [0, 1/2 + h] x [0, 1]^2, h = A^2 / 2 the distance of the
// radical plane: V_cell = (1 + A^2) / 2, its farthest vertex the corner (0, 0, 0) at
// sqrt(3) / 2 = 0.866 while A^2 / 4 + 1/2 < 3/4
TEST(VolumeRule, ACellInsideItsSphereIsFull)
{
  constexpr double V0 = 0.8;
  for (const double a : {0.9, 0.85}) {
    auto *lmp = open_lammps();
    cmds(lmp, {"units si", "atom_style sphere", "boundary f f f", "comm_modify vel yes",
               "region box block 0 2 0 1 0 1", "create_box 1 box",
               "create_atoms 1 single 0.5 0.5 0.5", "create_atoms 1 single 1.5 0.5 0.5",
               "set atom 1 diameter " + num(2 * std::cbrt(3.0 * V0 / (4.0 * M_PI))),
               "set atom 2 diameter 2.0", "set group all density 1.0", "pair_style granular",
               "pair_coeff * * hooke 1.0 0.0 tangential linear_nohistory 0 0",
               "neighbor 0.5 bin", "group one id 1", "fix grow one sinter/grow volume 1",
               "set atom 1 diameter " + num(2 * a), "run 0 post no"});
    const double fraction = V0 / (0.5 * (1.0 + a * a));
    EXPECT_NEAR(eval(lmp, "f_grow[4]"), fraction, 1e-12) << "a = " << a;
    EXPECT_LT(fraction, 1.0);
    const bool inside = 0.75 <= a * a;
    EXPECT_EQ(eval(lmp, "f_grow[5]"), inside ? 1.0 : 0.0)
        << "a = " << a << ": the cell " << (inside ? "lies" : "does not lie")
        << " inside the sphere";
    delete lmp;
  }
}

TEST(VolumeRule, BadInputIsNamed)
{
  struct Bad {
    std::string command, message;
  };
  for (const Bad &b :
       {Bad{"fix g all sinter/grow volume 0", "the steps between checks must be > 0"},
        Bad{"fix g all sinter/grow volume -3", "the steps between checks must be > 0"},
        Bad{"fix g all sinter/grow volume", "fix sinter/grow volume"},
        Bad{"fix g all sinter/grow volume 10 full 1.5", "must be in (0,1]"},
        Bad{"fix g all sinter/grow volume 10 full 0", "must be in (0,1]"},
        Bad{"fix g all sinter/grow full 0.9", "keyword full needs the volume keyword"},
        Bad{"fix g all sinter/grow full 1", "keyword full needs the volume keyword"}}) {
    auto *lmp = cube_layer("");
    cmd(lmp, "unfix grow");
    const std::string err = error_of(lmp, b.command);
    EXPECT_NE(err.find(b.message), std::string::npos) << b.command << ": \"" << err << "\"";
    delete lmp;
  }
  // a 2d system
  auto *flat = open_lammps();
  cmds(flat, {"units si", "dimension 2", "atom_style sphere", "boundary p p p",
              "comm_modify vel yes", "region box block 0 4 0 4 -0.5 0.5", "create_box 1 box",
              "create_atoms 1 single 1 1 0", "set group all diameter 2.0",
              "set group all density 1.0", "pair_style granular", "pair_coeff * * " + law(1, "20"),
              "fix g all sinter/grow volume 5", "fix 2d all enforce2d"});
  const std::string err2d = error_of(flat, "run 0 post no");
  EXPECT_NE(err2d.find("need a 3d system"), std::string::npos) << err2d;
  delete flat;
  // two volume rules
  auto *lmp = cube_layer("volume 5");
  cmds(lmp, {"group one id 1", "group rest id 2:4", "unfix grow",
             "fix g1 one sinter/grow volume 5", "fix g2 rest sinter/grow volume 5"});
  const std::string err = error_of(lmp, "run 1 post no");
  EXPECT_NE(err.find("both have the volume keyword"), std::string::npos) << err;
  delete lmp;
}
