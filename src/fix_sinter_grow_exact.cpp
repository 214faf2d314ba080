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
   fix sinter/grow ... shared all: the volume of a particle to every order
   of inclusion-exclusion, the ball of radius a less all its caps, i.e. the
   ball within the convex polyhedron P of its contacts' planes n.x <= p
   (the particle's radical Voronoi cell where its contacts are its cell's
   neighbours). By cones from the centre over the faces F of P:
     V = sum_F [ p/3 Area(F in D) + a^3/3 (Omega(F) - Omega(F in D)) ],
   D the disk where the face's plane lies inside the ball (radius
   sqrt(a^2 - p^2) about the foot of the centre), Omega a solid angle seen
   from the centre: a ray through F within D leaves the particle through the
   plane, one outside D through the sphere. Then dV/da at fixed planes is
   the sphere's area within P, a^2 sum (Omega(F) - Omega(F in D)), and
   dV/dp = Area(F in D) of the face on that plane. The faces of P come from
   voro++ (its cell cut by the planes, in units of a: voro++ decides with
   absolute tolerances); Area and Omega of F in D by Green's theorem along
   its boundary, segments of F's edges (the signed triangles from the foot:
   half the cross product, and Van Oosterom and Strackee's solid angle) and
   arcs of the circle (sectors: c^2 phi / 2 and (1 - p/a) phi).
------------------------------------------------------------------------- */

#include "fix_sinter_grow.h"

#include "math_const.h"

#include "voro++.hh"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::MY_2PI;
using MathConst::MY_PI;

namespace {

// what the part of a face within the disk adds: its area and its solid angle
struct Piece {
  double area, omega;
};

// a segment from q1 to q2 of a face's boundary (plane coordinates about the foot, the
// plane at distance p): the signed triangle (foot, q1, q2)
Piece segment(const double *q1, const double *q2, double p)
{
  const double cross = q1[0] * q2[1] - q1[1] * q2[0];
  const double r1 = sqrt(q1[0] * q1[0] + q1[1] * q1[1] + p * p);
  const double r2 = sqrt(q2[0] * q2[0] + q2[1] * q2[1] + p * p);
  const double dot = q1[0] * q2[0] + q1[1] * q2[1] + p * p;
  const double omega = 2.0 * atan2(p * cross, p * r1 * r2 + p * p * (r1 + r2) + dot * p);
  return {0.5 * cross, omega};
}

// the part of a convex polygon (u: n vertices, counter-clockwise about the plane's
// outward normal, coordinates about the foot) within the disk of radius c about the
// foot, and the whole polygon's solid angle; lengths in units of the ball's radius
Piece within_disk(const std::vector<double> &u, int n, double p, double c, double &omega_all)
{
  Piece in = {0.0, 0.0};
  omega_all = 0.0;
  // events along the boundary: +1 entering the disk, -1 leaving it, with their angles
  static thread_local std::vector<int> kind;
  static thread_local std::vector<double> angle;
  kind.clear();
  angle.clear();
  bool origin_inside = true;
  for (int i = 0; i < n; i++) {
    const double *q1 = &u[2 * i], *q2 = &u[2 * ((i + 1) % n)];
    omega_all += segment(q1, q2, p).omega;
    if (q1[0] * q2[1] - q1[1] * q2[0] <= 0.0) origin_inside = false;
    if (c <= 0.0) continue;
    const double dx = q2[0] - q1[0], dy = q2[1] - q1[1];
    const double A = dx * dx + dy * dy, B = q1[0] * dx + q1[1] * dy;
    const double C = q1[0] * q1[0] + q1[1] * q1[1] - c * c;
    const double disc = B * B - A * C;
    if (A <= 0.0 || disc <= 0.0) continue;
    const double s = sqrt(disc), t0 = (-B - s) / A, t1 = (-B + s) / A;
    const double lo = std::max(t0, 0.0), hi = std::min(t1, 1.0);
    if (lo >= hi) continue;
    const double e1[2] = {q1[0] + lo * dx, q1[1] + lo * dy};
    const double e2[2] = {q1[0] + hi * dx, q1[1] + hi * dy};
    const Piece seg = segment(e1, e2, p);
    in.area += seg.area;
    in.omega += seg.omega;
    if (t0 >= 0.0 && t0 < 1.0) {
      kind.push_back(+1);
      angle.push_back(atan2(e1[1], e1[0]));
    }
    if (t1 > 0.0 && t1 <= 1.0) {
      kind.push_back(-1);
      angle.push_back(atan2(e2[1], e2[0]));
    }
  }
  if (c <= 0.0) return in;
  const int ne = static_cast<int>(kind.size());
  if (ne == 0) {
    // every edge within the disk (summed above), or the disk within the polygon, or apart
    if (in.area > 0.0 || !origin_inside) return in;
    return {MY_PI * c * c, MY_2PI * (1.0 - p)};
  }
  // from each exit along the circle, counter-clockwise, to the next entry
  for (int e = 0; e < ne; e++) {
    if (kind[e] != -1) continue;
    for (int f = 1; f < ne; f++) {
      const int g = (e + f) % ne;
      if (kind[g] != +1) continue;
      double phi = angle[g] - angle[e];
      while (phi < 0.0) phi += MY_2PI;
      while (phi >= MY_2PI) phi -= MY_2PI;
      if (phi > MY_2PI - 1e-12) phi = 0.0;    // an exit and an entry at one vertex
      in.area += 0.5 * c * c * phi;
      in.omega += (1.0 - p) * phi;
      break;
    }
  }
  return in;
}

}    // namespace

