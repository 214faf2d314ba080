/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the lammps-sinter package, distributed under the
   GNU General Public License, as LAMMPS.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Normal contact model "sinter/glass": the cooled state of a sinter contact.
   Equations and choices: doc/gran_sub_mod_sinter_glass.rst.

   The neck freezes with the force it carried in the sintered state: the rest
   overlap delta_0 at which the law below gives that force at the current
   overlap (state()), neck radius a_0 of the lens geometry at delta_0. Around it the contact is elastic with the contact
   radius of Hertz on top of the neck, a^2 = a_0^2 + R_eff (delta - delta_0),
   and stiffness dF/d delta = 2 E* a:
     F = 4 E* (a^3 - a_0^3) / (3 R_eff)        delta >= delta_0
     F = 2 E* a_0 (delta - delta_0)            delta <  delta_0, bonded
     F = 0                                     delta <  delta_0, not bonded
   A bond breaks for good when its tension exceeds sigma_b pi a_0^2; the
   contact pressure F / (pi a^2) is limited to p_y, delta_0 moving on
   (plastic flattening) to keep it there. a_0 = 0 for a contact made in the
   glassy state, which is then Hertz's. Walls: the mirror image, as sinter.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter_glass.h"

#include "error.h"
#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "math_const.h"

#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using MathConst::MY_PI;

