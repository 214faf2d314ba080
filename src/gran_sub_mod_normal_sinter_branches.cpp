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
   The elasto-plastic branches of the sinter normal model (Luding 2008,
   paper eq. 3): the plastic overlap where the loading and the cohesive
   lines meet the unloading branch k(delta_p) (delta - delta_p), in closed
   form for psi = 0, 1/2, 1 and by the package's root finder otherwise.
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter.h"

#include "comm.h"
#include "error.h"
#include "sinter_root_finder.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

/* ----------------------------------------------------------------------
   largest delta_p in [0, dpc] with k(delta_p) (delta - delta_p) = k1 delta
------------------------------------------------------------------------- */

double GranSubModNormalSinter::loading_plastic_overlap(double delta, double dpc) const
{
  if (kcrit * (delta - dpc) >= k1 * delta) return dpc;    // fully sintered
  if (dk <= 0.0) return 0.0;                              // k = k1: elastic

  if (psi_case == PSI_ZERO) return dk / kcrit * delta;
  if (psi_case == PSI_ONE) {
    const double delta_y = k1 * dpc / dk;    // yield overlap
    return (delta > delta_y) ? delta - delta_y : 0.0;
  }

  // in xi = delta_p / dpc, the largest root of
  //   g(xi) = dk (D - xi) - k1 xi^(1-psi) = 0,   D = delta / dpc;
  // psi < 1: g decreasing and convex, g(0) > 0 > g(min(1, D)): one root
  const double D = delta / dpc;
  if (psi_case == PSI_HALF) {
    // quadratic in s = sqrt(xi): dk s^2 + k1 s - dk D = 0
    const double s = 2.0 * dk * D / (k1 + sqrt(k1 * k1 + 4.0 * dk * dk * D));
    return s * s * dpc;
  }
  const double e = 1.0 - psi;
  double lo = 0.0, hi = (D < 1.0) ? D : 1.0;
  if (psi > 1.0) {
    // g is concave, g(0+) = -inf: the roots lie right of the maximum of g at
    // xi_m = (k1 (psi - 1) / dk)^(1/psi); none if g(xi_m) <= 0 (elastic loading)
    const double xi_m = pow(k1 * (psi - 1.0) / dk, 1.0 / psi);
    if (xi_m >= hi || dk * (D - xi_m) - k1 * pow(xi_m, e) <= 0.0) return 0.0;
    lo = xi_m;
  }
  const auto xi = SinterRoot::newton(
      [&](double x, double &dg) {
        const double p = (x > 0.0) ? pow(x, e) : 0.0;
        dg = -dk - ((x > 0.0) ? k1 * e * p / x : 0.0);
        return dk * (D - x) - k1 * p;
      },
      lo, hi, hi);
  if (!xi.converged) root_failed("loading branch", xi.x * dpc);
  return xi.x * dpc;
}

/* ----------------------------------------------------------------------
   delta_p in [delta, delta_p_now] with k(delta_p) (delta - delta_p) = -kc delta
   (f_ep = k (delta - delta_p) decreases with delta_p for delta_p > delta)
------------------------------------------------------------------------- */

double GranSubModNormalSinter::cohesive_plastic_overlap(double delta, double dpc,
                                                        double delta_p) const
{
  if (psi_case == PSI_ZERO) return (kcrit + kc) / kcrit * delta;
  if (dk <= 0.0) return (k1 + kc) / k1 * delta;
  if (psi_case == PSI_ONE) {
    // a dp^2 - (a delta - k1) dp - (k1 + kc) delta = 0, a = dk / dpc, root > delta
    const double a = dk / dpc;
    const double b = a * delta - k1;
    const double c = (k1 + kc) * delta;
    const double sq = sqrt(b * b + 4.0 * a * c);
    return (b >= 0.0) ? (b + sq) / (2.0 * a) : 2.0 * c / (sq - b);
  }

  const auto dp = SinterRoot::newton(
      [&](double x, double &dh) {
        const double p = pow(x / dpc, psi);
        const double k = k1 + dk * p;
        dh = dk * psi * p / x * (delta - x) - k;
        return k * (delta - x) + kc * delta;
      },
      delta, delta_p, delta_p);
  if (!dp.converged) root_failed("cohesive branch", dp.x);
  return dp.x;
}

/* ----------------------------------------------------------------------
   a root of the laws that did not converge (SinterRoot::MAX_ITERATIONS):
   counted, and reported once per model, on the rank that met it
------------------------------------------------------------------------- */

void GranSubModNormalSinter::root_failed(const char *what, double x) const
{
  if (nroot_failed++ == 0)
    error->warning(FLERR,
                   "{} normal model: root of the {} not converged in {} iterations (last "
                   "iterate {:.17g}{}); further such roots are counted, not reported",
                   name, what, SinterRoot::MAX_ITERATIONS, x, rank_suffix(comm->me));
}

