/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#ifndef LMP_MATERIAL_FILE_MCA_H
#define LMP_MATERIAL_FILE_MCA_H

#include "mca_material.h"

#include <string>

namespace LAMMPS_NS {
class LAMMPS;

// The materials of a material file (found as LAMMPS finds potential files, its UNITS: tag
// checked against the run's units) and of the hardening tables it names; a LAMMPS error on any
// fault. Collective.
MCA::MaterialLibrary read_material_file(LAMMPS *lmp, const std::string &file);

}    // namespace LAMMPS_NS

#endif
