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

#include "mca_cell.h"
#include "mca_material.h"
#include "mca_pair.h"
#include "mca_plasticity.h"
#include "pair.h"

#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// Many-body elastic interaction of MCA elements: pair forces (3) with the mean stress of each
// element entering the normal pair stress (6), split between unlike elements by (7)-(8), and
// the averaged element stress (4); plasticity (9)-(10), fracture (11)-(12), contacts, friction
// and welding. The physics is in the pure kernels (mca_pair.h, mca_contact.h, mca_plasticity.h,
// mca_fracture.h, mca_cell.h); this class runs them over the pair records and communicates. The
// records (mca_pair.h) persist with the elements in fix MCA/PAIRS (fix_mca_pairs.h): each pair
// once, on the element of the smaller atom ID, updated by the rank that owns it. The neighbor
// list serves to find the pairs to bond and the unbonded pairs that touch.
class PairMCA : public Pair {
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

  // pair_style settings
  enum { KINEMATIC, LAGGED };
  enum { PLANE_STRAIN, PLANE_STRESS };

  // intact bonds, broken bonds (over the elements' history) and unbonded pairs in contact,
  // over all ranks (collective)
  void global_bond_counts(double *counts);
  bool has_material(int type) const { return type_material[type] >= 0; }
  double shear_modulus(int type) const { return type_G[type]; }
  double bulk_modulus(int type) const { return type_K[type]; }
  // number of intact bonds of each owned atom (collective: communicates ghost contributions)
  void bonds_per_atom(double *count);
  // evaluates the averaged stress (4) of the current state into atom_style mca (collective)
  void update_averaged_stress();
  // per owned element: max |(1/V) sum q S n n - I| over the components (collective)
  void fabric_residual(double *residual);
  // before atoms migrate at a reneighboring (fix MCA/PAIRS): a pair that grew past the ghost
  // cutoff (a stretched bond, the contact a stretched bond broke into) widens it
  void grow_ghost_cutoff();
  // per owned element: (stress intensity - yield stress)/yield stress after the last return
  // (0 for elements that did not yield in the last step); nullptr without plasticity
  // (collective: a step that did not sum the corrected stresses evaluates them)
  const double *yield_violations();
  // fix mca/pressure: for the owned elements of the group, sums over their bonds in the current
  // geometry (with the shares of records on other ranks) of S n (the area vector of the bonded
  // faces) and of q S n n (Voigt), 9 values per row of sums, nmax rows (collective)
  void sum_bonded_sides(int groupbit, double **sums);
  // what a pressure on the open sides of owned element i adds, from its sums: the averaged stress
  // per unit pressure, -(I - F) (Voigt; F the fabric), and the strain trace per unit pressure
  // increment (pressure_trace_coefficient()); false (and zeros) if its cell has no open side
  bool open_side_response(int i, const double *sums, double *stress_per_pressure,
                          double &trace_per_pressure) const;

 protected:
  // settings
  double tolerance;           // relative gap (of the smaller diameter) within which pairs bond
  int coupling;               // mean-stress coupling: KINEMATIC (this step) or LAGGED (paper)
  double dt_factor;           // critical step = dt_factor * d_min / c_p,max
  bool free_surface_trace;    // the trace scale of surface cells applies (surface_trace free)
  bool use_surface_offset;    // bonds of free-surface elements get their offset (surface_offset)
  bool surface_offsets;       // some bond has an offset (the records hold H_SIZE values)
  int plane;                  // 2d: PLANE_STRAIN or PLANE_STRESS
  double thickness;           // 2d: thickness of the discs (cells are prisms of this height)
  int contact_setting;        // CONTACT_AUTO, CONTACT_ON or CONTACT_OFF (pair_style contact)
  enum { CONTACT_AUTO, CONTACT_ON, CONTACT_OFF };

  // materials
  MCA::MaterialLibrary library;
  std::vector<int> type_material;    // material index per atom type (-1: NULL)
  double *type_G, *type_K, *type_a, *type_rho, *type_pmod;
  // mean-stress increment per unit volumetric (in 2d: in-plane) strain increment, and the
  // out-of-plane stress increment per in-plane strain increment (2d plane strain: lambda)
  double *type_Kmean, *type_lambda_zz;
  int **type_bondable;
  // per pair of types (index itype * (ntypes + 1) + jtype): the criterion of the itype side,
  // the friction law and the bond-formation rule
  std::vector<MCA::FractureCriterion> side_criterion;
  std::vector<MCA::FrictionLaw> pair_friction;
  std::vector<MCA::BondForming> pair_forming;
  int any_fracture, any_contact, any_plastic, any_forming, any_friction_state, type_stride;
  int type_index(int itype, int jtype) const { return itype * type_stride + jtype; }
  bool interacting_types(int itype, int jtype) const
  {
    return type_material[itype] >= 0 && type_material[jtype] >= 0;
  }
  double *maxrad;

