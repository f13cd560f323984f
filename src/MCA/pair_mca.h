/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mca,PairMCA);
// clang-format on
#else

#ifndef LMP_PAIR_MCA_H
#define LMP_PAIR_MCA_H

#include "pair.h"

#include "bonding_mca.h"
#include "broken_bonds_mca.h"
#include "contact_finder_mca.h"
#include "mca_interaction.h"
#include "mca_pair.h"
#include "mca_plasticity.h"
#include "settings_mca.h"

#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// Many-body elastic interaction of MCA elements: pair forces (3) with the mean stress of each
// element entering the normal pair stress (6), split between unlike elements by (7)-(8), and
// the averaged element stress (4); plasticity (9)-(10), fracture (11)-(12), contacts, friction
// and welding. The physics is in the pure kernels (mca_pair.h, mca_contact.h, mca_plasticity.h,
// mca_fracture.h); this class runs the passes of a step over the pair records and communicates.
// The records persist with the elements in fix MCA/PAIRS (fix_mca_pairs.h), which also owns
// their life cycle; new elements are bonded by BondingMCA (bonding_mca.h); the materials are
// the per-type table of pair_coeff (mca_type_table.h). The neighbor list serves to find the
// pairs to bond and the unbonded pairs that touch.
class PairMCA : public Pair, public MCA::Interaction, protected SettingsMCA {
 public:
  PairMCA(class LAMMPS *);
  ~PairMCA() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void init_list(int, class NeighList *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // MCA::Interaction
  const MCA::TypeTable &types() const override { return table; }
  bool surface_trace_scaled() const override { return free_surface_trace; }
  void add_surface_load(MCA::SurfaceLoad *load) override { surface_loads.push_back(load); }
  void update_averaged_stress() override;
  void fabric_residual(double *residual) override;
  void fabric_corrected_stress(double **corrected) override;
  const double *yield_violations() override;

 protected:
  MCA::TypeTable table;
  bool any_contact;        // unbonded pairs interact
  bool surface_offsets;    // some bond has an offset (the records hold H_SIZE values)
  double *maxrad;          // largest radius per type, for the cutoffs

  class FixMCAPairs *store;
  BondingMCA bonding;
  ContactFinderMCA contacts;
  // the list for the cell geometry and the bonding (the contacts' list, or an occasional one)
  class NeighList *list_bonding;
  class AtomVecMCA *avec;
  std::vector<MCA::SurfaceLoad *> surface_loads;    // their loads enter (4) and (6)
  bigint stress_step;       // time step of the last averaged-stress evaluation
  bigint violation_step;    // time step the yield violations are of

  // per-atom arrays of a step (owned + ghost), each where the scene needs it
  int nmax;
  double *strain_trace;         // shares of the strain-increment trace (kinematic coupling, 2d)
  double **stress_sum;          // sums of q S sym(n (x) T) of (4), before the division by V
  double *inverse_volume;       // 1/V of each element (plastic correction)
  double *intensity_squared;    // squared stress intensity of each element (fracture criteria)
  int **bond_events;            // bonds broken and formed in the step (fracture, welding)
  MCA::ElementReturn *element_return;    // plasticity: the return (9) of each element
  // output: relative distance of the corrected averaged stress from the yield surface
  double *yield_violation;
  bool violations_wanted;     // output asked for them: the array exists from then on
  bool stress_sums_wanted;    // the averaged stress was asked for, or the dynamics needs it
  // the plastic correction (10) adds to the averaged stress of the owned elements, and the
  // ghosts' shares to their rows of stress_sum: a row per element (owned + ghost)
  std::vector<double *> correction_rows;
  // where the passes sum (4): the rows of stress_sum, or of the correction while
  // apply_corrected_forces() sums
  double **stress_rows;
  double **stress_sums() const { return stress_rows ? stress_rows : stress_sum; }
  // an element of a type with a material and with its cell: it has an averaged stress (4)
  bool has_cell(int i) const;

  // what a communication moves: one mode per switch case in the pack/unpack functions
  int commflag;
  enum CommMode {
    COMM_DMEAN,       // forward: mean-stress increments
    COMM_RETURN,      // forward: the plastic return of each element
    COMM_AVERAGED,    // forward: averaged stress
    COMM_TRACE,       // reverse: strain-trace shares
    COMM_STRESS,      // reverse: stress sums
    COMM_EVENTS,      // reverse: bonds broken and formed this step
    COMM_FORCE        // reverse (newton off): forces, torques and per-atom energy and virial
  };
  [[noreturn]] void unknown_comm_mode() const;

  BrokenBondsMCA broken_log;    // broken-bond records (pair_style mca store/local)

  std::vector<double> previous_mean;    // lagged coupling: mean stress before the step

  void allocate();
  void grow_work_arrays();
  void destroy_work_arrays();

  // The one pair iterator of the passes: visit(i, j, h) for every record h of the owned elements
  // i in [first, last) with its partner j, in record order (the store's arrays, read as one
  // loop that the compiler keeps whole). The hot passes capture by value, so that the inlined
  // loop keeps its pointers in registers instead of reloading them after every store to a
  // pair record.
  template <class Visit> void for_each_pair(int first, int last, Visit &&visit);
  // visit(i, j, h) for the bonds and the touching contacts
  template <class Visit> void for_each_interacting(int first, int last, Visit &&visit);

  using BrokenBonds = BrokenBondsMCA::Rows;
  // Where a pass over the records adds what it sums over pairs, for owned and ghost elements:
  // the serial style gives one sink for all records; pair_style mca/omp one per thread, with
  // the thread's own copies of the sums, reduced after the pass.
  struct PassSink {
    MCA::Accumulators acc;     // forces, torques, stress sums (4)
    double *strain_trace;      // shares of the strain-increment trace
    int **bond_events;         // bonds broken, bonds formed
    double *energy, *eatom;    // stored work: sum, per atom (if asked for)
    double *virial, **vatom;
    BrokenBonds *broken;
  };
  // the sums a pass adds to besides forces, energy and virial (which every force pass may)
  enum PassSums { SUMS_TRACE = 1, SUMS_STRESS = 2, SUMS_EVENTS = 4 };
  using Pass = std::function<void(int first, int last, const PassSink &sink)>;
  // runs pass(first, last, sink) over the owned elements; sums: PassSums it adds to
  virtual void run_pass(const Pass &pass, int sums);
  // around the passes of a force evaluation: the thread sums of energy and virial prepared,
  // and the forces, energy and virial complete
  virtual void begin_force_sums(int eflag, int vflag) {}
  virtual void end_force_sums(int eflag, int vflag);
  BrokenBonds broken_bonds;    // the serial sink's rows of store/local
  // runs loop(first, last) over the atoms [begin, end) (mca/omp: split among the threads); the
  // loop writes per-atom values of its own atoms only
  using AtomLoop = std::function<void(int first, int last)>;
  virtual void for_atoms(int begin, int end, const AtomLoop &loop) { loop(begin, end); }

  // at every reneighboring: the records refreshed by their store, new elements bonded, the
  // contact list's pairs sorted, and whether the elements are alike
  void update_pair_store();
  // the volume change of an element in one step beyond which a run is taken as unstable
  static constexpr double UNSTABLE_STEP_STRAIN = 0.5;
  void check_stable_strain();
  std::string most_moved_bond();
  // the offset of a bond's contact point, or nullptr (on the pair axis: the bonds inside a body
  // skip the offsets' kinematics and torques)
  double *offset_of(double *h) const
  {
    return surface_offsets && MCA::bond_has_offset(h) ? &h[MCA::H_OFFSET] : nullptr;
  }
  const double *offset_of(const double *h) const
  {
    return surface_offsets && MCA::bond_has_offset(h) ? &h[MCA::H_OFFSET] : nullptr;
  }
  void sum_bond_events();
  void reverse_ghost_forces();
  void check_finite_forces();
  template <int ALIKE> void mean_stress_increments();
  // whether the strain-trace pass of mean_stress_increments() ran in this step, leaving the bonds'
  // lengths in their records (H_LENGTH_NOW) for the passes after it
  bool lengths_known() const;
  // ALIKE (the passes below): every interacting element has one radius and one material
  // (elements_alike()), so every pair takes the symmetric forms of the kernels (mca_pair.h)
  template <int ALIKE> void force_passes(int eflag);
  // the radius every interacting element of all ranks had at the last reneighboring, or NaN if
  // they differ or the moduli do (decide_alike(), collective)
  double alike_radius;
  void decide_alike();
  // whether this rank's interacting elements, owned and ghost, still have that radius: the
  // passes of this rank take the symmetric forms (a command or fix may change the radii)
  bool elements_alike() const;
  template <int STRESS, int TRIAL, int CONTACTS, int OFFSETS, int ALIKE> void eval(int eflag);
  // eval() compiled with or without the surface bonds' offsets (a scene without free surfaces
  // does not pay for them)
  template <int STRESS, int TRIAL, int CONTACTS, int ALIKE> void eval_offsets(int eflag)
  {
    if (surface_offsets)
      eval<STRESS, TRIAL, CONTACTS, 1, ALIKE>(eflag);
    else
      eval<STRESS, TRIAL, CONTACTS, 0, ALIKE>(eflag);
  }
  template <int OFFSETS, int ALIKE> void strain_trace_pass();
  void tally_energy(const PassSink &sink, int i, int j, double work) const;
  void apply_pair_force(const PassSink &sink, int i, int j, const MCA::PairGeometry &g,
                        const double *h, const double *offset, bool alike = false) const;
  template <int ALIKE> void break_bonds_and_apply_forces();
  void break_bond(const PassSink &sink, int i, int j, double *h, const MCA::PairGeometry &g,
                  int criterion, int mode) const;
  bool start_cohesive_law(const PassSink &sink, int i, int j, double *h, const MCA::PairGeometry &g,
                          const MCA::FractureCriterion &c) const;
  void remember_means();
  void set_lagged_mean_increments();
  void plastic_return();
  void plastic_return(int first, int last);
  template <int ALIKE> void apply_corrected_forces(bool forces);
  void find_yield_violations();
  void zero_stress_sums();
  void reverse_stress_sums();
  void finish_averaged_stress();
  // what sum_bond_tensors() sums: the tractions, or the fabric of the bonds or of all pairs
  enum BondTensor { TRACTIONS, BOND_FABRIC, PAIR_FABRIC };
  void sum_bond_tensors(BondTensor what);
};

}    // namespace LAMMPS_NS

#endif
#endif
