// The material volume of a packing, as examples/layer/layer.lmp composes it: the sum
// of the sphere volumes minus the lens each pair contact shares (compute neck/radius,
// vector element 6) minus the cap each wall contact cuts off (from the contact points
// of fix wall/gran ... contacts). Checked against
// - two overlapping spheres, equal and unequal, from a grazing contact to one sphere
//   inside the other: the textbook lens volume;
// - a sphere on a wall: the cap pi h^2 (3 R - h) / 3;
// - a sintered packing whose radii grow at constant volume (fix sinter/grow): its
//   material volume is the sum of 4/3 pi a0^3, an independent check of the two (the
//   fix cuts its caps by the plane of the neck circle, the compute sums lenses).
// - the part of a ball beyond two planes, which two caps of a growing particle share
//   (fix sinter/grow adds it back): the closed forms of a wedge, of half a cap and of
//   parallel planes, its derivatives against central differences, and a sphere grown
//   in a cube of six walls past the cube's edges against the volume of the sphere
//   within the cube (an integral of the disk within the square);
// - three mutually overlapping spheres held in place whose caps overlap, and two on a
//   wall whose wall and neck caps overlap: their radii keep the volume with the shared
//   part added back (by slices of the ball), and not without it.
// The 2-rank and periodic-image cases are in test_parallel.cpp.

#include "lammps_fixture.h"

#include "compute.h"
#include "fix_sinter_grow.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

const std::string LAW = "sinter 100 5 1000 50 0.3 1 1 20 1 damping velocity "
                        "tangential linear_history 40 0.5 0.5";

// layer.lmp's wall caps for the wall fix WALL (with the contacts keyword): the height
// h = R - distance d to the contact point where the fix reports a contact and d < R
// (a sinter contact may hold beyond touching); and the sums of the sphere volumes and
// of the caps
std::vector<std::string> material_volume(const std::string &wall)
{
  const std::string f = "f_" + wall;
  return {"variable vol atom 4/3*PI*radius^3",
          "variable wall_d atom sqrt((x-" + f + "[5])^2+(y-" + f + "[6])^2+(z-" + f + "[7])^2)",
          "variable wall_h atom " + f + "[1]*ternary(v_wall_d<radius,radius-v_wall_d,0)",
          "variable wall_cap atom PI*v_wall_h^2*(3*radius-v_wall_h)/3",
          "compute vsum all reduce sum v_vol v_wall_cap",
          "variable material equal c_vsum[1]-c_neck[6]-c_vsum[2]",
          "thermo_style custom step c_neck[*] c_vsum[*]"};
}

// the integral of f over [lo, hi]: 8-point Gauss-Legendre on PIECES equal pieces
template <class F> double gauss_legendre(F f, double lo, double hi, int pieces)
{
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363},
                      w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                              0.1012285362903763};
  double v = 0.0;
  for (int p = 0; p < pieces; p++) {
    const double a = lo + (hi - lo) * p / pieces, b = lo + (hi - lo) * (p + 1) / pieces;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int q = 0; q < 4; q++) v += half * w[q] * (f(mid - half * x[q]) + f(mid + half * x[q]));
  }
  return v;
}

// the volume of the ball of radius a centred in the cube [-1, 1]^3, for sqrt 2 < a <
// sqrt 3 (past the edges, not the corners): the integral over z of the area of the
// disk of radius rho = sqrt(a^2 - z^2) within the square, the whole square where rho
// >= sqrt 2, else the disk less its four segments beyond the sides (400 pieces)
double ball_in_cube(double a)
{
  auto area = [a](double z) {
    const double r2 = a * a - z * z, r = sqrt(r2);
    if (r2 >= 2.0) return 4.0;
    return M_PI * r2 - 4.0 * (r2 * acos(1.0 / r) - sqrt(r2 - 1.0));
  };
  const double zk = sqrt(a * a - 2.0);    // the disk fills the square for |z| < zk
  return 2.0 * zk * 4.0 + 2.0 * gauss_legendre(area, zk, 1.0, 400);
}

