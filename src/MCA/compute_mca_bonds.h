/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   compute mca/bonds
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(mca/bonds,ComputeMCABonds);
// clang-format on
#else

#ifndef LMP_COMPUTE_MCA_BONDS_H
#define LMP_COMPUTE_MCA_BONDS_H

#include "compute.h"

namespace LAMMPS_NS {

// Global bond state of pair style mca, for thermo output: intact bonds, broken bonds and
// unbonded pairs in contact.
class ComputeMCABonds : public Compute {
 public:
  ComputeMCABonds(class LAMMPS *, int, char **);
  ~ComputeMCABonds() override;
  void init() override;
  void compute_vector() override;

 private:
  class FixMCAPairs *store;
};

}    // namespace LAMMPS_NS

#endif
#endif