static constexpr int MAX_ITER = 200;

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterGlass::GranSubModNormalSinterGlass(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalSinter(gm, lmp)
{
  num_coeffs = 6;
  material_properties = 1;
  nsvector = 3;
  Estar = sigma_b = p_y = fa_sinter = 0.0;
  Fel = a_bond = 0.0;
  estar_mixed = 0.0;
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::coeffs_to_local()
{
  Emod = coeffs[0];
  damp = coeffs[1];
  poiss = coeffs[2];
  sigma_b = coeffs[3];
  p_y = coeffs[4];
  fa_sinter = coeffs[5];

  if (!(Emod > 0.0)) error->all(FLERR, "Illegal {} normal model: E = {} must be > 0", name, Emod);
  if (!(damp >= 0.0))
    error->all(FLERR, "Illegal {} normal model: eta_n0 = {} must be >= 0", name, damp);
  if (!(poiss > -1.0 && poiss <= 0.5))
    error->all(FLERR, "Illegal {} normal model: nu = {} must be in (-1, 0.5]", name, poiss);
  if (!(sigma_b >= 0.0))
    error->all(FLERR, "Illegal {} normal model: sigma_b = {} must be >= 0", name, sigma_b);
  if (!(p_y > 0.0)) error->all(FLERR, "Illegal {} normal model: p_y = {} must be > 0", name, p_y);
  if (!(fa_sinter >= 0.0))
    error->all(FLERR, "Illegal {} normal model: f_a = {} must be >= 0", name, fa_sinter);

  // two spheres of this material; a mixed pair of types has its own E* (mix_coeffs)
  Estar = (estar_mixed > 0.0) ? estar_mixed : Emod / (2.0 * (1.0 - poiss * poiss));
  dt_checked = -1.0;
}

/* ----------------------------------------------------------------------
   E* = 1 / ((1 - nu_i^2) / E_i + (1 - nu_j^2) / E_j) as LAMMPS's hertz/material;
   the other coefficients by geometric means
------------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  for (int i = 0; i < num_coeffs; i++) coeffs[i] = mix_geom(icoeffs[i], jcoeffs[i]);
  coeffs[2] = 0.5 * (icoeffs[2] + jcoeffs[2]);
  estar_mixed = mix_stiffnessE(icoeffs[0], jcoeffs[0], icoeffs[2], jcoeffs[2]);
  coeffs_to_local();
}

/* ----------------------------------------------------------------------
   the contact in gm as two spheres (a wall: the sphere and its mirror image,
   overlap 2 delta, R_eff = radius / 2), with delta_0 and the bond state from
   the history. sinter's history [delta_p, k > 0] is converted where it is
   first met (setup or step, once): a bonded neck that carries the force of the
   sintered state, F_s = k (delta - delta_p) - f_a, at the current overlap:
   the delta_0 with F(delta; delta_0) = F_s. The tangential displacement of the sintered state, kept
   for another stiffness, starts again from zero. [0, 0]: a contact new in the
   glassy state.
------------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::state(double &delta, double &reff, double &delta0, double &flag)
{
  const bool wall = (gm->contact_type != PAIR);
  const double scale = wall ? 2.0 : 1.0;
  delta = scale * gm->delta;
  reff = wall ? 0.5 * gm->Reff : gm->Reff;
  double *history = &gm->history[history_index];
  if (history[1] > 0.0) {
    // delta_0 with F(delta; delta_0) = F_s: F falls with delta_0 (bisection to round-off;
    // a compressive F_s beyond Hertz's at delta_0 = 0 keeps delta_0 = 0)
    const double fs =
        history[1] * (delta - scale * history[0]) - fa_sinter * size_factor(2.0 * reff);
    auto g = [&](double d0) {
      return elastic_force(delta, reff, d0, rest_neck(d0), BONDED) - fs;
    };
    double lo = 0.0, hi = delta;
    if (fs < 0.0) {
      lo = delta;
      hi = 2.0 * delta;
      while (g(hi) > 0.0 && hi < 1e3 * delta) hi = 2.0 * hi;
    }
    if (g(lo) <= 0.0) {
      delta0 = lo;
    } else {
      for (int it = 0; it < MAX_ITER && hi - lo > 4.0 * DBL_EPSILON * hi; it++) {
        const double mid = 0.5 * (lo + hi);
        (g(mid) > 0.0 ? lo : hi) = mid;
      }
      delta0 = 0.5 * (lo + hi);
    }
    history[0] = delta0 / scale;
    history[1] = BONDED;
    GranSubMod *tangential = gm->tangential_model;
    for (int i = 0; i < tangential->size_history; i++)
      gm->history[tangential->history_index + i] = 0.0;
  }
  delta0 = scale * history[0];
  flag = (history[1] == BONDED) ? BONDED : OPEN;
}

/* ----------------------------------------------------------------------
   a_0: the lens neck of two spheres at delta_0 (the mirror pair for a wall);
   none for a contact new in the glassy state (delta_0 = 0)
------------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::rest_neck(double delta0) const
{
  return neck_radius(gm->radi, (gm->contact_type != PAIR) ? gm->radi : gm->radj, delta0);
}

double GranSubModNormalSinterGlass::contact_radius(double delta, double reff, double delta0,
                                                   double a0, double flag) const
{
  if (delta >= delta0) return sqrt(a0 * a0 + reff * (delta - delta0));
  return (flag == BONDED) ? a0 : 0.0;
}

double GranSubModNormalSinterGlass::elastic_force(double delta, double reff, double delta0,
                                                  double a0, double flag) const
{
  if (delta >= delta0) {
    const double a = sqrt(a0 * a0 + reff * (delta - delta0));
    return 4.0 * Estar * (a * a * a - a0 * a0 * a0) / (3.0 * reff);
  }
  return (flag == BONDED) ? 2.0 * Estar * a0 * (delta - delta0) : 0.0;
}

/* ---------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::calculate_contact_radius()
{
  double delta, reff, delta0, flag;
  state(delta, reff, delta0, flag);
  // a wall's: that of its mirror pair
  return contact_radius(delta, reff, delta0, rest_neck(delta0), flag);
}

/* ---------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::calculate_forces()
{
  const bool wall = (gm->contact_type != PAIR);
  const double scale = wall ? 2.0 : 1.0;
  double delta, reff, delta0, flag;
  state(delta, reff, delta0, flag);

  double a0 = rest_neck(delta0);
  double f = elastic_force(delta, reff, delta0, a0, flag);
  double a = contact_radius(delta, reff, delta0, a0, flag);

  if (f > p_y * MY_PI * a * a) {
    // plastic flattening: delta_0 in (delta_0, delta) where the pressure is p_y;
    // g = F - p_y pi a^2 falls from > 0 to -p_y pi a_0(delta)^2 < 0 (regula falsi,
    // Illinois variant)
    auto g = [&](double d0) {
      const double n0 = rest_neck(d0);
      return elastic_force(delta, reff, d0, n0, flag) -
          p_y * MY_PI * (n0 * n0 + reff * (delta - d0));
    };
    double lo = delta0, hi = delta, glo = g(lo), ghi = g(hi);
    int side = 0;
    for (int it = 0; it < MAX_ITER && hi - lo > 1e-15 * hi; it++) {
      const double mid = (lo * ghi - hi * glo) / (ghi - glo);
      const double gm_ = g(mid);
      if (gm_ > 0.0) {
        lo = mid;
        glo = gm_;
        if (side == +1) ghi *= 0.5;
        side = +1;
      } else {
        hi = mid;
        ghi = gm_;
        if (side == -1) glo *= 0.5;
        side = -1;
      }
    }
    delta0 = 0.5 * (lo + hi);
    a0 = rest_neck(delta0);
    a = contact_radius(delta, reff, delta0, a0, flag);
    f = p_y * MY_PI * a * a;
  }

  if (flag == BONDED && f < -sigma_b * MY_PI * a0 * a0) {
    flag = OPEN;    // the neck breaks; it keeps its flattening delta_0
    f = 0.0;
    a = 0.0;
  }

  if (gm->history_update) {
    double *history = &gm->history[history_index];
    history[0] = delta0 / scale;
    history[1] = flag;
    // the stiffest state of this contact, 2 E* a (a wall: 2 x that per wall overlap)
    if (gm->dt != dt_warned) {
      const double k = scale * 2.0 * Estar * a;
      const double ndt = STEPS_PER_COLLISION * gm->dt;
      if (k > 0.0 && MY_PI * MY_PI * gm->meff < ndt * ndt * k) warn_timestep(gm->meff, k);
    }
  }

  Fel = f;
  a_bond = (flag == BONDED) ? a0 : 0.0;
  if (gm->calculate_svector) {
    gm->svector[index_svector] = delta0 / scale;
    gm->svector[index_svector + 1] = (flag == BONDED) ? 1.0 : 0.0;
    gm->svector[index_svector + 2] = a;
  }
  return f;
}

/* ----------------------------------------------------------------------
   friction limit: the compressive force, and for a bonded neck its shear
   strength (von Mises, sigma_b / sqrt(3) over pi a_0^2) as mu F_n0
------------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::set_fncrit()
{
  Fncrit = (Fel > 0.0) ? Fel : 0.0;
  if (a_bond > 0.0) {
    const double mu = gm->tangential_model->get_mu();
    if (mu > 0.0) Fncrit += sigma_b * MY_PI * a_bond * a_bond / (sqrt(3.0) * mu);
  }
}
