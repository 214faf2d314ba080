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
   fix sinter/grow: particles whose radii grow as their necks fill, at
   constant volume and mass (Pokluda, Bellehumeur, Vlachopoulos, AIChE J. 43
   (1997) 3253, for two spheres; here for any number of pair and wall
   contacts). fix adapt's "atom diameter" sets one value for a whole group
   (an equal-style variable); a per-atom root needs this fix.

   Each step (pre_force: after the neighbour decision, before the forces) the
   owned atoms of the group get the radius that conserves their volume, from
   the positions of this step and the neighbours' radii of the last (one
   Newton solve per atom, a Jacobi sweep), then the ghosts get it. Only real
   steps change radii (not setup, not run 0): restarted runs continue exactly.
   The neighbour lists stay valid: a rebuild is forced when an atom's
   displacement plus growth since the last build exceeds half the skin, and
   the growth within one run must stay below half the skin (checked), as
   pair granular sets the neighbour and ghost cutoffs from the radii at init.
------------------------------------------------------------------------- */

#include "fix_sinter_grow.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_store_atom.h"
#include "force.h"
#include "gran_sub_mod_normal_sinter.h"
#include "group.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSinterGrow::FixSinterGrow(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), store(nullptr), list(nullptr), xbuild(nullptr), rbuild(nullptr), nmax(0),
    nforced(0), natoms0(0), nroot_failed(0), volume_every(0), full_fraction(1.0), fraction(nullptr),
    comm_fraction(0), fraction_max(0.0), full_share(0.0), checked(0), full_given(0),
    ncells_empty(0), shared(1), relax_time(0.0)
{
  Granular_NS::GranSubModNormalSinter::cite(lmp);
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR,
               "Fix sinter/grow requires atom attributes radius and rmass (atom_style sphere)");

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "wall") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sinter/grow wall", error);
      wall_ids.emplace_back(arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "volume") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sinter/grow volume", error);
      volume_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (volume_every <= 0)
        error->all(FLERR, "Fix sinter/grow volume {}: the steps between checks must be > 0",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "full") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sinter/grow full", error);
      full_fraction = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      full_given = 1;
      if (!(full_fraction > 0.0 && full_fraction <= 1.0))
        error->all(
            FLERR,
            "Fix sinter/grow full {}: the solid fraction of a full particle must be in (0,1]",
            arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "relax") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sinter/grow relax", error);
      relax_time = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (relax_time < 0.0)
        error->all(FLERR, "Fix sinter/grow relax {}: the relaxation time must be >= 0",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "shared") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sinter/grow shared", error);
      const std::string value = arg[iarg + 1];
      if (value == "all")
        shared = 2;
      else if (value == "yes" || value == "no" || value == "on" || value == "off" ||
               value == "true" || value == "false" || value == "1" || value == "0")
        shared = utils::logical(FLERR, value, false, lmp);
      else
        error->all(FLERR, "Fix sinter/grow shared {}: expected yes, no or all", value);
      iarg += 2;
    } else
      error->all(FLERR,
                 "Unknown fix sinter/grow keyword {}: expected wall, volume, full, relax or shared",
                 arg[iarg]);
  }
  if (full_given && !volume_every)
    error->all(FLERR, "Fix sinter/grow: keyword full needs the volume keyword (the volume rule)");

  scalar_flag = vector_flag = 1;
  size_vector = 6;
  extscalar = 0;
  extvector = -1;    // [6], the conserved volume, is extensive
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; k++) extlist[k] = (k == 5) ? 1 : 0;
  global_freq = 1;
  force_reneighbor = 1;
  next_reneighbor = -1;
  comm_forward = 1;

  id_store = std::string(id) + "_SINTER_GROW_A0";
}

/* ----------------------------------------------------------------------
   a0 per atom, carried with the atoms and in restart files: a fix of the
   same ID defined after read_restart gets its values back (a fix may add
   another fix only after its own construction)
------------------------------------------------------------------------- */