  class FixMCAPairs *store;
  // the list for the cell geometry and the bonding (the contacts' list, or an occasional one),
  // and the neighbours of each owned element from it (gather_neighbors()) while elements bond
  class NeighList *list_bonding;
  std::vector<int> neighbor_first, neighbor_index;

  class AtomVecMCA *avec;
  bigint stress_step;       // time step of the last averaged-stress evaluation
  bigint violation_step;    // time step the yield violations are of
  bigint natoms_checked;    // number of atoms when the partners were last checked for removal

  // the pairs of the contact list (list, half, both sides of a sub-domain boundary) that need
  // no check for a new contact: they have a record, or the other rank starts theirs
  std::vector<char> pair_settled;
  std::vector<int> pair_settled_first;
  // the rows (ii) of the contact list that have pairs without a record, in list order: a bonded
  // scene checks none each step
  std::vector<int> unsettled_rows;
  // records whose partner is not among this rank's atoms: (element, record)
  std::vector<std::pair<int, int>> missing_records;

  // per-atom work arrays (owned + ghost)
  int nmax;
  // per-atom scalar: strain-increment trace (kinematic coupling), bonds, 1/V (the correction),
  // the squared stress intensity (the fracture criteria)
  double *atom_work;
  double **fabric_sums;    // fabric_residual()'s sums while it takes them
  double **side_sums;      // sum_bonded_sides() while it communicates
  std::vector<class FixMCAPressure *> pressure_fixes;    // their pressures enter (4) and (6)
  bool stress_sums_wanted;    // the averaged stress was asked for, or the dynamics needs it
  // Where the passes sum (4) over pairs: the averaged stress itself, which holds the sums of
  // q S sym(n (x) T) until finish_averaged_stress() divides them by V (no array of its own).
  double **stress_sums() const;
  // an element of a type with a material and with its cell: it has an averaged stress (4)
  bool has_cell(int i) const;

  // the cells of new elements while bonds are made (owned + ghost): whether the element is new,
  // and its bonded faces in cell_faces
  std::vector<char> cell_is_new;
  std::vector<int> face_begin, face_count;
  std::vector<double> cell_offset;    // 3 per element: its offset if its cell is new (else 0)
  std::vector<MCA::CellFace> cell_faces;
  static constexpr int FACES_PER_COMM = 5;    // faces a forward communication carries
  int face_round_first;                       // the first face of the current round

  // what a communication moves: one mode per switch case in the pack/unpack functions
  int commflag;
  enum CommMode {
    COMM_DMEAN,       // forward: mean-stress increments
    COMM_GEOMETRY,    // forward: cell volume and faces of new elements
    COMM_RETURN,      // forward: the plastic return of each element
    COMM_AVERAGED,    // forward: averaged stress
    COMM_SCALAR,      // reverse: atom_work
    COMM_STRESS,      // reverse: stress sums
    COMM_EVENTS,      // reverse: bonds broken and formed this step
    COMM_FORCE,       // reverse (newton off): forces, torques and per-atom energy and virial
    COMM_SIDES        // reverse: sum_bonded_sides()
  };
  [[noreturn]] void unknown_comm_mode() const;

  // fracture and bond formation: bonds broken and formed per element in the step (owned + ghost),
  // and the broken-bond records (pair_style store/local)
  int **bond_events;
  class FixStoreLocal *fix_store_local;
  std::string store_local_id;
  bool store_local_created;    // by this pair style (a user's own fix is left alone)
  int store_local_every;
  std::vector<int> store_local_values;
  enum { SL_ID1, SL_ID2, SL_TIME, SL_X, SL_Y, SL_Z, SL_CRITERION, SL_MODE, SL_SIGMA, SL_TAU };

  // plasticity (9)-(10), per atom (owned + ghost): the element's return (M_i, the scale of its
  // mean, 1 except in 2d plane stress, and the mean it scales about; one record, which the pairs
  // of the correction pass read for both their elements), and the relative distance of the
  // corrected averaged stress from the yield surface
  MCA::ElementReturn *element_return;
  double *yield_violation;
  bool violations_wanted;    // output asked for them: the array exists from then on
  void find_yield_violations();
  std::vector<double> previous_mean;

  void set_defaults();
  void allocate();
  void grow_work_arrays();
  void destroy_work_arrays();
  void read_material_file(const std::string &);
  void check_sizes();
  void check_timestep();
  bool set_ghost_cutoff();
  double logged_ghost_cutoff;    // the last communication cutoff the log reported

