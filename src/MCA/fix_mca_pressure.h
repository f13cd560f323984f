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

#include "mca_interaction.h"

#include <string>

namespace LAMMPS_NS {

// A pressure on the open sides of the cells of the group's elements (a body's loaded surface):
// the force P sum_j S_ij n_ij on each (the open sides close the cell), and, for pair style mca,
// the pressure's part of the element's averaged stress, -P (I - F) with F its bonds' fabric, and
// of its kinematic strain trace, which fix addforce's forces lack (the loaded face has no bond).
class FixMCAPressure : public Fix, public MCA::SurfaceLoad {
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
  double memory_usage() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // MCA::SurfaceLoad
  void update_open_sides() override;
  double pressure_trace(int i) const override;
  void add_averaged_stress(int i, double *stress) const override;

 private:
  MCA::Interaction *pair;
  class FixMCAPairs *store;
  class AtomVecMCA *avec;
  double pressure;    // this step's pressure
  std::string pressure_var;
  int pressure_ivar;
  int nmax;
  double **side_sums;              // per element: sum S n (3), sum q S n n (Voigt, 6)
  double **stress_per_pressure;    // -(I - F), Voigt
  double *trace_per_pressure;
  double **surface_normal;    // per element: its own open area vector and its neighbours' (3)
  bool reverse_normals;       // which array the reverse communication sums
  double total_force[3], total_force_all[3];
  bool total_known;

  void evaluate_pressure();
  // per element of the group, over its bonds in the current geometry (with the shares of
  // records on other ranks): sum S n (the area vector of the bonded faces) and sum q S n n
  // (Voigt), into side_sums (collective)
  void sum_bonded_sides();
  // per element of the group: its open area vector plus those of its bonded neighbours on the
  // same surface (same_surface()), the direction the pressure pushes (collective)
  void sum_surface_normals();
  // what a pressure on the open sides of owned element i adds, from its sums: the averaged
  // stress per unit pressure, -(I - F) (Voigt; F the fabric), and the strain trace per unit
  // pressure (pressure_trace_coefficient()); false (and zeros) if its cell has no open side
  bool open_side_response(int i, const double *sums, double *stress_per_pressure,
                          double &trace_per_pressure) const;
  // net area vector of an element's bonded faces, relative to V/R, above which it has an open
  // side
  static constexpr double OPEN_SIDE_AREA = 0.1;
};

}    // namespace LAMMPS_NS

#endif
#endif
