/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#ifndef LMP_SETTINGS_MCA_H
#define LMP_SETTINGS_MCA_H

#include "mca_type_table.h"

namespace LAMMPS_NS {
class BrokenBondsMCA;
class LAMMPS;

// The arguments of pair_style mca, and the checks of a scene against them when a run starts:
// the element sizes against the box and the skin, the time step against its stable limit.
struct SettingsMCA {
  enum { KINEMATIC, LAGGED };
  enum { CONTACT_AUTO, CONTACT_ON, CONTACT_OFF };

  double tolerance = 0.01;     // relative gap (of the smaller diameter) within which pairs bond
  int coupling = KINEMATIC;    // mean-stress coupling: KINEMATIC (this step) or LAGGED (paper)
  double dt_factor = 0.4;      // critical step = dt_factor * d_min / c_p,max
  bool free_surface_trace =
      true;    // the trace scale of surface cells applies (surface_trace free)
  bool use_surface_offset =
      true;    // bonds of free-surface elements get their offset (surface_offset)
  bool balance_surface_cells =
      false;    // 3d face cells balanced in a uniform stress (surface_balance)
  MCA::Plane plane = MCA::PLANE_STRAIN;    // 2d: plane strain or plane stress
  double thickness = 1.0;    // 2d: thickness of the discs (cells are prisms of this height)
  int contact_setting = CONTACT_AUTO;    // pair_style contact auto|yes|no

  // pair_style mca [keyword value ...] from the defaults; store/local goes to broken
  void parse(LAMMPS *lmp, int narg, char **arg, BrokenBondsMCA &broken);
  // elements larger than the box, a skin too small to find the pairs to bond, one so large that
  // every element lists its second neighbours (collective)
  void check_sizes(LAMMPS *lmp, const MCA::TypeTable &table, bool any_contact) const;
  // the time step against the stable limit dt_factor d_min / c (collective)
  void check_timestep(LAMMPS *lmp, const MCA::TypeTable &table) const;
};

}    // namespace LAMMPS_NS

#endif
