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
   sinter/size, sinter/wlf/size, sinter/glass/size: one more coefficient,
   r_ref, after those of the model (doc/gran_sub_mod_sinter_size.rst)
------------------------------------------------------------------------- */

#include "gran_sub_mod_normal_sinter_size.h"

using namespace LAMMPS_NS;
using namespace Granular_NS;

GranSubModNormalSinterSize::GranSubModNormalSinterSize(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalSinter(gm, lmp)
{
  size_index = num_coeffs++;
}

void GranSubModNormalSinterSize::coeffs_to_local()
{
  GranSubModNormalSinter::coeffs_to_local();
  read_reference_size(size_index);
}

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterWLFSize::GranSubModNormalSinterWLFSize(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalSinterWLF(gm, lmp)
{
  size_index = num_coeffs++;
}

void GranSubModNormalSinterWLFSize::coeffs_to_local()
{
  GranSubModNormalSinterWLF::coeffs_to_local();
  read_reference_size(size_index);
}

/* ---------------------------------------------------------------------- */

GranSubModNormalSinterGlassSize::GranSubModNormalSinterGlassSize(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormalSinterGlass(gm, lmp)
{
  size_index = num_coeffs++;
}

void GranSubModNormalSinterGlassSize::coeffs_to_local()
{
  GranSubModNormalSinterGlass::coeffs_to_local();
  read_reference_size(size_index);
}
