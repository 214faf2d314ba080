// sinter/glass/cavity: the contact pressure limit of each contact's geometry, Johnson's
// expanding cavity with tan(beta) = a / R_eff between first yield (1.1 Y) and the fully
// plastic limit (3 Y). A new glassy contact of two equal spheres, and of a sphere on a
// flat wall (the mirror pair: the pair's law at twice the wall overlap), is pressed from
// 1e-5 to 0.3 in geometric steps; its force is compared with the law of glass_law.h at
// every step, and each flattening step's mean pressure F / (pi a^2) with the limit at
// its radius, in each of the three regimes. Unloaded, the contact keeps its flattening
// and carries no tension.

#include "glass_law.h"
#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace sinter_test;

namespace {

class CavityContact : public ::testing::TestWithParam<bool> {};

TEST_P(CavityContact, NewContactFlattensAtTheCavityPressure)
{
  const bool wall = GetParam();
  const double scale = wall ? 2.0 : 1.0;    // mirror pair: its overlap is twice the wall's
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
  const std::string law = glass_words(CAVITY, 1.0);
  if (wall)
    cmds(lmp,
         {"create_atoms 1 single 0 0 1.1", "set type 1 diameter 2.0", "pair_style granular",
          "pair_coeff * * " + law, "fix wall all wall/gran granular " + law + " zplane 0.0 NULL"});
  else
    cmds(lmp,
         {"create_atoms 1 single 0 0 0", "create_atoms 1 single 2.1 0 0", "set type 1 diameter 2.0",
          "pair_style granular", "pair_coeff * * " + law});
  cmds(lmp,
       {"set type 1 density 1.0", "velocity all set 0 0 0", "neighbor 1.0 bin", "timestep 1e-6",
        "thermo 1"});
  auto at = [&](double d) {    // the pair's overlap d: the force on the atom that moves
    if (wall)
      cmd(lmp, "set atom 1 z " + num(1.0 - d / scale));
    else
      cmd(lmp, "set atom 2 x " + num(2.0 - d));
    cmd(lmp, "run 1 post no");
    return wall ? gather(lmp, "f", 3)[2] : -gather(lmp, "f", 3)[0];
  };
  double d0 = 0.0, max_err = 0.0, max_perr = 0.0;
  bool bonded = false;
  int regime[3] = {0, 0, 0};
  const int n = 600;
  for (int i = 0; i <= n; i++) {
    const double d = 1e-5 * std::pow(3e4, double(i) / n), before = d0;
    const double fref = CAVITY.update(d, d0, bonded);
    const double f = at(d);
    max_err = std::max(max_err, std::fabs(f / fref - 1.0));
    ASSERT_LT(max_err, 1e-8) << "delta " << d << " force " << f << " expected " << fref;
    if (d0 == before) continue;
    // flattened on this step: the mean pressure is the limit at the contact's radius
    const double a = CAVITY.radius(d, d0, false), c = f / (M_PI * a * a * CAVITY.Y);
    const double limit = CAVITY.limit(a) / CAVITY.Y;
    max_perr = std::max(max_perr, std::fabs(c / limit - 1.0));
    regime[limit < 1.1 * (1 + 1e-12) ? 0 : (limit > 3.0 * (1 - 1e-12) ? 2 : 1)]++;
  }
  const std::string what = wall ? "sphere on a wall" : "two spheres";
  report("sinter/glass/cavity, new contact of " + what + ": max relative force error", max_err);
  report("flattening steps at 1.1 Y", regime[0]);
  report("flattening steps in the cavity range", regime[1]);
  report("flattening steps at 3 Y", regime[2]);
  report("max relative error of the mean pressure at the limit", max_perr);
  EXPECT_LT(max_perr, 1e-8);
  for (int k = 0; k < 3; k++) EXPECT_GT(regime[k], 20) << "regime " << k;
  EXPECT_EQ(at(0.5 * d0), 0.0);    // flattened, no bond: no tension
  delete lmp;
}

INSTANTIATE_TEST_SUITE_P(GlassLaw, CavityContact, ::testing::Values(false, true),
                         [](const auto &info) {
                           return std::string(info.param ? "wall" : "pair");
                         });

}    // namespace
