/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the lammps-sinter package, distributed under the
   GNU General Public License, as LAMMPS.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   sinter/combined, sinter/wlf/combined: surface forces together with viscous
   flow, the model the paper's conclusion proposes. Three more coefficients
   after those of sinter or sinter/wlf: tau_a n_a growth.

   The adhesion-driven law: the JKR contact of a viscoelastic sphere pair,
   a^3 = 9 pi gamma R_eff^2 J(t) (1 - nu^2) (Johnson, Kendall, Roberts 1971,
   with the creep compliance J(t) in place of 1/E: Lin, Hui, Jagota, J. Colloid
   Interface Sci. 237 (2001) 267), grows as J(t). With a^2 = r_p delta_p and
   J ~ t^m, (delta_p / r_p)^(3 / (2 m)) grows linearly in t: the law of
   sinter with n_a = 3 / (2 m) and its own time tau_a. m = 1/2, the Rouse-like
   compliance of a polymer between its glassy and rubbery states, gives
   n_a = 3, the paper's surface law; a Newtonian melt, m = 1, gives 3/2. The
   two mechanisms act on the same neck at once, so their rates add (as in
   Ashby's sintering maps, Acta Metall. 22 (1974) 275).
   Equations and limits: doc/gran_sub_mod_sinter_combined.rst.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter_combined.h"

#include "error.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using namespace Granular_NS;

/* ----------------------------------------------------------------------
   coefficients INDEX.. INDEX+2: tau_a (NULL: no adhesion-driven law), n_a,
   growth (0: Frenkel's viscous rate, 1: Pokluda's)
------------------------------------------------------------------------- */

void GranSubModNormalSinter::read_combined_law(int index)
{
  tau_a = coeffs[index];
  n_a = coeffs[index + 1];
  const double growth = coeffs[index + 2];
  if (!(tau_a > 0.0 || tau_a == NULL_COEFF))
    error->all(FLERR,
               "Illegal {} normal model: tau_a = {} must be > 0 (or NULL: no adhesion-driven law)",
               name, tau_a);
  if (!(n_a > 0.0)) error->all(FLERR, "Illegal {} normal model: n_a = {} must be > 0", name, n_a);
  if (growth != 0.0 && growth != 1.0)
    error->all(FLERR,
               "Illegal {} normal model: growth = {} must be 0 (Frenkel's viscous rate) or 1 "
               "(Pokluda's, for radii grown by fix sinter/grow)",
               name, growth);
  pokluda = (growth == 1.0) ? 1 : 0;
  if (pokluda && n != 1.0)
    error->all(FLERR,
               "Illegal {} normal model: growth = 1 is the modified Frenkel rate of viscous "
               "sintering and needs n = 1 (n = {})",
               name, n);
  invn_a = 1.0 / n_a;
  phin_a = pow(phi, n_a);
  inv_fa_tau_a = (tau_a > 0.0) ? 1.0 / (fa * tau_a) : 0.0;
}

/* ----------------------------------------------------------------------
   Pokluda, Bellehumeur, Vlachopoulos, AIChE J. 43 (1997) 3253: two equal
   spheres whose radius a grows at constant volume, a = a0 (4 / ((1 + c)^2
   (2 - c)))^(1/3), with the neck angle theta, c = cos theta, grow it as
     d theta/dt = 2^(-5/3) c sin(theta) (2 - c)^(1/3) / (tau_s (1 - c) (1 + c)^(1/3)).
   The overlap of the pair is delta = 2 a (1 - c) (r_p = a): Frenkel's rate
   d delta/dt = r_p / tau_s becomes Pokluda's with the factor
     H = d(2 a (1 - c))/d theta (d theta/dt) tau_s / a
       = 2^(-2/3) c (3 - c) / ((1 + c) (2 - c)^2)^(1/3),
   H -> 1 for small necks. x = delta_p / r_p: c = 1 - x / 2.
------------------------------------------------------------------------- */

double GranSubModNormalSinter::pokluda_factor(double x)
{
  const double c = 1.0 - 0.5 * x;
  const double two_m23 = 0.62996052494743658;    // 2^(-2/3)
  return two_m23 * c * (3.0 - c) / cbrt((1.0 + c) * (2.0 - c) * (2.0 - c));
}

/* ----------------------------------------------------------------------
   mixing: tau_a as tau_s (geometric mean, none if either side has none);
   n_a and growth choose the laws and must agree
------------------------------------------------------------------------- */

// the model's own coefficients mixed by MIX, of copies in which the combined law's
// three are neutral (its coeffs_to_local() runs inside MIX), then the three
template <class Mix>
static void mix_combined(Error *error, const std::string &name, int ncoeffs, double *icoeffs,
                         double *jcoeffs, double *coeffs, Mix mix)
{
  const int index = ncoeffs - 3;
  if (icoeffs[index + 1] != jcoeffs[index + 1] || icoeffs[index + 2] != jcoeffs[index + 2])
    error->all(FLERR,
               "Cannot mix {} normal models with different n_a ({} vs {}) or growth ({} vs {}): "
               "set pair_coeff I J explicitly",
               name, icoeffs[index + 1], jcoeffs[index + 1], icoeffs[index + 2],
               jcoeffs[index + 2]);
  std::vector<double> ci(icoeffs, icoeffs + ncoeffs), cj(jcoeffs, jcoeffs + ncoeffs);
  for (auto *c : {&ci, &cj}) {
    (*c)[index] = GranSubModNormalSinter::NULL_COEFF;
    (*c)[index + 1] = 1.0;
    (*c)[index + 2] = 0.0;
  }
  mix(ci.data(), cj.data());
  const double ti = icoeffs[index], tj = jcoeffs[index];
  const bool none =
      (ti == GranSubModNormalSinter::NULL_COEFF || tj == GranSubModNormalSinter::NULL_COEFF);
  coeffs[index] = none ? GranSubModNormalSinter::NULL_COEFF : sqrt(ti * tj);
  coeffs[index + 1] = icoeffs[index + 1];
  coeffs[index + 2] = icoeffs[index + 2];
}

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterCombined::GranSubModNormalSinterCombined(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalSinter(gm, lmp)
{
  num_coeffs += 3;
}

void GranSubModNormalSinterCombined::coeffs_to_local()
{
  GranSubModNormalSinter::coeffs_to_local();
  read_combined_law(num_coeffs - 3);
}

void GranSubModNormalSinterCombined::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  mix_combined(error, name, num_coeffs, icoeffs, jcoeffs, coeffs,
               [&](double *ci, double *cj) { GranSubModNormalSinter::mix_coeffs(ci, cj); });
  coeffs_to_local();
}

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterWLFCombined::GranSubModNormalSinterWLFCombined(GranularModel *gm,
                                                                     LAMMPS *lmp) :
    GranSubModNormalSinterWLF(gm, lmp)
{
  num_coeffs += 3;
}

void GranSubModNormalSinterWLFCombined::coeffs_to_local()
{
  GranSubModNormalSinterWLF::coeffs_to_local();
  read_combined_law(num_coeffs - 3);
}

void GranSubModNormalSinterWLFCombined::mix_coeffs(double *icoeffs, double *jcoeffs)
{
  mix_combined(error, name, num_coeffs, icoeffs, jcoeffs, coeffs,
               [&](double *ci, double *cj) { GranSubModNormalSinterWLF::mix_coeffs(ci, cj); });
  coeffs_to_local();
}
