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
   fix sinter/grow: the volume of a particle, its sphere less what its
   contacts cut off, and the radius that keeps it (doc/fix_sinter_grow.rst).

   Each contact cuts the sphere (radius a, centre 0) by a plane n.x = p: the
   plane of the neck circle for a pair contact (the radical plane), the wall
   for a wall contact. The particle is the ball less the union of its caps;
   by inclusion-exclusion, to the second order,
     V = 4/3 pi a^3 - sum_k cap_k + sum_{j<k} W_jk,
   W_jk the part of the ball beyond both planes j and k, non-zero once two
   caps overlap (a point in three spheres). The third-order term (beyond
   three planes: a point in four spheres) is left out: V is then an upper
   bound of the exact volume and the pairwise caps a lower one.
------------------------------------------------------------------------- */

#include "fix_sinter_grow.h"

#include "math_const.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
using MathConst::MY_PI2;

namespace {

// length of the overlap of the arcs [-a1, a1] and [c - a2, c + a2] of a circle (a1, a2
// <= pi, 0 <= c <= pi): the arc of the second seen directly and across -pi
double arc_overlap(double a1, double a2, double c)
{
  auto overlap = [](double lo1, double hi1, double lo2, double hi2) {
    return std::max(0.0, std::min(hi1, hi2) - std::max(lo1, lo2));
  };
  return overlap(-a1, a1, c - a2, c + a2) +
      overlap(-a1, a1, c - a2 - 2.0 * MY_PI, c + a2 - 2.0 * MY_PI);
}

/* ----------------------------------------------------------------------
   the terms of one chord of the cross-section: in the plane normal to the
   line where the two planes meet, W = integral over the wedge beyond both
   lines of the ball's chord 2 sqrt(a^2 - |y|^2), which Green's theorem turns
   into the wedge's boundary: arcs of the circle |y| = a and segments of the
   two lines. A line at distance p from the centre, y = p n + t tau, half
   chord c = sqrt(a^2 - p^2), S = sqrt(c^2 - t^2), contributes [G] (volume),
   [H] (d/da at fixed planes: the spherical area) and [K] (its face, -dW/dp)
   between the segment's ends:
     G = 2/3 (a^3 D + (a^2 + c^2 / 2) p asin(t / c) + p t S / 2)
     H = 2 a^2 D + 2 a p asin(t / c),   K = t S + c^2 asin(t / c)
   D = atan(t / p) - atan(a t / (p S)), written as one atan2 that is regular
   at p = 0 and at the circle (S = 0).
------------------------------------------------------------------------- */

struct ChordTerms {
  double g, h, k;
};

ChordTerms chord_terms(double a, double p, double c, double t)
{
  const double s = sqrt(std::max(0.0, c * c - t * t));
  const double d = atan2(-t * p * (p * p + t * t) / (s + a), p * p * s + a * t * t);
  const double as = asin(std::max(-1.0, std::min(1.0, t / c)));
  return {2.0 / 3.0 * (a * a * a * d + (a * a + 0.5 * c * c) * p * as + 0.5 * p * t * s),
          2.0 * a * a * d + 2.0 * a * p * as, t * s + c * c * as};
}

// the same at the circle, t = c (S = 0, D = -asin(p / a)); t = -c is its negative.
// beta = asin(p / a), the complement of the cap's half-angle
ChordTerms circle_terms(double a, double p, double c, double beta)
{
  return {2.0 / 3.0 * (-a * a * a * beta + (a * a + 0.5 * c * c) * p * MY_PI2),
          -2.0 * a * a * beta + MY_PI * a * p, c * c * MY_PI2};
}

// pi h^2 (3 a - h) / 3 with h = a - p
inline double cap_volume(double a, double p)
{
  return MY_PI * (a - p) * (a - p) * (2.0 * a + p) / 3.0;
}

}    // namespace