// the part of the ball of radius a beyond the planes n1.x = p1 and n2.x = p2
// (n1.n2 = cos_angle), by slices normal to n1: at n1.x = s the disk of radius
// sqrt(a^2 - s^2) beyond the chord where plane 2 cuts it, at distance q = (p2 - s cos) /
// sin from the disk's centre (2000 pieces)
double ball_beyond_two_planes(double a, double p1, double p2, double cos_angle)
{
  const double sin_angle = sqrt(1.0 - cos_angle * cos_angle);
  auto segment = [&](double s) {
    const double r2 = std::max(0.0, a * a - s * s), r = sqrt(r2);
    const double q = (p2 - s * cos_angle) / sin_angle;
    if (q >= r) return 0.0;
    if (q <= -r) return M_PI * r2;
    return r2 * acos(q / r) - q * sqrt(r2 - q * q);
  };
  return gauss_legendre(segment, p1, a, 2000);
}

// the ball of radius a within the box [x0, x1] x [y0, y1] x [z0, z1] (about the centre),
// by slices in z of the disk within the rectangle, each by slices in x of its chords within
// [y0, y1]; both integrals split where their integrands have kinks and taken in the
// angle (x = r sin t), so that Gauss-Legendre converges fast
double ball_in_box(double a, const double *lo, const double *hi)
{
  auto split = [](double lo_, double hi_, std::vector<double> cuts, auto f) {
    cuts.push_back(lo_);
    cuts.push_back(hi_);
    std::sort(cuts.begin(), cuts.end());
    double v = 0.0;
    for (size_t k = 0; k + 1 < cuts.size(); k++) {
      const double u = std::max(cuts[k], lo_), w = std::min(cuts[k + 1], hi_);
      if (w > u) v += gauss_legendre(f, u, w, 256);
    }
    return v;
  };
  // the disk of radius r within the rectangle, in the angle t of x = r sin t
  auto disk_area = [&](double r) {
    if (r <= 0.0) return 0.0;
    auto chord = [&](double t) {
      const double sy = r * cos(t);
      return std::max(0.0, std::min(hi[1], sy) - std::max(lo[1], -sy)) * r * cos(t);
    };
    std::vector<double> cuts;
    for (double y : {lo[1], hi[1]})
      if (std::fabs(y) < r) {
        const double t = acos(std::fabs(y) / r);
        cuts.push_back(t);
        cuts.push_back(-t);
      }
    const double t0 = asin(std::max(-1.0, std::min(1.0, lo[0] / r)));
    const double t1 = asin(std::max(-1.0, std::min(1.0, hi[0] / r)));
    return split(t0, t1, cuts, chord);
  };
  auto slice = [&](double t) { return disk_area(a * cos(t)) * a * cos(t); };
  std::vector<double> cuts;
  for (double x : {lo[0], hi[0], 0.0})
    for (double y : {lo[1], hi[1], 0.0}) {
      const double r = sqrt(x * x + y * y);
      if (r < a && r > 0.0) {
        cuts.push_back(acos(r / a));
        cuts.push_back(-acos(r / a));
      }
    }
  const double t0 = asin(std::max(-1.0, std::min(1.0, lo[2] / a)));
  const double t1 = asin(std::max(-1.0, std::min(1.0, hi[2] / a)));
  return split(t0, t1, cuts, slice);
}

// two spheres (radii r1, r2, centre distance d along x) in a closed box, evaluated
// at run 0; optionally on a wall z = zwall with contacts
LAMMPS_NS::LAMMPS *two_spheres(double r1, double r2, double d, const std::string &wall = "")
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-4 6 -4 4 -4 4"));
  cmds(lmp,
       {"create_atoms 1 single 0 0 0", "create_atoms 1 single " + num(d) + " 0 0",
        "set atom 1 diameter " + num(2 * r1), "set atom 2 diameter " + num(2 * r2),
        "set group all density 1.0", "pair_style granular", "pair_coeff * * " + LAW,
        "neighbor 0.5 bin", "fix 1 all nve/sphere", "timestep 0.005",
        "compute neck all neck/radius"});
  if (!wall.empty())
    cmd(lmp, "fix base all wall/gran granular " + LAW + " zplane " + wall + " NULL contacts");
  else
    cmd(lmp, "fix base all wall/gran granular " + LAW + " zplane -3.9 NULL contacts");
  cmds(lmp, material_volume("base"));
  cmd(lmp, "run 0 post no");
  return lmp;
}

}    // namespace

