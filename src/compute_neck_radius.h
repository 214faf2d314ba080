/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the lammps-sinter package, distributed under the
   GNU General Public License, as LAMMPS.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(neck/radius,ComputeNeckRadius);
// clang-format on
#else

#ifndef LMP_COMPUTE_NECK_RADIUS_H
#define LMP_COMPUTE_NECK_RADIUS_H

#include "compute.h"

namespace LAMMPS_NS {

// mean neck radius (exact lens geometry) of the particle-particle contacts of
// pair_style granular between atoms of the group, each contact counted once
class ComputeNeckRadius : public Compute {
 public:
  ComputeNeckRadius(class LAMMPS *, int, char **);
  ~ComputeNeckRadius() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  class PairGranular *pair;
  class FixNeighHistory *fix_history;
};

}    // namespace LAMMPS_NS

#endif
#endif
