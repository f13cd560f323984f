/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   pair_style mca/omp: the passes of pair_style mca on OpenMP threads
------------------------------------------------------------------------- */

#include "pair_mca_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_mca_pairs.h"
#include "memory.h"
#include "suffix.h"
#include "timer.h"
#include "update.h"

#include <algorithm>
#include <cstring>

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

// the calling thread's number in the enclosing parallel region
static int thread_id()
{
#if defined(_OPENMP)
  return omp_get_thread_num();
#else
  return 0;
#endif
}

PairMCAOMP::PairMCAOMP(LAMMPS *lmp) :
    PairMCA(lmp), ThrOMP(lmp, THR_PAIR), copies_nmax(0), copies_count(0), trace_copies(nullptr),
    stress_copies(nullptr), events_copies(nullptr), split_layout(-1), split_nlocal(-1),
    split_nall(-1), touched_stale(true)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

PairMCAOMP::~PairMCAOMP()
{
  destroy_copies();
}

void PairMCAOMP::destroy_copies()
{
  memory->destroy(trace_copies);
  memory->destroy(stress_copies);
  memory->destroy(events_copies);
  copies_nmax = copies_count = 0;
}

// copies for threads 1.. of the sums the scene has (stress sums and bond events only if the
// serial style has them)
void PairMCAOMP::grow_copies(int nthreads)
{
  const int count = nthreads - 1;
  const bool stress = count > 0 && stress_sums_wanted, events = count > 0 && bond_events;
  if (copies_count == count && (count == 0 || copies_nmax >= atom->nmax) &&
      stress == (stress_copies != nullptr) && events == (events_copies != nullptr))
    return;
  destroy_copies();
  if (count == 0) return;
  copies_count = count;
  copies_nmax = atom->nmax;
  const size_t n = (size_t) copies_count * copies_nmax;
  memory->create(trace_copies, copies_count, copies_nmax, "pair:trace_copies");
  std::fill(&trace_copies[0][0], &trace_copies[0][0] + n, 0.0);
  if (stress) {
    memory->create(stress_copies, copies_count, copies_nmax, 6, "pair:stress_copies");
    std::fill(&stress_copies[0][0][0], &stress_copies[0][0][0] + 6 * n, 0.0);
  }
  if (events) {
    memory->create(events_copies, copies_count, copies_nmax, 2, "pair:events_copies");
    std::fill(&events_copies[0][0][0], &events_copies[0][0][0] + 2 * n, 0);
  }
}

// contiguous ranges of owned elements with about the same number of records each; redone when
// the layout of the records has changed (contacts start, a reneighboring)
void PairMCAOMP::split_elements(int nthreads)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if ((int) thread_first.size() == nthreads + 1 && split_layout == store->layout_version() &&
      split_nlocal == nlocal && split_nall == nall)
    return;
  split_layout = store->layout_version();
  split_nlocal = nlocal;
  split_nall = nall;
  touched_stale = true;
  touched_first.assign(nthreads, 0);
  touched_end.assign(nthreads, nall);
  thread_first.assign(nthreads + 1, nlocal);
  thread_first[0] = 0;
  bigint total = 0;
  for (int i = 0; i < nlocal; i++) total += store->records_of(i);
  bigint seen = 0;
  int t = 1;
  for (int i = 0; i < nlocal && t < nthreads; i++) {
    while (t < nthreads && seen >= total * t / nthreads) thread_first[t++] = i;
    seen += store->records_of(i);
  }
}

// the atoms a thread's pairs write to: its own elements and their partners
void PairMCAOMP::find_touched_range(int tid)
{
  int lo = thread_first[tid], hi = thread_first[tid + 1];
  for (int i = thread_first[tid]; i < thread_first[tid + 1]; i++) {
    const int *partner = store->partners_of(i);
    for (int k = 0; k < store->records_of(i); k++) {
      lo = std::min(lo, partner[k]);
      hi = std::max(hi, partner[k] + 1);
    }
  }
  touched_first[tid] = lo;
  touched_end[tid] = hi;
}

