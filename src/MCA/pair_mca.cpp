/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   pair_style mca: the LAMMPS side of the MCA interaction (settings, materials, lists,
   communication, bookkeeping); the physics is in the kernels it calls.
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mca_pairs.h"
#include "force.h"
#include "material_file_mca.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include "mca_contact.h"
#include "mca_fracture.h"
#include "mca_physics.h"
#include "mca_plasticity.h"
#include "mca_principal_stress.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

using namespace LAMMPS_NS;
using namespace MCA;

static const char cite_mca[] =
    "pair_style mca: doi:10.3221/IGF-ESIS.24.04\n\n"
    "@Article{Psakhie2013,\n"
    " author = {S. G. Psakhie and E. V. Shilko and A. Yu. Smolin and S. V. Astafurov and "
    "V. V. Ovcharenko},\n"
    " title = {Development of a formalism of movable cellular automaton method for numerical "
    "modeling of fracture of heterogeneous elastic-plastic materials},\n"
    " journal = {Frattura ed Integrit\\`a Strutturale},\n"
    " year = 2013, volume = 24, pages = {26--59},\n"
    " doi = {10.3221/IGF-ESIS.24.04}\n}\n\n";

/* ---------------------------------------------------------------------- */

PairMCA::PairMCA(LAMMPS *lmp) :
    Pair(lmp), any_contact(false), surface_offsets(false), maxrad(nullptr), store(nullptr),
    bonding(lmp), contacts(lmp), list_bonding(nullptr), avec(nullptr), stress_step(-1),
    violation_step(-1), nmax(0), strain_trace(nullptr), stress_sum(nullptr),
    inverse_volume(nullptr), intensity_squared(nullptr), bond_events(nullptr),
    element_return(nullptr), yield_violation(nullptr), violations_wanted(false),
    stress_sums_wanted(false), stress_rows(nullptr), commflag(COMM_DMEAN), broken_log(lmp),
    alike_radius(0.0)
{
  if (lmp->citeme) lmp->citeme->add(cite_mca);
  single_enable = 0;
  restartinfo = 0;    // like pair eam: pair_style and pair_coeff are given again after read_restart
  manybody_flag = 1;
  one_coeff = 1;
  finitecutflag = 1;
  // the largest forward message: the averaged stress
  comm_forward = 6;
  comm_reverse = 6;
  store = FixMCAPairs::instance(lmp);
}

PairMCA::~PairMCA()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    delete[] maxrad;
  }
  destroy_work_arrays();
}

/* ---------------------------------------------------------------------- */

void PairMCA::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  maxrad = new double[n]();
}

void PairMCA::settings(int narg, char **arg)
{
  // the element mass is density times volume, a pair force stress times area, the energy
  // stress times volume: right in the unit styles in which stress is force per area
  if (force->nktv2p != 1.0)
    error->all(FLERR,
               "Pair style mca does not support units {}, whose pressure is not force per area "
               "(a conversion factor of {}): use units si, cgs, micro, nano or lj",
               update->unit_style, force->nktv2p);
  parse(lmp, narg, arg, broken_log);
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE M1 M2 ... (one material name or NULL per atom type)
------------------------------------------------------------------------- */

void PairMCA::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Incorrect args for pair_style mca coefficients: expected * * FILE and {} "
               "material names (or NULL), got {} words",
               ntypes, narg);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR,
               "Incorrect args for pair_style mca coefficients: use pair_coeff * * FILE ...");

  std::vector<std::string> names(ntypes + 1);
  for (int t = 1; t <= ntypes; t++) names[t] = arg[2 + t];
  try {
    table =
        build_type_table(read_material_file(lmp, arg[2]), names, domain->dimension, plane, arg[2]);
  } catch (MaterialError &e) {
    error->all(FLERR, e.what());
  }
  // a NULL material does not interact: standalone its pairs are set (without interaction),
  // under pair_style hybrid they are left to the other sub-styles
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      setflag[i][j] = force->pair == this || table.interacting(i, j) ? 1 : 0;
  // unbonded pairs interact (contact) only in scenes that can have them, so that a single
  // bonded body runs the bonded loop alone
  if (contact_setting == CONTACT_OFF && table.any_fracture)
    error->all(FLERR,
               "Pair style mca contact no: material file {} gives fracture criteria, whose "
               "broken bonds are contacts",
               arg[2]);
  any_contact = contact_setting == CONTACT_ON ||
      (contact_setting == CONTACT_AUTO && (table.any_fracture || table.unbonded_physics));
}

/* ---------------------------------------------------------------------- */

void PairMCA::init_style()
{
  avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
  if (!avec) error->all(FLERR, "Pair style mca requires atom style mca");
  if (!comm->ghost_velocity)
    error->all(FLERR,
               "Pair style mca requires ghost atoms store velocity: use comm_modify vel yes");
  // a force evaluation advances the pair records by a step: the trial configurations of a
  // line search would be taken as motion
  if (update->whichflag == 2)
    error->all(FLERR,
               "Pair style mca does not support minimize: its pair stresses follow the "
               "path of the elements; relax with run and a damping fix (fix viscous, fix "
               "damping/cundall) instead");

  // the largest reverse message: the stress sums (6), or with newton off for pairs and bonds
  // (LAMMPS then sums no ghost forces) the ghosts' forces, torques, energy and virial (13)
  comm_reverse = force->newton ? 6 : 13;
  // the loads register again in their init(), which follows this one
  surface_loads.clear();
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Pair style mca requires an atom map: use atom_modify map yes");
  if (domain->dimension == 3 && (plane != MCA::PLANE_STRAIN || thickness != 1.0) && comm->me == 0)
    error->warning(FLERR,
                   "Pair style mca: plane and thickness apply to 2d runs; this 3d run "
                   "ignores them");
  store = FixMCAPairs::instance(lmp);
  store->fit_record_size(any_contact, table.any_friction_state, table.any_softening);
  surface_offsets = store->has_offsets();

  // the records hold the bonds; a list every step only finds the unbonded pairs that touch,
  // and holds each pair with a ghost on both ranks, so that the rank owning the pair's record
  // starts it. The bonding takes the same kind of list: that one with contacts, else its own,
  // built when elements bond.
  if (any_contact)
    neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_NEWTON_OFF);
  else
    neighbor
        ->add_request(
            this, NeighConst::REQ_SIZE | NeighConst::REQ_NEWTON_OFF | NeighConst::REQ_OCCASIONAL)
        ->set_id(1);

  // largest radius per type, for the cutoffs (as pair granular)
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = std::max(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);

  // every MCA type must have a material; elements of NULL types do not interact
  for (int i = 0; i < atom->nlocal; i++)
    if (table.has_material(atom->type[i]) && atom->radius[i] <= 0.0)
      error->one(FLERR, "Pair style mca requires atoms with a positive radius (atom {})",
                 atom->tag[i]);

  check_sizes(lmp, table, any_contact);
  check_timestep(lmp, table);
  double pair_cut = 0.0;
  for (int t = 1; t <= ntypes; t++) pair_cut = std::max(pair_cut, 2.0 * maxrad[t]);
  store->set_ghost_cutoff(pair_cut);

  broken_log.init();
  if (comm->me == 0)
    utils::logmesg(lmp, "pair mca: {}{}{}\n", table.any_plastic ? "plasticity, " : "",
                   table.any_fracture ? "fracture, " : "",
                   any_contact ? "contacts of unbonded pairs" : "bonded pairs only");
}