/* ----------------------------------------------------------------------
   W: the ball of radius a beyond the planes n1.x = p1 and n2.x = p2 (|p| < a),
   cos_angle = n1.n2, with dW/da at fixed planes and dW/dp1, dW/dp2
------------------------------------------------------------------------- */

FixSinterGrow::DoubleCap FixSinterGrow::double_cap(double a, double p1, double p2, double cos_angle)
{
  DoubleCap w = {0.0, 0.0, 0.0, 0.0};
  if (!(p1 < a && p2 < a && p1 > -a && p2 > -a)) return w;
  const double c1 = sqrt(a * a - p1 * p1), c2 = sqrt(a * a - p2 * p2);
  // the caps meet on the sphere only if the angle between their axes is below the sum
  // of their half-angles (the region beyond both planes reaches the sphere if not
  // empty), always if that sum is pi or more (p1 + p2 <= 0)
  if (p1 + p2 > 0.0 && cos_angle <= (p1 * p2 - c1 * c2) / (a * a)) return w;
  const double sin_angle = sqrt(std::max(0.0, 1.0 - cos_angle * cos_angle));
  if (sin_angle < 1e-12) {    // parallel planes: one cap, or the slab of two opposite ones
    if (cos_angle > 0.0) {
      const double p = std::max(p1, p2);
      w.volume = cap_volume(a, p);
      w.d_a = 2.0 * MY_PI * a * (a - p);
      (p1 >= p2 ? w.d_p1 : w.d_p2) = -MY_PI * (a * a - p * p);
    } else {    // p1 < n.x < -p2
      w.volume = cap_volume(a, p1) - cap_volume(a, -p2);
      w.d_a = 2.0 * MY_PI * a * (a - p1) - 2.0 * MY_PI * a * (a + p2);
      w.d_p1 = -MY_PI * c1 * c1;
      w.d_p2 = -MY_PI * c2 * c2;
    }
    return w;
  }
  // the arcs of the circle beyond both lines, then the two segments (line 1: t from
  // where it enters the half-plane beyond line 2; line 2: up to where it leaves that of
  // line 1), each traversed against its tangent: the lower end minus the upper end
  const double beta1 = asin(p1 / a), beta2 = asin(p2 / a);
  const double arc = arc_overlap(MY_PI2 - beta1, MY_PI2 - beta2, atan2(sin_angle, cos_angle));
  w.volume = 2.0 / 3.0 * a * a * a * arc;
  w.d_a = 2.0 * a * a * arc;
  // line 1 from t1 (or -c1) to its upper end at the circle
  const double t1 = (p2 - p1 * cos_angle) / sin_angle;
  if (t1 < c1) {
    const auto top = circle_terms(a, p1, c1, beta1);
    const auto low = (t1 > -c1) ? chord_terms(a, p1, c1, t1) : ChordTerms{-top.g, -top.h, -top.k};
    w.volume += low.g - top.g;
    w.d_a += low.h - top.h;
    w.d_p1 = low.k - top.k;
  }
  // line 2 from its lower end at the circle to t2 (or c2)
  const double t2 = (p2 * cos_angle - p1) / sin_angle;
  if (t2 > -c2) {
    const auto circle = circle_terms(a, p2, c2, beta2);
    const ChordTerms low = {-circle.g, -circle.h, -circle.k};
    const auto high = (t2 < c2) ? chord_terms(a, p2, c2, t2) : circle;
    w.volume += low.g - high.g;
    w.d_a += low.h - high.h;
    w.d_p2 = low.k - high.k;
  }
  return w;
}