void PairMCAOMP::run_pass(const Pass &pass, int sums)
{
  const int nthreads = comm->nthreads;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  grow_copies(nthreads);
  split_elements(nthreads);
  thread_energy.assign(nthreads, 0.0);
  thread_virial.assign(6 * (size_t) nthreads, 0.0);
  thread_broken.resize(nthreads);
  // per-thread energy and virial arrays exist only in a force evaluation that asks for them
  double *eatom_all = eflag_atom ? eatom : nullptr;
  double **vatom_all = vflag_atom ? vatom : nullptr;

#if defined(_OPENMP)
#pragma omp parallel num_threads(comm->nthreads)
#endif
  {
    const int tid = thread_id();
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    if (touched_stale && sums && tid > 0) find_touched_range(tid);
    // threads 1.. add to their copies of the sums the pass declares, and to no other (a sum it
    // did not declare would fail at once instead of racing); the copies are zero between
    // passes (the reduction below clears what it adds)
    double **stress_all = stress_sums();
    double *trace = strain_trace, **stress = stress_all;
    int **events = bond_events;
    if (tid > 0) {
      trace = nullptr;
      stress = nullptr;
      events = nullptr;
      if (sums & SUMS_TRACE) trace = trace_copies[tid - 1];
      if (sums & SUMS_STRESS) stress = stress_copies[tid - 1];
      if (sums & SUMS_EVENTS) events = events_copies[tid - 1];
    }
    const PassSink sink{{thr->get_f(), thr->get_torque(), stress, nlocal},
                        trace,
                        events,
                        &thread_energy[tid],
                        eatom_all ? eatom_all + (size_t) tid * nall : nullptr,
                        &thread_virial[6 * (size_t) tid],
                        vatom_all ? vatom_all + (size_t) tid * nall : nullptr,
                        &thread_broken[tid]};
    pass(thread_first[tid], thread_first[tid + 1], sink);
    thr->timer(Timer::PAIR);

    if (nthreads > 1 && sums) {
      // every thread sums a slice of the atoms the copy's thread touched and clears it, which
      // shares the clearing among the threads (the loop waits for the pass); copy by copy, so
      // that each atom's sum is taken in thread order
      sync_threads();
      for (int c = 0; c < nthreads - 1; c++) {
        const int from = touched_first[c + 1], to = touched_end[c + 1];
#if defined(_OPENMP)
#pragma omp for schedule(static)
#endif
        for (int i = from; i < to; i++) {
          if (sums & SUMS_TRACE) {
            strain_trace[i] += trace_copies[c][i];
            trace_copies[c][i] = 0.0;
          }
          if (sums & SUMS_STRESS)
            for (int k = 0; k < 6; k++) {
              stress_all[i][k] += stress_copies[c][i][k];
              stress_copies[c][i][k] = 0.0;
            }
          if (sums & SUMS_EVENTS)
            for (int k = 0; k < 2; k++) {
              bond_events[i][k] += events_copies[c][i][k];
              events_copies[c][i][k] = 0;
            }
        }
      }
      thr->timer(Timer::PAIR);
    }
  }
  if (sums) touched_stale = false;

  for (int t = 0; t < nthreads; t++) {
    eng_vdwl += thread_energy[t];
    for (int k = 0; k < 6; k++) virial[k] += thread_virial[6 * (size_t) t + k];
    if (!thread_broken[t].atoms.empty()) broken_log.store(thread_broken[t]);
  }
}

void PairMCAOMP::for_atoms(int begin, int end, const AtomLoop &loop)
{
  const int nthreads = comm->nthreads;
  const bigint n = end - begin;
#if defined(_OPENMP)
#pragma omp parallel num_threads(comm->nthreads)
#endif
  {
    const int tid = thread_id();
    loop(begin + (int) (n * tid / nthreads), begin + (int) (n * (tid + 1) / nthreads));
  }
}

void PairMCAOMP::begin_force_sums(int eflag, int vflag)
{
  const int nall = atom->nlocal + atom->nghost;
#if defined(_OPENMP)
#pragma omp parallel num_threads(comm->nthreads)
#endif
  {
    const int tid = thread_id();
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, fix->get_thr(tid));
  }
}

// the threads' forces, torques, per-atom energy and virial into atom->f, atom->torque and the
// style's arrays (and the virial from F dot r, per thread, if asked for that way)
void PairMCAOMP::end_force_sums(int eflag, int vflag)
{
#if defined(_OPENMP)
#pragma omp parallel num_threads(comm->nthreads)
#endif
  {
    const int tid = thread_id();
    reduce_thr(this, eflag, vflag, fix->get_thr(tid));
  }
}

double PairMCAOMP::memory_usage()
{
  const double per_atom =
      sizeof(double) * (1 + (stress_copies ? 6 : 0)) + sizeof(int) * (events_copies ? 2 : 0);
  return PairMCA::memory_usage() + (double) copies_count * copies_nmax * per_atom;
}
