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

#include "compute_indenter_force.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "gran_sub_mod_normal_sinter.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeIndenterForce::ComputeIndenterForce(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), id_fix(nullptr), fix(nullptr)
{
  Granular_NS::GranSubModNormalSinter::cite(lmp);
  if (narg != 4) error->all(FLERR, "Illegal compute indenter/force command: expected FIX-ID");
  id_fix = utils::strdup(arg[3]);

  scalar_flag = vector_flag = 1;
  size_vector = 4;
  extscalar = extvector = 1;
  vector = new double[size_vector];
}

/* ---------------------------------------------------------------------- */

ComputeIndenterForce::~ComputeIndenterForce()
{
  delete[] id_fix;
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeIndenterForce::init()
{
  fix = modify->get_fix_by_id(id_fix);
  if (!fix) error->all(FLERR, "Compute indenter/force: fix ID {} does not exist", id_fix);
  if (!utils::strmatch(fix->style, "^wall/gran"))
    error->all(FLERR,
               "Compute indenter/force: fix {} is of style {}, not wall/gran or wall/gran/region",
               id_fix, fix->style);
  if (!fix->peratom_flag)
    error->all(FLERR,
               "Compute indenter/force needs the per-atom contact forces of fix {}: add the "
               "'contacts' keyword to it",
               id_fix);
}

/* ---------------------------------------------------------------------- */

double ComputeIndenterForce::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  compute_vector();
  return scalar = vector[2];
}

/* ----------------------------------------------------------------------
   the fix stores per atom: [0] contact flag, [1..3] force of the wall on the
   atom; the atoms exert the opposite force on the wall
------------------------------------------------------------------------- */

void ComputeIndenterForce::compute_vector()
{
  invoked_vector = update->ntimestep;
  double **contact = fix->array_atom;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double sum[4] = {0.0, 0.0, 0.0, 0.0};
  if (contact) {
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit) || contact[i][0] == 0.0) continue;
      sum[0] -= contact[i][1];
      sum[1] -= contact[i][2];
      sum[2] -= contact[i][3];
      sum[3] += 1.0;
    }
  }
  MPI_Allreduce(sum, vector, 4, MPI_DOUBLE, MPI_SUM, world);
}