// the lens volume against the closed form, and the union of the two spheres
TEST(NeckVolume, TwoSpheresShareTheClosedFormLens)
{
  struct Case {
    double r1, r2, d;
  };
  double worst = 0.0;
  for (const Case &c : {Case{1, 1, 1.999}, Case{1, 1, 1.6}, Case{1, 1, 1.0}, Case{1, 0.6, 1.599},
                        Case{1, 0.6, 1.3}, Case{0.6, 1, 0.8}, Case{1, 0.6, 0.45}}) {
    auto *lmp = two_spheres(c.r1, c.r2, c.d);
    const double lens = lens_volume_closed(c.r1, c.r2, c.d);
    const double got = eval(lmp, "c_neck[6]");
    worst = std::max(worst, std::fabs(got / lens - 1.0));
    EXPECT_NEAR(got, lens, 1e-12 * lens) << c.r1 << " " << c.r2 << " " << c.d;
    EXPECT_EQ(eval(lmp, "c_neck[3]"), 1.0);
    const double spheres = 4.0 / 3.0 * M_PI * (pow(c.r1, 3) + pow(c.r2, 3));
    EXPECT_NEAR(eval(lmp, "v_material"), spheres - lens, 1e-12 * spheres);
    delete lmp;
  }
  report("two spheres: max relative deviation of the lens volume from the closed form", worst);

  // one sphere inside the other: they share the smaller one; apart: nothing
  auto *lmp = two_spheres(1.0, 0.6, 0.3);
  EXPECT_NEAR(eval(lmp, "c_neck[6]"), 4.0 / 3.0 * M_PI * 0.216, 1e-14);
  EXPECT_NEAR(eval(lmp, "v_material"), 4.0 / 3.0 * M_PI, 1e-14);
  delete lmp;
  lmp = two_spheres(1.0, 0.6, 1.7);
  EXPECT_EQ(eval(lmp, "c_neck[6]"), 0.0);
  EXPECT_EQ(eval(lmp, "c_neck[3]"), 0.0);
  delete lmp;
}

// the summed lens volume is extensive (thermo_modify norm yes divides it by the number
// of atoms), the other elements intensive
TEST(NeckVolume, LensVolumeIsExtensive)
{
  auto *lmp = two_spheres(1.0, 1.0, 1.6);
  auto *neck = lmp->modify->get_compute_by_id("neck");
  ASSERT_NE(neck, nullptr);
  EXPECT_EQ(neck->size_vector, 6);
  EXPECT_EQ(neck->extscalar, 0);
  EXPECT_EQ(neck->extvector, -1);
  for (int k = 0; k < 5; k++) EXPECT_EQ(neck->extlist[k], 0) << k;
  EXPECT_EQ(neck->extlist[5], 1);
  delete lmp;
}

// a sphere on a wall loses the cap the wall cuts off; two spheres on it, their lens too
TEST(NeckVolume, SphereOnWallLosesTheCap)
{
  for (double h : {0.001, 0.05, 0.3}) {
    auto *lmp = two_spheres(1.0, 0.6, 3.0, num(-(1.0 - h)));
    EXPECT_EQ(eval(lmp, "c_neck[6]"), 0.0);
    EXPECT_NEAR(eval(lmp, "c_vsum[2]"), cap_volume(1.0, h), 1e-12 * cap_volume(1.0, h)) << h;
    delete lmp;
  }
  // two equal spheres touching each other, both on the wall z = -0.9 (caps of h = 0.1)
  auto *lmp = two_spheres(1.0, 1.0, 1.8, "-0.9");
  const double expected = 8.0 / 3.0 * M_PI - lens_volume_closed(1, 1, 1.8) - 2 * cap_volume(1, 0.1);
  EXPECT_NEAR(eval(lmp, "v_material"), expected, 1e-12 * expected);
  delete lmp;
}

