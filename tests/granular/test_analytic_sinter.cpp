/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS Development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

// Closed-form ("analytic") reference solutions for the sintering contacts
// (normal models sinter and sinter/wlf), for the DEM verification tests 12
// and 13.  As in test_analytic_models.cpp, a model is selected by the YAML
// key 'analytic_model' and reads its parameters from the 'variables' block.
// The laws are those of the sinter page of the manual:
//
//   f_ep = k(delta_p) (delta - delta_p),
//   k(delta_p) = min(k1 + (kcrit - k1) (delta_p / (phi r_p))^psi, kcrit),
//   d delta_p / dt = f_ep r_p / (n f_a tau_s) (r_p / delta_p)^(n-1),
//   normal force f_n = f_ep - f_a (+ damping), r_p = 2 R_eff.
//
// Sintering is slow against the collision time, so one state at the end of a
// segment says little: the YAML case records the history of the contact with
//
//   fix sample all vector N <columns>
//
// and the model compares every row of that fix with the closed form.  The
// columns each model expects are listed with it.  All errors are relative
// (to the quantity, or to the force or overlap scale where it crosses zero)
// and compared with analytic_tol; with the driver's -s option the largest
// error of each check is printed.

#include "test_analytic_sinter.h"

#include "test_main.h"

#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// a numeric variable of the YAML case; a missing or non-numeric one is a failure
double var(const TestConfig &cfg, const std::string &name)
{
    for (const auto &v : cfg.variables)
        if (v.first == name) {
            try {
                return std::stod(v.second);
            } catch (std::exception &) {
                break;
            }
        }
    ADD_FAILURE() << cfg.analytic_model << ": variable '" << name << "' is not a number";
    return 0.0;
}

bool has_var(const TestConfig &cfg, const std::string &name)
{
    for (const auto &v : cfg.variables)
        if (v.first == name) return true;
    return false;
}

// the rows of fix vector "sample" (empty, with a failure, if it is not there
// or has fewer than ncols columns)
std::vector<std::vector<double>> samples(const TestConfig &cfg, LAMMPS *lmp, int ncols)
{
    std::vector<std::vector<double>> rows;
    Fix *fix = lmp->modify->get_fix_by_id("sample");
    if (!fix || !fix->array_flag || fix->size_array_cols < ncols) {
        ADD_FAILURE() << cfg.analytic_model << ": needs 'fix sample all vector N' with " << ncols
                      << " columns";
        return rows;
    }
    for (int i = 0; i < fix->size_array_rows; ++i) {
        std::vector<double> row(ncols);
        for (int j = 0; j < ncols; ++j)
            row[j] = fix->compute_array(i, j);
        rows.push_back(row);
    }
    return rows;
}

// largest error of a check, printed with -s
struct MaxError {
    std::string what;
    double max = 0.0;
    void add(double err) { max = std::max(max, err); }
    ~MaxError()
    {
        if (print_stats) std::cerr << what << ": max error " << max << std::endl;
    }
};

double relerr(double expected, double actual)
{
    return std::fabs(actual - expected) / std::max(std::fabs(expected), 1.0e-300);
}

// the stiffness law of the sinter models
struct Stiffness {
    double k1, kcrit, dpc, psi;
    [[nodiscard]] double operator()(double dp) const
    {
        if (psi == 0.0) return kcrit;
        return std::min(k1 + (kcrit - k1) * std::pow(dp / dpc, psi), kcrit);
    }
};

