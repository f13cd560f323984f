/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   the contacts that start between unbonded elements, for pair_style mca
------------------------------------------------------------------------- */

#ifndef LMP_CONTACT_FINDER_MCA_H
#define LMP_CONTACT_FINDER_MCA_H

#include "pointers.h"

#include "mca_type_table.h"

#include <vector>

namespace LAMMPS_NS {

// Elements that were never bonded start a contact when their spheres touch. The contact list
// (half, both sides of a sub-domain boundary) holds each pair with a ghost on both ranks: a pair
// is checked only on the rank owning its record, and only while it has none, so that a bonded
// scene checks nothing each step.
class ContactFinderMCA : protected Pointers {
 public:
  ContactFinderMCA(class LAMMPS *lmp) : Pointers(lmp) {}
  // at a reneighboring: the pairs of the list that have no record yet
  void sort_pairs(class NeighList *list, const MCA::TypeTable &types, class FixMCAPairs *store);
  // the pairs of those that touch now get a contact record, on the element that owns the pair
  void start_contacts(class NeighList *list, const MCA::TypeTable &types, class FixMCAPairs *store,
                      const class BondingMCA &bonding);
  double memory_usage() const;

 private:
  // per pair of the list (rows of pair_settled_first): no check needed
  std::vector<char> pair_settled;
  std::vector<int> pair_settled_first;
  // the rows (ii) of the list that have pairs without a record, in list order
  std::vector<int> unsettled_rows;
};

}    // namespace LAMMPS_NS

#endif