void FixSinterGrow::post_constructor()
{
  natoms0 = atom->natoms;
  store = dynamic_cast<FixStoreAtom *>(
      modify->add_fix(fmt::format("{} {} STORE/ATOM 1 0 0 1", id_store, group->names[igroup])));
  if (store->restart_reset)
    store->restart_reset = 0;
  else {
    const double *radius = atom->radius;
    const int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; i++)
      store->vstore[i] = (mask[i] & groupbit) ? radius[i] : 0.0;
  }
  if (volume_every) add_volume_rule();
}

/* ---------------------------------------------------------------------- */

FixSinterGrow::~FixSinterGrow()
{
  if (modify->nfix) modify->delete_fix(id_store);
  if (volume_every && modify->get_fix_by_id(id_fraction)) modify->delete_fix(id_fraction);
  memory->destroy(xbuild);
  memory->destroy(rbuild);
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

int FixSinterGrow::setmask()
{
  return POST_INTEGRATE | PRE_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixSinterGrow::init()
{
  store = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(id_store));
  if (!store) error->all(FLERR, "Fix sinter/grow {} lost its storage fix {}", id, id_store);
  // a0 is taken when the fix is defined: atoms added later would have none
  if (atom->natoms > natoms0)
    error->all(FLERR,
               "Fix sinter/grow: {} atoms now, {} when the fix was defined: define it after the "
               "atoms are created (atoms inserted later have no initial radius)",
               atom->natoms, natoms0);
  if (!force->pair || !force->pair_match("^granular", 0))
    error->all(FLERR, "Fix sinter/grow requires pair_style granular");
  // one radius per atom: a second fix would solve it again from its own a0
  for (auto *other : modify->get_fix_by_style("^sinter/grow$")) {
    if (other == this) continue;
    const int both = groupbit | other->groupbit;
    int mine = 0, all = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & both) == both) mine = 1;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
    if (all)
      error->all(FLERR,
                 "Fix sinter/grow {} and fix sinter/grow {} both act on atoms of groups {} and {}: "
                 "one fix sinter/grow per atom",
                 id, other->id, group->names[igroup], group->names[other->igroup]);
  }

  walls.clear();
  for (const auto &wid : wall_ids) {
    Fix *f = modify->get_fix_by_id(wid);
    if (!f) error->all(FLERR, "Fix sinter/grow: wall fix ID {} does not exist", wid);
    if (!utils::strmatch(f->style, "^wall/gran"))
      error->all(FLERR, "Fix sinter/grow: fix {} is a {}, not a fix wall/gran", wid, f->style);
    if (!f->peratom_flag || f->size_peratom_cols < 8)
      error->all(FLERR,
                 "Fix sinter/grow: fix {} must have the contacts keyword (its per-atom contact "
                 "points give the wall caps)",
                 wid);
    walls.push_back(f);
  }
  if (volume_every) init_volume_rule();

  // a half list with newton off has each pair of an owned atom and a ghost on both
  // ranks, so that every owned atom sees all its contacts without a reverse
  // communication (a full list would be taken by LAMMPS to derive the half lists of
  // other requests, e.g. compute pair/local, for which it has no size method)
  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_NEWTON_OFF);
}

/* ---------------------------------------------------------------------- */

void FixSinterGrow::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

void FixSinterGrow::grow_local()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(xbuild);
    memory->destroy(rbuild);
    memory->create(xbuild, nmax, 3, "sinter/grow:xbuild");
    memory->create(rbuild, nmax, "sinter/grow:rbuild");
    ncontact.resize(nmax);
    cdist.resize((size_t) nmax * MAX_CONTACTS);
    cradius.resize((size_t) nmax * MAX_CONTACTS);
    cdir.resize((size_t) 3 * nmax * MAX_CONTACTS);
  }
}

/* ----------------------------------------------------------------------
   setup: no growth (radii change on real steps only); the reference state of
   the skin check
------------------------------------------------------------------------- */

void FixSinterGrow::setup_pre_force(int)
{
  grow_local();
  record_build();
  // the cells of the continuous run: checks at multiples of N (the first setup, before
  // any check or restart file, makes one)
  if (volume_every && (!checked || update->ntimestep % volume_every == 0)) check_volume();
}

