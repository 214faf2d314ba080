// Contact law of the sinter and sinter/wlf models, sintering off: two spheres at rest are
// placed along a prescribed overlap path (load, unload into cohesion, reload
// past the old maximum and past the fully sintered limit, separate, touch
// again) and the normal force LAMMPS computes is compared with the piecewise
// law of SPEC.md, evaluated here by brute-force bisection (not the model's
// closed forms or Newton iterations).

#include "lammps_fixture.h"

#include "atom.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace sinter_test;

namespace {

struct Law {
  double k1, kcrit, kc, phi, psi, fa, rp;
  long double k(long double dp) const
  {
    const long double dpc = phi * rp;
    if (psi == 0.0) return kcrit;
    long double kk = k1 + (kcrit - k1) * std::pow(dp / dpc, (long double) psi);
    return std::min<long double>(kk, kcrit);
  }
  long double fep(long double delta, long double dp) const { return k(dp) * (delta - dp); }

  // largest root of h on [a, b] by scanning downwards from b, then bisection
  template <class H> static long double largest_root(H h, long double a, long double b)
  {
    const int nscan = 4000;
    long double hi = b, fhi = h(b);
    if (fhi >= 0) return b;
    for (int s = 1; s <= nscan; s++) {
      const long double lo = b - (b - a) * s / nscan;
      const long double flo = h(lo);
      if (flo >= 0) {
        long double l = lo, u = hi;
        for (int it = 0; it < 200; it++) {
          const long double m = 0.5L * (l + u);
          if (h(m) >= 0)
            l = m;
          else
            u = m;
        }
        return l;
      }
      hi = lo;
      fhi = flo;
    }
    return a;
  }

  // history update of eq. 3, then the elasto-plastic force
  long double update(long double delta, long double &dp) const
  {
    const long double dpc = phi * rp;
    if (fep(delta, dp) >= k1 * delta) {
      const long double dl = largest_root(
          [&](long double x) {
            return fep(delta, x) - k1 * delta;
          },
          0.0L, dpc);
      dp = std::max(dp, dl);
    } else if (fep(delta, dp) < -kc * delta) {
      long double l = delta, u = dp;    // fep + kc delta > 0 at l, < 0 at u
      for (int it = 0; it < 200; it++) {
        const long double m = 0.5L * (l + u);
        if (fep(delta, m) + kc * delta > 0)
          l = m;
        else
          u = m;
      }
      dp = 0.5L * (l + u);
    }
    return fep(delta, dp);
  }
};

// overlap path in units of the fully sintered plastic overlap phi r_p
std::vector<double> overlap_path()
{
  const double nodes[] = {0.0, 0.5, 0.2, -0.05, 0.8, 0.3, 1.5, 0.6, -0.1, 0.4};
  std::vector<double> path;
  const int per_unit = 200;
  for (size_t s = 0; s + 1 < sizeof(nodes) / sizeof(nodes[0]); s++) {
    const int m = std::max(1, static_cast<int>(std::fabs(nodes[s + 1] - nodes[s]) * per_unit));
    for (int i = 1; i <= m; i++) path.push_back(nodes[s] + (nodes[s + 1] - nodes[s]) * i / m);
  }
  return path;
}

class ContactLaw : public ::testing::TestWithParam<double> {};

TEST_P(ContactLaw, ForceFollowsPiecewiseLaw)
{
  const double psi = GetParam();
  const double radius = 1.0;    // r_p = 2 R_eff = radius for equal spheres
  Law law{1.0e3, 1.0e4, 5.0e2, 0.2, psi, 1.0, radius};
  const double dpc = law.phi * law.rp;

  // sinter, and sinter/wlf with sintering off (no temperature needed): the same law
  for (const std::string wlf : {std::string(), WLF_PACKING}) {
    auto *lmp = open_lammps();
    cmds(lmp, closed_box("-3 5 -3 3 -3 3"));
    cmds(lmp,
         {"create_atoms 1 single 0 0 0", "create_atoms 1 single 2 0 0", "set type 1 diameter 2.0",
          "set type 1 density 1.0", "velocity all set 0 0 0", "pair_style granular",
          "pair_coeff * * " +
              sinter_model(law.k1, 0.0, law.kcrit, law.kc, law.phi, psi, law.fa, "NULL", 1.0, wlf),
          "neighbor 1.0 bin", "neigh_modify every 1 delay 0 check yes", "timestep 1e-6",
          "thermo 1"});

    long double dp_ref = 0.0L;
    double max_err = 0.0, fscale = law.k1 * dpc;
    int nbranch_coh = 0, nbranch_load = 0, nfull = 0;
    for (double s : overlap_path()) {
      const double delta = s * dpc;
      cmd(lmp, "set atom 2 x " + num(2.0 * radius - delta));
      cmd(lmp, "run 1 post no");
      const double fn = -gather(lmp, "f", 3)[0];    // repulsive > 0 pushes atom 1 to -x

      double fref = 0.0;
      if (delta > 0.0) {
        const long double before = dp_ref;
        fref = static_cast<double>(law.update(delta, dp_ref)) - law.fa;
        if (dp_ref < before) nbranch_coh++;
        if (dp_ref > before) nbranch_load++;
        if (dp_ref >= dpc * (1 - 1e-12)) nfull++;
      } else {
        dp_ref = 0.0L;    // contact broken: history cleared
      }
      const double err = std::fabs(fn - fref) / std::max(std::fabs(fref), 1e-3 * fscale);
      max_err = std::max(max_err, err);
      ASSERT_LT(err, 1e-6) << (wlf.empty() ? "sinter" : "sinter/wlf") << " psi " << psi
                           << " delta/dpc " << s << " force " << fn << " expected " << fref;
    }
    report(std::string(wlf.empty() ? "sinter" : "sinter/wlf") + " psi " + std::to_string(psi) +
               ": max relative force error",
           max_err);
    // the path went through all branches of Figure 1
    EXPECT_GT(nbranch_load, 10);
    EXPECT_GT(nbranch_coh, 10);
    if (psi > 0.0) EXPECT_GT(nfull, 10);
    delete lmp;
  }
}

// psi = 1, 1/2, 0 have closed forms in the model; 0.7 and 2 take its Newton
// iterations (psi > 1: loading stays elastic until the virgin-line root appears)
INSTANTIATE_TEST_SUITE_P(Psi, ContactLaw, ::testing::Values(1.0, 0.5, 0.0, 0.7, 2.0),
                         [](const ::testing::TestParamInfo<double> &p) {
                           std::string name = "psi_" + std::to_string(p.param);
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

}    // namespace
