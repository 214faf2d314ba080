/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifdef GRAN_SUB_MOD_CLASS
// clang-format off
GranSubModStyle(neck,GranSubModRollingNeck,ROLLING);
// clang-format on
#else

#ifndef GRAN_SUB_MOD_ROLLING_NECK_H
#define GRAN_SUB_MOD_ROLLING_NECK_H

#include "gran_sub_mod_rolling.h"

namespace LAMMPS_NS {
namespace Granular_NS {

  class GranSubModNormalSinter;

  /* Bending resistance of a neck: the rocking stiffness of a circular contact of
     radius a between elastic bodies, M / theta = 4/3 E* a^3, as a rolling spring
     on LAMMPS's rolling displacement (xi = R_eff theta, M = R_eff |f_r|):
     k_r = 4/3 E* a^3 / R_eff^2, a the contact radius of the normal model.
     The moment is limited where the contact opens at its edge: a F / 4 under a
     compressive force F, plus the bending strength h sigma_b pi a_0^3 / 4 of a bonded
     neck of sinter/glass.

     coefficients: E* (NULL: from the normal model's E and nu), x_r (damping: x_r
     times the normal damping prefactor, as mindlin's x_gamma)
     history:      the rolling displacement (3): rolling sds with k_r, its damping
                   and its limit set per contact                             */

  class GranSubModRollingNeck : public GranSubModRollingSDS {
   public:
    GranSubModRollingNeck(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
    void init() override;
    void calculate_forces() override;

   protected:
    double Estar, xr;
    GranSubModNormalSinter *sinter;    // the normal model, if of the sinter family
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
#endif