void PairMCA::init_list(int id, NeighList *ptr)
{
  if (id == 0) list = ptr;
  list_bonding = ptr;
}

double PairMCA::init_one(int i, int j)
{
  // a NULL material does not interact (no cutoff); under pair_style hybrid its pairs are not
  // mapped to this style at all
  if (!table.interacting(i, j)) return 0.0;
  return maxrad[i] + maxrad[j];
}

/* ---------------------------------------------------------------------- */

void PairMCA::destroy_work_arrays()
{
  memory->destroy(strain_trace);
  memory->destroy(stress_sum);
  memory->destroy(inverse_volume);
  memory->destroy(intensity_squared);
  memory->destroy(element_return);
  memory->destroy(yield_violation);
  memory->destroy(bond_events);
}

// Each array exists only in the scenes that use it: the plastic return and its corrections, the
// fracture criteria, the bond events of fracture and welding; the stress sums where the dynamics
// sums the averaged stress, or once output asked for it (sum_bond_tensors()).
void PairMCA::grow_work_arrays()
{
  const bool plastic = table.any_plastic, fracture = table.any_fracture,
             events = table.any_fracture || table.any_forming;
  const bool violations = plastic && violations_wanted;
  stress_sums_wanted = stress_sums_wanted || plastic || fracture || coupling == LAGGED;
  if (atom->nmax > nmax) {
    destroy_work_arrays();
    nmax = atom->nmax;
  }
  // an array the scene needs now is made, one it no longer needs goes; the others keep their
  // values (this step's plastic return, when output first asks for the yield violations)
  auto fit = [this](auto *&array, bool needed, const char *name) {
    if (needed && !array)
      memory->create(array, nmax, name);
    else if (!needed && array)
      memory->destroy(array);
  };
  auto fit_rows = [this](auto **&array, bool needed, int cols, const char *name) {
    if (needed && !array)
      memory->create(array, nmax, cols, name);
    else if (!needed && array)
      memory->destroy(array);
  };
  fit(strain_trace, true, "pair:strain_trace");
  fit_rows(stress_sum, stress_sums_wanted, 6, "pair:stress_sum");
  fit(element_return, plastic, "pair:element_return");
  fit(inverse_volume, plastic, "pair:inverse_volume");
  fit(intensity_squared, fracture, "pair:intensity_squared");
  fit_rows(bond_events, events, 2, "pair:bond_events");
  if (violations && !yield_violation) {
    fit(yield_violation, true, "pair:yield_violation");
    for (int i = 0; i < nmax; i++) yield_violation[i] = 0.0;
    violation_step = -1;
  }
  fit(yield_violation, violations, "pair:yield_violation");
}

/* ----------------------------------------------------------------------
   the pair iterator of every pass, and what the passes share
------------------------------------------------------------------------- */

// defined ahead of the per-atom loops, which inline it
inline bool PairMCA::has_cell(int i) const
{
  return table.has_material(atom->type[i]) && avec->volume[i] > 0.0;
}

template <class Visit>
MCA_LOOP void PairMCA::for_each_pair(int first_atom, int last_atom, Visit &&visit)
{
  const FixMCAPairs::View records = store->view();
  for (int i = first_atom; i < last_atom; i++) {
    const int end = records.first[i] + records.count[i];
    for (int k = records.first[i]; k < end; k++)
      visit(i, records.partner[k], &records.records[records.stride * k]);
  }
}

template <class Visit>
MCA_LOOP void PairMCA::for_each_interacting(int first_atom, int last_atom, Visit &&visit)
{
  for_each_pair(first_atom, last_atom, [&](int i, int j, double *h) {
    if (interacts(h)) visit(i, j, h);
  });
}

// One sink for all records. Every pair is computed once, by the rank of its record: a ghost's
// share always goes back to its owner (LAMMPS does it for forces with newton on,
// reverse_ghost_forces() with newton off).
void PairMCA::run_pass(const Pass &pass, int)
{
  const PassSink sink{{atom->f, atom->torque, stress_sums(), atom->nlocal},
                      strain_trace,
                      bond_events,
                      &eng_vdwl,
                      eatom,
                      virial,
                      vatom,
                      &broken_bonds};
  pass(0, atom->nlocal, sink);
  broken_log.store(broken_bonds);
}

