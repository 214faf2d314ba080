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
   The fully sintered limit from volume (fix sinter/grow ... volume N): the
   paper sets delta_p^crit "to avoid solid volume fractions above one". With
   the particles' volumes kept by the fix, that is a per-particle criterion:
   particle i has its material V0 = 4/3 pi a0^3 and the space of its radical
   Voronoi (Laguerre) cell V_cell, whose faces between two overlapping spheres
   are the planes of their neck circles, the planes that cut the fix's caps.
   The truncated sphere lies in its cell, so V0 / V_cell <= 1 is the local
   solid fraction, and V0 = V_cell means the sphere has filled its cell: no
   pore is left to it. A contact stops sintering once one of its two atoms
   has filled its cell (the neck's growth moves both atoms' material towards
   each other, and the full one has no room), per atom rather than per
   contact because the space is the atom's. The check runs every N steps: the cells change on the
   time scale of sintering, not of a collision. The cells are voro++'s, the
   library of LAMMPS's VORONOI package.
------------------------------------------------------------------------- */

#include "fix_sinter_grow.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_atom.h"
#include "gran_sub_mod_normal_sinter.h"
#include "group.h"
#include "math_const.h"
#include "modify.h"
#include "update.h"

#include "voro++.hh"

#include <algorithm>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the fractions: a per-atom store that migrates with the atoms, reaches the
   ghosts when they are made (between checks by a forward communication) and
   is kept in restart files, so that checks happen at multiples of N only and
   a restarted or split run uses the cells of the continuous one
------------------------------------------------------------------------- */

void FixSinterGrow::add_volume_rule()
{
  id_fraction = std::string(id) + "_SINTER_GROW_FRACTION";
  fraction = dynamic_cast<FixStoreAtom *>(
      modify->add_fix(fmt::format("{} {} STORE/ATOM 1 0 1 1", id_fraction, group->names[igroup])));
  if (fraction->restart_reset) {
    // a restart file holds the fractions of its last check
    fraction->restart_reset = 0;
    checked = 1;
  } else
    for (int i = 0; i < atom->nmax; i++) fraction->vstore[i] = -1.0;
}

/* ----------------------------------------------------------------------
   one volume rule per run: the normal models read one set of fractions
------------------------------------------------------------------------- */

void FixSinterGrow::init_volume_rule()
{
  fraction = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(id_fraction));
  if (!fraction) error->all(FLERR, "Fix sinter/grow {} lost its storage fix {}", id, id_fraction);
  if (domain->triclinic)
    error->all(FLERR, "Fix sinter/grow volume: the Voronoi cells need an orthogonal box");
  if (domain->dimension != 3)
    error->all(FLERR, "Fix sinter/grow volume: the Voronoi cells need a 3d system");
  for (auto *other : modify->get_fix_by_style("^sinter/grow$"))
    if (other != this && dynamic_cast<FixSinterGrow *>(other)->volume_every)
      error->all(FLERR,
                 "Fix sinter/grow {} and fix sinter/grow {} both have the volume keyword: one "
                 "volume rule per run",
                 id, other->id);
}

/* ----------------------------------------------------------------------
   the radical Voronoi cells of the owned atoms of the group (voro++), in a
   container spanning this rank's sub-domain and its ghost atoms, bounded by
   the box in non-periodic directions. voro++ decides geometry with absolute
   tolerances (1e-11 on lengths and their squares), so lengths enter it in
   units of the group's largest a0: in SI units at micrometres it would find
   every plane degenerate (compute voronoi/atom does not return there).
------------------------------------------------------------------------- */

