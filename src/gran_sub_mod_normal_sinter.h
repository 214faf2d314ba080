/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the lammps-sinter package, distributed under the
   GNU General Public License, as LAMMPS.
------------------------------------------------------------------------- */

#ifdef GRAN_SUB_MOD_CLASS
// clang-format off
GranSubModStyle(sinter,GranSubModNormalSinter,NORMAL);
// clang-format on
#else

#ifndef GRAN_SUB_MOD_NORMAL_SINTER_H
#define GRAN_SUB_MOD_NORMAL_SINTER_H

#include "gran_sub_mod_normal.h"

namespace LAMMPS_NS {
namespace Granular_NS {

  /* Elasto-plastic adhesive contact (Luding 2008) whose plastic overlap grows
     by viscous (n = 1) or surface (n = 3) sintering.

     coefficients: k1 eta_n0 kcrit kc phi psi fa tau_s n
     history:      [0] plastic overlap delta_p, [1] stiffness k(delta_p)
     svector:      [0] delta_p, [1] k, [2] neck radius                          */

  class GranSubModNormalSinter : public GranSubModNormal {
   public:
    GranSubModNormalSinter(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
    double calculate_forces() override;
    void set_fncrit() override;

    // neck radius: radius of the circle in which two spheres (radii r1, r2, centre
    // distance r1 + r2 - delta) intersect; r2 = 0 stands for a flat wall
    static double neck_radius(double r1, double r2, double delta);

   protected:
    double k1, kcrit, kc, phi, psi, fa, tau_s, n;    // coefficients
    double dk, invn, phin, Fep;
    int psi_case, n_case;
    double dt_warned;    // time step of the last warning (0: none yet)

    // the laws for two spheres at overlap delta with r_p = 2 R_eff:
    // f_ep = k(delta_p) (delta - delta_p) after the plastic branches update delta_p
    double elastoplastic_force(double delta, double rp, double &delta_p) const;
    // one sintering step of length dt at elasto-plastic force fep (paper eq. 4)
    double sinter_step(double delta_p, double rp, double fep, double dt) const;
    double stiffness(double delta_p, double rp) const;
    double loading_plastic_overlap(double delta, double dpc) const;
    double cohesive_plastic_overlap(double delta, double dpc, double delta_p) const;
    void warn_timestep(double, double);
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
#endif