void PairMCA::end_force_sums(int, int)
{
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   At a reneighboring: the records refreshed (fix MCA/PAIRS), the elements that are new or lost
   bonded partners bonded, the pairs of the contact list sorted.
------------------------------------------------------------------------- */

void PairMCA::update_pair_store()
{
  const FixMCAPairs::Rules rules{[this](int itype, int jtype) {
                                   return table.interacting(itype, jtype);
                                 },
                                 cutsq};
  if (store->refresh(rules)) {
    if (bonding.bond_new_elements({tolerance, thickness, use_surface_offset, balance_surface_cells},
                                  table, store, list_bonding))
      surface_offsets = store->has_offsets();
    store->remember_bonds();
  }
  if (any_contact) contacts.sort_pairs(list, table, store);
  decide_alike();
}

/* ----------------------------------------------------------------------
   Mean-stress increment of every element over this step (the a_i dsigma_mean^i of (6)).
   KINEMATIC: K_i times the trace of the element's averaged strain increment,
   (1/V_i) sum_j S_ij dq_ij, from this step's pair displacements (strain_trace_shares()), times
   the trace scale of its cell (1 inside the body, cell_trace_scale() at free surfaces); it
   makes the ensemble's bulk response exact for any nu, and keeps a stiff element's mean stress
   from following the strain of its soft neighbours (which made inclusions of 100x contrast
   unstable). LAGGED: the paper's previous-step value.
------------------------------------------------------------------------- */

bool PairMCA::lengths_known() const
{
  return coupling == KINEMATIC || domain->dimension == 2;
}

// Each pair's share of its elements' strain traces over the step, summed into strain_trace (bonds
// and contacts carry the strain); with OFFSETS, with the motion of the surface bonds' contact
// points by the elements' relative rotation.
template <int OFFSETS, int ALIKE> void PairMCA::strain_trace_pass()
{
  double **x = atom->x;
  double **omega = atom->omega;
  double *radius = atom->radius;
  const int *type = atom->type;
  const double *pmod = table.pmod.data();
  // the elements turn over a step, not in a setup call (eval())
  const double dt_turn = update->setupflag ? 0.0 : update->dt;
  run_pass(
      [=](int first, int last, const PassSink &sink) {
        double *trace = sink.strain_trace;
        for_each_interacting(first, last, [=](int i, int j, double *h) {
          const PairGeometry g(x[i], x[j]);
          const double r = std::sqrt(g.rsq);
          // a bond has no use for the contact distance: it keeps the length for the force pass
          if (h[H_STATE] == BONDED) h[H_LENGTH_NOW] = r;
          double share_i, share_j, dr_offset = 0.0;
          if (OFFSETS && bond_has_offset(h)) {
            double moved[3];
            offset_motion(&h[H_OFFSET], omega[i], omega[j], dt_turn, moved);
            dr_offset = dot3(moved, g.d) / r;
          }
          strain_trace_shares(h, r, radius[i], radius[j], pmod[type[i]], pmod[type[j]], share_i,
                              share_j, dr_offset, ALIKE);
          trace[i] += share_i;
          trace[j] += share_j;
        });
      },
      SUMS_TRACE);
}

template <int ALIKE> void PairMCA::mean_stress_increments()
{
  const int nlocal = atom->nlocal;
  double *dmean = avec->dmean;
  const bool planar = domain->dimension == 2;
  if (coupling == LAGGED && update->setupflag) {
    // the previous step's increment was applied already; a setup call must not add it again
    for (int i = 0; i < nlocal; i++) dmean[i] = 0.0;
  }
  // the strain trace of the step: the kinematic coupling needs it, and so does szz in 2d
  if (coupling == KINEMATIC || planar) {
    const int *type = atom->type;
    const int nall = nlocal + atom->nghost;
    double *trace_sum = strain_trace;
    for_atoms(0, nall, [=](int first, int last) {
      std::fill(trace_sum + first, trace_sum + last, 0.0);
    });
    if (surface_offsets)
      strain_trace_pass<1, ALIKE>();
    else
      strain_trace_pass<0, ALIKE>();
    commflag = COMM_TRACE;
    comm->reverse_comm(this);
    const double *volume = avec->volume;
    const double *Kmean = table.Kmean.data(), *lambda_zz = table.lambda_zz.data();
    const double *trace_scale = free_surface_trace ? avec->trace_scale : nullptr;
    double *szz = avec->szz, *ptrace = avec->ptrace;
    const bool loaded = !surface_loads.empty();
    for_atoms(0, nlocal, [=](int first, int last) {
      for (int i = first; i < last; i++) {
        const int t = type[i];
        if (!has_cell(i)) {
          if (coupling == KINEMATIC) dmean[i] = 0.0;
          continue;
        }
        double trace = (trace_scale ? trace_scale[i] : 1.0) * trace_sum[i] / volume[i];
        // the surface loads' share of the trace is state of the element (a data file, a
        // restart, a fix defined again or removed: the trace takes only its change)
        if (loaded || ptrace[i] != 0.0) {
          double now = 0.0;
          for (const SurfaceLoad *load : surface_loads) now += load->pressure_trace(i);
          trace += now - ptrace[i];
          ptrace[i] = now;
        }
        if (coupling == KINEMATIC) dmean[i] = Kmean[t] * trace;
        if (planar) szz[i] += lambda_zz[t] * trace;
      }
    });
    if (coupling == KINEMATIC) check_stable_strain();
  }
  commflag = COMM_DMEAN;
  comm->forward_comm(this);
}

/* ---------------------------------------------------------------------- */

void PairMCA::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_work_arrays();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if (!force->newton) {
    // LAMMPS clears the ghosts' forces, energy and virial only with newton on (for pairs or
    // bonds, when it also sums them into their owners); this style always writes them
    for (int i = nlocal; i < nall; i++) {
      for (int k = 0; k < 3; k++) atom->f[i][k] = atom->torque[i][k] = 0.0;
      if (eflag_atom) eatom[i] = 0.0;
      if (vflag_atom)
        for (int k = 0; k < 6; k++) vatom[i][k] = 0.0;
    }
  }
  if (update->setupflag || neighbor->ago == 0) update_pair_store();
  for (SurfaceLoad *load : surface_loads) load->update_open_sides();
  if (bond_events) {
    int **events = bond_events;
    for_atoms(0, nall, [=](int first, int last) {
      for (int i = first; i < last; i++) events[i][0] = events[i][1] = 0;
    });
  }

  begin_force_sums(eflag, vflag);
  if (elements_alike())
    force_passes<1>(eflag);
  else
    force_passes<0>(eflag);
  end_force_sums(eflag, vflag);
  if (bond_events) sum_bond_events();
  if (!force->newton) reverse_ghost_forces();
  // a force that is not a number would only show as nan in the thermo output: at the setup of a
  // run and at every energy evaluation, stop instead, naming an element (or the unstable step
  // that led to it)
  if (update->setupflag || eflag_global) {
    store->report_deferred_error();
    check_finite_forces();
  }
}

// The passes of a force evaluation. The averaged stress enters the dynamics only with the lagged
// coupling or plasticity; otherwise it is evaluated when asked for (compute mca/atom), and the
// elastic loop does not pay for it. Plasticity splits the loop: trial stresses, radial return,
// corrected forces. Fracture adds a pass after the averaged stress is known: the criteria (11) of
// every bond need the averaged stress of both elements, and the forces follow the breaking.
template <int ALIKE> void PairMCA::force_passes(int eflag)
{
  mean_stress_increments<ALIKE>();
  if (coupling == LAGGED) remember_means();
  if (table.any_plastic || table.any_fracture) {
    if (any_contact)
      eval_offsets<1, 1, 1, ALIKE>(eflag);
    else
      eval_offsets<1, 1, 0, ALIKE>(eflag);
    if (table.any_plastic) {
      plastic_return();
      apply_corrected_forces<ALIKE>(!table.any_fracture);
    }
    if (table.any_fracture) break_bonds_and_apply_forces<ALIKE>();
  } else if (coupling == LAGGED) {
    if (any_contact)
      eval_offsets<1, 0, 1, ALIKE>(eflag);
    else
      eval_offsets<1, 0, 0, ALIKE>(eflag);
  } else {
    if (any_contact)
      eval_offsets<0, 0, 1, ALIKE>(eflag);
    else
      eval_offsets<0, 0, 0, ALIKE>(eflag);
  }
}