  // The one pair iterator of the passes: visit(i, j, h) for every record h (mca_pair.h) of the
  // owned elements i in [first, last) with its partner j (owned or ghost), in record order.
  template <class Visit> void for_each_pair(int first, int last, Visit &&visit);
  // visit(i, j, h) for the bonds and the touching contacts. The hot passes capture by value, so
  // that the inlined loop keeps its pointers in registers instead of reloading them after every
  // store to a pair record.
  template <class Visit> void for_each_interacting(int first, int last, Visit &&visit);

  // rows of pair_style store/local for the bonds broken in a pass, with the elements of each
  struct BrokenBonds {
    std::vector<double> values;
    std::vector<int> atoms;
  };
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
  BrokenBonds broken_bonds;    // the serial sink's rows
  // runs loop(first, last) over the atoms [begin, end) (mca/omp: split among the threads); the
  // loop writes per-atom values of its own atoms only
  using AtomLoop = std::function<void(int first, int last)>;
  virtual void for_atoms(int begin, int end, const AtomLoop &loop) { loop(begin, end); }
  void store_broken_bonds(BrokenBonds &broken);
  // whether the record of the pair i-j (d: from i to j) belongs to i: the smaller atom ID, and
  // of an element and its own periodic image the image ahead
  static bool owns_pair(tagint ti, tagint tj, const double *d);
  // the record of owned element i for its partner j, or -1
  int find_record(int i, int j) const;

  // at every reneighboring: the records in atom order, their partners' local indices, the
  // records of removed partners dropped, cells of elements that lost bonded partners closed
  // anew, new elements bonded
  void update_pair_store();
  void follow_renumbered_ids(std::vector<int> &lost_partner);
  double image_deviation(int i, int m, const double *d_old) const;
  void resolve_partners_into(std::vector<int> &lost_partner, bool check);
  void find_removed_partners(std::vector<int> &lost_partner);
  void fit_record_size();
  // the volume change of an element in one step beyond which a run is taken as unstable
  static constexpr double UNSTABLE_STEP_STRAIN = 0.5;
  tagint first_by_atom_id(tagint local_first) const;
  void check_stable_strain();
  static bool at_free_surface(const MCA::ElementCell &, const std::vector<double> &others);
  // the offset of a bond's contact point, or nullptr (on the pair axis)
  double *offset_of(double *h) const
  {
    return surface_offsets && h[MCA::H_STATE] == MCA::BONDED ? &h[MCA::H_OFFSET] : nullptr;
  }
  const double *offset_of(const double *h) const
  {
    return surface_offsets && h[MCA::H_STATE] == MCA::BONDED ? &h[MCA::H_OFFSET] : nullptr;
  }
  void settle_listed_pairs();
  void start_contacts();
  bool create_bonds();
  void gather_neighbors();
  void compute_cells();
  double cell_trace_scale(const MCA::ElementCell &cell, int itype,
                          const std::vector<double> &others) const;
  static void fabric_eigenvalues(const double *fabric, bool planar, double *ascending);
  // net area vector of an element's bonded faces, relative to V/R, above which it has an open
  // side (open_side_response())
  static constexpr double OPEN_SIDE_AREA = 0.1;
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
  bool elements_alike() const;
  bool moduli_alike = false;    // all materials of the types have the moduli the pair kernels use
  bool every_type_interacts = false;    // no type is NULL in pair_coeff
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
  // centre distance, relative to the radius, below which two elements count as coincident
  static constexpr double COINCIDENT = 1e-6;
  [[noreturn]] void coincident_error(int i, int j) const;
  void tally_energy(const PassSink &sink, int i, int j, double work) const;
  void apply_pair_force(const PassSink &sink, int i, int j, const MCA::PairGeometry &g,
                        const double *h, const double *offset, bool alike = false) const;
  template <int ALIKE> void break_bonds_and_apply_forces();
  void break_bond(const PassSink &sink, int i, int j, double *h, const MCA::PairGeometry &g,
                  int criterion, int mode) const;
  void record_broken_bond(BrokenBonds &broken, int i, int j, const double *h,
                          const MCA::PairGeometry &g, int criterion, int mode) const;
  void remember_means();
  void set_lagged_mean_increments();
  void plastic_return();
  void plastic_return(int first, int last);
  template <int ALIKE> void apply_corrected_forces(bool forces);
  void zero_stress_sums(int from = 0);
  void reverse_stress_sums();
  void finish_averaged_stress();
  void sum_bond_tensors(bool fabric);
};

}    // namespace LAMMPS_NS

#endif
#endif
