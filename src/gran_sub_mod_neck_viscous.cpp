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
   Tangential and rolling sub-models "neck/viscous": the viscous sliding and
   rolling resistance of a hot neck as Maxwell elements.
   doc/gran_sub_mod_neck_viscous.rst.
------------------------------------------------------------------------- */

#include "gran_sub_mod_neck_viscous.h"

#include "error.h"
#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal.h"
#include "gran_sub_mod_normal_sinter.h"
#include "gran_sub_mod_twisting.h"
#include "granular_model.h"
#include "math_extra.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using namespace MathExtra;

namespace {

/* ----------------------------------------------------------------------
   the displacement xi carried into the tangent plane of normal nx, its
   length kept, as LAMMPS's history models rotate theirs, and as they only
   once its normal component exceeds EPSILON = 1e-10 of it (linear_history:
   of the Coulomb limit): a contact whose plane has not turned keeps xi
------------------------------------------------------------------------- */

inline void rotate_into_plane(double *xi, const double *nx)
{
  constexpr double EPSILON_SQ = 1e-20;
  const double xn = dot3(xi, nx);
  const double len2 = dot3(xi, xi);
  if (xn * xn <= EPSILON_SQ * len2) return;
  for (int i = 0; i < 3; i++) xi[i] -= xn * nx[i];
  const double len2_t = len2 - xn * xn;
  const double scale = (len2_t > 0.0) ? sqrt(len2 / len2_t) : 0.0;
  scale3(scale, xi);
}

/* ----------------------------------------------------------------------
   one step dt of the Maxwell element d xi / dt = v - xi / tau at the velocity v
   of the step, solved exactly: xi <- xi e^(-r) + v dt g(r), r = dt / tau, g(r) =
   (1 - e^(-r)) / r; tau = inf (no flow): xi + v dt; tau = 0: 0. For r < 0.01
   (every neck of a layer: tau ~ 1 s, dt ~ 1e-4 s) g is its Taylor series to
   r^7, whose remainder r^8 / 9! is below 3e-22: exact in double precision,
   without a call to exp
------------------------------------------------------------------------- */

inline void maxwell_step(double *xi, const double *v, double dt, double r)
{
  double relax, g;
  if (r < 0.01) {
    // g = sum_k (-r)^k / (k + 1)!, k = 0..7
    constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720,
                     c7 = 1.0 / 5040, c8 = 1.0 / 40320;
    g = 1.0 - r * (c2 - r * (c3 - r * (c4 - r * (c5 - r * (c6 - r * (c7 - r * c8))))));
    relax = 1.0 - r * g;
  } else {
    const double em = expm1(-r);
    relax = 1.0 + em;
    g = -em / r;    // r = inf: 0
  }
  const double flow = g * dt;
  for (int i = 0; i < 3; i++) xi[i] = relax * xi[i] + flow * v[i];
}

/* ----------------------------------------------------------------------
   the normal model as the sinter family with a viscous law, else an ERROR
------------------------------------------------------------------------- */

GranSubModNormalSinter *viscous_normal_model(GranularModel *gm, Error *error, const char *what)
{
  auto sinter = dynamic_cast<GranSubModNormalSinter *>(gm->normal_model);
  if (!sinter || !sinter->has_viscous_law())
    error->all(FLERR,
               "{} model neck/viscous needs a normal model of the sinter family with a viscous "
               "law (n = 1, tau_s > 0) for its melt viscosity, not {}",
               what, gm->normal_model->name);
  return sinter;
}

// a wall contact's dashpot: the mirror pair's (relative velocity twice the sphere's)
inline double mirror_factor(GranularModel *gm)
{
  return (gm->contact_type == PAIR) ? 1.0 : 2.0;
}

/* ----------------------------------------------------------------------
   the history update of both elements: the displacement xi turned with the
   contact and relaxed over the step through the dashpot c = mirror beta eta G,
   G the neck's geometry (x, or x^3 / R_eff^2), in series with the spring k
------------------------------------------------------------------------- */

inline void flow_step(GranularModel *gm, const GranSubModNormalSinter *sinter, double *xi,
                      const double *v, double k, double beta, double geometry)
{
  const double c = mirror_factor(gm) * beta * sinter->melt_viscosity() * geometry;
  rotate_into_plane(xi, gm->nx);
  maxwell_step(xi, v, gm->dt, gm->dt * k / c);
}

}    // namespace

/* ---------------------------------------------------------------------- */

GranSubModTangentialNeckViscous::GranSubModTangentialNeckViscous(GranularModel *gm, LAMMPS *lmp) :
    GranSubModTangential(gm, lmp)
{
  GranSubModNormalSinter::cite(lmp);
  num_coeffs = 3;
  size_history = 3;
  contact_radius_flag = 1;
  xt = beta = 0.0;
  sinter = nullptr;
}