// Whether the n values v are value, bit for bit. It runs every step, in the serial part of a
// threaded step: integer operations, which the compiler vectorises, unlike comparisons of doubles
// or a running minimum and maximum (a radius of -0 against 0 takes the general forms).
static bool all_bitwise_equal(const double *v, int n, double value)
{
  uint64_t bits, differ = 0;
  std::memcpy(&bits, &value, sizeof bits);
  for (int i = 0; i < n; i++) {
    uint64_t vi;
    std::memcpy(&vi, &v[i], sizeof vi);
    differ |= vi ^ bits;
  }
  return differ == 0;
}

// Whether every interacting element of all ranks has the radius of every other, and every
// material the moduli of every other, at a reneighboring (collective).
void PairMCA::decide_alike()
{
  alike_radius = std::numeric_limits<double>::quiet_NaN();
  if (!table.moduli_alike) return;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  int first = 0;
  while (first < nlocal && !table.has_material(type[first])) first++;
  // (-smallest, largest) radius of all ranks' interacting elements; a rank with several radii
  // holds (max, max), which no pair (-r, r) matches
  constexpr double most = std::numeric_limits<double>::max();
  double range[2] = {-most, -most};
  if (first < nlocal) {
    const double r0 = radius[first];
    bool several = false;
    if (table.every_type_interacts)
      several = !all_bitwise_equal(radius + first, nlocal - first, r0);
    else
      for (int i = first; i < nlocal; i++)
        several |= table.has_material(type[i]) && radius[i] != r0;
    range[0] = several ? most : -r0;
    range[1] = several ? most : r0;
  }
  MPI_Allreduce(MPI_IN_PLACE, range, 2, MPI_DOUBLE, MPI_MAX, world);
  if (-range[0] == range[1]) alike_radius = range[1];
}

// Per step, without a collective: a radius changed since the reneighboring (fix adapt) shows on
// every rank that holds the element, owned or ghost, and those ranks take the general forms.
bool PairMCA::elements_alike() const
{
  if (std::isnan(alike_radius)) return false;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  if (table.every_type_interacts) return all_bitwise_equal(radius, nall, alike_radius);
  for (int i = 0; i < nall; i++)
    if (table.has_material(type[i]) && radius[i] != alike_radius) return false;
  return true;
}

// A run past its stable time step grows without bound; before its positions are far enough out
// for LAMMPS' binning to fail, some element changes its volume by a large fraction in one step,
// which no stable step does (the strain of a step is of the order of v dt / d). Checked every
// step on each rank, and reported by fix MCA/PAIRS before atoms next migrate (a blow-up outruns
// a check at the reneighborings: atoms are lost first), or at the next energy evaluation or the
// end of the run.
void PairMCA::check_stable_strain()
{
  const double *dmean = avec->dmean, *Kmean = table.Kmean.data();
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  std::atomic<tagint> first_bad{MAXTAGINT};
  for_atoms(0, atom->nlocal, [&](int first, int last) {
    tagint bad = MAXTAGINT;
    for (int i = first; i < last; i++)
      if (!(std::fabs(dmean[i]) <= UNSTABLE_STEP_STRAIN * std::fabs(Kmean[type[i]])))
        bad = std::min(bad, tag[i]);
    tagint seen = first_bad.load();
    while (bad < seen && !first_bad.compare_exchange_weak(seen, bad)) {}
  });
  const tagint bad = first_bad.load();
  // a setup is collective on every rank: a command's move is named with the bond it moved most
  std::string moved;
  if (update->setupflag) {
    int any = bad != MAXTAGINT;
    MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, world);
    if (any) moved = most_moved_bond();
  }
  if (bad != MAXTAGINT) {
    const std::string element =
        fmt::format("Pair style mca: element {} (the first by atom ID)", bad);
    // the owned element of that ID (atom->map() may give a periodic image among the ghosts,
    // whose increment is not sent yet)
    int owned = 0;
    while (tag[owned] != bad) owned++;
    if (std::isnan(dmean[owned]))
      store->defer_error(bad,
                         element +
                             fmt::format(" has a strain that is not a number in step {}: a "
                                         "position, velocity or load that is not a number "
                                         "(velocity, set, a variable of a fix)",
                                         update->ntimestep));
    else if (update->setupflag)
      store->defer_error(bad,
                         element +
                             fmt::format(" changed its volume by more than {} since the last "
                                         "step{}: a command moved elements far from their "
                                         "bonded partners (displace_atoms, change_box, set); "
                                         "move them in the steps of a run instead (fix move, fix "
                                         "deform)",
                                         UNSTABLE_STEP_STRAIN, moved));
    else
      store->defer_error(bad,
                         element +
                             fmt::format(" changed its volume by more than {} in step {}: the "
                                         "run is unstable; the time step must be smaller "
                                         "(pair_style mca refuses one above its stable limit "
                                         "unless dtfactor is raised)",
                                         UNSTABLE_STEP_STRAIN, update->ntimestep));
  }
  if (update->setupflag) store->report_deferred_error();
}

// At a setup, the bond whose length changed most since the last step, of all ranks, as words
// of a message ("" if none changed); collective.
std::string PairMCA::most_moved_bond()
{
  double **x = atom->x;
  const tagint *tag = atom->tag;
  struct {
    double change;
    int rank;
  } most{0.0, comm->me};
  tagint pair[2] = {0, 0};
  for_each_pair(0, atom->nlocal, [&](int i, int j, const double *h) {
    if (h[H_STATE] != BONDED) return;
    const PairGeometry g(x[i], x[j]);
    const double change = std::fabs(std::sqrt(g.rsq) / h[H_ROLD] - 1.0);
    if (!(change <= most.change)) {
      most.change = change;
      pair[0] = tag[i];
      pair[1] = tag[j];
    }
  });
  MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  MPI_Bcast(pair, 2, MPI_LMP_TAGINT, most.rank, world);
  if (!(most.change > 0.0)) return "";
  return fmt::format(" (the bond of elements {} and {} changed its length by {:.3g}%)", pair[0],
                     pair[1], 100.0 * most.change);
}

void PairMCA::check_finite_forces()
{
  tagint bad = MAXTAGINT;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++)
      if (!std::isfinite(atom->f[i][k]) || !std::isfinite(atom->torque[i][k]))
        bad = std::min(bad, atom->tag[i]);
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (bad == MAXTAGINT) return;
  error->all(FLERR,
             "Pair style mca: the force on element {} is not a number at step {} (the first "
             "of its kind by atom ID): a position or velocity that is not a number, or a time "
             "step far above the stable one",
             bad, update->ntimestep);
}