// fix sinter/grow keeps each particle's volume, 4/3 pi a^3 minus the caps its pair
// contacts cut by the plane of the neck circle and its wall contacts cut: so the
// packing's material volume is the sum of 4/3 pi a0^3. While it sinters, each radius
// is solved with the neighbours' radii of the last step (off by one step's growth);
// with the positions then held (no time integration) the radii settle and the two
// agree to round-off
TEST(NeckVolume, GrowingPackingKeepsItsMaterialVolume)
{
  auto *lmp = open_lammps();
  const auto p = grown_packing("on", "1 1 1", 4, 2);
  cmds(lmp, p.system);
  cmds(lmp, p.dynamics);
  cmds(lmp, material_volume("wall"));
  cmd(lmp, "run 1500 post no");
  const double natoms = static_cast<double>(lmp->atom->natoms);
  const double v0 = natoms * 4.0 / 3.0 * M_PI;    // a0 = 1
  const double sinters = std::fabs(eval(lmp, "v_material") / v0 - 1.0);
  const double spheres = eval(lmp, "c_vsum[1]") / v0 - 1.0;
  report("growing packing: |material volume / sum of 4/3 pi a0^3 - 1| while sintering", sinters);
  report("growing packing: sum of sphere volumes / sum of 4/3 pi a0^3 - 1", spheres);
  report("growing packing: lens volume / sum of 4/3 pi a0^3", eval(lmp, "c_neck[6]") / v0);
  report("growing packing: wall caps / sum of 4/3 pi a0^3", eval(lmp, "c_vsum[2]") / v0);
  EXPECT_GT(eval(lmp, "f_grow[2]"), 1.005);
  EXPECT_NEAR(eval(lmp, "f_grow[6]"), v0, 1e-14 * v0);    // the fix's conserved volume
  EXPECT_GT(eval(lmp, "c_vsum[2]"), 0.0);                 // the wall cuts caps
  EXPECT_GT(spheres, 0.01);                               // whole spheres count the overlaps twice
  EXPECT_LT(sinters, 1e-3 * spheres);
  cmds(lmp, {"unfix 1", "run 50 post no"});
  const double held = std::fabs(eval(lmp, "v_material") / v0 - 1.0);
  report("growing packing: |material volume / sum of 4/3 pi a0^3 - 1|, positions held", held);
  EXPECT_LT(held, 1e-13);
  delete lmp;
}

using LAMMPS_NS::FixSinterGrow;

