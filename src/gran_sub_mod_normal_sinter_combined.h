/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the lammps-sinter package, distributed under the
   GNU General Public License, as LAMMPS.
------------------------------------------------------------------------- */

#ifdef GRAN_SUB_MOD_CLASS
// clang-format off
GranSubModStyle(sinter/combined,GranSubModNormalSinterCombined,NORMAL);
GranSubModStyle(sinter/wlf/combined,GranSubModNormalSinterWLFCombined,NORMAL);
// clang-format on
#else

#ifndef GRAN_SUB_MOD_NORMAL_SINTER_COMBINED_H
#define GRAN_SUB_MOD_NORMAL_SINTER_COMBINED_H

#include "gran_sub_mod_normal_sinter_wlf.h"

namespace LAMMPS_NS {
namespace Granular_NS {

  /* Surface forces together with viscous flow (doc/gran_sub_mod_sinter_combined.rst):
     the coefficients of sinter or sinter/wlf, whose (tau_s, n) law is the viscous
     one, then tau_a n_a growth. The plastic overlap grows by both laws at once,

       d delta_p/dt = (f_ep / f_a) r_p [ 1/(n tau_s) (r_p/delta_p)^(n-1)
                                       + 1/(n_a tau_a) (r_p/delta_p)^(n_a-1) ],

     the second the adhesion-driven (viscoelastic JKR) flattening of the contact;
     tau_a = NULL: none (the model is sinter). growth = 1: the viscous law runs at
     Pokluda's modified Frenkel rate, for radii that grow (fix sinter/grow).      */

  class GranSubModNormalSinterCombined : public GranSubModNormalSinter {
   public:
    GranSubModNormalSinterCombined(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
  };

  class GranSubModNormalSinterWLFCombined : public GranSubModNormalSinterWLF {
   public:
    GranSubModNormalSinterWLFCombined(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
#endif
