/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   What pair_style mca offers the fixes and computes of the package. They include this header,
   never pair_mca.h; the pair style includes no fix or compute but the pair store
   (fix_mca_pairs.h), so the dependencies run one way.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_INTERACTION_H
#define LMP_MCA_INTERACTION_H

#include "mca_type_table.h"

namespace LAMMPS_NS {
class Force;
}

namespace MCA {

// A load on the open sides of surface elements that enters their averaged stress (4) and their
// kinematic strain trace (fix mca/pressure). The pair style calls it in every force evaluation.
// The interfaces are not owned through their pointers: their destructors are not virtual (the
// LAMMPS base classes of the styles that implement them declare theirs noexcept(false)).
class SurfaceLoad {
 public:
  // once the pair records know their partners, before the passes (collective)
  virtual void update_open_sides() = 0;
  // owned element i: the strain trace this step's load gives it (the whole, not an increment:
  // the element carries what it had, so that a load defined again takes only its change)
  virtual double pressure_trace(int i) const = 0;
  // owned element i: the load's part of the averaged stress, added to stress (Voigt)
  virtual void add_averaged_stress(int i, double *stress) const = 0;

 protected:
  ~SurfaceLoad() = default;
};

class Interaction {
 public:
  // the per-type material table of pair_coeff
  virtual const TypeTable &types() const = 0;
  // whether the trace scale of surface cells applies (pair_style mca surface_trace free)
  virtual bool surface_trace_scaled() const = 0;
  // a load that enters the averaged stress and strain trace until the next init
  virtual void add_surface_load(SurfaceLoad *load) = 0;
  // evaluates the averaged stress (4) of the current state into atom_style mca (collective)
  virtual void update_averaged_stress() = 0;
  // per owned element: max |(1/V) sum q S n n - I| over the components (collective)
  virtual void fabric_residual(double *residual) = 0;
  // per owned element: the averaged stress corrected for the fabric of its pairs, Voigt
  // (fabric_corrected_stress() of mca_physics.h; collective)
  virtual void fabric_corrected_stress(double **corrected) = 0;
  // per owned element: (stress intensity - yield stress)/yield stress after the last return (0
  // for elements that did not yield in the last step); nullptr without plasticity (collective)
  virtual const double *yield_violations() = 0;

 protected:
  ~Interaction() = default;
};

// pair_style mca or mca/omp, standalone or as a sub-style of hybrid; nullptr if there is none
Interaction *find_interaction(LAMMPS_NS::Force *force);

}    // namespace MCA

#endif