// the part of a ball beyond two planes: closed forms and derivatives
TEST(SharedCaps, ClosedFormsAndDerivatives)
{
  const double ball = 4.0 / 3.0 * M_PI;
  double worst = 0.0;
  auto check = [&](double got, double expected) {
    worst = std::max(worst, std::fabs(got - expected));
    EXPECT_NEAR(got, expected, 1e-14);
  };
  // both planes through the centre: the wedge of dihedral angle pi - angle
  for (double angle : {0.3, 1.0, M_PI / 2, 2.5})
    check(FixSinterGrow::double_cap(1.0, 0.0, 0.0, cos(angle)).volume,
          ball * (M_PI - angle) / (2.0 * M_PI));
  // one through the centre, normal to the other: half of the other's cap
  for (double p : {0.1, 0.4, 0.8}) {
    check(FixSinterGrow::double_cap(1.0, 0.0, p, 0.0).volume, cap_volume(1.0, 1.0 - p) / 2);
    check(FixSinterGrow::double_cap(1.0, p, 0.0, 0.0).volume, cap_volume(1.0, 1.0 - p) / 2);
  }
  // parallel: the smaller cap; opposite, the slab -0.3 < x < 0.2; caps apart on the sphere
  check(FixSinterGrow::double_cap(1.0, 0.3, 0.6, 1.0).volume, cap_volume(1.0, 0.4));
  check(FixSinterGrow::double_cap(1.0, -0.3, -0.2, -1.0).volume,
        cap_volume(1.0, 1.3) - cap_volume(1.0, 0.8));
  EXPECT_EQ(FixSinterGrow::double_cap(1.0, 0.5, 0.5, cos(2.2)).volume, 0.0);    // 126 > 2 x 60 deg
  EXPECT_GT(FixSinterGrow::double_cap(1.0, 0.5, 0.5, cos(2.0)).volume, 0.0);    // 115 deg
  report("shared caps: max deviation from the closed forms (ball of radius 1)", worst);

  // general cases against slices of the ball (ball_beyond_two_planes)
  struct General {
    double a, p1, p2, cos_angle;
  };
  double gworst = 0.0;
  for (const General &c : {General{1.0, 0.3, 0.5, 0.4}, General{1.2, -0.2, 0.7, -0.1},
                           General{1.0, -0.4, -0.1, 0.6}, General{1.0, -0.6, -0.5, -0.7},
                           General{1.0, 0.6, 0.2, 0.999999}, General{1.0, 0.2, 0.6, -0.9999}}) {
    const double got = FixSinterGrow::double_cap(c.a, c.p1, c.p2, c.cos_angle).volume;
    const double ref = ball_beyond_two_planes(c.a, c.p1, c.p2, c.cos_angle);
    gworst = std::max(gworst, std::fabs(got - ref));
    EXPECT_NEAR(got, ref, 1e-9) << c.a << " " << c.p1 << " " << c.p2 << " " << c.cos_angle;
  }
  report("shared caps: max deviation from slices, general cases", gworst);

  // derivatives: d/da at fixed planes, d/dp1, d/dp2, against central differences
  struct Case {
    double a, p1, p2, cos_angle;
  };
  double dworst = 0.0;
  const double e = 1e-6;
  for (const Case &c :
       {Case{1.0, 0.3, 0.5, 0.4}, Case{1.2, -0.2, 0.7, -0.1}, Case{0.9, 0.6, 0.1, 0.8},
        Case{1.0, -0.4, -0.1, 0.6}, Case{1.1, 0.85, 0.2, 0.3}}) {
    auto vol = [&](double a, double p1, double p2) {
      return FixSinterGrow::double_cap(a, p1, p2, c.cos_angle).volume;
    };
    const auto w = FixSinterGrow::double_cap(c.a, c.p1, c.p2, c.cos_angle);
    EXPECT_GT(w.volume, 0.0);
    const double fd[3] = {(vol(c.a + e, c.p1, c.p2) - vol(c.a - e, c.p1, c.p2)) / (2 * e),
                          (vol(c.a, c.p1 + e, c.p2) - vol(c.a, c.p1 - e, c.p2)) / (2 * e),
                          (vol(c.a, c.p1, c.p2 + e) - vol(c.a, c.p1, c.p2 - e)) / (2 * e)};
    const double got[3] = {w.d_a, w.d_p1, w.d_p2};
    for (int k = 0; k < 3; k++) {
      dworst = std::max(dworst, std::fabs(got[k] - fd[k]));
      EXPECT_NEAR(got[k], fd[k], 1e-8) << c.a << " " << c.p1 << " " << c.p2 << " " << k;
    }
  }
  report("shared caps: max deviation of the derivatives from central differences", dworst);
}

