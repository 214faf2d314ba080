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
GranSubModStyle(sinter/wlf,GranSubModNormalSinterWLF,NORMAL);
// clang-format on
#else

#ifndef GRAN_SUB_MOD_NORMAL_SINTER_WLF_H
#define GRAN_SUB_MOD_NORMAL_SINTER_WLF_H

#include "gran_sub_mod_normal_sinter.h"

namespace LAMMPS_NS {
namespace Granular_NS {

  /* sinter with a temperature-dependent sintering time (WLF shift of the melt
     viscosity): tau_s(T) = tau_s(T_ref) a_T,
       log10 a_T = -C1 (T - T_ref) / (C2 + T - T_ref),
     at the contact temperature T = (T_i + T_j) / 2 (a wall contact: T_j is the
     wall's temperature). No sintering at T <= T_ref - C2.

     coefficients: k1 eta_n0 kcrit kc phi psi fa tau_s n T_ref C1 C2          */

  class GranSubModNormalSinterWLF : public GranSubModNormalSinter {
   public:
    GranSubModNormalSinterWLF(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
    void init() override;

    // 1 / a_T: the factor by which sintering at T is faster than at T_ref (0 at and
    // below T_ref - C2)
    static double inverse_shift(double T, double T_ref, double C1, double C2);

   protected:
    double T_ref, C1, C2;
    double T_last, shift_last;    // the last contact temperature and its 1 / a_T
    double inverse_shift() override;
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
#endif
