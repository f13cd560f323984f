/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: pair_style mca
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mca,PairMCA);
// clang-format on
#else

#ifndef LMP_PAIR_MCA_H
#define LMP_PAIR_MCA_H

#include "mca_material.h"
#include "pair.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Many-body elastic interaction of MCA elements: pair forces (3) with the mean stress of each
// element entering the normal pair stress (6), split between unlike elements by (7)-(8), and
// the averaged element stress (4). Bond state and per-pair history live in a FixNeighHistory.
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
  void transfer_history(double *, double *, int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

  // per-pair history layout in FixNeighHistory: state, area, length and vector of the pair at
  // the last step, normal and tangential stress, stored work (bonds) or elastic energy
  // (contacts); for unbonded pairs the centre distance of zero normal stress, the Dieterich state
  // and the time held under bond-forming conditions. The strain-trace pass reads only the first
  // three, which sit together in memory.
  enum {
    H_STATE = 0, H_AREA = 1, H_ROLD = 2, H_DOLD = 3, H_SIGMA = 6, H_TAU = 7, H_WORK = 10,
    H_RZERO = 11, H_THETA = 12, H_CLOCK = 13, H_SIZE = 14
  };
  // pair states: a bond, an unbonded pair in contact, an unbonded pair apart
  enum { BONDED = 1, CONTACT = 2, SEPARATED = 3 };
  enum { KINEMATIC, LAGGED };
  enum { PLANE_STRAIN, PLANE_STRESS };

  double critical_timestep() const { return dt_critical; }
  bigint bond_count() const { return nbonds_total; }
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
  // per owned element: (stress intensity - yield stress)/yield stress after the last return
  // (0 for elements that did not yield in the last step)
  const double *yield_violations() const { return yield_violation; }

 protected:
  // settings
  double tolerance;      // relative gap (of the smaller diameter) within which pairs bond
  int coupling;          // mean-stress coupling: KINEMATIC (this step) or LAGGED (paper)
  double dt_factor;      // critical step = dt_factor * d_min / c_p,max
  int plane;             // 2d: PLANE_STRAIN or PLANE_STRESS
  double thickness;      // 2d: thickness of the discs (cells are prisms of this height)
  int contact_setting;   // CONTACT_AUTO, CONTACT_ON or CONTACT_OFF (pair_style contact)
  enum { CONTACT_AUTO, CONTACT_ON, CONTACT_OFF };

  // materials
  std::string material_file;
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
  int any_fracture, any_contact, type_stride;
  int type_index(int itype, int jtype) const { return itype * type_stride + jtype; }
  double *maxrad;

  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  class NeighList *list_full;    // occasional full list for the cell geometry

  class AtomVecMCA *avec;
  double dt_critical;
  bigint nbonds_total;
  bigint stress_step;    // time step of the last averaged-stress evaluation

  // per-atom work arrays (owned + ghost)
  int nmax;
  double *atom_work;       // per-atom scalar: strain-increment trace (kinematic coupling), bond counts
  double **stress_sum;     // volume-weighted stress sums (4) before division by V
  static constexpr int MAXFACE = 64;
  int *face_count;
  double **face_tag, **face_area;    // cell faces of each element: partner tag and area

  int commflag;
  enum { COMM_DMEAN, COMM_GEOMETRY, COMM_SCALAR, COMM_STRESS, COMM_RETURN, COMM_AVERAGED, COMM_BROKEN };

  // fracture and bond formation: counts since the last bond count (this rank), broken bonds
  // per element of the step (owned + ghost), and the broken-bond records (pair_style store/local)
  bigint nbroken_local = 0, nformed_local = 0;
  double *broken_work = nullptr;
  class FixStoreLocal *fix_store_local = nullptr;
  std::string store_local_id;
  int store_local_every = 0;
  std::vector<int> store_local_values;
  std::vector<double> store_local_row;
  enum { SL_ID1, SL_ID2, SL_TIME, SL_X, SL_Y, SL_Z, SL_CRITERION, SL_MODE, SL_SIGMA, SL_TAU };

  // plasticity (9)-(10), per atom (owned + ghost): M_i, the mean stress it scales about and the
  // scale of that mean (1 except in 2d plane stress), the trial intensity, and the relative
  // distance of the corrected averaged stress from the yield surface
  double *return_scale, *return_mean, *return_alpha, *trial_intensity, *yield_violation;
  int any_plastic;
  std::vector<double> previous_mean;

  void allocate();
  void grow_work_arrays();
  void destroy_work_arrays();
  void destroy_face_tables();
  void read_material_file(const std::string &);
  void check_timestep();
  void create_bonds();
  void compute_cells();
  double face_area_of(int, tagint) const;
  void mean_stress_increments();
  template <int STRESS, int TRIAL, int CONTACTS> void eval(int eflag);
  // centre distance, relative to the radius, below which two elements count as coincident
  static constexpr double COINCIDENT = 1e-6;
  void coincident_error(int i, int j) const;
  void start_contact(int i, int j, double *h, const double *d, double r);
  bool update_contact(int i, int j, double *h, double r, double kn);
  double slip(double *h, double kn, const MCA::FrictionLaw &friction);
  void break_bonds_and_apply_forces();
  void break_bond(int i, int j, double *h, const double *n, double qi, double r, int criterion, int mode);
  void apply_pair_force(int i, int j, double qi, double qj, double S, const double *n,
                        const double *d, double sigma, const double *tau);
  void remember_means();
  void plastic_return();
  void apply_corrected_forces(bool forces);
  void zero_stress_sums(int from = 0);
  void add_pair_stress(int i, int j, double qi, double qj, double S, const double *n,
                       double sigma, const double *tau);
  void reverse_stress_sums();
  void finish_averaged_stress(bool lagged_increment);
  void sum_bond_tensors(bool fabric);
  void count_bonds();
};

}    // namespace LAMMPS_NS

#endif
#endif