// the volume to every order (shared all): the ball within the planes, against the
// closed forms with no plane, one, and two (the second order is exact there), against
// the box of slices (ball_in_box) where three or more caps overlap, a cube inside the
// ball, and its derivatives against central differences
TEST(ExactVolume, BallWithinPlanes)
{
  const double ball = 4.0 / 3.0 * M_PI;
  double dp[8], worst = 0.0;
  auto exact = [&](double a, std::vector<double> p, std::vector<double> n) {
    const int m = static_cast<int>(p.size());
    return FixSinterGrow::exact_volume(a, m, p.data(), n.data(), dp);
  };
  auto check = [&](double got, double expected, double tol, const std::string &what) {
    worst = std::max(worst, std::fabs(got - expected));
    EXPECT_NEAR(got, expected, tol) << what;
  };
  check(exact(1.3, {}, {}).volume, ball * 1.3 * 1.3 * 1.3, 1e-13, "no plane");
  check(exact(1.0, {0.4}, {0, 0, 1}).volume, ball - cap_volume(1.0, 0.6), 1e-14, "one plane");
  // two planes: the caps and their shared part (double_cap, checked against slices above)
  for (double c : {0.4, -0.1, 0.6, -0.7}) {
    const double s = sqrt(1.0 - c * c);
    const auto v = exact(1.0, {0.3, 0.5}, {1, 0, 0, c, s, 0});
    check(v.volume,
          ball - cap_volume(1.0, 0.7) - cap_volume(1.0, 0.5) +
              FixSinterGrow::double_cap(1.0, 0.3, 0.5, c).volume,
          1e-13, "two planes, cos " + std::to_string(c));
  }
  // boxes: six planes, the corners of some inside the ball (points beyond three planes)
  struct Box {
    double a, lo[3], hi[3];
  };
  double bworst = 0.0;
  for (const Box &b : {Box{1.75, {-0.9, -1.0, -1.05}, {1.1, 0.95, 1.2}},
                       Box{1.5, {-1, -1, -1}, {1, 1, 1}}, Box{1.2, {-0.8, -1.1, -0.7}, {0.9, 0.6, 1.3}},
                       Box{1.0, {-0.3, -2, -2}, {0.5, 0.6, 0.7}}}) {
    const auto v = exact(b.a, {-b.lo[0], b.hi[0], -b.lo[1], b.hi[1], -b.lo[2], b.hi[2]},
                         {-1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1});
    const double ref = ball_in_box(b.a, b.lo, b.hi);
    bworst = std::max(bworst, std::fabs(v.volume - ref));
    EXPECT_NEAR(v.volume, ref, 1e-10) << "box at a = " << b.a;
  }
  report("exact volume: ball within a box, against slices", bworst);
  // a cube inside the ball: the cube
  check(exact(1.8, {1, 1, 1, 1, 1, 1}, {-1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1})
            .volume,
        8.0, 1e-13, "cube inside the ball");
  report("exact volume: max deviation from the closed forms", worst);

  // derivatives: d/da at fixed planes and d/dp_k against central differences, for a
  // box and for five planes in general directions
  const std::vector<double> pk = {0.8, 0.9, 0.7, 1.0, 0.75};
  std::vector<double> nk;
  for (const double *d : {(const double[3]){1, 0.2, 0.1}, (const double[3]){-0.3, 1, 0.2},
                          (const double[3]){0.1, -0.4, -1}, (const double[3]){-1, -0.5, 0.3},
                          (const double[3]){0.2, 0.3, 1}}) {
    const double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; k++) nk.push_back(d[k] / l);
  }
  const double a = 1.15, e = 1e-6;
  double dpk[5];
  const auto v = FixSinterGrow::exact_volume(a, 5, pk.data(), nk.data(), dpk);
  auto vol = [&](double r, const std::vector<double> &p) {
    double scratch[5];
    return FixSinterGrow::exact_volume(r, 5, p.data(), nk.data(), scratch).volume;
  };
  double dworst = std::fabs(v.d_a - (vol(a + e, pk) - vol(a - e, pk)) / (2 * e));
  EXPECT_NEAR(v.d_a, (vol(a + e, pk) - vol(a - e, pk)) / (2 * e), 1e-7);
  for (int k = 0; k < 5; k++) {
    auto plus = pk, minus = pk;
    plus[k] += e;
    minus[k] -= e;
    const double fd = (vol(a, plus) - vol(a, minus)) / (2 * e);
    dworst = std::max(dworst, std::fabs(dpk[k] - fd));
    EXPECT_NEAR(dpk[k], fd, 1e-7) << "plane " << k;
  }
  report("exact volume: max deviation of the derivatives from central differences", dworst);

  // the radius that keeps the volume of a sphere in a box of six walls past some of its
  // corners (shared all) is the one whose ball within the box has that volume (slices)
  const double lo[3] = {-0.9, -1.0, -1.05}, hi[3] = {1.1, 0.95, 1.2};
  const double d[6] = {0.9, 1.1, 1.0, 0.95, 1.05, 1.2}, rj[6] = {-1, -1, -1, -1, -1, -1};
  const double dir[18] = {-1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1};
  const double target = 1.75;    // two of its corners within it, at 1.678 and 1.707
  const double a0 = std::cbrt(3.0 * ball_in_box(target, lo, hi) / (4.0 * M_PI));
  const auto all = FixSinterGrow::conserved_radius(a0, a0, 6, d, rj, dir, true);
  EXPECT_TRUE(all.converged);
  report("shared all: radius in a box past its corners - the slices' radius", all.x - target);
  EXPECT_NEAR(all.x, target, 1e-10);
  const auto pairs = FixSinterGrow::conserved_radius(a0, a0, 6, d, rj, dir, false);
  report("shared yes (pairs of caps) there: radius - the slices' radius", pairs.x - target);
  EXPECT_GT(std::fabs(pairs.x - target), 1e3 * 1e-10) << "the second order errs beyond three planes";
}

