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
   Sintering normal contact model "sinter/wlf": "sinter" whose sintering time
   follows the melt viscosity, tau_s(T) = tau_s(T_ref) a_T, with the WLF shift
   factor (Williams, Landel, Ferry, J. Am. Chem. Soc. 77 (1955) 3701)
     log10 a_T = -C1 (T - T_ref) / (C2 + T - T_ref).
   Viscous sintering has tau_s = eta r / gamma (Frenkel): the surface tension
   varies little near T_g, the viscosity by decades. The temperature is
   LAMMPS's per-atom temperature, which pair granular and fix wall/gran hand
   to the sub-models (GranularModel::Ti, Tj) when a heat sub-model is given.
   Choices and limits: doc/gran_sub_mod_sinter_wlf.rst.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter_wlf.h"

#include "error.h"
#include "granular_model.h"

#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

// what Ti and Tj hold until pair granular or fix wall/gran hand in a temperature,
// which they do only with a heat sub-model
static constexpr double NO_TEMPERATURE = -DBL_MAX;

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterWLF::GranSubModNormalSinterWLF(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalSinter(gm, lmp)
{
  num_coeffs = 12;
  temperature_dependent = 1;
  T_ref = C1 = C2 = 0.0;
  T_last = -1.0;
  shift_last = 0.0;
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalSinterWLF::coeffs_to_local()
{
  GranSubModNormalSinter::coeffs_to_local();
  T_ref = coeffs[9];
  C1 = coeffs[10];
  C2 = coeffs[11];
  require(T_ref > 0.0, "T_ref", T_ref, "> 0 (kelvin)");
  require(C1 >= 0.0, "C1", C1, ">= 0");
  require(C2 > 0.0 && C2 < T_ref, "C2", C2,
          fmt::format("> 0 and below T_ref = {} (T_ref - C2 is the temperature at which the "
                      "viscosity diverges)",
                      T_ref));
  T_last = -1.0;    // no cached shift
}

/* ----------------------------------------------------------------------
   the WLF constants describe one material: mixed types must share them, and
   the geometric mean of sinter's mixing gives back equal values exactly
   (sqrt(a a) = a in IEEE arithmetic)
------------------------------------------------------------------------- */

void GranSubModNormalSinterWLF::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  if (icoeffs[9] != jcoeffs[9] || icoeffs[10] != jcoeffs[10] || icoeffs[11] != jcoeffs[11])
    error->all(FLERR,
               "Cannot mix {} normal models with different T_ref, C1 or C2 ({} {} {} vs {} {} {}): "
               "set pair_coeff I J explicitly",
               name, icoeffs[9], icoeffs[10], icoeffs[11], jcoeffs[9], jcoeffs[10], jcoeffs[11]);
  GranSubModNormalSinter::mix_coeffs(icoeffs, jcoeffs);
}

/* ----------------------------------------------------------------------
   called when the model is defined (pair_coeff, mixing, read_restart,
   fix wall/gran), not at each run: a model that is never handed a
   temperature keeps the marker
------------------------------------------------------------------------- */

void GranSubModNormalSinterWLF::init()
{
  GranSubModNormalSinter::init();
  gm->Ti = gm->Tj = NO_TEMPERATURE;
}

/* ----------------------------------------------------------------------
   1 / a_T = 10^(C1 (T - T_ref) / (C2 + T - T_ref)); the law diverges at
   T_inf = T_ref - C2 (infinite viscosity) and changes sign below it, where
   it has no meaning: no sintering at T <= T_inf
------------------------------------------------------------------------- */

double GranSubModNormalSinterWLF::inverse_shift(double T, double T_ref, double C1, double C2)
{
  const double dT = T - T_ref;
  if (!(C2 + dT > 0.0)) return 0.0;
  return pow(10.0, C1 * dT / (C2 + dT));
}

/* ----------------------------------------------------------------------
   1 / a_T at the contact temperature T = (T_i + T_j) / 2: the neck
   lies between the two centres, and for equal spheres conducting heat
   through it, its temperature is the mean. The last temperature's rate is
   kept: at a uniform temperature the shift is computed once.
------------------------------------------------------------------------- */

double GranSubModNormalSinterWLF::inverse_shift()
{
  const double Ti = gm->Ti, Tj = gm->Tj;
  if (!(Ti >= 0.0 && Tj >= 0.0)) {
    if (Ti == NO_TEMPERATURE || Tj == NO_TEMPERATURE)
      error->one(FLERR,
                 "Normal model {} has no temperature: give a heat sub-model (heat none, or heat "
                 "area/radius for conduction) in pair_coeff and in fix wall/gran (with its "
                 "temperature keyword), with per-atom temperature from fix property/atom "
                 "temperature heatflow; after read_restart, issue pair_coeff again",
                 name);
    error->one(FLERR, "Normal model {}: contact temperatures {} and {} must be >= 0 (kelvin)", name,
               Ti, Tj);
  }
  const double T = 0.5 * (Ti + Tj);
  if (T != T_last) {
    T_last = T;
    shift_last = inverse_shift(T, T_ref, C1, C2);
  }
  return shift_last;
}
