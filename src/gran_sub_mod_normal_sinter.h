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
GranSubModStyle(sinter,GranSubModNormalSinter,NORMAL);
// clang-format on
#else

#ifndef GRAN_SUB_MOD_NORMAL_SINTER_H
#define GRAN_SUB_MOD_NORMAL_SINTER_H

#include "gran_sub_mod_normal.h"
#include "granular_model.h"    // the contact, read by the inline accessors of the force loop
#include "math_const.h"

#include <cmath>
#include <functional>
#include <string>

namespace LAMMPS_NS {
namespace Granular_NS {

  /* Elasto-plastic adhesive contact (Luding 2008) whose plastic overlap grows
     by viscous (n = 1) or surface (n = 3) sintering.

     coefficients: k1 eta_n0 kcrit kc phi psi fa tau_s n
     history:      [0] plastic overlap delta_p, [1] stiffness k(delta_p), [2] healing
                   time (the contact's age while it sinters, at the reference temperature)
     svector:      [0] delta_p, [1] k, [2] neck radius                          */

  class GranSubModNormalSinter : public GranSubModNormal {
   public:
    GranSubModNormalSinter(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
    double calculate_forces() override;
    // the neck radius x at the current overlap: what the sub-models that scale with
    // the contact radius (mindlin, marshall, viscoelastic damping, heat) see
    double calculate_contact_radius() override;
    void set_fncrit() override;
    // after all sub-models are defined: whether GranularModel computes the contact radius
    void init() override;

    // neck radius: radius of the circle in which two spheres (radii r1, r2, centre
    // distance r1 + r2 - delta) intersect; r2 = 0 stands for a flat wall
    static double neck_radius(double r1, double r2, double delta);

    static constexpr double NULL_COEFF = -1.0;    // what GranularModel stores for "NULL"
    static void cite(class LAMMPS *);             // the paper, for every style of the package
    // the force that holds the contact evaluated last against opening at its edge (the
    // moment limit of rolling neck): F_ncrit; a bonded sinter/glass neck adds its bond
    virtual double holding_force() const { return Fncrit; }
    // the melt viscosity that the viscous law (n = 1) of the contact evaluated last
    // implies, eta = f_a tau_s / (pi r_p^2) at its size and temperature (Frenkel:
    // tau_s = 2 eta r / (3 gamma), JKR: f_a = 3 pi gamma R_eff); infinite below the
    // temperature where the law stops. Only for has_viscous_law(), and after a step
    // that updated the history (the sintering step sets it: 1 / (f_a tau_s) before
    // Pokluda's factor of growing radii, a matter of geometry, not of the melt).
    double melt_viscosity() const
    {
      return 1.0 / (MathConst::MY_PI * viscous_rp * viscous_rp * viscous_rate);
    }
    virtual bool has_viscous_law() const { return tau_s > 0.0 && n == 1.0; }

   protected:
    double k1, kcrit, kc, phi, psi, fa, tau_s, n;       // coefficients
    double dk, invn, inv_phi, phin, inv_fa_tau, Fep;    // derived in coeffs_to_local()
    // size scaling (the /size variants): f_a and tau_s are those of a contact with
    // r_p = r_ref, and a contact of r_p has f_a (r_p / r_ref) and tau_s (r_p / r_ref)
    // (tau_a: adhesion_time_factor()); inv_rp_ref = 1 / r_ref, 0: no scaling
    double inv_rp_ref;
    double fa_contact;                  // f_a of the last contact computed
    bool radius_given;                  // a sub-model asked GranularModel for contact_radius
    double viscous_rate, viscous_rp;    // its viscous law's rate and r_p (melt_viscosity())
    void read_reference_size(int index);
    void read_damping(int index);
    void require(bool ok, const char *coeff, double value, const std::string &range) const;
    double size_factor(double rp) const { return (inv_rp_ref > 0.0) ? rp * inv_rp_ref : 1.0; }
    enum { PSI_ZERO, PSI_ONE, PSI_HALF, PSI_GENERAL };
    int psi_case;                   // which closed form the plastic branches use
    double dt_warned;               // time step of the last time-step warning (0: none yet)
    bigint growth_checked;          // first step of the run checked for fix sinter/grow
    mutable bigint nroot_failed;    // roots of the laws that did not converge

    // the force loop for one psi case, sintering exponent case and set of laws, chosen by
    // select_contact_force() once the coefficients are read
    double (GranSubModNormalSinter::*contact_force)();
    void select_contact_force();
    // temperature_dependent = 1 (sinter/wlf): the laws' rates vary from contact to contact
    // with 1 / a_T of the contact's temperature
    int temperature_dependent;
    virtual double inverse_shift() { return 1.0; }
    // the combined variants (sinter/combined, sinter/wlf/combined): a second, adhesion-
    // driven law du_a/dt = (f_ep / f_a) / tau_a in u_a = (delta_p / r_p)^n_a added to
    // the sintering law (inv_fa_tau_a = 1 / (f_a tau_a), 0: none), and the modified
    // Frenkel (Pokluda) rate of the viscous law for radii that grow (pokluda = 1)
    double tau_a, n_a, invn_a, phin_a, inv_fa_tau_a;
    int pokluda;
    // tau_a of a contact over tau_a at r_ref, (r_p / r_ref)^(2 n_a / 3) (the viscoelastic
    // JKR neck: tau_a ~ (r_p / gamma)^(1/m), n_a = 3 / (2 m)); SIZE = r_p / r_ref
    double adhesion_time_factor(double size) const
    {
      if (inv_rp_ref <= 0.0) return 1.0;
      return (n_a == 3.0) ? size * size : pow(size, 2.0 * n_a / 3.0);
    }
    void read_combined_law(int index);
    void mix_combined_law(int index, double *icoeffs, double *jcoeffs,
                          const std::function<void(double *, double *)> &mix);
    // Pokluda's neck rate over Frenkel's at the plastic overlap x = delta_p / r_p
    static double pokluda_factor(double x);
    // PLAIN: the sintering law alone (no size scaling, temperature, second law or
    // Pokluda's rate), with the branches of the others compiled out
    template <int PSI, int NS, bool PLAIN> double contact_force_t();

    // the laws for two spheres at overlap delta with r_p = 2 R_eff (inv_rp = 1 / r_p):
    // f_ep = k(delta_p) (delta - delta_p) after the plastic branches update delta_p
    // (past_phi: a contact of the volume rule, whose delta_p may exceed phi r_p), with
    // k = k(delta_p) of the updated delta_p
    template <int PSI>
    double elastoplastic_force(double delta, double rp, double inv_rp, double &delta_p,
                               bool past_phi, double &k) const;
    // one sintering step of length dt at elasto-plastic force fep (paper eq. 4), with
    // rate = 1/(f_a tau) and exponent e (NS: the compiled case of e, 0: any)
    template <int NS>
    double sinter_step(double delta_p, double rp, double inv_rp, double fep, double rate, double dt,
                       double e, double inv_e, double cap, double cap_e) const;
    // k(delta_p) of x = delta_p / r_p
    template <int PSI> double stiffness(double x) const;
    double loading_plastic_overlap(double delta, double dpc) const;
    double cohesive_plastic_overlap(double delta, double dpc, double delta_p) const;
    void root_failed(const char *what, double x) const;
    void cooled_history() const;

    // the contact in gm as two spheres: for a wall, the sphere and its mirror image
    struct PairView {
      bool wall;
      double scale;    // pair overlaps per wall overlap: 2 for a wall, else 1
      double delta;    // overlap of the pair
      double rp;       // r_p = 2 R_eff of the pair
    };
    PairView pair_view() const
    {
      const bool wall = (gm->contact_type != PAIR);
      const double scale = wall ? 2.0 : 1.0;
      return {wall, scale, scale * gm->delta, wall ? gm->Reff : 2.0 * gm->Reff};
    }
    // a WARNING when a contact of stiffness SCALE kcrit gets fewer than
    // STEPS_PER_COLLISION steps per collision time t_c = pi sqrt(m_eff / k), i.e. when
    // m_eff < SCALE meff_limit (meff_limit: that of kcrit at the time step dt_limit)
    void check_timestep(double scale)
    {
      if (gm->dt != dt_limit) set_meff_limit();
      if (gm->meff < scale * meff_limit) warn_timestep(scale * kcrit);
    }
    // of a contact whose stiffness k varies (sinter/glass: 2 E* a): the same test
    void check_stiffness(double k);
    double dt_limit, meff_limit;    // meff_limit holds for dt = dt_limit (-1: not set yet)
    void set_meff_limit();
    void warn_timestep(double k);
    // the layer example stays within 0.3 % of its fine-step run at 4.7 steps per collision
    // at kcrit and runs away at 2.9 (examples/layer/README.md, Convergence)
    static constexpr double STEPS_PER_COLLISION = 4.0;
    void check_growth();
    // fix sinter/grow's volume rule: its per-atom local solid fraction V0 / V_cell
    // (owned and ghost atoms, -1 outside its group; nullptr: no rule), looked up once
    // per step (find_volume_rule(), fix_sinter_grow_volume.cpp)
    const double *volume_fraction;
    bigint volume_step, volume_run;
    void find_volume_rule();

   public:
    // " (on MPI rank N)" for a warning met on another rank than 0
    static std::string rank_suffix(int me);
  };

  /* ----------------------------------------------------------------------
   radius of the intersection circle of two spheres (exact lens geometry):
   x^2 = delta (2 r1 - delta) (2 r2 - delta) (2 (r1 + r2) - delta) / (4 d^2),
   d = r1 + r2 - delta; r2 = 0 is a flat wall: x^2 = delta (2 r1 - delta).
   Inline: it is the contact radius of every sinter contact that a sub-model
   scaling with it asks for.
------------------------------------------------------------------------- */

  inline double GranSubModNormalSinter::neck_radius(double r1, double r2, double delta)
  {
    if (delta <= 0.0) return 0.0;
    double x2;
    if (r2 <= 0.0) {
      x2 = delta * (2.0 * r1 - delta);
    } else {
      const double d = r1 + r2 - delta;
      if (d <= fabs(r1 - r2)) return (r1 == r2) ? r1 : 0.0;    // one sphere inside the other
      x2 = delta * (2.0 * r1 - delta) * (2.0 * r2 - delta) * (2.0 * (r1 + r2) - delta) /
          (4.0 * d * d);
    }
    return (x2 > 0.0) ? sqrt(x2) : 0.0;
  }

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif
#endif
