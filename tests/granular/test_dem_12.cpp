/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS Development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

// DEM verification test 12: sintering of contacts at rest.  Two free spheres
// touching at the elastic overlap of their adhesion force, and a sphere on a
// flat wall, sinter by the sinter and sinter/wlf normal models of GRANULAR:
// their plastic overlap follows the closed form delta_p / r_p = (t / tau_s)^(1/n)
// (Frenkel's viscous law for n = 1), tau_s shifted by the WLF factor of the
// contact temperature for sinter/wlf, and the wall contact is the mirror image
// of the pair (half its overlap and plastic overlap).  All test logic is shared
// via test_dem_common; the analytic models are in test_analytic_sinter.cpp and
// the reference systems in dem12-*.yaml.

#include "test_dem_common.h"
#include "test_main.h"

#include "info.h"

#include "gtest/gtest.h"

using namespace LAMMPS_NS;

TEST(Dem12, newton_on)
{
    if (!Info::has_package("GRANULAR")) GTEST_SKIP();
    if (test_config.skip_tests.count(test_info_->name())) GTEST_SKIP();
    run_dem_trajectory_test(true, "newton on");
}

TEST(Dem12, newton_off)
{
    if (!Info::has_package("GRANULAR")) GTEST_SKIP();
    if (test_config.skip_tests.count(test_info_->name())) GTEST_SKIP();
    run_dem_trajectory_test(false, "newton off");
}