/* ----------------------------------------------------------------------
   the root a of f(a) = (V(a) - 4/3 pi a0^3) / (4/3 pi), V above, each cap
   pi h^2 (3 a - h) / 3: a pair contact at distance d with a sphere of radius
   rj is cut by the plane of the intersection circle, h = (rj^2 - (a - d)^2) /
   (2 d), p = a - h (dp/da = a / d); a plane at distance d: h = a - d. dir:
   the unit vectors to the contacts (3 per contact) for the shared volumes W;
   nullptr: the caps alone. Bracketed from a0 upwards, Newton from the
   current radius a. A radius without a root is returned as not converged:
   the current one where neither volume has a root, the caps' one where the
   second-order volume exceeds 4/3 pi a0^3 already at a0 (caps that share
   much of their volume). The caps alone have a largest volume where their
   spherical areas cover the sphere (a sphere in a cube of side 2: 7.85 at
   a = 1.5, against the cube's 8); the shared volumes move that limit to the
   cell's.
------------------------------------------------------------------------- */

SinterRoot::Root FixSinterGrow::conserved_radius(double a0, double a, int ncontacts,
                                                 const double *d, const double *rj,
                                                 const double *dir, bool all)
{
  const double a03 = a0 * a0 * a0;
  constexpr double TO_CUBE = 3.0 / (4.0 * MY_PI);    // a volume in units of a^3
  double h[MAX_CONTACTS], dpda[MAX_CONTACTS];
  // f and f' of the caps alone
  auto caps = [&](double r, double &df) {
    double f = r * r * r - a03;
    df = 3.0 * r * r;
    for (int k = 0; k < ncontacts; k++) {
      double dh;
      if (rj[k] < 0.0) {
        h[k] = r - d[k];
        dh = 1.0;
      } else {
        h[k] = (rj[k] * rj[k] - (r - d[k]) * (r - d[k])) / (2.0 * d[k]);
        dh = (d[k] - r) / d[k];
      }
      dpda[k] = 1.0 - dh;
      if (h[k] <= 0.0) continue;
      f -= 0.25 * h[k] * h[k] * (3.0 * r - h[k]);
      df -= 0.25 * (2.0 * h[k] * dh * (3.0 * r - h[k]) + h[k] * h[k] * (3.0 - dh));
    }
    return f;
  };
  // the shared volumes at r and their derivative in the radius, for the pairs of caps
  // that meet on the sphere: the angle between their axes below the sum of their
  // half-angles (always if that sum is pi or more)
  double rs = (a > a0) ? a : a0, ws = 0.0, dws = 0.0;
  double cos_half[MAX_CONTACTS], sin_half[MAX_CONTACTS];
  auto shared_at = [&](double r) {
    double df;
    const double f_caps = caps(r, df);    // and the heights at r
    ws = dws = 0.0;
    // no two caps meet if their axes are farther apart than twice the largest half-angle
    double cos_widest = 1.0;
    const double inv_r = 1.0 / r;
    for (int k = 0; k < ncontacts; k++) {
      if (h[k] <= 0.0) continue;
      cos_half[k] = (r - h[k]) * inv_r;
      sin_half[k] = -1.0;    // when needed
      cos_widest = std::min(cos_widest, cos_half[k]);
    }
    const double cos_apart = (cos_widest > 0.0) ? 2.0 * cos_widest * cos_widest - 1.0 : -2.0;
    auto sin_of = [&](int k) {
      if (sin_half[k] < 0.0) sin_half[k] = sqrt(std::max(0.0, 1.0 - cos_half[k] * cos_half[k]));
      return sin_half[k];
    };
    uint64_t meets[MAX_CONTACTS] = {0};    // the caps each cap meets
    bool triple = false;
    for (int k = 1; k < ncontacts; k++) {
      if (h[k] <= 0.0) continue;
      const double *nk = &dir[3 * k];
      for (int j = 0; j < k; j++) {
        if (h[j] <= 0.0) continue;
        const double *nj = &dir[3 * j];
        const double cos_jk = nj[0] * nk[0] + nj[1] * nk[1] + nj[2] * nk[2];
        if (cos_jk <= cos_apart) continue;
        if (cos_half[j] + cos_half[k] > 0.0 &&
            cos_jk <= cos_half[j] * cos_half[k] - sin_of(j) * sin_of(k))
          continue;
        const auto w = double_cap(r, r - h[j], r - h[k], cos_jk);
        if (w.volume <= 0.0) continue;
        ws += TO_CUBE * w.volume;
        dws += TO_CUBE * (w.d_a + w.d_p1 * dpda[j] + w.d_p2 * dpda[k]);
        if (meets[j] & meets[k]) triple = true;    // a third cap meets both
        meets[j] |= uint64_t(1) << k;
        meets[k] |= uint64_t(1) << j;
      }
    }
    // every order (shared all) where three caps meet pairwise: the exact volume less
    // the caps' (a point beyond three planes is possible only there)
    if (all && triple) {
      double p[MAX_CONTACTS], d_p[MAX_CONTACTS];
      for (int k = 0; k < ncontacts; k++) p[k] = r - h[k];
      const auto v = exact_volume(r, ncontacts, p, dir, d_p);
      if (v.volume < 0.0) return;    // a plane through the centre: the second order
      double dv = v.d_a;
      for (int k = 0; k < ncontacts; k++) dv += d_p[k] * dpda[k];
      ws = TO_CUBE * v.volume - (f_caps + a03);
      dws = TO_CUBE * dv - df;
    }
  };
  // -f and -f' with the shared volumes linearised about rs: decreasing, as the root
  // finder takes it
  auto g = [&](double r, double &dg) {
    double df;
    const double f = caps(r, df) + (ws + dws * (r - rs));
    dg = -(df + dws);
    return -f;
  };
  // and with W itself at every iterate
  auto g_exact = [&](double r, double &dg) {
    shared_at(r);
    rs = r;
    return g(r, dg);
  };
  // the root in a bracket [a0, hi]; none: {start, false}
  auto solve = [&](auto fn, double start, bool check_a0) -> SinterRoot::Root {
    double dg;
    // the volume at a0 already V0 (the caps alone are below it: checked before)
    if (check_a0 && fn(a0, dg) <= 0.0) return {start, false};
    double hi = (start > a0) ? start : a0, step = (start > a0) ? start - a0 : 1e-3 * a0;
    bool bracketed = false;
    for (int it = 0; it < SinterRoot::MAX_ITERATIONS; it++) {
      if (fn(hi, dg) <= 0.0) {
        bracketed = true;
        break;
      }
      hi += step;
      step *= 2.0;
    }
    if (!bracketed) return {start, false};
    return SinterRoot::newton(fn, a0, hi, (start > a0 && start < hi) ? start : hi);
  };
  if (ncontacts > MAX_CONTACTS) return {a, false};
  double df;
  if (caps(a0, df) >= 0.0) return {a0, true};    // no caps
  if (!dir || ncontacts < 2) return solve(g, a, false);
  // W linearised about the radius of the last step, and again about the root while that
  // moves by more than 1e-6 of it: over a step the root moves by the step's growth, and
  // the error is of the order of its square (below 1e-12 of the radius). No shared
  // volume at the start and at the root: the caps' root, exact. Where the linearised
  // volume has no root (caps that begin to overlap in this solve), W itself.
  for (int it = 0; it < 10; it++) {
    shared_at(rs);
    const bool none = (ws == 0.0 && dws == 0.0);
    const auto root = solve(g, it == 0 ? a : rs, !none);
    if (!root.converged) break;
    if (fabs(root.x - rs) <= 1e-6 * rs) return root;
    if (none) {
      shared_at(root.x);
      if (ws == 0.0 && dws == 0.0) return root;
    }
    rs = root.x;
  }
  const auto exact = solve(g_exact, a, true);
  if (exact.converged) return exact;
  // no root of the second-order volume above a0 (caps that share much of their volume,
  // points in four spheres): the caps alone, a lower bound, reported as not converged
  ws = dws = 0.0;
  return {solve(g, a, false).x, false};
}