// STRESS: sum the averaged stress; TRIAL: stresses only, the forces follow the return and the
// criteria; CONTACTS: unbonded pairs interact
template <int STRESS, int TRIAL, int CONTACTS, int OFFSETS, int ALIKE> void PairMCA::eval(int eflag)
{
  double **x = atom->x;
  double **omega = atom->omega;
  double *radius = atom->radius;
  int *type = atom->type;
  double *dmean = avec->dmean;
  const double *G = table.G.data(), *a = table.a.data();
  // the per-pair-of-types laws, at index itype * stride + jtype (TypeTable::index())
  const FrictionLaw *friction = table.friction.data();
  const BondForming *forming = table.forming.data();
  const int stride = table.ntypes + 1;
  const double dt = update->dt;
  const bool moving = !update->setupflag;
  // the elements turn by omega dt over a step; a setup call (no step taken: the positions are
  // those of the last step, or displaced by a command) must not turn them
  const double dt_turn = moving ? dt : 0.0;

  if (STRESS) zero_stress_sums();
  // elements that were never bonded start a contact when their spheres touch
  if (CONTACTS) {
    contacts.start_contacts(list, table, store, bonding);
    store->compact_if_fragmented();
  }

  const bool lengths_known = this->lengths_known();
  const int sums = (STRESS ? SUMS_STRESS : 0) | (CONTACTS && table.any_forming ? SUMS_EVENTS : 0);
  // the trial pass of a fracture scene with fracture energies: softening bonds take their return
  const bool cohesive = TRIAL && table.any_softening;
  const int law = store->law_place();

  run_pass(
      [=](int first, int last, const PassSink &sink) {
        int **events = sink.bond_events;
        for_each_pair(first, last, [=](int i, int j, double *h) {
          if (!CONTACTS && h[H_STATE] != BONDED) return;
          const int itype = type[i], jtype = type[j];
          PairGeometry g(x[i], x[j]);
          // geometry of the minimum-image vector, so that affine box deformation and periodic
          // images are seen as the pair's own deformation
          finish_geometry(g, h, radius[i], radius[j], lengths_known, ALIKE);
          if (CONTACTS && h[H_STATE] == SEPARATED &&
              !close_if_touching(h, g, friction[itype * stride + jtype]))
            return;
          PairStep step;
          advance_pair(h, g, {G[itype], a[itype] * dmean[i], omega[i]},
                       {G[jtype], a[jtype] * dmean[j], omega[j]}, dt_turn, step,
                       OFFSETS ? offset_of(h) : nullptr, ALIKE);
          if (CONTACTS && h[H_STATE] == CONTACT) {
            const int t = itype * stride + jtype;
            const ContactEvent event =
                update_contact(h, g.r, step.stiffness, dt, moving, friction[t], forming[t]);
            if (event == CONTACT_OPENED) return;
            if (event == CONTACT_WELDED) {
              events[i][1]++;
              events[j][1]++;
              h[H_LENGTH_NOW] = g.r;    // a bond now: the later passes of the step take its length
              // it acts on its axis: the slots of the offset held the contact's friction state
              if (surface_offsets) std::fill(&h[H_OFFSET], &h[H_OFFSET] + 3, 0.0);
              // and starts intact: the place of its cohesive law held the contact's state
              if (law) std::fill(h + law, h + law + LAW_SIZE, 0.0);
            }
          } else {
            if (cohesive && softening(h + law)) soften_bond(h, h + law, step);
            add_bond_work(h, step);
          }
          if (eflag) tally_energy(sink, i, j, h[H_WORK]);
          if (STRESS) add_pair_stress(sink.acc, i, j, g, h[H_AREA], h[H_SIGMA], &h[H_TAU], ALIKE);
          if (!TRIAL) apply_pair_force(sink, i, j, g, h, OFFSETS ? offset_of(h) : nullptr, ALIKE);
        });
      },
      sums);

  if (STRESS) {
    reverse_stress_sums();
    finish_averaged_stress();
    if (coupling == LAGGED && !TRIAL) set_lagged_mean_increments();
  }
}

// the work stored in a pair, half to each element
inline void PairMCA::tally_energy(const PassSink &sink, int i, int j, double work) const
{
  if (eflag_global) *sink.energy += work;
  if (eflag_atom) {
    sink.eatom[i] += 0.5 * work;
    sink.eatom[j] += 0.5 * work;
  }
}

// force and torque of a pair on both elements (3), and the virial (half to each element)
inline void PairMCA::apply_pair_force(const PassSink &sink, int i, int j, const PairGeometry &g,
                                      const double *h, const double *offset, bool alike) const
{
  double F[3];
  add_pair_force(sink.acc, i, j, g, h[H_AREA], h[H_SIGMA], &h[H_TAU], F, offset, alike);
  if (!vflag_either) return;
  // F acts on i, and d points from i to j
  const double v[6] = {-g.d[0] * F[0], -g.d[1] * F[1], -g.d[2] * F[2],
                       -g.d[0] * F[1], -g.d[0] * F[2], -g.d[1] * F[2]};
  if (vflag_global)
    for (int k = 0; k < 6; k++) sink.virial[k] += v[k];
  if (vflag_atom)
    for (int k = 0; k < 6; k++) {
      sink.vatom[i][k] += 0.5 * v[k];
      sink.vatom[j][k] += 0.5 * v[k];
    }
}

/* ----------------------------------------------------------------------
   Fracture (11): every bond is checked on both sides with the averaged stress of the current
   step, in the pair's frame; a broken bond becomes a contact (if compressed) or opens. Then the
   forces of all bonds and contacts.
------------------------------------------------------------------------- */

