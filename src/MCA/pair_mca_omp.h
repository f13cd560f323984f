/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mca/omp,PairMCAOMP);
// clang-format on
#else

#ifndef LMP_PAIR_MCA_OMP_H
#define LMP_PAIR_MCA_OMP_H

#include "pair_mca.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

// pair_style mca with OpenMP threads, in the conventions of the OPENMP package (package omp N,
// or the omp suffix). Each pass over the pair records is split among the threads by ranges of
// owned elements with about equal numbers of records; a record is written only by its own
// iteration. Sums that pairs of different threads share (forces and torques in the threads'
// ThrData arrays, per-atom energy and virial, the stress sums, strain traces and bond events)
// go to per-thread copies, reduced after the pass in thread order, so a run is reproducible for
// a given number of threads and equals the serial one to round-off.
class PairMCAOMP : public PairMCA, public ThrOMP {
 public:
  PairMCAOMP(class LAMMPS *);
  ~PairMCAOMP() override;
  double memory_usage() override;

 protected:
  void run_pass(const Pass &pass, int sums) override;
  void begin_force_sums(int eflag, int vflag) override;
  void end_force_sums(int eflag, int vflag) override;
  void for_atoms(int begin, int end, const AtomLoop &loop) override;

 private:
  // copies of the sums for threads 1.. (thread 0 adds to the style's own arrays)
  int copies_nmax, copies_count;
  double **trace_copies;                               // [thread - 1][atom]
  double ***stress_copies;                             // [thread - 1][atom][6]
  int ***events_copies;                                // [thread - 1][atom][2]
  std::vector<double> thread_energy, thread_virial;    // [thread], [thread][6]
  std::vector<BrokenBonds> thread_broken;
  // thread t takes the owned elements thread_first[t] .. thread_first[t + 1] - 1; its pairs
  // touch the atoms touched_first[t] .. touched_end[t] - 1 (owned and ghost), the part of its
  // copies that the reduction adds
  std::vector<int> thread_first, touched_first, touched_end;
  // the layout of the records (FixMCAPairs::layout_version()) and the atom counts they were
  // split for, and whether the touched ranges are still to be found for that split
  bigint split_layout;
  int split_nlocal, split_nall;
  bool touched_stale;

  void grow_copies(int nthreads);
  void destroy_copies();
  void split_elements(int nthreads);
  void find_touched_range(int tid);
};

}    // namespace LAMMPS_NS

#endif
#endif