// ---------------------------------------------------------------------------
// sinter_free_pair: two equal spheres (variable radius, so r_p = radius) at
// rest, placed at the elastic overlap f_a / k1, sintering freely.  With f_ep =
// f_a the plastic overlap grows as
//   delta_p / r_p = (t / tau)^(1/n)
// and the pair stays at the elastic overlap of the adhesion force,
//   delta - delta_p = f_a / k(delta_p),
// so that its neck radius (the lens of two spheres of radius r) is
//   x^2 = r delta - delta^2 / 4,  delta = r (t / tau)^(1/n) + f_a / k,
// Frenkel's x / r = sqrt(t / tau) for n = 1 with the elastic and lens terms.
// tau = tau_s, or for sinter/wlf (variables T_ref, C1, C2 and the two atoms'
// temperatures T1, T2) tau = tau_s a_T at the contact temperature T = (T1 + T2)/2:
//   log10 a_T = -C1 (T - T_ref) / (C2 + T - T_ref).
// fix sample columns: time, delta_p / r_p of the contact (compute neck/radius
// [4]), delta from the atoms' positions, neck radius (compute neck/radius [1]).
// Rows from t >= t_from on, while delta_p < phi r_p, are compared; at least 10.
// The damping force of the slow approach, gamma d(delta)/dt, takes from f_ep;
// with d(delta)/dt <= d(delta_p)/dt the relative error of each check is at
// most gamma (d delta_p / dt) / f_a at t_from (tests/granular/README.md).

void free_pair(const TestConfig &cfg, LAMMPS *lmp)
{
    const double rp = var(cfg, "radius"), fa = var(cfg, "fa"), n = var(cfg, "nsint");
    const double phi = var(cfg, "phi"), t_from = var(cfg, "t_from");
    const Stiffness k{var(cfg, "k1"), var(cfg, "kcrit"), phi * rp, var(cfg, "psi")};
    double tau = var(cfg, "tau_s");
    if (has_var(cfg, "T_ref")) {
        const double dT = 0.5 * (var(cfg, "T1") + var(cfg, "T2")) - var(cfg, "T_ref");
        const double C1 = var(cfg, "C1"), C2 = var(cfg, "C2");
        ASSERT_GT(C2 + dT, 0.0) << "sinter_free_pair: no sintering at or below T_ref - C2";
        tau *= std::pow(10.0, -C1 * dT / (C2 + dT));
    }

    MaxError edp{"sinter_free_pair delta_p / r_p vs (t/tau)^(1/n)"};
    MaxError eel{"sinter_free_pair delta - delta_p vs f_a / k(delta_p)"};
    MaxError enk{"sinter_free_pair neck radius vs Frenkel (lens)"};
    int compared = 0;
    for (const auto &row : samples(cfg, lmp, 4)) {
        const double t = row[0], dp = row[1] * rp, delta = row[2], neck = row[3];
        const double expected = std::pow(t / tau, 1.0 / n);
        if (t < t_from || expected >= phi) continue;
        const double delta_ref = rp * expected + fa / k(rp * expected);
        const double neck_ref  = std::sqrt(rp * delta_ref - 0.25 * delta_ref * delta_ref);
        edp.add(relerr(expected, dp / rp));
        eel.add(relerr(fa / k(dp), delta - dp));
        enk.add(relerr(neck_ref, neck));
        EXPECT_LE(relerr(expected, dp / rp), cfg.analytic_tol)
            << "sinter_free_pair: delta_p / r_p = " << dp / rp << " at t = " << t << ", expected "
            << expected;
        EXPECT_LE(relerr(fa / k(dp), delta - dp), cfg.analytic_tol)
            << "sinter_free_pair: elastic overlap " << delta - dp << " at t = " << t
            << ", expected f_a / k = " << fa / k(dp);
        EXPECT_LE(relerr(neck_ref, neck), cfg.analytic_tol)
            << "sinter_free_pair: neck radius " << neck << " at t = " << t << ", expected "
            << neck_ref;
        ++compared;
    }
    EXPECT_GE(compared, 10) << "sinter_free_pair: too few samples compared";
}

// ---------------------------------------------------------------------------
// sinter_wall_mirror: a free pair of spheres (atoms 1, 2) and a sphere on a flat
// fix wall/gran plane (atom 3), far apart, all of radius r, the wall with the
// pair's law and twice its velocity damping.  The wall is a mirror plane: the
// sphere and its image are the pair, so at all times
//   delta_wall = delta_pair / 2,  delta_p,wall = delta_p,pair / 2,
//   neck radius of the wall contact = neck radius of the pair.
// fix sample columns: time, delta_p / r_p of the pair (compute neck/radius [4]),
// delta of the pair, delta_p of the wall contact (fix wall/gran contacts column
// 9), delta of the wall contact, neck radius of the pair (compute neck/radius
// [1]), neck radius of the wall contact (column 11).  Rows with t > 0, at least 10.
// The identity is exact; the two runs differ by rounding only.

