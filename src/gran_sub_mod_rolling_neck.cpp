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
   Rolling sub-model "neck": the bending stiffness of a sintered neck,
   k_r = 4/3 E* a^3 / R_eff^2 on the rolling displacement (the rocking
   stiffness of a rigid circular punch, 8 G a^3 / (3 (1 - nu)) for a rigid
   body on an elastic half-space, written with E*). The rolling displacement
   is kept and limited as rolling sds does. doc/gran_sub_mod_sinter_glass.rst.
------------------------------------------------------------------------- */

#include "gran_sub_mod_rolling_neck.h"

#include "error.h"
#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal.h"
#include "gran_sub_mod_normal_sinter.h"
#include "granular_model.h"
#include "math_extra.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

static constexpr double NULL_COEFF = GranSubModNormalSinter::NULL_COEFF;

/* ---------------------------------------------------------------------- */

GranSubModRollingNeck::GranSubModRollingNeck(GranularModel *gm, LAMMPS *lmp) :
    GranSubModRollingSDS(gm, lmp)
{
  GranSubModNormalSinter::cite(lmp);
  num_coeffs = 2;
  contact_radius_flag = 1;
  Estar = xr = 0.0;
  sinter = nullptr;
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingNeck::coeffs_to_local()
{
  Estar = coeffs[0];
  xr = coeffs[1];
  if (Estar == NULL_COEFF) {
    if (!gm->normal_model->get_material_properties())
      error->all(FLERR,
                 "Rolling neck model: E* = NULL needs a normal model with material properties "
                 "(sinter/glass, hertz/material, ...)");
    const double E = gm->normal_model->get_emod(), nu = gm->normal_model->get_poiss();
    Estar = (gm->contact_type == PAIR) ? mix_stiffnessE(E, E, nu, nu) : mix_stiffnessE_wall(E, nu);
  }
  if (!(Estar > 0.0))
    error->all(FLERR, "Illegal rolling neck model: E* = {} must be > 0 (or NULL)", Estar);
  if (!(xr >= 0.0)) error->all(FLERR, "Illegal rolling neck model: x_r = {} must be >= 0", xr);
}

/* ----------------------------------------------------------------------
   E* of a mixed pair from those of the two materials' own pairs, 1 / E*_ij =
   (1 / E*_ii + 1 / E*_jj) / 2 (exact for 1 / E* = (1 - nu_i^2) / E_i +
   (1 - nu_j^2) / E_j); NULL on either side: from the mixed normal model
------------------------------------------------------------------------- */

void GranSubModRollingNeck::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  const double ei = icoeffs[0], ej = jcoeffs[0];
  if (ei == NULL_COEFF || ej == NULL_COEFF)
    coeffs[0] = NULL_COEFF;
  else
    coeffs[0] = (ei == ej) ? ei : 2.0 / (1.0 / ei + 1.0 / ej);
  coeffs[1] = mix_geom(icoeffs[1], jcoeffs[1]);
  coeffs_to_local();
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingNeck::init()
{
  // the sinter family's holding force, or F_ncrit of any other normal model
  sinter = dynamic_cast<GranSubModNormalSinter *>(gm->normal_model);
}

/* ----------------------------------------------------------------------
   rolling sds with the neck's stiffness k_r, damping and moment limit of this
   contact (LAMMPS's sds limits |f_r| to mu F_ncrit of the normal model)
------------------------------------------------------------------------- */

void GranSubModRollingNeck::calculate_forces()
{
  const double a = gm->contact_radius;
  const double reff = gm->Reff;
  k = 4.0 / 3.0 * Estar * a * a * a / (reff * reff);
  if (k == 0.0) {
    // no contact area: no moment, and the rolling displacement starts again
    MathExtra::zero3(gm->fr);
    if (gm->history_update)
      for (int i = 0; i < size_history; i++) gm->history[history_index + i] = 0.0;
    return;
  }
  gamma = xr * gm->damping_model->get_damp_prefactor();

  // the limit of |f_r| = M / R_eff: the contact opens at its edge, where the bending
  // stress 4 M / (pi a^3) exceeds the mean pressure F / (pi a^2) plus, for a bonded
  // neck of sinter/glass, its strength h sigma_b: M = a (F + h sigma_b pi a_0^2) / 4
  const double Fhold = sinter ? sinter->holding_force() : gm->normal_model->get_fncrit();
  // sds limits |f_r| to mu F_ncrit; F_ncrit = 0 only where Fhold = 0 (no compression and
  // no bond; sinter/glass without friction counts its bond in F_ncrit)
  const double fncrit = gm->normal_model->get_fncrit();
  mu = (fncrit > 0.0) ? a * Fhold / (4.0 * reff * fncrit) : 0.0;
  GranSubModRollingSDS::calculate_forces();
}