/* ----------------------------------------------------------------------
   positions and radii at the last neighbour build (atoms migrate only then)
------------------------------------------------------------------------- */

void FixSinterGrow::record_build()
{
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 3; k++) xbuild[i][k] = atom->x[i][k];
    rbuild[i] = atom->radius[i];
  }
}

/* ----------------------------------------------------------------------
   before the neighbour decision: force a rebuild this step when a contact
   could have been missed. Pair granular's lists are size lists: a pair is
   listed when its distance is below the sum of the radii at the build plus
   the skin, so two atoms that moved d_i, d_j and grew g_i, g_j since the
   build touch outside the list only if d_i + g_i + d_j + g_j > skin: a
   rebuild when d + g exceeds half the skin for some atom (LAMMPS's own check
   counts the displacement only). The ghost cutoff and the bins are those of
   the radii at the start of the run, hence the limit on the growth in a run
   (pre_force()).
------------------------------------------------------------------------- */

void FixSinterGrow::post_integrate()
{
  const double **x = (const double **) atom->x;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  double worst = 0.0;
  for (int i = 0; i < nlocal; i++) {
    const double growth = radius[i] - rbuild[i];
    if (growth <= 0.0) continue;
    const double dx = x[i][0] - xbuild[i][0], dy = x[i][1] - xbuild[i][1],
                 dz = x[i][2] - xbuild[i][2];
    worst = MAX(worst, sqrt(dx * dx + dy * dy + dz * dz) + growth);
  }
  double all;
  MPI_Allreduce(&worst, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (all > 0.5 * neighbor->skin) {
    next_reneighbor = update->ntimestep;
    nforced++;
  }
}

/* ---------------------------------------------------------------------- */

void FixSinterGrow::pre_force(int)
{
  grow_local();
  if (neighbor->ago == 0) record_build();    // the reference of the skin check
  find_contacts();

  // the contacts hold the neighbours' radii of the last step (a Jacobi sweep), so each
  // radius can be replaced as it is solved
  double *radius = atom->radius;
  const int *mask = atom->mask;
  const double *a0 = store->vstore;
  // relax T: each radius approaches its root with the time constant T, exactly over a
  // step: the part of the distance kept (0: the root at once)
  const double keep = (relax_time > 0.0) ? exp(-update->dt / relax_time) : 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int k = i * MAX_CONTACTS;
    const auto root = conserved_radius(a0[i], radius[i], ncontact[i], &cdist[k], &cradius[k],
                                       shared ? &cdir[3 * k] : nullptr, shared == 2);
    if (!root.converged && nroot_failed++ == 0)
      error->warning(FLERR,
                     "Fix sinter/grow: the radius of atom {} has no root or did not converge in "
                     "{} iterations (radius set to {:.17g}); further such radii are counted, not "
                     "reported{}",
                     atom->tag[i], SinterRoot::MAX_ITERATIONS, root.x,
                     Granular_NS::GranSubModNormalSinter::rank_suffix(comm->me));
    radius[i] = (keep > 0.0) ? root.x + (radius[i] - root.x) * keep : root.x;
    // pair granular sets the neighbour cutoff (bins, stencils, ghosts) from the radii
    // at the start of a run: a contact of two grown spheres lies within it while
    // 2 a <= cutneighmax, i.e. while the growth in a run stays below half the skin
    if (2.0 * radius[i] > neighbor->cutneighmax)
      error->one(FLERR,
                 "Fix sinter/grow: atom {} grew to radius {:.6g} ({:.6g} a0), beyond half the "
                 "neighbour cutoff {:.6g} of this run: use a larger skin (neighbor command) or "
                 "shorter runs",
                 atom->tag[i], radius[i], radius[i] / a0[i], neighbor->cutneighmax);
  }
  comm->forward_comm(this);
  if (volume_every && update->ntimestep % volume_every == 0) check_volume();
}

/* ----------------------------------------------------------------------
   the contacts of each owned atom of the group: centre distance and the
   other radius (-1: a wall plane); a pair of owned atoms is listed once, for
   both; a wall contact at the contact point of the wall fix's last evaluation
------------------------------------------------------------------------- */

