/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   The bonding of new elements for pair_style mca: their Laguerre cells and their bonds
------------------------------------------------------------------------- */

#ifndef LMP_BONDING_MCA_H
#define LMP_BONDING_MCA_H

#include "pointers.h"

#include "mca_cell.h"
#include "mca_type_table.h"

#include <vector>

namespace LAMMPS_NS {

// Elements whose cell volume is 0 (new, or opened by fix MCA/PAIRS after they lost partners)
// get their Laguerre (radical) cell, cut by the partners they bond with and closed at free
// surfaces (mca_cell.h), which sets their volume V_i, mass rho V_i and trace scale; the pairs
// within the gap tolerance whose interface allows it become bonds of area S_ij, the face their
// two cells share. A bond that exists takes the area of the new cells.
class BondingMCA : protected Pointers {
 public:
  struct Settings {
    double tolerance;        // relative gap (of the smaller diameter) within which pairs bond
    double thickness;        // 2d: thickness of the discs (cells are prisms of this height)
    bool surface_offsets;    // bonds of free-surface elements get their offset
    bool balance_faces;      // 3d face cells balanced in a uniform stress (laguerre_cell())
  };
  // centre distance, relative to the radius, below which two elements count as coincident
  static constexpr double COINCIDENT = 1e-6;

  BondingMCA(class LAMMPS *lmp) : Pointers(lmp) {}
  // bonds the new elements of the neighbor list `list` (half, both sides of a sub-domain
  // boundary; built here if occasional); returns whether any element was new (collective)
  bool bond_new_elements(const Settings &settings, const MCA::TypeTable &types,
                         class FixMCAPairs *store, class NeighList *list);
  // two elements at (nearly) the same position have no pair direction: a duplicated atom in the
  // input, or a run that has blown up
  [[noreturn]] void coincident_error(int i, int j) const;

 private:
  // the neighbours of each owned element (CSR over local indices) from the list
  std::vector<int> neighbor_first, neighbor_index;
  // the cells of new elements (owned + ghost): whether the element is new, its offset (3 per
  // element, 0 if its cell is not new) and its bonded faces in cell_faces
  std::vector<char> cell_is_new;
  std::vector<int> face_begin, face_count;
  std::vector<double> cell_offset;
  std::vector<MCA::CellFace> cell_faces;
  // faces a forward communication carries, which keeps LAMMPS' buffers small
  static constexpr int FACES_PER_COMM = 5;

  void gather_neighbors(class NeighList *list);
  void compute_cells(const Settings &settings, const MCA::TypeTable &types);
  void send_cells_to_ghosts();
  static bool at_free_surface(const MCA::ElementCell &cell, const std::vector<double> &others);
  double cell_trace_scale(const MCA::ElementCell &cell, const MCA::TypeTable &types, int itype,
                          const std::vector<double> &others) const;
  void release();
};

}    // namespace LAMMPS_NS

#endif
