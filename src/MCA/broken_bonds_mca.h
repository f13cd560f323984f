/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   the broken-bond records of pair_style mca (keyword store/local)
------------------------------------------------------------------------- */

#ifndef LMP_BROKEN_BONDS_MCA_H
#define LMP_BROKEN_BONDS_MCA_H

#include "pointers.h"

#include "mca_pair.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// A row per broken bond in a fix STORE/LOCAL, as the BPM bond styles keep theirs, which dump
// local outputs: pair_style mca store/local FIX_ID N value ... (id1 id2 time x y z criterion
// mode sigma tau work). The fix is created unless the user defined it.
class BrokenBondsMCA : protected Pointers {
 public:
  // the rows of one pass (or one thread of it), with the elements of each
  struct Rows {
    std::vector<double> values;
    std::vector<int> atoms;
  };

  BrokenBondsMCA(class LAMMPS *lmp);
  ~BrokenBondsMCA() override;
  // pair_style given again: no records, and the fix this made is gone
  void reset();
  // the keyword store/local at arg[iarg]; returns the index after its values
  int parse(int narg, char **arg, int iarg);
  // after the pair_style arguments: the fix, if the user did not define it
  void create_fix();
  // in init: binds the fix and checks its width
  void init();
  bool active() const { return fix != nullptr; }
  // a row for the bond of elements i and j (record h, geometry g) that breaks now
  void record(Rows &rows, int i, int j, const double *h, const MCA::PairGeometry &g, int criterion,
              int mode) const;
  // the rows to the fix, in the order the bonds broke
  void store(Rows &rows);

 private:
  class FixStoreLocal *fix;
  std::string fix_id;
  bool created;    // by the pair style (a user's own fix is left alone)
  int every;
  std::vector<int> values;
  enum { ID1, ID2, TIME, X, Y, Z, CRITERION, MODE, SIGMA, TAU, WORK };
};

}    // namespace LAMMPS_NS

#endif