void FixSinterGrow::find_contacts()
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  std::fill(ncontact.begin(), ncontact.begin() + nlocal, 0);
  // a contact of atom i at distance r, other radius rj, in the direction u * (dx, dy, dz)
  auto add = [&](int i, double r, double rj, double u, double dx, double dy, double dz) {
    if (i >= nlocal || !(mask[i] & groupbit)) return;
    if (ncontact[i] == MAX_CONTACTS)
      error->one(FLERR, "Fix sinter/grow: atom {} has more than {} contacts", atom->tag[i],
                 MAX_CONTACTS);
    const int k = i * MAX_CONTACTS + ncontact[i]++;
    cdist[k] = r;
    cradius[k] = rj;
    if (!shared) return;    // the directions serve the shared volumes alone
    cdir[3 * k] = u * dx;
    cdir[3 * k + 1] = u * dy;
    cdir[3 * k + 2] = u * dz;
  };
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= radius[i] + radius[j] || r <= fabs(radius[i] - radius[j])) continue;
      add(i, r, radius[j], -1.0 / r, dx, dy, dz);
      add(j, r, radius[i], 1.0 / r, dx, dy, dz);
    }
  }
  for (auto *w : walls)
    for (int i = 0; i < nlocal; i++) {
      const double *c = w->array_atom[i];
      if (c[0] == 0.0) continue;
      const double dx = x[i][0] - c[4], dy = x[i][1] - c[5], dz = x[i][2] - c[6];
      const double r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r < radius[i] && r > 0.0) add(i, r, -1.0, -1.0 / r, dx, dy, dz);
    }
}

/* ---------------------------------------------------------------------- */

int FixSinterGrow::pack_forward_comm(int n, int *list_send, double *buf, int, int *)
{
  const double *value = comm_fraction ? fraction->vstore : atom->radius;
  for (int i = 0; i < n; i++) buf[i] = value[list_send[i]];
  return n;
}

void FixSinterGrow::unpack_forward_comm(int n, int first, double *buf)
{
  double *value = comm_fraction ? fraction->vstore : atom->radius;
  for (int i = 0; i < n; i++) value[first + i] = buf[i];
}

/* ----------------------------------------------------------------------
   scalar: mean a / a0 of the group; vector: [1] mean a / a0, [2] max a / a0,
   [3] neighbour rebuilds forced by growth; with the volume rule, of its last
   check (else 0): [4] largest V0 / V_cell, [5] share of the group's atoms at
   >= 1; [6] the volume conserved, sum of 4/3 pi a0^3 (extensive)
------------------------------------------------------------------------- */

double FixSinterGrow::compute_scalar()
{
  return compute_vector(0);
}

double FixSinterGrow::compute_vector(int n)
{
  if (n == 2) return (double) nforced;
  if (n == 3) return fraction_max;
  if (n == 4) return full_share;
  const double *radius = atom->radius;
  const double *a0 = store->vstore;
  const int *mask = atom->mask;
  if (n == 5) {    // the volume the fix conserves: sum of 4/3 pi a0^3
    double mine = 0.0, sum = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (mask[i] & groupbit) mine += a0[i] * a0[i] * a0[i];
    MPI_Allreduce(&mine, &sum, 1, MPI_DOUBLE, MPI_SUM, world);
    return 4.0 / 3.0 * MathConst::MY_PI * sum;
  }
  double local[3] = {0.0, 0.0, 0.0}, all[3];
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && a0[i] > 0.0) {
      const double g = radius[i] / a0[i];
      local[0] += g;
      local[1] += 1.0;
      local[2] = MAX(local[2], g);
    }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local[2], &all[2], 1, MPI_DOUBLE, MPI_MAX, world);
  if (n == 1) return all[2];
  return (all[1] > 0.0) ? all[0] / all[1] : 1.0;
}

/* ---------------------------------------------------------------------- */

double FixSinterGrow::memory_usage()
{
  return (double) nmax * (4 + 5 * MAX_CONTACTS) * sizeof(double) + nmax * sizeof(int);
}