// a sphere in a cube of six walls at distance 1, grown past the edges: the radius that
// keeps its volume is that of the ball within the cube. With the caps alone (the twelve
// edges' shared volumes removed twice) their volume 4/3 pi a^3 - 6 caps peaks at a = 1.5
// (d/da = 4 pi a (3 - 2 a)), 2.5 pi: a larger volume has no radius, a smaller one a
// radius too large
TEST(SharedCaps, SphereInACubeOfWalls)
{
  const double d[6] = {1, 1, 1, 1, 1, 1}, rj[6] = {-1, -1, -1, -1, -1, -1};
  const double dir[18] = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  const double caps_peak = 4.0 / 3.0 * M_PI * 1.5 * 1.5 * 1.5 - 6.0 * cap_volume(1.5, 0.5);
  EXPECT_NEAR(caps_peak, 2.5 * M_PI, 1e-14);
  report("sphere in a cube: the largest volume of the caps alone", caps_peak);
  double worst = 0.0;
  for (double a : {1.45, 1.55, 1.7}) {
    const double a0 = cbrt(ball_in_cube(a) / (4.0 / 3.0 * M_PI));
    // the closed form of the volume against the integral
    const double edges = FixSinterGrow::double_cap(a, 1.0, 1.0, 0.0).volume;
    const double closed =
        4.0 / 3.0 * M_PI * a * a * a - 6.0 * cap_volume(a, a - 1.0) + 12.0 * edges;
    EXPECT_NEAR(closed, ball_in_cube(a), 1e-12) << a;
    const auto root = FixSinterGrow::conserved_radius(a0, a0, 6, d, rj, dir);
    ASSERT_TRUE(root.converged);
    // the volume at the root (the radius itself is as good as the volume over the
    // sphere's area left in the cube, 0.022 at a = 1.7)
    const double v0 = ball_in_cube(a);
    worst = std::max(worst, std::fabs(ball_in_cube(root.x) / v0 - 1.0));
    EXPECT_NEAR(ball_in_cube(root.x), v0, 1e-14 * v0) << a;
    EXPECT_NEAR(root.x, a, 1e-12 * a) << a;
    const auto alone = FixSinterGrow::conserved_radius(a0, a0, 6, d, rj, nullptr);
    if (v0 > caps_peak)
      EXPECT_FALSE(alone.converged) << a << ": no radius of the caps alone";
    else {
      EXPECT_TRUE(alone.converged) << a;
      EXPECT_GT(alone.x, a + 1e-3) << a;
    }
  }
  EXPECT_LT(ball_in_cube(1.45), caps_peak);
  EXPECT_GT(ball_in_cube(1.55), caps_peak);
  report("sphere in a cube: max relative deviation of the ball within the cube at the radius "
         "from the volume",
         worst);
}