template <int ALIKE> void PairMCA::break_bonds_and_apply_forces()
{
  commflag = COMM_AVERAGED;
  comm->forward_comm(this);
  double **x = atom->x;
  double *radius = atom->radius;
  double **stress = avec->stress;
  int *type = atom->type;
  const bool all_advanced = any_contact;
  // each element's squared stress intensity, the part of the criteria that is its own
  double *sint2 = intensity_squared;
  const FractureCriterion *criterion = table.side_criterion.data();
  const int stride = table.ntypes + 1;    // TypeTable::index()
  const bool cohesive = table.any_softening;
  const int law = store->law_place();
  for_atoms(0, atom->nlocal + atom->nghost, [=](int first, int last) {
    for (int i = first; i < last; i++) sint2[i] = stress_intensity_squared(stress[i]);
  });
  run_pass(
      [=](int first, int last, const PassSink &sink) {
        for_each_interacting(first, last, [=](int i, int j, double *h) {
          PairGeometry g(x[i], x[j]);
          finish_advanced_geometry(g, h, radius[i], radius[j], all_advanced, ALIKE);
          if (h[H_STATE] == BONDED) {
            const FractureCriterion &ci = criterion[type[i] * stride + type[j]];
            const FractureCriterion &cj = criterion[type[j] * stride + type[i]];
            if (cohesive && softening(h + law)) {
              // the cohesive law, not the criterion, holds a softening bond (eval())
              if (!(h[law + LAW_STRENGTH] > 0.0)) {
                break_bond(sink, i, j, h, g, (ci.energy > 0.0 ? ci : cj).kind, CRACK_OPENED);
                if (h[H_STATE] == SEPARATED) return;
              }
            } else if (bond_fails(ci, cj, stress[i], stress[j], sint2[i], sint2[j], g.n, h[H_SIGMA],
                                  &h[H_TAU])) {
              // the side further beyond its strength breaks it
              const double fi = failure_ratio(ci, stress[i], g.n, h[H_SIGMA], &h[H_TAU]);
              const double fj = failure_ratio(cj, stress[j], g.n, h[H_SIGMA], &h[H_TAU]);
              const FractureCriterion &c = fi >= fj ? ci : cj;
              if (!(c.energy > 0.0 && start_cohesive_law(sink, i, j, h, g, c))) {
                break_bond(sink, i, j, h, g, c.kind, break_mode(c, h[H_SIGMA], &h[H_TAU]));
                if (h[H_STATE] == SEPARATED) return;
              }
            }
          }
          apply_pair_force(sink, i, j, g, h, offset_of(h), ALIKE);
        });
      },
      SUMS_EVENTS);
  if (coupling == LAGGED) set_lagged_mean_increments();
}

// the bonds broken and formed in the step, per element: broken ones are its damage; both keep
// the count of bonds that tells removed partners (find_removed_partners())
void PairMCA::sum_bond_events()
{
  commflag = COMM_EVENTS;
  comm->reverse_comm(this);
  for_atoms(0, atom->nlocal, [this](int first, int last) {
    for (int i = first; i < last; i++) {
      avec->damage[i] += bond_events[i][0];
      store->note_bond_events(i, bond_events[i][0], bond_events[i][1]);
    }
  });
}

// newton off for pairs and bonds: LAMMPS does not sum the ghosts' forces into their owners
void PairMCA::reverse_ghost_forces()
{
  commflag = COMM_FORCE;
  comm->reverse_comm(this);
}

void PairMCA::break_bond(const PassSink &sink, int i, int j, double *h, const PairGeometry &g,
                         int criterion, int mode) const
{
  if (broken_log.active()) broken_log.record(*sink.broken, i, j, h, g, criterion, mode);
  sink.bond_events[i][0]++;
  sink.bond_events[j][0]++;
  const int ti = atom->type[i], tj = atom->type[j];
  const double stiffness = pair_stiffness(table.G[ti], g.qi, table.G[tj], g.qj);
  // a contact has no cohesive law; its state may take the law's place
  if (const int law = store->law_place()) std::fill(h + law, h + law + LAW_SIZE, 0.0);
  break_into_contact(h, g.r, stiffness, update->dt, !update->setupflag,
                     table.friction[table.index(ti, tj)]);
}

// A bond that reaches its criterion c, which has a fracture energy: it starts to soften along its
// cohesive law (start_softening(); the crack normal from the mean averaged stress of its
// elements), with a record of its start; false if it cannot soften and breaks at once.
bool PairMCA::start_cohesive_law(const PassSink &sink, int i, int j, double *h,
                                 const PairGeometry &g, const FractureCriterion &c) const
{
  const double *si = avec->stress[i], *sj = avec->stress[j];
  const double mean[6] = {0.5 * (si[0] + sj[0]), 0.5 * (si[1] + sj[1]), 0.5 * (si[2] + sj[2]),
                          0.5 * (si[3] + sj[3]), 0.5 * (si[4] + sj[4]), 0.5 * (si[5] + sj[5])};
  double crack_normal[3];
  largest_principal_direction(mean, domain->dimension == 2, crack_normal);
  if (!start_softening(h, h + store->law_place(), c, g.n, crack_normal)) return false;
  if (broken_log.active()) broken_log.record(*sink.broken, i, j, h, g, c.kind, SOFTENING_STARTS);
  return true;
}

// mean stress of each element before the step, for the lagged coupling's increment
void PairMCA::remember_means()
{
  previous_mean.resize(atom->nlocal);
  for (int i = 0; i < atom->nlocal; i++) previous_mean[i] = mean_stress(avec->stress[i]);
}

// the lagged coupling's increment: the change of the mean averaged stress over the step
void PairMCA::set_lagged_mean_increments()
{
  for (int i = 0; i < atom->nlocal; i++)
    avec->dmean[i] = mean_stress(avec->stress[i]) - previous_mean[i];
}

/* ----------------------------------------------------------------------
   Plasticity (9): radial return of every plastic element from its trial averaged stress; the
   scale M_i and the trial mean stress go to the ghosts for the pair consistency (10).
------------------------------------------------------------------------- */

void PairMCA::plastic_return()
{
  for_atoms(0, atom->nlocal, [this](int first, int last) {
    plastic_return(first, last);
  });
  commflag = COMM_RETURN;
  comm->forward_comm(this);
}

void PairMCA::plastic_return(int first, int last)
{
  double **stress = avec->stress;
  double *epl = avec->epl;
  for (int i = first; i < last; i++) {
    const int t = atom->type[i];
    ElementReturn &ret = element_return[i];
    ret = {1.0, 1.0, mean_stress(stress[i])};
    if (!has_cell(i) || !table.plastic(t)) continue;
    const Hardening &hardening = table.hardening(t);
    if (domain->dimension == 2 && plane == PLANE_STRESS) {
      // szz stays 0: the in-plane mean relaxes too (alpha), about the in-plane mean
      const double *s = stress[i];
      const PlaneStressReturn ps = plane_stress_return(s[0], s[1], s[3], table.G[t], table.E[t],
                                                       table.nu[t], epl[i], hardening);
      ret = {ps.beta, ps.alpha, 0.5 * (s[0] + s[1])};
      epl[i] += ps.depl;
      continue;
    }
    const RadialReturn rr =
        radial_return(stress_intensity(stress[i]), table.G[t], epl[i], hardening);
    ret.scale = rr.scale;
    epl[i] += rr.depl;
    // 2d plane strain: the out-of-plane stress returns with the in-plane pairs (9)
    if (domain->dimension == 2) avec->szz[i] = (avec->szz[i] - ret.mean) * rr.scale + ret.mean;
  }
}

