/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the lammps-sinter developers
------------------------------------------------------------------------- */
/* ----------------------------------------------------------------------
   Normal contact model "sinter/glass/cavity": sinter/glass whose contact
   pressure limit follows the contact's geometry. Equations and sources:
   doc/gran_sub_mod_sinter_glass.rst.

   Johnson's expanding cavity (K.L. Johnson, Contact Mechanics, CUP 1985,
   6.3): under an indenter whose surface meets the contact at the angle beta,
   the mean pressure of the elastic-plastic contact is
     p_m / Y = 2/3 (1 + ln(E* tan(beta) / (3 Y))),
   with tan(beta) = a / R_eff for a sphere (two spheres: their R_eff, E* the
   pair's). It holds between first yield, p_m = 1.1 Y (Hertz's mean pressure
   when the von Mises stress under the surface reaches Y), and the rigid-plastic
   limit p_m = 3 Y (Tabor's constraint factor; Shield's flat punch, 2.84 Y
   with Tresca), which bound it here. The neck's radius enters through a: a
   frozen neck is loaded through the contact that spreads from it (a^2 = a_0^2
   + R_eff (delta - delta_0)). Walls: the mirror pair, whose E* and R_eff give
   the same E* tan(beta) as the rigid wall's contact.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter_glass_cavity.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterGlassCavity::GranSubModNormalSinterGlassCavity(GranularModel *gm,
                                                                     LAMMPS *lmp) :
    GranSubModNormalSinterGlass(gm, lmp)
{
  Y = 0.0;
}

void GranSubModNormalSinterGlassCavity::read_pressure_limit(double c)
{
  Y = c;
  require(Y > 0.0, "Y", Y, "> 0");
}

/* ----------------------------------------------------------------------
   p_m(a) = Y min(3, max(1.1, 2/3 (1 + ln(E* a / (3 Y R_eff)))))
------------------------------------------------------------------------- */

// the arguments x at which the cavity term reaches 1.1 and 3: outside them no log is taken
static const double X_FIRST_YIELD = exp(1.5 * GranSubModNormalSinterGlassCavity::FIRST_YIELD - 1.0);
static const double X_FULLY_PLASTIC = exp(1.5 * GranSubModNormalSinterGlassCavity::FULLY_PLASTIC - 1.0);

double GranSubModNormalSinterGlassCavity::pressure_limit(double a) const
{
  const double x = Estar * a / (3.0 * Y * reff);
  if (x <= X_FIRST_YIELD) return FIRST_YIELD * Y;
  if (x >= X_FULLY_PLASTIC) return FULLY_PLASTIC * Y;
  return fmax(FIRST_YIELD, fmin(FULLY_PLASTIC, 2.0 / 3.0 * (1.0 + log(x)))) * Y;
}
