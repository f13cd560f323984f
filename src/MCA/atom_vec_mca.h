/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   Many-body discrete elements (movable cellular automata).
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(mca,AtomVecMCA);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_MCA_H
#define LMP_ATOM_VEC_MCA_H

#include "atom_vec.h"

namespace LAMMPS_NS {

// Finite-size elements (spheres or discs) carrying the many-body state of the MCA formalism:
// the averaged element stress, its mean-stress increment, accumulated plastic strain, cell
// volume and trace scale, damage, (2d plane strain) out-of-plane stress and the strain trace of
// the surface pressure it carries. The per-bond state
// lives in the records of fix MCA/PAIRS (fix_mca_pairs.h).
class AtomVecMCA : public AtomVec {
 public:
  AtomVecMCA(class LAMMPS *);
  ~AtomVecMCA() override;

  void process_args(int, char **) override;
  void grow_pointers() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  void pack_data_pre(int) override;
  void pack_data_post(int) override;
  void write_data(FILE *, int, double **) override;
  int unpack_restart(double *) override;

  // Per-atom MCA fields; their names (prefix "mca_") are registered in Atom::peratom so that
  // AtomVec's generic comm, exchange, restart and data code handles them.
  double **stress;        // averaged stress: xx yy zz xy xz yz (tension positive)
  double *dmean;          // increment of the mean stress over the last step
  double *epl;            // accumulated equivalent plastic strain
  double *volume;         // cell volume (0 until pair mca sets it from the packing)
  double *damage;         // number of the element's bonds that have broken
  double *szz;            // out-of-plane stress of a 2d element (plane strain), else 0
  double *trace_scale;    // factor on the kinematic strain trace of a surface cell (1 inside)
  double *ptrace;         // the strain trace the surface pressures on its open sides give it

 private:
  double *radius, *rmass;
  double **omega;
  double radius_one;
  void register_field(const char *, void *, int);
};

}    // namespace LAMMPS_NS

#endif
#endif