// (10): each bond and contact takes the mean of its elements' returns, each about its
// element's mean stress; then the forces (unless the fracture pass applies them). The averaged
// stress after the correction is summed only where the step needs it (the fracture criteria,
// the lagged coupling); the corrected pairs add their change, weighted by q/V, to the trial
// pass's averaged stress, so pairs of two elastic elements cost nothing here unless the forces
// are applied. Output evaluates it from the pair stresses when asked (update_averaged_stress()).
template <int ALIKE> void PairMCA::apply_corrected_forces(bool forces)
{
  double **x = atom->x;
  double *radius = atom->radius;
  const bool all_advanced = any_contact;
  const bool sums = !forces || coupling == LAGGED;
  double *inverse_volume = this->inverse_volume;
  if (sums) {
    // the corrected pairs add their change, weighted by q/V, to the averaged stress of the
    // trial pass, and the ghosts' shares to their own rows, which start from zero
    const int nlocal = atom->nlocal;
    const double *volume = avec->volume;
    correction_rows.resize(nlocal + atom->nghost);
    double **rows = correction_rows.data(), **sum = stress_sum, **stress = avec->stress;
    for_atoms(0, nlocal + atom->nghost, [=](int first, int last) {
      for (int i = first; i < last; i++) {
        inverse_volume[i] = volume[i] > 0.0 ? 1.0 / volume[i] : 0.0;
        rows[i] = i < nlocal ? stress[i] : sum[i];
        if (i >= nlocal) std::fill(sum[i], sum[i] + 6, 0.0);
      }
    });
    stress_rows = rows;
  }
  run_pass(
      [=](int first, int last, const PassSink &sink) {
        for_each_interacting(first, last, [=](int i, int j, double *h) {
          const ElementReturn &ri = element_return[i], &rj = element_return[j];
          const bool corrected = ri.scale < 1.0 || rj.scale < 1.0;
          if (!corrected && !forces) return;
          PairGeometry g(x[i], x[j]);
          finish_advanced_geometry(g, h, radius[i], radius[j], all_advanced, ALIKE);
          if (corrected) {
            double *tau = &h[H_TAU];
            const double sigma_trial = h[H_SIGMA], tau_trial[3] = {tau[0], tau[1], tau[2]};
            correct_pair_stress(ri, rj, h[H_SIGMA], tau);
            if (h[H_STATE] == CONTACT) h[H_SIGMA] = std::min(h[H_SIGMA], 0.0);    // no tension
            if (sums) {
              const double dtau[3] = {tau[0] - tau_trial[0], tau[1] - tau_trial[1],
                                      tau[2] - tau_trial[2]};
              add_weighted_pair_stress(sink.acc, i, j, g.qi * inverse_volume[i],
                                       g.qj * inverse_volume[j], g.n, h[H_AREA],
                                       h[H_SIGMA] - sigma_trial, dtau);
            }
          }
          if (forces) apply_pair_force(sink, i, j, g, h, offset_of(h), ALIKE);
        });
      },
      sums ? SUMS_STRESS : 0);
  if (!sums) {
    violation_step = -1;    // of this step's returns, evaluated when asked
    return;
  }
  reverse_stress_sums();
  stress_rows = nullptr;
  if (domain->dimension == 2) {
    // the out-of-plane stress is the element's own, which the return changed
    double **stress = avec->stress;
    const double *szz = avec->szz;
    for (int i = 0; i < atom->nlocal; i++)
      if (has_cell(i)) stress[i][2] = szz[i];
  }
  if (yield_violation)
    find_yield_violations();
  else
    violation_step = -1;
  if (coupling == LAGGED && forces) set_lagged_mean_increments();
}

// the distance of the averaged stress of the elements that yielded in the last step from their
// yield surfaces, relative to the yield stress
void PairMCA::find_yield_violations()
{
  for_atoms(0, atom->nlocal, [this](int first, int last) {
    double **stress = avec->stress;
    for (int i = first; i < last; i++) {
      yield_violation[i] = 0.0;
      if (element_return[i].scale >= 1.0) continue;
      const double sy = table.hardening(atom->type[i]).yield_stress(avec->epl[i]);
      yield_violation[i] = (stress_intensity(stress[i]) - sy) / sy;
    }
  });
  violation_step = update->ntimestep;
}

const double *PairMCA::yield_violations()
{
  if (!element_return) return nullptr;
  // the array exists once output asks for it
  violations_wanted = true;
  grow_work_arrays();
  if (violation_step != update->ntimestep) {
    update_averaged_stress();
    find_yield_violations();
  }
  return yield_violation;
}

/* ----------------------------------------------------------------------
   averaged stress (4): sums of q S sym(n (x) T) over the bonds of each element, divided by V
------------------------------------------------------------------------- */

void PairMCA::zero_stress_sums()
{
  double **sums = stress_sums();
  for_atoms(0, atom->nlocal + atom->nghost, [=](int first, int last) {
    if (last > first) std::fill(&sums[first][0], &sums[last - 1][6], 0.0);
  });
}

void PairMCA::reverse_stress_sums()
{
  commflag = COMM_STRESS;
  comm->reverse_comm(this);
}

// the averaged stress: the sums divided by V_i, with the surface loads' part and, in 2d, the
// element's own out-of-plane stress (an element without a cell keeps its sums, zero)
void PairMCA::finish_averaged_stress()
{
  const bool planar = domain->dimension == 2;
  for_atoms(0, atom->nlocal, [=](int first, int last) {
    double **sum = stress_sum;
    for (int i = first; i < last; i++) {
      if (!has_cell(i)) continue;
      const double volume = avec->volume[i];
      for (int k = 0; k < 6; k++) sum[i][k] /= volume;
      for (const SurfaceLoad *load : surface_loads) load->add_averaged_stress(i, sum[i]);
      if (planar) sum[i][2] = avec->szz[i];
    }
  });
  // The rows are the averaged stress now: the two arrays trade places instead of copying (the
  // atom style reaches its field through the pointer, and both are nmax x 6 arrays of
  // Memory::create, which either grows), and the former averaged stress takes the next sums.
  std::swap(avec->stress, stress_sum);
  stress_step = update->ntimestep;
}

// Sums of q S sym(n (x) T) over the bonds and contacts of every owned element in the current
// geometry, with T the traction of the pair's stresses, or with unit normal stress (a fabric: the
// sum is then sum q S n n, over the bonds or over all pairs). Collective.
void PairMCA::sum_bond_tensors(BondTensor what)
{
  const bool fabric = what != TRACTIONS, bonds_only = what == BOND_FABRIC;
  stress_sums_wanted = true;
  grow_work_arrays();
  zero_stress_sums();
  double **x = atom->x;
  double *radius = atom->radius;
  run_pass(
      [=](int first, int last, const PassSink &sink) {
        const double zero[3] = {0.0, 0.0, 0.0};
        for_each_interacting(first, last, [&](int i, int j, const double *h) {
          if (bonds_only && h[H_STATE] != BONDED) return;
          PairGeometry g(x[i], x[j]);
          g.finish(radius[i], radius[j]);
          if (fabric)
            add_pair_stress(sink.acc, i, j, g, h[H_AREA], 1.0, zero);
          else
            add_pair_stress(sink.acc, i, j, g, h[H_AREA], h[H_SIGMA], &h[H_TAU]);
        });
      },
      SUMS_STRESS);
  reverse_stress_sums();
}

