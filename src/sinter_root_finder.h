/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifndef LMP_SINTER_ROOT_FINDER_H
#define LMP_SINTER_ROOT_FINDER_H

#include <cfloat>
#include <cmath>

namespace LAMMPS_NS {
namespace SinterRoot {

  /* The one root finder of the sinter package (plastic branches of sinter, the
     rest overlap and the flattening of sinter/glass, the radius of fix
     sinter/grow): the root of f in a bracket [lo, hi] with f(lo) > 0 >= f(hi),
     to machine precision. Each step is Newton's (f(x, df) sets df = f'(x)) or,
     without a derivative, the Illinois variant of regula falsi on the bracket;
     a step that leaves the bracket is a bisection. Converged: the step or the
     bracket within TOLERANCE of x, or f(x) = 0. A caller reports a root that
     did not converge in MAX_ITERATIONS (Root::converged).                    */

  static constexpr int MAX_ITERATIONS = 200;
  static constexpr double TOLERANCE = 4.0 * DBL_EPSILON;

  struct Root {
    double x;
    bool converged;
  };

  // f(x, df) returns f(x) and sets df = f'(x); the first step is from x0 in [lo, hi]
  template <class F> Root newton(F f, double lo, double hi, double x0)
  {
    double x = x0;
    for (int it = 0; it < MAX_ITERATIONS; it++) {
      double df;
      const double fx = f(x, df);
      if (fx == 0.0) return {x, true};
      if (fx > 0.0)
        lo = x;
      else
        hi = x;
      double next = x - fx / df;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = fabs(next - x) <= TOLERANCE * fabs(next) || hi - lo <= TOLERANCE * fabs(hi);
      x = next;
      if (done) return {x, true};
    }
    return {x, false};
  }

  // f(x) alone, flo = f(lo) > 0 >= fhi = f(hi) given
  template <class F> Root falsi(F f, double lo, double hi, double flo, double fhi)
  {
    double x = lo;
    int side = 0;
    for (int it = 0; it < MAX_ITERATIONS; it++) {
      double next = (lo * fhi - hi * flo) / (fhi - flo);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const double fx = f(next);
      const bool done = fx == 0.0 || fabs(next - x) <= TOLERANCE * fabs(next);
      x = next;
      if (fx > 0.0) {
        lo = x;
        flo = fx;
        if (side == +1) fhi *= 0.5;    // the same end kept twice: Illinois
        side = +1;
      } else {
        hi = x;
        fhi = fx;
        if (side == -1) flo *= 0.5;
        side = -1;
      }
      if (done || hi - lo <= TOLERANCE * fabs(hi)) return {x, true};
    }
    return {x, false};
  }

}    // namespace SinterRoot
}    // namespace LAMMPS_NS

#endif
