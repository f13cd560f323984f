/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   fix mca/pressure
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mca/pressure,FixMCAPressure);
// clang-format on
#else

#ifndef LMP_FIX_MCA_PRESSURE_H
#define LMP_FIX_MCA_PRESSURE_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

// A pressure on the open sides of the cells of the group's elements (a body's loaded surface):
// the force P sum_j S_ij n_ij on each (the open sides close the cell), and, for pair style mca,
// the pressure's part of the element's averaged stress, -P (I - F) with F its bonds' fabric, and
// of its kinematic strain trace, which fix addforce's forces lack (the loaded face has no bond).
class FixMCAPressure : public Fix {
 public:
  FixMCAPressure(class LAMMPS *, int, char **);
  ~FixMCAPressure() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // for pair style mca, owned element i: the strain-trace increment of this step's pressure
  // increment, and the pressure's part of the averaged stress (added to stress, Voigt)
  double trace_increment(int i) const;
  void add_averaged_stress(int i, double *stress) const;
  void update_open_sides();

 private:
  class PairMCA *pair;
  double pressure;    // this step's pressure
  double applied;     // the pressure the elements carry from earlier steps
  std::string pressure_var;
  int pressure_ivar;
  int nmax;
  double **side_sums;              // per element: sum S n (3), sum q S n n (Voigt, 6)
  double **stress_per_pressure;    // -(I - F), Voigt
  double *trace_per_pressure;
  double total_force[3], total_force_all[3];
  bool total_known;

  void evaluate_pressure();
};

}    // namespace LAMMPS_NS

#endif
#endif