/* ----------------------------------------------------------------------
   the ball of radius a about 0 within the planes dir_k.x <= p_k (k <
   ncontacts, unit normals; p_k > 0: the centre inside), with dV/da at fixed
   planes and dV/dp_k (d_p, ncontacts values); volume < 0: no polyhedron
   (a plane through or beyond the centre)
------------------------------------------------------------------------- */

FixSinterGrow::ExactVolume FixSinterGrow::exact_volume(double a, int ncontacts, const double *p,
                                                       const double *dir, double *d_p)
{
  ExactVolume v = {-1.0, 0.0};
  for (int k = 0; k < ncontacts; k++) d_p[k] = 0.0;
  // the cell in units of a, within a cube of half-side 2 (faces beyond the ball); the
  // cell and the face lists are kept between calls (their memory, not their contents)
  static thread_local voro::voronoicell_neighbor cell;
  static thread_local std::vector<int> ids, fv;
  static thread_local std::vector<double> xv, u;
  cell.init(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
  for (int k = 0; k < ncontacts; k++) {
    const double q = p[k] / a;
    if (q >= 1.0) continue;    // no cap
    if (q <= 1e-6) return v;
    if (!cell.nplane(2.0 * q * dir[3 * k], 2.0 * q * dir[3 * k + 1], 2.0 * q * dir[3 * k + 2],
                     4.0 * q * q, k))
      return v;
  }
  cell.neighbors(ids);
  cell.face_vertices(fv);
  cell.vertices(xv);
  double volume = 0.0, sphere = 0.0;    // in units of a^3 and a^2
  size_t at = 0;
  for (const int id : ids) {
    const int n = fv[at];
    const int *idx = &fv[at + 1];
    at += n + 1;
    // the face's outward normal (Newell's, from the vertex order) and its distance
    double nn[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < n; i++) {
      const double *v1 = &xv[3 * idx[i]], *v2 = &xv[3 * idx[(i + 1) % n]];
      nn[0] += (v1[1] - v2[1]) * (v1[2] + v2[2]);
      nn[1] += (v1[2] - v2[2]) * (v1[0] + v2[0]);
      nn[2] += (v1[0] - v2[0]) * (v1[1] + v2[1]);
    }
    const double len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    if (len <= 0.0) continue;
    for (double &x : nn) x /= len;
    const double *v0 = &xv[3 * idx[0]];
    double q = nn[0] * v0[0] + nn[1] * v0[1] + nn[2] * v0[2];
    const double sign = (q < 0.0) ? -1.0 : 1.0;    // vertices clockwise: reverse
    q *= sign;
    for (double &x : nn) x *= sign;
    // plane coordinates about the foot q n: e1 normal to n and to the axis n leans on
    // least, e2 = n x e1
    const int k0 = (fabs(nn[0]) <= fabs(nn[1]) && fabs(nn[0]) <= fabs(nn[2])) ? 0
        : (fabs(nn[1]) <= fabs(nn[2]))                                        ? 1
                                                                              : 2;
    double e1[3] = {0.0, 0.0, 0.0};
    e1[(k0 + 1) % 3] = nn[(k0 + 2) % 3];
    e1[(k0 + 2) % 3] = -nn[(k0 + 1) % 3];
    const double l1 = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (double &x : e1) x /= l1;
    const double e2[3] = {nn[1] * e1[2] - nn[2] * e1[1], nn[2] * e1[0] - nn[0] * e1[2],
                          nn[0] * e1[1] - nn[1] * e1[0]};
    u.assign(2 * n, 0.0);
    for (int i = 0; i < n; i++) {
      const int j = (sign > 0.0) ? i : n - 1 - i;
      const double *w = &xv[3 * idx[j]];
      const double r[3] = {w[0] - q * nn[0], w[1] - q * nn[1], w[2] - q * nn[2]};
      u[2 * i] = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2];
      u[2 * i + 1] = r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2];
    }
    const double c = (q < 1.0) ? sqrt(1.0 - q * q) : 0.0;
    double omega;
    const Piece in = within_disk(u, n, q, c, omega);
    volume += q / 3.0 * in.area + (omega - in.omega) / 3.0;
    sphere += omega - in.omega;
    if (id >= 0 && id < ncontacts) d_p[id] = in.area * a * a;
  }
  v.volume = volume * a * a * a;
  v.d_a = sphere * a * a;
  return v;
}
