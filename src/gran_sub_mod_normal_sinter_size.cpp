/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the lammps-sinter package, distributed under the
   GNU General Public License, as LAMMPS.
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