void wall_mirror(const TestConfig &cfg, LAMMPS *lmp)
{
    const double rp = var(cfg, "radius");
    MaxError edp{"sinter_wall_mirror delta_p"}, edl{"sinter_wall_mirror delta"};
    MaxError enk{"sinter_wall_mirror neck radius"};
    const auto rows = samples(cfg, lmp, 7);
    ASSERT_FALSE(rows.empty());
    EXPECT_GT(rows.back()[1], 0.0) << "sinter_wall_mirror: the pair must sinter";
    int compared = 0;
    for (const auto &row : rows) {
        if (row[0] <= 0.0) continue;
        const double dp_pair = row[1] * rp, d_pair = row[2], dp_wall = row[3], d_wall = row[4];
        edp.add(relerr(0.5 * dp_pair, dp_wall));
        edl.add(relerr(0.5 * d_pair, d_wall));
        enk.add(relerr(row[5], row[6]));
        EXPECT_LE(relerr(0.5 * dp_pair, dp_wall), cfg.analytic_tol)
            << "sinter_wall_mirror: delta_p of the wall " << dp_wall << " at t = " << row[0]
            << ", half the pair's: " << 0.5 * dp_pair;
        EXPECT_LE(relerr(0.5 * d_pair, d_wall), cfg.analytic_tol)
            << "sinter_wall_mirror: overlap of the wall " << d_wall << " at t = " << row[0]
            << ", half the pair's: " << 0.5 * d_pair;
        EXPECT_LE(relerr(row[5], row[6]), cfg.analytic_tol)
            << "sinter_wall_mirror: neck radius of the wall " << row[6] << " at t = " << row[0]
            << ", the pair's: " << row[5];
        ++compared;
    }
    EXPECT_GE(compared, 10) << "sinter_wall_mirror: too few samples compared";
}

// ---------------------------------------------------------------------------
// sinter_luding_cycle: two spheres of radius r (r_p = r), sintering off (tau_s
// NULL), no damping, one held and one moved so that the overlap follows a
// prescribed path.  At each step the plastic overlap is updated first, then
// f_n = k(delta_p) (delta - delta_p) - f_a (Luding 2008):
//   loading   (f_ep >= k1 delta):      delta_p <- max(delta_p, delta_p^load(delta)),
//   cohesive  (f_ep < -kc delta):      delta_p <- root of k(delta_p)(delta - delta_p) = -kc delta,
//   otherwise (unloading/reloading):   delta_p unchanged;
// delta <= 0: the contact breaks, delta_p = 0, f_n = 0.  Closed forms, for
// psi = 1 (yield overlap delta_y = k1 phi r_p / (kcrit - k1)):
//   delta_p^load = min(max(delta - delta_y, 0), phi r_p),
//   cohesive root of (k1 + a p)(delta - p) = -kc delta, a = (kcrit - k1) / (phi r_p);
// for psi = 0 (k = kcrit): delta_p^load = min((kcrit - k1) delta / kcrit, phi r_p),
//   cohesive root (kcrit + kc) delta / kcrit.
// fix sample columns (every step): delta from the positions, the normal force
// on the held atom (-f_x of atom 1 for a pair along x), delta_p / r_p of the
// contact (compute neck/radius [4], 0 without contact).  Errors relative to
// the force scale k1 phi r_p and the overlap scale phi r_p.  The path must
// visit every branch: loading with yield, cohesion, the fully sintered limit,
// breaking.

struct LudingLaw {
    double k1, kcrit, kc, dpc, psi;

