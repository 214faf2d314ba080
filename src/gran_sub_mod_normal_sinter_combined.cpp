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
   sinter/combined, sinter/wlf/combined: surface forces together with viscous
   flow, the model the paper's conclusion proposes. Three more coefficients
   after those of sinter or sinter/wlf: tau_a n_a growth.

   The adhesion-driven law: the JKR contact of a viscoelastic sphere pair at
   zero load, a^3 = 9 pi gamma R_eff^2 / E* = 18 pi gamma R_eff^2 (1 - nu^2) J(t)
   (Johnson, Kendall, Roberts 1971, E* = E / (2 (1 - nu^2)), with the creep
   compliance J(t) in place of 1/E: Lin, Hui, Jagota, J. Colloid Interface Sci.
   237 (2001) 267), grows as J(t). With a^2 = r_p delta_p, R_eff = r_p / 2 and
   J = J_1 (t / t_1)^m, (delta_p / r_p)^(3 / (2 m)) = t / tau_a with
   tau_a = t_1 (2 r_p / (9 pi (1 - nu^2) gamma J_1))^(1/m): the law of sinter
   with n_a = 3 / (2 m) and tau_a ~ r_p^(2 n_a / 3) a_T (the /size variants).
   m = 1/2, the Rouse-like compliance of a polymer between its glassy and
   rubbery states, gives n_a = 3, the paper's surface law; a Newtonian melt,
   m = 1, gives 3/2. The two laws' rates add (as in Ashby's sintering maps,
   Acta Metall. 22 (1974) 275); with the paper's two times, each fitted alone
   to the same necks, that counts the measured neck twice (the doc page).
   Equations and limits: doc/gran_sub_mod_sinter_combined.rst.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter_combined.h"

#include "error.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using namespace Granular_NS;

/* ----------------------------------------------------------------------
   coefficients INDEX.. INDEX+2: tau_a (NULL: no adhesion-driven law), n_a
   (NULL with tau_a NULL), growth (0: Frenkel's viscous rate, 1: Pokluda's)
------------------------------------------------------------------------- */

void GranSubModNormalSinter::read_combined_law(int index)
{
  tau_a = coeffs[index];
  n_a = coeffs[index + 1];
  const double growth = coeffs[index + 2];
  require(tau_a > 0.0 || tau_a == NULL_COEFF, "tau_a", tau_a,
          "> 0 (or NULL: no adhesion-driven law)");
  if (tau_a == NULL_COEFF && n_a == NULL_COEFF) n_a = 1.0;    // no law: any exponent
  require(n_a > 0.0, "n_a", n_a, "> 0 (NULL only with tau_a NULL)");
  require(growth == 0.0 || growth == 1.0, "growth", growth,
          "0 (Frenkel's viscous rate) or 1 (Pokluda's, for radii grown by fix sinter/grow)");
  pokluda = (growth == 1.0) ? 1 : 0;
  require(!pokluda || n == 1.0, "growth", growth,
          fmt::format("0 with n = {}: 1 is the modified Frenkel rate of viscous sintering and "
                      "needs n = 1",
                      n));
  invn_a = 1.0 / n_a;
  phin_a = pow(phi, n_a);
  inv_fa_tau_a = (tau_a > 0.0) ? 1.0 / (fa * tau_a) : 0.0;
  select_contact_force();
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
   mixing of coefficients INDEX.. INDEX+2: tau_a as tau_s (geometric mean,
   none if either side has none); n_a and growth choose the laws and must
   agree (n_a only where both sides have the law). The model's own
   coefficients are mixed by MIX, of copies in which these three are neutral
   (MIX runs coeffs_to_local()).
------------------------------------------------------------------------- */

void GranSubModNormalSinter::mix_combined_law(int index, double *icoeffs, double *jcoeffs,
                                              const std::function<void(double *, double *)> &mix)
{
  const double ti = icoeffs[index], tj = jcoeffs[index];
  const bool none = (ti == NULL_COEFF || tj == NULL_COEFF);
  if ((!none && icoeffs[index + 1] != jcoeffs[index + 1]) ||
      icoeffs[index + 2] != jcoeffs[index + 2])
    error->all(FLERR,
               "Cannot mix {} normal models with different n_a ({} vs {}) or growth ({} vs {}): "
               "set pair_coeff I J explicitly",
               name, icoeffs[index + 1], jcoeffs[index + 1], icoeffs[index + 2],
               jcoeffs[index + 2]);
  std::vector<double> ci(icoeffs, icoeffs + num_coeffs), cj(jcoeffs, jcoeffs + num_coeffs);
  for (auto *c : {&ci, &cj}) {
    (*c)[index] = NULL_COEFF;
    (*c)[index + 1] = NULL_COEFF;
    (*c)[index + 2] = 0.0;
  }
  mix(ci.data(), cj.data());
  coeffs[index] = none ? NULL_COEFF : sqrt(ti * tj);
  coeffs[index + 1] = none ? NULL_COEFF : icoeffs[index + 1];
  coeffs[index + 2] = icoeffs[index + 2];
}

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterNoStyle::GranSubModNormalSinterNoStyle(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormal(gm, lmp)
{
  num_coeffs = 0;
}

void GranSubModNormalSinterNoStyle::coeffs_to_local()
{
  error->all(FLERR,
             "Normal model {} does not exist: the sinter styles are sinter[/wlf][/size][/combined] "
             "(suffixes in this order: sinter, sinter/wlf, sinter/size, sinter/wlf/size, "
             "sinter/combined, sinter/wlf/combined, sinter/size/combined, "
             "sinter/wlf/size/combined) and sinter/glass[/cavity][/size] (the cooled state)",
             name);
}
