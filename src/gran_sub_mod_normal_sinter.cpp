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
   Sintering normal contact model "sinter"

   Elasto-plastic adhesive contact (Luding, Granular Matter 10 (2008) 235)
   whose plastic overlap delta_p grows in time by viscous (n = 1, Frenkel) or
   surface (n = 3) sintering, as in "Initial stage sintering of polymer
   particles - Experiments and modelling of size-, temperature- and
   time-dependent contacts". Equations and choices: doc/gran_sub_mod_sinter.rst.

   All laws are written for two spheres with r_p = 2 R_eff. A wall contact
   (fix wall/gran, fix wall/gran/region) is the sphere and its mirror image:
   overlap 2 delta, r_p = R_eff, delta_p of the wall contact = half the pair's.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter.h"

#include "citeme.h"
#include "comm.h"
#include "error.h"
#include "granular_model.h"
#include "math_const.h"
#include "modify.h"
#include "sinter_root_finder.h"
#include "update.h"

#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

static const char cite_sinter[] =
    "GRANULAR sinter models: doi:10.1051/epjconf/201714013012\n\n"
    "@Article{Fuchs17,\n"
    " author = {R. Fuchs and T. Weinhart and M. Ye and S. Luding and H.-J. Butt and M. Kappl},\n"
    " title = {Initial Stage Sintering of Polymer Particles -- Experiments and Modelling of\n"
    "  Size-, Temperature- and Time-Dependent Contacts},\n"
    " journal = {EPJ Web of Conferences},\n"
    " year = 2017,\n"
    " volume = 140,\n"
    " pages = {13012}\n"
    "}\n\n";

/* ----------------------------------------------------------------------
   the citation of every style of the package (LAMMPS prints it once)
------------------------------------------------------------------------- */

void GranSubModNormalSinter::cite(LAMMPS *lmp)
{
  if (lmp->citeme) lmp->citeme->add(cite_sinter);
}

/* ---------------------------------------------------------------------- */

