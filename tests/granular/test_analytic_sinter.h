/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/ Sandia National Laboratories
   LAMMPS Development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifndef TEST_ANALYTIC_SINTER_H
#define TEST_ANALYTIC_SINTER_H

#include "test_config.h"

namespace LAMMPS_NS {
class LAMMPS;
}

// Closed-form models of the sintering contacts (normal models sinter and
// sinter/wlf of GRANULAR), reached from check_analytic_model() for a model name
// it does not know.  Returns false if cfg.analytic_model is none of them;
// otherwise evaluates the model selected (GoogleTest expectations, parameters
// from the variables block, the run's samples from the fix vector with ID
// "sample" that the YAML case defines) and returns true.
bool check_analytic_sinter(const TestConfig &cfg, LAMMPS_NS::LAMMPS *lmp);

#endif
