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

  // per-pair history layout in FixNeighHistory
  enum { H_DOLD = 0, H_SIGMA = 3, H_TAU = 4, H_AREA = 7, H_STATE = 8, H_WORK = 9, H_SIZE = 10 };
  enum { UNBONDED = 0, BONDED = 1 };
  enum { KINEMATIC, LAGGED };
  enum { PLANE_STRAIN, PLANE_STRESS };

  double critical_timestep() const { return dt_critical; }
  bigint bond_count() const { return nbonds_total; }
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

  // materials
  std::string material_file;
  MCA::MaterialLibrary library;
  std::vector<int> type_material;    // material index per atom type (-1: NULL)
  double *type_G, *type_K, *type_a, *type_rho;
  // mean-stress increment per unit volumetric (in 2d: in-plane) strain increment, and the
  // out-of-plane stress increment per in-plane strain increment (2d plane strain: lambda)
  double *type_Kmean, *type_lambda_zz;
  int **type_bondable;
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
  static constexpr int MAXFACE = 32;
  int *face_count;
  double **face_tag, **face_area;    // cell faces of each element: partner tag and area

  int commflag;
  enum { COMM_DMEAN, COMM_GEOMETRY, COMM_SCALAR, COMM_STRESS, COMM_RETURN };

  // plasticity (9)-(10), per atom (owned + ghost): M_i, the mean stress it scales about and the
  // scale of that mean (1 except in 2d plane stress), the trial intensity, and the relative
  // distance of the corrected averaged stress from the yield surface
  double *return_scale, *return_mean, *return_alpha, *trial_intensity, *yield_violation;
  int any_plastic;
  double yield_violation_max;    // largest |violation| of the last step, over all ranks
  std::vector<double> previous_mean;

  void allocate();
  void grow_work_arrays();
  void destroy_work_arrays();
  void read_material_file(const std::string &);
  void check_timestep();
  void create_bonds();
  void compute_cells();
  double face_area_of(int, tagint) const;
  void mean_stress_increments();
  template <int STRESS, int TRIAL> void eval(int eflag);
  void apply_pair_force(int i, int j, double qi, double qj, double S, const double *n,
                        const double *d, double sigma, const double *tau);
  void remember_means();
  void plastic_return();
  void apply_corrected_forces();
  void zero_stress_sums();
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
