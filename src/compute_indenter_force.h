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

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(indenter/force,ComputeIndenterForce);
// clang-format on
#else

#ifndef LMP_COMPUTE_INDENTER_FORCE_H
#define LMP_COMPUTE_INDENTER_FORCE_H

#include "compute.h"

namespace LAMMPS_NS {

// total force the atoms of the group exert on a granular wall (the indenter),
// from the per-atom contact forces of a fix wall/gran or wall/gran/region
class ComputeIndenterForce : public Compute {
 public:
  ComputeIndenterForce(class LAMMPS *, int, char **);
  ~ComputeIndenterForce() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  char *id_fix;
  class Fix *fix;
};

}    // namespace LAMMPS_NS

#endif
#endif
