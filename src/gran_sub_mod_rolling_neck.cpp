/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the lammps-sinter package, distributed under the
   GNU General Public License, as LAMMPS.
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
#include "gran_sub_mod_normal_sinter_glass.h"
#include "granular_model.h"
#include "math_const.h"
#include "math_extra.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using namespace MathExtra;

static constexpr double EPSILON = 1e-10;

/* ---------------------------------------------------------------------- */

GranSubModRollingNeck::GranSubModRollingNeck(GranularModel *gm, LAMMPS *lmp) :
    GranSubModRolling(gm, lmp)
{
  num_coeffs = 2;
  size_history = 3;
  contact_radius_flag = 1;
  Estar = xr = 0.0;
  glass = nullptr;
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingNeck::coeffs_to_local()
{
  Estar = coeffs[0];
  xr = coeffs[1];
  if (Estar == -1.0) {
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

/* ---------------------------------------------------------------------- */

void GranSubModRollingNeck::init()
{
  glass = dynamic_cast<GranSubModNormalSinterGlass *>(gm->normal_model);
}

/* ---------------------------------------------------------------------- */

void GranSubModRollingNeck::calculate_forces()
{
  const double a = gm->contact_radius;
  const double reff = gm->Reff;
  const double k = 4.0 / 3.0 * Estar * a * a * a / (reff * reff);
  const double gamma = xr * gm->damping_model->get_damp_prefactor();

  // the limit of |f_r| = M / R_eff: the contact opens at its edge, where the bending
  // stress 4 M / (pi a^3) exceeds the mean pressure F / (pi a^2) plus, for a bonded
  // neck of sinter/glass, its strength sigma_b: M = a (F + sigma_b pi a_0^2) / 4
  double Fhold;
  if (glass) {
    const double ab = glass->bond_radius();
    Fhold = glass->compressive_force() + glass->bond_strength() * MathConst::MY_PI * ab * ab;
  } else {
    Fhold = gm->normal_model->get_fncrit();
  }
  const double Frcrit = a * Fhold / (4.0 * reff);

  double *history = &gm->history[history_index];
  double xi[3] = {history[0], history[1], history[2]};
  double tmp[3];
  if (gm->history_update) {
    // keep the displacement in the tangent plane, with its length
    const double xin = dot3(xi, gm->nx);
    if (fabs(xin) * k > EPSILON * Frcrit) {
      const double len = len3(xi);
      scale3(xin, gm->nx, tmp);
      sub3(xi, tmp, xi);
      const double prj = len3(xi);
      scale3((prj > 0.0) ? len / prj : 0.0, xi);
    }
    scale3(gm->dt, gm->vrl, tmp);
    add3(xi, tmp, xi);
  }

  scaleadd3(-k, xi, -gamma, gm->vrl, gm->fr);

  // beyond the limit the spring slips: the displacement that gives the limit
  const double fr = len3(gm->fr);
  if (fr > Frcrit) {
    if (k > 0.0 && len3(xi) != 0.0) {
      scale3(-Frcrit / (k * fr), gm->fr, xi);
      scale3(-gamma / k, gm->vrl, tmp);
      add3(xi, tmp, xi);
      scale3(Frcrit / fr, gm->fr);
    } else {
      zero3(gm->fr);
      if (k == 0.0) zero3(xi);
    }
  }

  if (gm->history_update) {
    history[0] = xi[0];
    history[1] = xi[1];
    history[2] = xi[2];
  }
}