GranSubModNormalSinter::GranSubModNormalSinter(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormal(gm, lmp)
{
  cite(lmp);
  num_coeffs = 9;
  cohesive_flag = 1;
  size_history = 3;
  nsvector = 3;
  dt_warned = 0.0;
  dt_limit = -1.0;
  meff_limit = 0.0;
  growth_checked = -1;
  volume_fraction = nullptr;
  volume_step = volume_run = -1;
  nroot_failed = 0;
  Fep = 0.0;
  inv_rp_ref = 0.0;
  fa_contact = 0.0;
  radius_given = false;
  viscous_rate = viscous_rp = 0.0;
  temperature_dependent = 0;
  tau_a = NULL_COEFF;
  n_a = invn_a = phin_a = 1.0;
  inv_fa_tau_a = 0.0;
  pokluda = 0;
  // the general loop until the coefficients are read (a variant with a force loop of its
  // own, sinter/glass, may read its size without the sintering law's coefficients)
  psi_case = PSI_GENERAL;
  n = 0.0;
  tau_s = NULL_COEFF;
  contact_force = &GranSubModNormalSinter::contact_force_t<PSI_GENERAL, 0, false>;

  // delta_p, k and the healing time are scalars: kept as they are when the owner of a
  // pair flips
  nondefault_history_transfer = 1;
  transfer_history_factor = new double[size_history];
  for (int i = 0; i < size_history; i++) transfer_history_factor[i] = +1.0;
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalSinter::coeffs_to_local()
{
  k1 = coeffs[0];
  read_damping(1);
  kcrit = coeffs[2];
  kc = coeffs[3];
  phi = coeffs[4];
  psi = coeffs[5];
  fa = coeffs[6];
  tau_s = coeffs[7];
  n = coeffs[8];

  require(k1 > 0.0, "k1", k1, "> 0");
  require(kcrit >= k1, "kcrit", kcrit, fmt::format(">= k1 = {}", k1));
  require(kc >= 0.0, "kc", kc, ">= 0");
  require(phi > 0.0 && phi < 1.0, "phi", phi, "in (0,1)");
  require(psi >= 0.0, "psi", psi, ">= 0");
  require(fa > 0.0, "fa", fa, "> 0");
  require(tau_s > 0.0 || tau_s == NULL_COEFF, "tau_s", tau_s, "> 0 (or NULL: no sintering)");
  require(n > 0.0, "n", n, "> 0");

  // constants of the inner loop
  dk = kcrit - k1;
  invn = 1.0 / n;
  inv_phi = 1.0 / phi;
  phin = pow(phi, n);
  inv_fa_tau = (tau_s > 0.0) ? 1.0 / (fa * tau_s) : 0.0;
  fa_contact = fa;
  if (psi == 0.0)
    psi_case = PSI_ZERO;
  else if (psi == 1.0)
    psi_case = PSI_ONE;
  else if (psi == 0.5)
    psi_case = PSI_HALF;
  else
    psi_case = PSI_GENERAL;
  dt_limit = -1.0;    // the time-step check follows kcrit
  select_contact_force();
}

/* ----------------------------------------------------------------------
   the force loop of the coefficients read so far: called again by the
   variants' readers (read_reference_size(), read_combined_law()) as their
   laws are set
------------------------------------------------------------------------- */

void GranSubModNormalSinter::select_contact_force()
{
  const int n_case = (n == 1.0 || n == 2.0 || n == 3.0) ? static_cast<int>(n) : 0;
  const bool plain = tau_s > 0.0 && inv_rp_ref <= 0.0 && !temperature_dependent &&
      inv_fa_tau_a <= 0.0 && !pokluda;

  using S = GranSubModNormalSinter;
  using Fn = double (S::*)();
#define SINTER_FORCES(PSI, PLAIN)                                                          \
  {                                                                                        \
    &S::contact_force_t<PSI, 0, PLAIN>, &S::contact_force_t<PSI, 1, PLAIN>,                \
        &S::contact_force_t<PSI, 2, PLAIN>, &S::contact_force_t<PSI, 3, PLAIN>             \
  }
  static constexpr Fn table[2][4][4] = {
      {SINTER_FORCES(PSI_ZERO, false), SINTER_FORCES(PSI_ONE, false),
       SINTER_FORCES(PSI_HALF, false), SINTER_FORCES(PSI_GENERAL, false)},
      {SINTER_FORCES(PSI_ZERO, true), SINTER_FORCES(PSI_ONE, true),
       SINTER_FORCES(PSI_HALF, true), SINTER_FORCES(PSI_GENERAL, true)}};
#undef SINTER_FORCES
  contact_force = table[plain ? 1 : 0][psi_case][n_case];
}

/* ----------------------------------------------------------------------
   the /size variants: coefficient INDEX is r_ref, the r_p at which f_a and
   tau_s are given (after the model's own coefficients were read)
------------------------------------------------------------------------- */

void GranSubModNormalSinter::read_reference_size(int index)
{
  const double r_ref = coeffs[index];
  require(r_ref > 0.0, "r_ref", r_ref, "> 0");
  inv_rp_ref = 1.0 / r_ref;
  select_contact_force();
}

/* ----------------------------------------------------------------------
   coefficient INDEX: eta_n0, the damping coefficient handed to the damping
   sub-model (LAMMPS's convention: a normal model's second coefficient)
------------------------------------------------------------------------- */

void GranSubModNormalSinter::read_damping(int index)
{
  damp = coeffs[index];
  require(damp >= 0.0, "eta_n0", damp, ">= 0");
}

/* ----------------------------------------------------------------------
   the check of one coefficient: an ERROR naming it, its value and its range
------------------------------------------------------------------------- */

void GranSubModNormalSinter::require(bool ok, const char *coeff, double value,
                                     const std::string &range) const
{
  if (!ok)
    error->all(FLERR, "Illegal {} normal model: {} = {} must be {}", name, coeff, value, range);
}

/* ----------------------------------------------------------------------
   geometric means as for LAMMPS's other models; psi and n are exponents of
   the laws and must agree; no sintering if either side has none
------------------------------------------------------------------------- */

void GranSubModNormalSinter::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  if (icoeffs[5] != jcoeffs[5] || icoeffs[8] != jcoeffs[8])
    error->all(FLERR,
               "Cannot mix {} normal models with different psi ({} vs {}) or n ({} vs {}): "
               "set pair_coeff I J explicitly",
               name, icoeffs[5], jcoeffs[5], icoeffs[8], jcoeffs[8]);
  for (int i = 0; i < num_coeffs; i++) coeffs[i] = mix_geom(icoeffs[i], jcoeffs[i]);
  coeffs[5] = icoeffs[5];
  coeffs[8] = icoeffs[8];
  if (icoeffs[7] == NULL_COEFF || jcoeffs[7] == NULL_COEFF) coeffs[7] = NULL_COEFF;
  coeffs_to_local();
}

/* ----------------------------------------------------------------------
   k(delta_p) = k1 + (kcrit - k1) (delta_p / delta_p^crit)^psi, paper eq. 2,
   of x = delta_p / r_p (delta_p^crit = phi r_p). The force loop is
   instantiated for each psi case and sintering exponent case (PSI, NS), so
   that the common ones (psi = 1, n = 1 or 3) compile to plain arithmetic.
------------------------------------------------------------------------- */

template <int PSI> inline double GranSubModNormalSinter::stiffness(double x) const
{
  if (PSI == PSI_ZERO) return kcrit;
  const double xi = x * inv_phi;
  double k;
  if (PSI == PSI_ONE)
    k = k1 + dk * xi;
  else if (PSI == PSI_HALF)
    k = k1 + dk * sqrt(xi);
  else
    k = k1 + dk * pow(xi, psi);
  return (k < kcrit) ? k : kcrit;
}

/* ----------------------------------------------------------------------
   paper eq. 3: history first (loading, cohesive or unloading/reloading
   branch), then f_ep = k(delta_p) (delta - delta_p)
------------------------------------------------------------------------- */

template <int PSI>
inline double GranSubModNormalSinter::elastoplastic_force(double delta, double rp, double inv_rp,
                                                          double &delta_p, bool past_phi,
                                                          double &k) const
{
  const double dpc = phi * rp;
  k = stiffness<PSI>(delta_p * inv_rp);
  double f = k * (delta - delta_p);

  if (f >= k1 * delta) {
    // on or above the virgin line k1 delta: plastic loading
    const double dl = loading_plastic_overlap(delta, dpc);
    if (dl > delta_p) {
      delta_p = dl;
      k = stiffness<PSI>(delta_p * inv_rp);
      f = k * (delta - delta_p);
    }
  } else if (f < -kc * delta) {
    // below the cohesive line -kc delta: the plastic overlap shrinks; beyond dpc
    // (sintered past phi by the volume rule) on the line of k = kcrit
    const double beyond = (past_phi && delta_p > dpc) ? (kcrit + kc) / kcrit * delta : 0.0;
    if (beyond > dpc)
      delta_p = beyond;
    else
      delta_p = cohesive_plastic_overlap(delta, dpc, (delta_p < dpc) ? delta_p : dpc);
    if (delta_p > dpc && beyond <= dpc) delta_p = dpc;
    k = stiffness<PSI>(delta_p * inv_rp);
    f = k * (delta - delta_p);
  }
  return f;
}

/* ----------------------------------------------------------------------
   paper eq. 4 in u = (delta_p / r_p)^e:  du/dt = (f_ep / f_a) / tau = f_ep rate,
   exact over a step of constant force, regular at delta_p = 0 for any e; the
   sintering law has e = n, the adhesion-driven law of the combined variants
   e = n_a (inv_e = 1 / e); the fully sintered x = delta_p / r_p is cap
   (cap_e = cap^e)
------------------------------------------------------------------------- */

template <int NS>
inline double GranSubModNormalSinter::sinter_step(double delta_p, double rp, double inv_rp,
                                                  double fep, double rate, double dt, double e,
                                                  double inv_e, double cap, double cap_e) const
{
  const double x = delta_p * inv_rp;
  double u;
  if (NS == 1)
    u = x;
  else if (NS == 2)
    u = x * x;
  else if (NS == 3)
    u = x * x * x;
  else
    u = pow(x, e);
  u += dt * fep * rate;
  if (u <= 0.0) return 0.0;
  if (u >= cap_e) return cap * rp;
  if (NS == 1) return rp * u;
  if (NS == 2) return rp * sqrt(u);
  if (NS == 3) return rp * cbrt(u);
  return rp * pow(u, inv_e);
}

/* ---------------------------------------------------------------------- */

double GranSubModNormalSinter::calculate_forces()
{
  return (this->*contact_force)();
}

template <int PSI, int NS, bool PLAIN> double GranSubModNormalSinter::contact_force_t()
{
  const PairView c = pair_view();
  const double inv_rp = 1.0 / c.rp;
  const double inv_scale = c.wall ? 0.5 : 1.0;    // exact: a wall's history holds half
  double *history = &gm->history[history_index];
  if (history[1] < 0.0) cooled_history();
  double delta_p = c.scale * history[0];
  // f_a ~ R_eff (JKR pull-off) and tau_s ~ r_p (Frenkel: tau_s = 2 eta r / (3 gamma))
  const double size = PLAIN ? 1.0 : size_factor(c.rp);
  if (!PLAIN) fa_contact = fa * size;

  // the fully sintered limit: delta_p = phi r_p, or with fix sinter/grow's volume rule
  // until an atom of the contact fills its Voronoi cell (cap: geometric bound r_p)
  double cap = phi, cap_n = phin, cap_na = phin_a;
  bool sinters = true, past_phi = false;
  if (volume_step != update->ntimestep || volume_run != update->firststep) find_volume_rule();
  if (volume_fraction) {
    const double fi = volume_fraction[gm->i];
    const double fj = c.wall ? -1.0 : volume_fraction[gm->j];
    if (fi >= 0.0 || fj >= 0.0) {
      cap = cap_n = cap_na = 1.0;
      past_phi = true;
      sinters = (fi < 1.0 && fj < 1.0);
    }
  }

  double k;    // k(delta_p) of the final delta_p
  Fep = elastoplastic_force<PSI>(c.delta, c.rp, inv_rp, delta_p, past_phi, k);

  if (gm->history_update) {
    check_timestep(c.scale);
    // sintering moves delta_p on at the force of the branch update (eq. 4), and the
    // step's force is that of the delta_p stored: the same force the setup of a
    // following run (or a restart) recomputes from the history, so that a run split
    // in two is one run. The branches are applied again to the sintered delta_p
    // (a projection: a second call at the same delta changes nothing).
    // rates of the contact: 1 / (f_a tau) at its temperature and size
    const bool hot = PLAIN || tau_s > 0.0 || inv_fa_tau_a > 0.0;
    const double shift = (!PLAIN && hot && temperature_dependent) ? inverse_shift() : 1.0;
    if (sinters && hot) {
      if (PLAIN || tau_s > 0.0) {
        double rate = PLAIN ? inv_fa_tau : inv_fa_tau * shift / (size * size);
        viscous_rate = rate;    // for melt_viscosity()
        viscous_rp = c.rp;
        if (!PLAIN && pokluda) {
          check_growth();
          rate *= pokluda_factor(delta_p * inv_rp);
        }
        delta_p = sinter_step<NS>(delta_p, c.rp, inv_rp, Fep, rate, gm->dt, n, invn, cap, cap_n);
      }
      // the adhesion-driven law of the combined variants, the two laws split over the step
      // (n_a = 3, the paper's surface law, with the arithmetic of sinter's n = 3);
      // f_a ~ r_p and tau_a ~ r_p^(2 n_a / 3)
      if (!PLAIN && inv_fa_tau_a > 0.0) {
        const double rate_a = inv_fa_tau_a * shift / (size * adhesion_time_factor(size));
        delta_p = (n_a == 3.0)
            ? sinter_step<3>(delta_p, c.rp, inv_rp, Fep, rate_a, gm->dt, n_a, invn_a, cap, cap_na)
            : sinter_step<0>(delta_p, c.rp, inv_rp, Fep, rate_a, gm->dt, n_a, invn_a, cap, cap_na);
      }
      Fep = elastoplastic_force<PSI>(c.delta, c.rp, inv_rp, delta_p, past_phi, k);
    }
    history[0] = delta_p * inv_scale;
    history[1] = k;
    // the healing time of the interface (sinter/glass's bond strength): the contact's
    // age while its sintering law is on (also where the volume rule has stopped it), at
    // the reference temperature of tau_s (dt / a_T: the reptation time shifts with
    // temperature as the viscosity does)
    if (hot) history[2] += gm->dt * shift;
  }

  // per-contact output: the state of this step, as single() sees it later
  if (gm->calculate_svector) {
    gm->svector[index_svector] = delta_p * inv_scale;
    gm->svector[index_svector + 1] = k;
    // the neck radius, computed once: GranularModel has it when a sub-model asked for it
    gm->svector[index_svector + 2] = radius_given ? gm->contact_radius : calculate_contact_radius();
  }

  return Fep - fa_contact;
}

/* ----------------------------------------------------------------------
   GranularModel::contact_radius_flag is protected: the same test on its
   sub-models, once they are all defined
------------------------------------------------------------------------- */

void GranSubModNormalSinter::init()
{
  radius_given = false;
  for (auto *sub : gm->sub_models) radius_given = radius_given || (sub && sub->contact_radius_flag);
}

/* ----------------------------------------------------------------------
   contact radius = neck radius of the current overlap (a flat wall: radj = 0
   from fix wall/gran, < 0 from some regions). GranularModel asks for it before
   calculate_forces() whenever a sub-model has contact_radius_flag set.
------------------------------------------------------------------------- */

double GranSubModNormalSinter::calculate_contact_radius()
{
  const bool flat = (gm->contact_type != PAIR && gm->radj <= 0.0);
  return neck_radius(gm->radi, flat ? 0.0 : gm->radj, gm->delta);
}

/* ----------------------------------------------------------------------
   friction limit from the repulsive part, as for DMT: |f_ep - f_a + 2 f_a|
------------------------------------------------------------------------- */

void GranSubModNormalSinter::set_fncrit()
{
  Fncrit = fabs(Fep + fa_contact);
}

/* ----------------------------------------------------------------------
   the time-step check of every contact (check_timestep()) as one comparison:
   a contact of stiffness scale kcrit gets fewer than STEPS_PER_COLLISION steps
   per collision time t_c = pi sqrt(m_eff / k) where
   m_eff < scale (STEPS_PER_COLLISION dt / pi)^2 kcrit; check_stiffness() is
   the same test for a contact of its own stiffness k. Warned once per time
   step value: none after the warning at dt (meff_limit = 0).
------------------------------------------------------------------------- */

void GranSubModNormalSinter::set_meff_limit()
{
  dt_limit = gm->dt;
  const double ndt = STEPS_PER_COLLISION * gm->dt / MathConst::MY_PI;
  meff_limit = (gm->dt == dt_warned) ? 0.0 : ndt * ndt * kcrit;
}

void GranSubModNormalSinter::check_stiffness(double k)
{
  if (gm->dt == dt_warned) return;
  const double ndt = STEPS_PER_COLLISION * gm->dt;
  if (MathConst::MY_PI * MathConst::MY_PI * gm->meff < ndt * ndt * k) warn_timestep(k);
}

void GranSubModNormalSinter::warn_timestep(double k)
{
  dt_warned = gm->dt;
  meff_limit = 0.0;
  const double tc = MathConst::MY_PI * sqrt(gm->meff / k);
  error->warning(FLERR,
                 "Timestep {:.6g} too large for {} normal model: collision time at stiffness "
                 "{:.6g} is {:.6g} (m_eff = {:.6g}), resolved by fewer than {} steps{}",
                 gm->dt, name, k, tc, gm->meff, STEPS_PER_COLLISION, rank_suffix(comm->me));
}

/* ----------------------------------------------------------------------
   growth = 1 is Pokluda's rate for spheres whose radii grow: without a fix
   sinter/grow the spheres keep their radii (checked once per run)
------------------------------------------------------------------------- */

void GranSubModNormalSinter::check_growth()
{
  if (growth_checked == update->beginstep) return;
  growth_checked = update->beginstep;
  if (modify->get_fix_by_style("^sinter/grow$").empty())
    error->warning(FLERR,
                   "{} normal model: growth = 1 (Pokluda's rate for growing radii) without a fix "
                   "sinter/grow: the radii stay fixed{}",
                   name, rank_suffix(comm->me));
}

/* ----------------------------------------------------------------------
   a contact whose history is sinter/glass's ([delta_0, BONDED or OPEN]): the
   sintering law has no plastic overlap for it
------------------------------------------------------------------------- */

void GranSubModNormalSinter::cooled_history() const
{
  error->one(FLERR,
             "Normal model {}: a contact holds the history of a cooled neck (sinter/glass); a "
             "cooled packing cannot be sintered again from it: continue from a restart file "
             "written before sinter/glass was issued",
             name);
}

/* ----------------------------------------------------------------------
   warnings are LAMMPS's (counted, thermo_modify warn); one met on another
   rank than 0 says so, as it reaches that rank's screen and log only
------------------------------------------------------------------------- */

std::string GranSubModNormalSinter::rank_suffix(int me)
{
  return (me == 0) ? std::string() : fmt::format(" (on MPI rank {})", me);
}
