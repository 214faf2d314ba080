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

#ifdef FIX_CLASS
// clang-format off
FixStyle(sinter/grow,FixSinterGrow);
// clang-format on
#else

#ifndef LMP_FIX_SINTER_GROW_H
#define LMP_FIX_SINTER_GROW_H

#include "fix.h"
#include "sinter_root_finder.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

/* Radius growth at constant volume (doc/fix_sinter_grow.rst): each step the
   radius a of a particle is the root of
     4/3 pi a^3 - sum of the caps its contacts cut off
                + sum of the volumes that two caps share = 4/3 pi a0^3,
   a0 its radius when the fix was defined (kept in restart files); the caps of
   pair contacts are cut by the plane of the neck circle, those of wall contacts
   (fix wall/gran ... contacts) by the wall. Mass is unchanged. */

class FixSinterGrow : public Fix {
 public:
  FixSinterGrow(class LAMMPS *, int, char **);
  ~FixSinterGrow() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup_pre_force(int) override;
  void post_integrate() override;
  void pre_force(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  double memory_usage() override;

  static constexpr int MAX_CONTACTS = 64;    // per atom

  // the radius a >= a0 at which the sphere less the caps its contacts cut off, plus the
  // volume each two caps share, has the volume 4/3 pi a0^3 (fix_sinter_grow_caps.cpp):
  // contacts at centre distances d[k] with spheres of radii rj[k] (rj < 0: a plane at
  // distance d[k]) in the directions dir[3k..3k+2] (unit vectors; nullptr: caps alone)
  // all: where three caps overlap pairwise, the volume to every order (exact_volume)
  static SinterRoot::Root conserved_radius(double a0, double a, int ncontacts, const double *d,
                                           const double *rj, const double *dir, bool all = false);
  // the part of a ball of radius a beyond two planes n1.x = p1 and n2.x = p2 (|p| < a,
  // n1.n2 = cos_angle), with its derivatives in a (planes fixed), p1 and p2
  struct DoubleCap {
    double volume, d_a, d_p1, d_p2;
  };
  static DoubleCap double_cap(double a, double p1, double p2, double cos_angle);
  // the ball of radius a within the planes dir[3k..].x <= p[k] (k < ncontacts): the volume
  // to every order (fix_sinter_grow_exact.cpp), dV/da at fixed planes and dV/dp[k] in
  // d_p; volume < 0 where a plane passes through or beyond the centre
  struct ExactVolume {
    double volume, d_a;
  };
  static ExactVolume exact_volume(double a, int ncontacts, const double *p, const double *dir,
                                  double *d_p);

  // the volume rule (keyword volume N, fix_sinter_grow_volume.cpp): of each atom, owned
  // and ghost, V0 / V_cell in the radical Voronoi tessellation of the last check (every
  // N steps) over that of a full atom (keyword full), -1 outside the group; nullptr
  // without the rule. A sinter contact stops sintering once one of its atoms reaches 1.
  const double *local_solid_fraction() const;

 private:
  std::string id_store;
  class FixStoreAtom *store;            // a0 of each atom (migrates, restart)
  std::vector<std::string> wall_ids;    // fix wall/gran (with contacts) of the walls
  std::vector<class Fix *> walls;
  class NeighList *list;
  double **xbuild, *rbuild;              // positions and radii at the last build
  std::vector<int> ncontact;             // contacts of each owned atom
  std::vector<double> cdist, cradius;    // their distances and other radii (-1: wall)
  std::vector<double> cdir;              // and the unit vectors to them
  int nmax;
  bigint nforced;         // rebuilds forced by growth
  bigint natoms0;         // atoms when the fix was defined
  bigint nroot_failed;    // radii whose root did not converge
  void grow_local();
  void record_build();
  void find_contacts();

  int volume_every;        // steps between the volume rule's checks (0: no rule)
  double full_fraction;    // V0 / V_cell of a full atom (keyword full, default 1)
  std::string id_fraction;
  class FixStoreAtom *fraction;       // V0 / V_cell per atom (ghosts too)
  std::vector<double> cell_volume;    // of the owned atoms, at the last check
  std::vector<int> cell_inside;       // their cells lie inside their spheres
  int comm_fraction;                  // forward comm of the fractions, not of the radii
  double fraction_max, full_share;    // largest V0 / V_cell, share of atoms with >= 1
  int checked;                        // fractions known (a check or a restart file)
  int full_given;                     // keyword full given
  bigint ncells_empty;                // atoms without a cell, summed over checks
  int shared;           // keyword shared: 0 no, 1 yes (pairs of caps), 2 all (every order)
  double relax_time;    // keyword relax: time constant of the radius' approach to its root
  void add_volume_rule();
  void init_volume_rule();
  void compute_cells();
  void check_volume();
};

}    // namespace LAMMPS_NS

#endif
#endif