    [[nodiscard]] double k(double dp) const { return Stiffness{k1, kcrit, dpc, psi}(dp); }
    [[nodiscard]] double load(double delta) const
    {
        if (psi == 0.0) return std::min((kcrit - k1) * delta / kcrit, dpc);
        if (kcrit == k1) return 0.0;
        const double delta_y = k1 * dpc / (kcrit - k1);
        return std::min(std::max(delta - delta_y, 0.0), dpc);
    }
    [[nodiscard]] double cohesive(double delta) const
    {
        const double a  = (psi == 0.0) ? 0.0 : (kcrit - k1) / dpc;
        const double k0 = (psi == 0.0) ? kcrit : k1;
        if (a == 0.0) return (k0 + kc) * delta / k0;
        // a p^2 + b p + c = 0, c < 0: the positive root, without cancellation
        const double b = k0 - a * delta, c = -(k0 + kc) * delta;
        const double s = std::sqrt(b * b - 4.0 * a * c);
        return (b <= 0.0) ? (-b + s) / (2.0 * a) : -2.0 * c / (b + s);
    }
    // history update, then the elasto-plastic force
    double update(double delta, double &dp) const
    {
        const double fep = k(dp) * (delta - dp);
        if (fep >= k1 * delta)
            dp = std::max(dp, load(delta));
        else if (fep < -kc * delta)
            dp = cohesive(delta);
        return k(dp) * (delta - dp);
    }
};

void luding_cycle(const TestConfig &cfg, LAMMPS *lmp)
{
    const double rp = var(cfg, "radius"), fa = var(cfg, "fa"), psi = var(cfg, "psi");
    ASSERT_TRUE(psi == 0.0 || psi == 1.0) << "sinter_luding_cycle: closed forms for psi = 0 and 1";
    const LudingLaw law{var(cfg, "k1"), var(cfg, "kcrit"), var(cfg, "kc"), var(cfg, "phi") * rp,
                        psi};
    const double fscale = law.k1 * law.dpc;

    MaxError ef{"sinter_luding_cycle force"}, edp{"sinter_luding_cycle delta_p"};
    double dp     = 0.0;
    bool touching = false;
    int nload = 0, ncoh = 0, nfull = 0, nbreak = 0, nrows = 0;
    for (const auto &row : samples(cfg, lmp, 3)) {
        const double delta = row[0], fn = row[1], dp_lmp = row[2] * rp;
        double fref = 0.0;
        if (delta > 0.0) {
            const double before = dp;
            fref                = law.update(delta, dp) - fa;
            if (dp > before) ++nload;
            if (dp < before) ++ncoh;
            if (dp >= law.dpc) ++nfull;
            touching = true;
        } else {
            if (touching) ++nbreak;
            touching = false;
            dp       = 0.0;
        }
        ef.add(std::fabs(fn - fref) / fscale);
        edp.add(std::fabs(dp_lmp - dp) / law.dpc);
        EXPECT_LE(std::fabs(fn - fref) / fscale, cfg.analytic_tol)
            << "sinter_luding_cycle: force " << fn << " at delta = " << delta << ", expected "
            << fref;
        EXPECT_LE(std::fabs(dp_lmp - dp) / law.dpc, cfg.analytic_tol)
            << "sinter_luding_cycle: delta_p " << dp_lmp << " at delta = " << delta << ", expected "
            << dp;
        ++nrows;
    }
    EXPECT_GT(nload, 10) << "sinter_luding_cycle: the path must load plastically";
    EXPECT_GT(ncoh, 10) << "sinter_luding_cycle: the path must enter the cohesive branch";
    EXPECT_GT(nfull, 10) << "sinter_luding_cycle: the path must sinter fully";
    EXPECT_GE(nbreak, 2) << "sinter_luding_cycle: the path must break the contact twice";
    if (print_stats)
        std::cerr << "sinter_luding_cycle: " << nrows << " steps, " << nload << " loading, " << ncoh
                  << " cohesive, " << nfull << " fully sintered, " << nbreak << " breaks"
                  << std::endl;
}

} // namespace

bool check_analytic_sinter(const TestConfig &cfg, LAMMPS *lmp)
{
    if (cfg.analytic_model == "sinter_free_pair")
        free_pair(cfg, lmp);
    else if (cfg.analytic_model == "sinter_wall_mirror")
        wall_mirror(cfg, lmp);
    else if (cfg.analytic_model == "sinter_luding_cycle")
        luding_cycle(cfg, lmp);
    else
        return false;
    return true;
}
