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
   Normal contact model "sinter/glass": the cooled state of a sinter contact.
   Equations and choices: doc/gran_sub_mod_sinter_glass.rst.

   The neck freezes with the force it carried in the sintered state: the rest
   overlap delta_0 at which the law below gives that force at the current
   overlap (frozen_rest_overlap()), neck radius a_0 of the lens geometry at
   delta_0. Around it the contact is elastic with the contact radius of Hertz
   on top of the neck, a^2 = a_0^2 + R_eff (delta - delta_0), and stiffness
   dF/d delta = 2 E* a:
     F = 4 E* (a^3 - a_0^3) / (3 R_eff)        delta >= delta_0
     F = 2 E* a_0 (delta - delta_0)            delta <  delta_0, bonded
     F = 0                                     delta <  delta_0, not bonded
   A bond breaks for good when its tension exceeds its strength h sigma_b pi a_0^2,
   h = min(1, (t_h / tau_rep)^(1/4)) the healed fraction of an interface in
   contact for the healing time t_h (Wool: the strength of a polymer interface
   grows as t^(1/4) until the reptation time; t_h is sinter's history, the
   contact's age while it sintered, at the reference temperature); the contact
   pressure F / (pi a^2) is limited to p_y, delta_0 moving on (plastic
   flattening) to keep it there. a_0 = 0 for a contact made in the glassy state,
   which is then Hertz's. Walls: the mirror image, as sinter.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter_glass.h"

#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "math_const.h"
#include "sinter_root_finder.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using MathConst::MY_PI;

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterGlass::GranSubModNormalSinterGlass(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalSinter(gm, lmp)
{
  num_coeffs = 7;
  material_properties = 1;
  contact_radius_flag = 1;    // the state is evaluated with the contact radius
  nsvector = 4;
  Estar = sigma_b = p_y = fa_sinter = tau_rep = 0.0;
  pv = {false, 1.0, 0.0, 0.0};
  reff = delta0 = a0 = flag = Fel = a = a_bond = healed = strength = 0.0;
  frozen_now = false;
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::coeffs_to_local()
{
  Emod = coeffs[0];
  read_damping(1);
  poiss = coeffs[2];
  sigma_b = coeffs[3];
  read_pressure_limit(coeffs[4]);
  fa_sinter = coeffs[5];
  tau_rep = coeffs[6];

  require(Emod > 0.0, "E", Emod, "> 0");
  require(poiss > -1.0 && poiss <= 0.5, "nu", poiss, "in (-1, 0.5]");
  require(sigma_b >= 0.0, "sigma_b", sigma_b, ">= 0");
  require(fa_sinter >= 0.0, "f_a", fa_sinter, ">= 0");
  require(tau_rep >= 0.0, "tau_rep", tau_rep, ">= 0 (0: healed at once)");

  // two spheres of this material (a mixed pair of types: of its effective material)
  Estar = Emod / (2.0 * (1.0 - poiss * poiss));
}

void GranSubModNormalSinterGlass::read_pressure_limit(double c)
{
  p_y = c;
  require(p_y > 0.0, "p_y", p_y, "> 0");
}

/* ----------------------------------------------------------------------
   a mixed pair of types is two spheres of an effective material: nu the mean,
   E such that E / (2 (1 - nu^2)) is the pair's E* = 1 / ((1 - nu_i^2) / E_i +
   (1 - nu_j^2) / E_j), as LAMMPS's hertz/material (so that a sub-model taking
   E and nu from the normal model, e.g. rolling neck NULL, gets that E*; equal
   materials keep theirs exactly); the other coefficients by geometric means
------------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  for (int i = 0; i < num_coeffs; i++) coeffs[i] = mix_geom(icoeffs[i], jcoeffs[i]);
  const double nu = 0.5 * (icoeffs[2] + jcoeffs[2]);    // exact, sign included, for equal nu
  coeffs[2] = nu;
  if (icoeffs[0] != jcoeffs[0] || icoeffs[2] != jcoeffs[2])
    coeffs[0] =
        2.0 * (1.0 - nu * nu) * mix_stiffnessE(icoeffs[0], jcoeffs[0], icoeffs[2], jcoeffs[2]);
  coeffs_to_local();
}

/* ----------------------------------------------------------------------
   the rest overlap delta_0 of a bonded neck that carries, at the current
   overlap, the force of the sintered state F_s = k (delta - delta_p) - f_a:
   F(delta; delta_0) = F_s, where F falls with delta_0 (a compressive F_s beyond
   Hertz's at delta_0 = 0 keeps delta_0 = 0)
------------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::frozen_rest_overlap(const double *history) const
{
  const double delta = pv.delta;
  const double fs = history[1] * (delta - pv.scale * history[0]) - fa_sinter * size_factor(pv.rp);
  auto g = [&](double d0) {
    return elastic_force(delta, d0, rest_neck(d0), BONDED) - fs;
  };
  double lo = 0.0, hi = delta;
  if (fs < 0.0) {
    lo = delta;
    hi = 2.0 * delta;
    while (g(hi) > 0.0 && hi < 1e3 * delta) hi = 2.0 * hi;
  }
  const double glo = g(lo), ghi = g(hi);
  if (glo <= 0.0) return lo;
  if (ghi > 0.0) {
    root_failed("rest overlap of the frozen neck (no bracket up to 1000 delta)", hi);
    return hi;
  }
  const auto d0 = SinterRoot::falsi(
      [&](double x) {
        return g(x);
      },
      lo, hi, glo, ghi);
  if (!d0.converged) root_failed("rest overlap of the frozen neck", d0.x);
  return d0.x;
}

/* ----------------------------------------------------------------------
   the contact radius: the glassy state of the contact in gm is evaluated
   here, once per contact and step (GranularModel asks for the radius before
   the force: contact_radius_flag), so that the force and every sub-model that
   scales with the radius see the same state, after flattening and breakage
------------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::calculate_contact_radius()
{
  pv = pair_view();
  reff = 0.5 * pv.rp;
  const double *history = &gm->history[history_index];
  // sinter's history [delta_p, k > 0]: a neck frozen now; [delta_0, BONDED or OPEN]
  // (or [0, 0], a contact new in the glassy state) otherwise
  frozen_now = history[1] > 0.0;
  delta0 = frozen_now ? frozen_rest_overlap(history) : pv.scale * history[0];
  flag = (frozen_now || history[1] == BONDED) ? BONDED : OPEN;
  a0 = rest_neck(delta0);
  const double t_h = history[2];
  if (tau_rep <= 0.0 || t_h >= tau_rep)
    healed = 1.0;
  else
    healed = (t_h > 0.0) ? sqrt(sqrt(t_h / tau_rep)) : 0.0;
  Fel = elastic_force(pv.delta, delta0, a0, flag);
  a = contact_radius(pv.delta, delta0, a0, flag);
  if (Fel > pressure_limit(a) * MY_PI * a * a) flatten();
  if (flag == BONDED && Fel < -healed * sigma_b * MY_PI * a0 * a0) {
    flag = OPEN;    // the neck breaks; it keeps its flattening delta_0
    Fel = 0.0;
    a = 0.0;
  }
  a_bond = (flag == BONDED) ? a0 : 0.0;
  strength = healed * sigma_b * MY_PI * a_bond * a_bond;
  return a;
}

/* ----------------------------------------------------------------------
   plastic flattening: delta_0 moves on in (delta_0, delta) to where the
   contact pressure is the limit p(a); g = F - p(a) pi a^2 goes from > 0 to
   -p(a_0(delta)) pi a_0(delta)^2 <= 0
------------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::flatten()
{
  const double delta = pv.delta;
  auto g = [&](double d0) {
    const double n0 = rest_neck(d0);
    const double a2 = n0 * n0 + reff * (delta - d0);
    return elastic_force(delta, d0, n0, flag) - pressure_limit(sqrt(a2)) * MY_PI * a2;
  };
  const auto d0 = SinterRoot::falsi(g, delta0, delta, g(delta0), g(delta));
  if (!d0.converged) root_failed("flattening at the pressure limit", d0.x);
  delta0 = d0.x;
  a0 = rest_neck(delta0);
  a = contact_radius(delta, delta0, a0, flag);
  Fel = pressure_limit(a) * MY_PI * a * a;
}

/* ----------------------------------------------------------------------
   a_0: the lens neck of two spheres at delta_0 (the mirror pair for a wall);
   none for a contact new in the glassy state (delta_0 = 0)
------------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::rest_neck(double d0) const
{
  return neck_radius(gm->radi, pv.wall ? gm->radi : gm->radj, d0);
}

double GranSubModNormalSinterGlass::contact_radius(double delta, double d0, double n0,
                                                   double bond) const
{
  if (delta >= d0) return sqrt(n0 * n0 + reff * (delta - d0));
  return (bond == BONDED) ? n0 : 0.0;
}

double GranSubModNormalSinterGlass::elastic_force(double delta, double d0, double n0,
                                                  double bond) const
{
  if (delta >= d0) {
    const double r = sqrt(n0 * n0 + reff * (delta - d0));
    return 4.0 * Estar * (r * r * r - n0 * n0 * n0) / (3.0 * reff);
  }
  return (bond == BONDED) ? 2.0 * Estar * n0 * (delta - d0) : 0.0;
}

/* ----------------------------------------------------------------------
   the force of the state evaluated by calculate_contact_radius(); the
   history is written on real steps only. A neck frozen on this step starts
   the tangential displacement again from zero: the displacement of the
   sintered state belongs to the sintered contact's tangential stiffness.
------------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::calculate_forces()
{
  if (gm->history_update) {
    double *history = &gm->history[history_index];
    history[0] = delta0 / pv.scale;
    history[1] = flag;
    if (frozen_now) {
      const GranSubMod *tangential = gm->tangential_model;
      for (int i = 0; i < tangential->size_history; i++)
        gm->history[tangential->history_index + i] = 0.0;
    }
    // the stiffest state of this contact, 2 E* a (per wall overlap: 2 x that)
    check_stiffness(pv.scale * 2.0 * Estar * a);
  }
  if (gm->calculate_svector) {
    gm->svector[index_svector] = delta0 / pv.scale;
    gm->svector[index_svector + 1] = (flag == BONDED) ? 1.0 : 0.0;
    gm->svector[index_svector + 2] = a;
    gm->svector[index_svector + 3] = healed;
  }
  return Fel;
}

/* ---------------------------------------------------------------------- */

double GranSubModNormalSinterGlass::holding_force() const
{
  return ((Fel > 0.0) ? Fel : 0.0) + strength;
}

/* ----------------------------------------------------------------------
   friction limit: the compressive force, and for a bonded neck its shear
   strength (von Mises, 1 / sqrt(3) of its tensile strength h sigma_b pi a_0^2)
   as mu F_n0; without friction (mu = 0) a bonded neck's F_ncrit is its tensile
   strength (rolling and twisting limits scale with F_ncrit)
------------------------------------------------------------------------- */

void GranSubModNormalSinterGlass::set_fncrit()
{
  Fncrit = (Fel > 0.0) ? Fel : 0.0;
  if (a_bond > 0.0) {
    const double mu = gm->tangential_model->get_mu();
    Fncrit += (mu > 0.0) ? strength / (sqrt(3.0) * mu) : strength;
  }
}