// three equal spheres (a0 = 1) on an equilateral triangle of side 1.4, held in place:
// each one's two caps (half-angle acos(0.7 / a) > 30 deg) overlap, and the radii settle
// where 4/3 pi a^3 - 2 caps + the shared part (by slices of the ball) = 4/3 pi
TEST(SharedCaps, ThreeOverlappingSpheresKeepTheirVolume)
{
  for (const std::string shared : {"yes", "no"}) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-4 6 -4 4 -4 4"));
    const double s = 1.4;
    cmds(lmp,
         {"create_atoms 1 single 0 0 0", "create_atoms 1 single " + num(s) + " 0 0",
          "create_atoms 1 single " + num(s / 2) + " " + num(s * sqrt(3.0) / 2) + " 0",
          "set group all diameter 2.0", "set group all density 1.0", "pair_style granular",
          "pair_coeff * * sinter/combined 100 5 1000 50 0.3 1 1 20 1 30 3 1 damping velocity "
          "tangential linear_history 40 0.5 0.5",
          "neighbor 1.0 bin", "timestep 0.005", "fix grow all sinter/grow shared " + shared,
          "run 300 post no"});
    const auto r = gather(lmp, "radius", 1);
    const double cos60 = 0.5, p = s / 2;
    double worst = 0.0;
    for (double a : r) {
      const double v = 4.0 / 3.0 * M_PI * a * a * a - 2.0 * cap_volume(a, a - p) +
          ball_beyond_two_planes(a, p, p, cos60);
      worst = std::max(worst, std::fabs(v / (4.0 / 3.0 * M_PI) - 1.0));
    }
    // the radius from the caps alone
    double lo = 1.0, hi = 2.0;
    for (int it = 0; it < 200; it++) {
      const double a = 0.5 * (lo + hi);
      (4.0 / 3.0 * M_PI * a * a * a - 2.0 * cap_volume(a, a - p) < 4.0 / 3.0 * M_PI ? lo : hi) = a;
    }
    if (shared == "yes") {
      report("three spheres: radius a/a0", r[0]);
      report("three spheres: max relative volume error with the shared part", worst);
      report("three spheres: radius from the caps alone", lo);
      EXPECT_GT(FixSinterGrow::double_cap(r[0], p, p, cos60).volume, 1e-3);
      EXPECT_LT(worst, 1e-10);    // the slices' accuracy (2e-11 of a unit ball above)
      EXPECT_GT(lo - r[0], 1e-3);
    } else    // the control: the caps alone
      for (double a : r) EXPECT_NEAR(a, lo, 1e-14);
    delete lmp;
  }
}

// two equal spheres (a0 = 1) 1.2 apart on a wall 0.7 below their centres, held in
// place: each one's wall cap (half-angle 45.6 deg) and neck cap (53.1 deg at a = 1)
// overlap, their axes 90 deg apart: a wall and a pair contact sharing volume, through
// fix wall/gran's contact points
TEST(SharedCaps, SphereOnAWallNextToANeighbour)
{
  auto *lmp = open_lammps();
  cmds(lmp, closed_box("-4 6 -4 4 -0.7 4"));
  const double s = 1.2, zc = 0.0, wall = -0.7;
  const std::string law = "sinter/combined 100 5 1000 50 0.3 1 1 20 1 30 3 1 damping velocity "
                          "tangential linear_history 40 0.5 0.5";
  cmds(lmp,
       {"create_atoms 1 single 0 0 " + num(zc), "create_atoms 1 single " + num(s) + " 0 " + num(zc),
        "set group all diameter 2.0", "set group all density 1.0", "pair_style granular",
        "pair_coeff * * " + law, "neighbor 1.0 bin", "timestep 0.005",
        "fix base all wall/gran granular " + law + " zplane " + num(wall) + " NULL contacts",
        "fix grow all sinter/grow wall base", "run 300 post no"});
  const auto r = gather(lmp, "radius", 1);
  const double p_pair = s / 2, p_wall = zc - wall;
  double worst = 0.0;
  for (double a : r) {
    const double shared = ball_beyond_two_planes(a, p_pair, p_wall, 0.0);
    const double v = 4.0 / 3.0 * M_PI * a * a * a - cap_volume(a, a - p_pair) -
        cap_volume(a, a - p_wall) + shared;
    EXPECT_GT(shared, 1e-3);
    worst = std::max(worst, std::fabs(v / (4.0 / 3.0 * M_PI) - 1.0));
  }
  report("sphere on a wall next to a neighbour: radius a/a0", r[0]);
  report("sphere on a wall next to a neighbour: max relative volume error", worst);
  EXPECT_NEAR(r[0], r[1], 1e-14);
  EXPECT_LT(worst, 1e-10);    // the slices' accuracy
  delete lmp;
}