// The averaged stress of the current state, for output (collective). With the lagged coupling
// the force loop has just computed it.
void PairMCA::update_averaged_stress()
{
  if (coupling == LAGGED && stress_step == update->ntimestep) return;
  sum_bond_tensors(TRACTIONS);
  finish_averaged_stress();
}

// Residual of the identity (1/V_i) sum_j q_ij S_ij n n = I that (4) relies on, per owned
// element: the largest deviation of a component (collective). 0 for sc, fcc, hcp interiors;
// elements at a free surface lack their outer bonds and show it.
void PairMCA::fabric_residual(double *residual)
{
  sum_bond_tensors(BOND_FABRIC);
  for (int i = 0; i < atom->nlocal; i++) {
    residual[i] = 0.0;
    if (!has_cell(i)) continue;
    double fabric[6];
    for (int k = 0; k < 6; k++) fabric[k] = stress_sum[i][k] / avec->volume[i];
    residual[i] = fabric_deviation(fabric, domain->dimension);
  }
}

// The averaged stress of every owned element from the tractions and the fabric of its pairs
// (bonds and contacts alike), with neither the surface loads' share nor, in 2d, szz from the
// pairs (szz is the element's own): the bonds carry the loads of the open sides in equilibrium.
// An element without a cell, or whose pairs leave a direction without any, keeps the
// uncorrected sum (collective).
void PairMCA::fabric_corrected_stress(double **corrected)
{
  const int nlocal = atom->nlocal, dimension = domain->dimension;
  sum_bond_tensors(PAIR_FABRIC);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 6; k++)
      corrected[i][k] = has_cell(i) ? stress_sum[i][k] / avec->volume[i] : 0.0;
  sum_bond_tensors(TRACTIONS);
  for (int i = 0; i < nlocal; i++) {
    double fabric[6], tractions[6];
    for (int k = 0; k < 6; k++) {
      fabric[k] = corrected[i][k];
      tractions[k] = has_cell(i) ? stress_sum[i][k] / avec->volume[i] : 0.0;
    }
    if (dimension == 2) tractions[2] = avec->szz[i];
    MCA::fabric_corrected_stress(fabric, tractions, dimension, corrected[i]);
  }
}

/* ----------------------------------------------------------------------
   communication: one mode per case
------------------------------------------------------------------------- */

void PairMCA::unknown_comm_mode() const
{
  error->one(FLERR, "Pair style mca: internal error, unknown communication mode {}", commflag);
}

int PairMCA::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int j = list_[ii];
    switch (commflag) {
      case COMM_DMEAN:
        buf[m++] = avec->dmean[j];
        break;
      case COMM_AVERAGED:
        for (int k = 0; k < 6; k++) buf[m++] = avec->stress[j][k];
        break;
      case COMM_RETURN:
        buf[m++] = element_return[j].scale;
        buf[m++] = element_return[j].alpha;
        buf[m++] = element_return[j].mean;
        break;
      default:
        unknown_comm_mode();
    }
  }
  return m;
}

void PairMCA::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    switch (commflag) {
      case COMM_DMEAN:
        avec->dmean[i] = buf[m++];
        break;
      case COMM_AVERAGED:
        for (int k = 0; k < 6; k++) avec->stress[i][k] = buf[m++];
        break;
      case COMM_RETURN:
        element_return[i].scale = buf[m++];
        element_return[i].alpha = buf[m++];
        element_return[i].mean = buf[m++];
        break;
      default:
        unknown_comm_mode();
    }
  }
}

int PairMCA::pack_reverse_comm(int n, int first, double *buf)
{
  double **sums = stress_sums();
  int m = 0;
  for (int i = first; i < first + n; i++) {
    switch (commflag) {
      case COMM_TRACE:
        buf[m++] = strain_trace[i];
        break;
      case COMM_EVENTS:
        buf[m++] = bond_events[i][0];
        buf[m++] = bond_events[i][1];
        break;
      case COMM_STRESS:
        for (int k = 0; k < 6; k++) buf[m++] = sums[i][k];
        break;
      case COMM_FORCE:
        for (int k = 0; k < 3; k++) buf[m++] = atom->f[i][k];
        for (int k = 0; k < 3; k++) buf[m++] = atom->torque[i][k];
        if (eflag_atom) buf[m++] = eatom[i];
        if (vflag_atom)
          for (int k = 0; k < 6; k++) buf[m++] = vatom[i][k];
        break;
      default:
        unknown_comm_mode();
    }
  }
  return m;
}

void PairMCA::unpack_reverse_comm(int n, int *list_, double *buf)
{
  double **sums = stress_sums();
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int j = list_[ii];
    switch (commflag) {
      case COMM_TRACE:
        strain_trace[j] += buf[m++];
        break;
      case COMM_EVENTS:
        bond_events[j][0] += (int) buf[m++];
        bond_events[j][1] += (int) buf[m++];
        break;
      case COMM_STRESS:
        for (int k = 0; k < 6; k++) sums[j][k] += buf[m++];
        break;
      case COMM_FORCE:
        for (int k = 0; k < 3; k++) atom->f[j][k] += buf[m++];
        for (int k = 0; k < 3; k++) atom->torque[j][k] += buf[m++];
        if (eflag_atom) eatom[j] += buf[m++];
        if (vflag_atom)
          for (int k = 0; k < 6; k++) vatom[j][k] += buf[m++];
        break;
      default:
        unknown_comm_mode();
    }
  }
}

double PairMCA::memory_usage()
{
  // per-atom work arrays, and the contact list's flags
  const int doubles = 1 + (stress_sum ? 6 : 0) + (element_return ? 4 : 0) +
      (yield_violation ? 1 : 0) + (intensity_squared ? 1 : 0);
  const int events = bond_events ? 2 : 0;
  return (double) nmax * (sizeof(double) * doubles + sizeof(int) * events) +
      contacts.memory_usage() + (double) correction_rows.capacity() * sizeof(double *);
}

MCA::Interaction *MCA::find_interaction(Force *force)
{
  return dynamic_cast<Interaction *>(force->pair_match("^mca", 0));
}