/* ----------------------------------------------------------------------
   coefficients: k_t x_gamma_t beta_t
------------------------------------------------------------------------- */

void GranSubModTangentialNeckViscous::coeffs_to_local()
{
  k = coeffs[0];
  xt = coeffs[1];
  beta = coeffs[2];
  mu = 0.0;    // no Coulomb limit: the neck flows
  for (int i = 0; i < num_coeffs; i++)
    if (coeffs[i] == GranSubModNormalSinter::NULL_COEFF)
      error->all(FLERR, "Illegal tangential neck/viscous model: coefficient {} cannot be NULL",
                 i + 1);
  if (!(k > 0.0))
    error->all(FLERR, "Illegal tangential neck/viscous model: k_t = {} must be > 0", k);
  if (!(xt >= 0.0))
    error->all(FLERR, "Illegal tangential neck/viscous model: x_gamma_t = {} must be >= 0", xt);
  if (!(beta > 0.0))
    error->all(FLERR, "Illegal tangential neck/viscous model: beta_t = {} must be > 0", beta);
}

/* ---------------------------------------------------------------------- */

void GranSubModTangentialNeckViscous::init()
{
  sinter = viscous_normal_model(gm, error, "Tangential");
  // marshall limits its torque by the tangential model's Coulomb coefficient, 0 here
  if (gm->twisting_model && gm->twisting_model->name == "marshall")
    error->all(FLERR,
               "Twisting model marshall takes its limit from the tangential model's friction "
               "coefficient, which tangential neck/viscous does not have: use twisting sds");
}

/* ----------------------------------------------------------------------
   f_t = -k_t xi - gamma v_t, xi relaxing through the dashpot c_t = beta_t eta x
------------------------------------------------------------------------- */

void GranSubModTangentialNeckViscous::calculate_forces()
{
  damp = xt * gm->damping_model->get_damp_prefactor();
  double *xi = &gm->history[history_index];
  if (gm->history_update) {
    const double x = gm->contact_radius;
    if (x > 0.0)
      flow_step(gm, sinter, xi, gm->vtr, k, beta, x);
    else
      zero3(xi);    // no neck, no resistance (and no inf * 0 of a frozen melt)
  }
  scaleadd3(-k, xi, -damp, gm->vtr, gm->fs);
}

/* ---------------------------------------------------------------------- */

GranSubModRollingNeckViscous::GranSubModRollingNeckViscous(GranularModel *gm, LAMMPS *lmp) :
    GranSubModRollingNeck(gm, lmp)
{
  num_coeffs = 3;
  beta = 0.0;
  // the rolling displacement integrates R_eff (omega_i - omega_j) x n, the same for the
  // pair seen from j: kept as it is when the owner of the pair flips (LAMMPS's default
  // -1, right for the tangential displacement, would reverse the moment)
  nondefault_history_transfer = 1;
  transfer_history_factor = new double[size_history];
  for (int i = 0; i < size_history; i++) transfer_history_factor[i] = +1.0;
}

/* ----------------------------------------------------------------------
   coefficients: E* x_r (those of rolling neck) beta_r
------------------------------------------------------------------------- */

void GranSubModRollingNeckViscous::coeffs_to_local()
{
  beta = coeffs[2];
  if (beta == GranSubModNormalSinter::NULL_COEFF)
    error->all(FLERR, "Illegal rolling neck/viscous model: beta_r cannot be NULL");
  if (!(beta > 0.0))
    error->all(FLERR, "Illegal rolling neck/viscous model: beta_r = {} must be > 0", beta);
  GranSubModRollingNeck::coeffs_to_local();
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingNeckViscous::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  coeffs[2] = mix_geom(icoeffs[2], jcoeffs[2]);
  GranSubModRollingNeck::mix_coeffs(icoeffs, jcoeffs);
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingNeckViscous::init()
{
  sinter = viscous_normal_model(gm, error, "Rolling");
}

/* ----------------------------------------------------------------------
   f_r = -k_r xi - gamma v_r with the neck's bending stiffness k_r = 4/3 E* x^3 /
   R_eff^2 (rolling neck), xi relaxing through c_r = beta_r eta x^3 / R_eff^2; a
   flowing neck has no moment limit
------------------------------------------------------------------------- */

void GranSubModRollingNeckViscous::calculate_forces()
{
  const double x = gm->contact_radius;
  const double reff = gm->Reff;
  const double x3_r2 = x * x * x / (reff * reff);
  k = 4.0 / 3.0 * Estar * x3_r2;
  double *xi = &gm->history[history_index];
  if (k == 0.0) {
    zero3(gm->fr);
    if (gm->history_update) zero3(xi);
    return;
  }
  gamma = xr * gm->damping_model->get_damp_prefactor();
  if (gm->history_update) flow_step(gm, sinter, xi, gm->vrl, k, beta, x3_r2);
  scaleadd3(-k, xi, -gamma, gm->vrl, gm->fr);
}