void FixSinterGrow::compute_cells()
{
  const double *a0 = store->vstore;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double amax = 0.0, all;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) amax = MAX(amax, a0[i]);
  MPI_Allreduce(&amax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  const double s = (all > 0.0) ? 1.0 / all : 1.0;

  // the container: sub-domain and ghosts (periodic directions: a margin EPS, so that the
  // ghosts on its faces are in), the box's faces in the others; blocks of about eight
  // atoms, as compute voronoi/atom sizes them
  constexpr double EPS = 0.01;
  double lo[3], hi[3];
  int nblock[3];
  for (int k = 0; k < 3; k++) {
    lo[k] = domain->sublo[k] - comm->cutghost[k];
    hi[k] = domain->subhi[k] + comm->cutghost[k];
    if (!domain->periodicity[k]) {
      lo[k] = MAX(lo[k], domain->boxlo[k]);
      hi[k] = MIN(hi[k], domain->boxhi[k]);
    } else {
      lo[k] -= EPS / s;
      hi[k] += EPS / s;
    }
  }
  const double per_block =
      cbrt(MAX(nall, 1) / (8.0 * (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])));
  for (int k = 0; k < 3; k++)
    nblock[k] = static_cast<int>(MIN((hi[k] - lo[k]) * per_block + 1.0, 1000.0));
  voro::container_poly con(lo[0] * s, hi[0] * s, lo[1] * s, hi[1] * s, lo[2] * s, hi[2] * s,
                           nblock[0], nblock[1], nblock[2], false, false, false, 8);
  double **x = atom->x;
  const double *radius = atom->radius;
  for (int i = 0; i < nall; i++)
    if (x[i][0] >= lo[0] && x[i][0] <= hi[0] && x[i][1] >= lo[1] && x[i][1] <= hi[1] &&
        x[i][2] >= lo[2] && x[i][2] <= hi[2])
      con.put(i, x[i][0] * s, x[i][1] * s, x[i][2] * s, radius[i] * s);

  // the volume of each cell and whether it lies inside its sphere (its farthest vertex
  // within the radius): no pore is left to the particle. 0 for a cell voro++ finds empty.
  cell_volume.assign(nlocal, 0.0);
  cell_inside.assign(nlocal, 0);
  voro::voronoicell cell;
  voro::c_loop_all loop(con);
  const double s3 = s * s * s;
  if (loop.start()) do {
      const int i = loop.pid();
      if (i < nlocal && (mask[i] & groupbit) && con.compute_cell(cell, loop)) {
        cell_volume[i] = cell.volume() / s3;
        // voro++ keeps its vertices at twice their coordinates: max_radius_squared() is
        // four times the farthest vertex's squared distance
        const double r = radius[i] * s;
        cell_inside[i] = (0.25 * cell.max_radius_squared() <= r * r) ? 1 : 0;
      }
    } while (loop.inc());
}

/* ----------------------------------------------------------------------
   V0 / V_cell of the owned atoms of the group over that of a full atom (-1
   for the others; 1 for one whose cell lies inside its sphere, or that has
   no cell), then to the ghosts; the largest V0 / V_cell and the share of
   full atoms for the output. The caps of fix sinter/grow are exact while no
   point lies in three spheres, so that its V0 <= sphere within the cell <=
   V_cell: V0 / V_cell reaches 1 only where the caps overlap, the cell inside
   the sphere is the geometric test of a full particle.
------------------------------------------------------------------------- */

void FixSinterGrow::check_volume()
{
  compute_cells();
  const double *a0 = store->vstore;
  const int *mask = atom->mask;
  double *f = fraction->vstore;
  double local[3] = {0.0, 0.0, 0.0}, all[3];
  bigint local_empty = 0, empty;
  for (int i = 0; i < atom->nlocal; i++) {
    f[i] = -1.0;
    if (!(mask[i] & groupbit)) continue;
    const double v0 = 4.0 / 3.0 * MathConst::MY_PI * a0[i] * a0[i] * a0[i];
    const double solid = (cell_volume[i] > 0.0) ? v0 / cell_volume[i] : 0.0;
    f[i] = (cell_inside[i] || cell_volume[i] <= 0.0) ? MAX(1.0, solid / full_fraction)
                                                     : solid / full_fraction;
    if (cell_volume[i] <= 0.0) local_empty++;
    local[0] += (f[i] >= 1.0) ? 1.0 : 0.0;
    local[1] += 1.0;
    local[2] = MAX(local[2], solid);
  }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local[2], &all[2], 1, MPI_DOUBLE, MPI_MAX, world);
  full_share = (all[1] > 0.0) ? all[0] / all[1] : 0.0;
  fraction_max = all[2];
  MPI_Allreduce(&local_empty, &empty, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (empty > 0 && ncells_empty == 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix sinter/grow volume: {} atoms without a Voronoi cell (covered by their "
                   "neighbours' power cells) count as full; further ones are counted, not "
                   "reported",
                   empty);
  ncells_empty += empty;
  checked = 1;
  comm_fraction = 1;
  comm->forward_comm(this);
  comm_fraction = 0;
}

/* ---------------------------------------------------------------------- */

const double *FixSinterGrow::local_solid_fraction() const
{
  return (volume_every && fraction) ? fraction->vstore : nullptr;
}

/* ----------------------------------------------------------------------
   the normal model's side: the fractions of this step's fix sinter/grow
   with the volume rule, if any (looked up once per step: the store's array
   moves when atoms are added)
------------------------------------------------------------------------- */

void Granular_NS::GranSubModNormalSinter::find_volume_rule()
{
  volume_step = update->ntimestep;
  volume_run = update->firststep;
  volume_fraction = nullptr;
  for (auto *f : modify->get_fix_by_style("^sinter/grow$")) {
    const double *v = dynamic_cast<FixSinterGrow *>(f)->local_solid_fraction();
    if (v) volume_fraction = v;
  }
}
