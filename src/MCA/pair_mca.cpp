/* ----------------------------------------------------------------------
   MCA package for LAMMPS: pair_style mca (elastic many-body core)
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_store_local.h"
#include "fix_neigh_history_mca.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include "mca_fracture.h"
#include "mca_physics.h"
#include "mca_plasticity.h"

#include <voro++/voro++.hh>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;
using namespace MCA;

namespace {

// a pair as it is now: the minimum-image vector from i to j, its length and direction, and the
// distance q_ij from i to the interaction surface
struct PairGeometry {
  double d[3], r, n[3], qi;
  PairGeometry(double **x, const double *radius, int i, int j)
  {
    for (int k = 0; k < 3; k++) d[k] = x[j][k] - x[i][k];
    r = std::sqrt(dot3(d, d));
    const double rinv = 1.0 / r;
    for (int k = 0; k < 3; k++) n[k] = d[k] * rinv;
    qi = surface_distance(r, rinv, radius[i], radius[j]);
  }
};

}    // namespace

static const char cite_mca[] =
    "pair_style mca: doi:10.1134/S1029959911040011\n\n"
    "@Article{Psakhie2011,\n"
    " author = {S. G. Psakhie and E. V. Shilko and A. Yu. Smolin and S. V. Astafurov and "
    "V. V. Ovcharenko},\n"
    " title = {Development of a formalism of movable cellular automaton method for numerical "
    "modeling of fracture of heterogeneous elastic-plastic materials},\n"
    " journal = {Frattura ed Integrita Strutturale},\n"
    " year = 2013, volume = 24, pages = {26--59}\n}\n\n";

static constexpr const char *HISTORY_FIX_ID = "NEIGH_HISTORY_MCA";
static constexpr const char *DUMMY_FIX_ID = "NEIGH_HISTORY_MCA_DUMMY";

/* ---------------------------------------------------------------------- */

PairMCA::PairMCA(LAMMPS *lmp) :
    Pair(lmp), type_G(nullptr), type_K(nullptr), type_a(nullptr), type_rho(nullptr), type_pmod(nullptr),
    type_Kmean(nullptr), type_lambda_zz(nullptr),
    type_bondable(nullptr), maxrad(nullptr), fix_history(nullptr), list_full(nullptr),
    avec(nullptr), dt_critical(0.0), nbonds_total(0), stress_step(-1), nmax(0), atom_work(nullptr),
    stress_sum(nullptr), face_count(nullptr), face_tag(nullptr), face_area(nullptr),
    commflag(COMM_DMEAN), return_scale(nullptr), return_mean(nullptr), return_alpha(nullptr),
    trial_intensity(nullptr),
    yield_violation(nullptr), any_plastic(0)
{
  if (lmp->citeme) lmp->citeme->add(cite_mca);
  single_enable = 0;
  restartinfo = 0;    // like pair eam: pair_style and pair_coeff are given again after read_restart
  manybody_flag = 1;
  one_coeff = 1;
  beyond_contact = 1;    // bonds carry tension: keep history beyond r = Ri + Rj
  nondefault_history_transfer = 1;
  finitecutflag = 1;
  comm_forward = 2 + 2 * MAXFACE;
  comm_reverse = 6;

  tolerance = 0.01;
  coupling = KINEMATIC;
  dt_factor = 0.4;
  plane = PLANE_STRAIN;
  thickness = 1.0;
  contact_setting = CONTACT_AUTO;
  any_fracture = any_contact = 0;
  type_stride = 0;

  // placeholder, so that the history fix keeps its place in the fix list (as pair granular)
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(std::string(DUMMY_FIX_ID) + " all DUMMY"));
}

PairMCA::~PairMCA()
{
  if (modify->get_fix_by_id(HISTORY_FIX_ID)) modify->delete_fix(HISTORY_FIX_ID);
  if (modify->get_fix_by_id(DUMMY_FIX_ID)) modify->delete_fix(DUMMY_FIX_ID);
  if (!store_local_id.empty() && modify->get_fix_by_id(store_local_id)) modify->delete_fix(store_local_id);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(type_bondable);
    delete[] type_G;
    delete[] type_K;
    delete[] type_a;
    delete[] type_rho;
    delete[] type_pmod;
    delete[] type_Kmean;
    delete[] type_lambda_zz;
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
  memory->create(type_bondable, n, n, "pair:type_bondable");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = type_bondable[i][j] = 0;
  type_G = new double[n]();
  type_K = new double[n]();
  type_a = new double[n]();
  type_rho = new double[n]();
  type_pmod = new double[n]();
  type_Kmean = new double[n]();
  type_lambda_zz = new double[n]();
  maxrad = new double[n]();
}

/* ----------------------------------------------------------------------
   pair_style mca [tolerance T] [coupling kinematic|lagged] [dtfactor C] [plane strain|stress]
     [thickness T] [contact auto|yes|no] [store/local FIX_ID N value ...]
------------------------------------------------------------------------- */

void PairMCA::settings(int narg, char **arg)
{
  static const std::map<std::string, int> STORE_LOCAL_VALUES = {
      {"id1", SL_ID1}, {"id2", SL_ID2}, {"time", SL_TIME}, {"x", SL_X}, {"y", SL_Y}, {"z", SL_Z},
      {"criterion", SL_CRITERION}, {"mode", SL_MODE}, {"sigma", SL_SIGMA}, {"tau", SL_TAU}};
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "store/local") {
      // broken-bond records, as the BPM bond styles keep them: a fix STORE/LOCAL that
      // dump local outputs
      if (iarg + 4 > narg)
        error->all(FLERR, "Illegal pair_style mca store/local: expected FIX_ID N and at least one value");
      store_local_id = arg[iarg + 1];
      store_local_every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (store_local_every <= 0) error->all(FLERR, "Illegal pair_style mca store/local N {}: must be > 0", arg[iarg + 2]);
      store_local_values.clear();
      iarg += 3;
      for (; iarg < narg; iarg++) {
        auto v = STORE_LOCAL_VALUES.find(arg[iarg]);
        if (v == STORE_LOCAL_VALUES.end()) break;
        store_local_values.push_back(v->second);
      }
      if (store_local_values.empty())
        error->all(FLERR, "Illegal pair_style mca store/local: no value given (id1 id2 time x y z "
                   "criterion mode sigma tau)");
      continue;
    }
    if (iarg + 2 > narg) error->all(FLERR, "Illegal pair_style mca command: missing value for {}", key);
    if (key == "tolerance") {
      tolerance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tolerance < 0.0 || tolerance >= 1.0)
        error->all(FLERR, "Illegal pair_style mca tolerance {}: must be in [0, 1)", tolerance);
    } else if (key == "coupling") {
      const std::string v = arg[iarg + 1];
      if (v == "kinematic") coupling = KINEMATIC;
      else if (v == "lagged") coupling = LAGGED;
      else error->all(FLERR, "Illegal pair_style mca coupling {}: use kinematic or lagged", v);
    } else if (key == "plane") {
      const std::string v = arg[iarg + 1];
      if (v == "strain") plane = PLANE_STRAIN;
      else if (v == "stress") plane = PLANE_STRESS;
      else error->all(FLERR, "Illegal pair_style mca plane {}: use strain or stress", v);
    } else if (key == "thickness") {
      thickness = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (thickness <= 0.0) error->all(FLERR, "Illegal pair_style mca thickness {}: must be > 0", thickness);
    } else if (key == "contact") {
      const std::string v = arg[iarg + 1];
      if (v == "auto") contact_setting = CONTACT_AUTO;
      else if (v == "yes") contact_setting = CONTACT_ON;
      else if (v == "no") contact_setting = CONTACT_OFF;
      else error->all(FLERR, "Illegal pair_style mca contact {}: use auto, yes or no", v);
    } else if (key == "dtfactor") {
      dt_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (dt_factor <= 0.0) error->all(FLERR, "Illegal pair_style mca dtfactor {}: must be > 0", dt_factor);
    } else {
      error->all(FLERR, "Unknown pair_style mca keyword: {}", key);
    }
    iarg += 2;
  }
  if (!store_local_id.empty() && !modify->get_fix_by_id(store_local_id))
    modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", store_local_id, store_local_every,
                                store_local_values.size()));
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE M1 M2 ... (one material name or NULL per atom type)
------------------------------------------------------------------------- */

void PairMCA::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR, "Incorrect args for pair_style mca coefficients: expected * * FILE and {} "
               "material names (or NULL), got {} words", ntypes, narg);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Incorrect args for pair_style mca coefficients: use pair_coeff * * FILE ...");

  read_material_file(arg[2]);

  type_material.assign(ntypes + 1, -1);
  for (int t = 1; t <= ntypes; t++) {
    const std::string name = arg[2 + t];
    if (name == "NULL") continue;
    const Material *m = library.find(name);
    if (!m) error->all(FLERR, "Material {} for atom type {} is not in material file {}", name, t, arg[2]);
    type_material[t] = (int) (m - library.materials.data());
    type_G[t] = m->G;
    type_K[t] = m->K;
    type_a[t] = mean_stress_coefficient(m->K, m->G);
    type_rho[t] = m->density;
    type_pmod[t] = m->p_modulus();
    // 2d: the mean stress includes szz; plane strain keeps ezz = 0 (szz grows by lambda tr),
    // plane stress keeps szz = 0 (ezz = -lambda/(lambda + 2G) tr). The coefficient a of (6)
    // is the same in both (doc/formalism.md).
    const double lambda = m->K - 2.0 * m->G / 3.0;
    const bool planar = domain->dimension == 2;
    type_Kmean[t] = (planar && plane == PLANE_STRESS) ? m->K * 2.0 * m->G / (lambda + 2.0 * m->G) : m->K;
    type_lambda_zz[t] = (planar && plane == PLANE_STRAIN) ? lambda : 0.0;
  }
  any_plastic = 0;
  for (int t = 1; t <= ntypes; t++)
    if (type_material[t] >= 0 && library.materials[type_material[t]].plastic()) any_plastic = 1;
  type_stride = ntypes + 1;
  side_criterion.assign(type_stride * type_stride, FractureCriterion{});
  pair_friction.assign(type_stride * type_stride, FrictionLaw{});
  pair_forming.assign(type_stride * type_stride, BondForming{});
  any_fracture = 0;
  int unbonded_physics = 0;
  int count = 0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      setflag[i][j] = 0;
      if (type_material[i] < 0 || type_material[j] < 0) continue;
      const auto &mi = library.materials[type_material[i]];
      const auto &mj = library.materials[type_material[j]];
      const Interface *f = library.find_interface(mi.name, mj.name);
      type_bondable[i][j] = type_bondable[j][i] = f ? f->bonded : 1;
      // strength: the interface's on both sides, else each side its own material's (11)
      const bool f_fracture = f && f->fracture.kind != FractureCriterion::NONE;
      side_criterion[type_index(i, j)] = f_fracture ? f->fracture : mi.fracture;
      side_criterion[type_index(j, i)] = f_fracture ? f->fracture : mj.fracture;
      // friction: the interface's, else the materials' (unlike Coulomb laws: the smaller mu)
      FrictionLaw fr;
      if (f && f->friction.kind != FrictionLaw::NONE) fr = f->friction;
      else if (&mi == &mj || mj.friction.kind == FrictionLaw::NONE) fr = mi.friction;
      else if (mi.friction.kind == FrictionLaw::NONE) fr = mj.friction;
      else if (mi.friction.kind == FrictionLaw::COULOMB && mj.friction.kind == FrictionLaw::COULOMB)
        fr = mi.friction.mu <= mj.friction.mu ? mi.friction : mj.friction;
      else
        error->all(FLERR, "Materials {} and {} have different friction laws: give their interface "
                   "a friction line in {}", mi.name, mj.name, arg[2]);
      // welding: the interface's, else a material's with itself; unlike materials do not weld
      BondForming bf;
      if (f && f->forming.given) bf = f->forming;
      else if (&mi == &mj) bf = mi.forming;
      pair_friction[type_index(i, j)] = pair_friction[type_index(j, i)] = fr;
      pair_forming[type_index(i, j)] = pair_forming[type_index(j, i)] = bf;
      if (side_criterion[type_index(i, j)].kind != FractureCriterion::NONE ||
          side_criterion[type_index(j, i)].kind != FractureCriterion::NONE)
        any_fracture = 1;
      if (fr.kind != FrictionLaw::NONE || bf.enabled || !type_bondable[i][j]) unbonded_physics = 1;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair_style mca coefficients: all types NULL");
  // unbonded pairs interact (contact) only in scenes that can have them, so that a single
  // bonded body runs the bonded loop alone
  if (contact_setting == CONTACT_OFF && any_fracture)
    error->all(FLERR, "Pair style mca contact no: material file {} gives fracture criteria, whose "
               "broken bonds are contacts", arg[2]);
  any_contact = contact_setting == CONTACT_ON ||
      (contact_setting == CONTACT_AUTO && (any_fracture || unbonded_physics));
}

void PairMCA::read_material_file(const std::string &file)
{
  std::string text;
  if (comm->me == 0) {
    int unit_convert = 0;
    FILE *fp = utils::open_potential(file, lmp, &unit_convert);
    if (!fp) error->one(FLERR, "Cannot open pair_style mca material file {}: {}", file, utils::getsyserror());
    if (unit_convert) {
      fclose(fp);
      error->one(FLERR, "Material file {} is not in the units of this run ({})", file, update->unit_style);
    }
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
    fclose(fp);
    // LAMMPS reads the UNITS: tag of a potential file from its first line only
    if (text.substr(0, text.find('\n')).find("UNITS:") == std::string::npos)
      error->one(FLERR, "Material file {} has no 'UNITS:' tag on its first line; begin it with "
                 "e.g. '# UNITS: si'", file);
  }
  int len = (int) text.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  text.resize(len);
  MPI_Bcast(text.data(), len, MPI_CHAR, 0, world);
  try {
    const auto slash = file.find_last_of('/');
    library = parse_materials(text, slash == std::string::npos ? "." : file.substr(0, slash));
  } catch (MaterialError &e) {
    error->all(FLERR, "Error in material file {}: {}", file, e.what());
  }
  material_file = file;
}

/* ---------------------------------------------------------------------- */

void PairMCA::init_style()
{
  avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
  if (!avec) error->all(FLERR, "Pair style mca requires atom style mca");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair style mca requires ghost atoms store velocity: use comm_modify vel yes");

  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);
  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL)
      ->set_id(1);

  if (!fix_history) {
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix(DUMMY_FIX_ID, std::string(HISTORY_FIX_ID) + " all NEIGH_HISTORY/MCA " +
                            std::to_string((int) H_SIZE), 1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }

  // largest radius per type, for the cutoffs (as pair granular)
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = std::max(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local.data(), maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);

  // every MCA type must have a material; elements of NULL types do not interact
  for (int i = 0; i < atom->nlocal; i++)
    if (type_material[atom->type[i]] >= 0 && atom->radius[i] <= 0.0)
      error->one(FLERR, "Pair style mca requires atoms with a positive radius (atom {})", atom->tag[i]);

  if (tolerance * 2.0 * *std::max_element(maxrad + 1, maxrad + ntypes + 1) > neighbor->skin)
    error->all(FLERR, "Pair style mca tolerance {} times the largest diameter exceeds the neighbor "
               "skin {}: pairs to be bonded would be missed; increase the skin (neighbor command)",
               tolerance, neighbor->skin);
  check_timestep();

  fix_store_local = nullptr;
  if (!store_local_id.empty()) {
    fix_store_local = dynamic_cast<FixStoreLocal *>(modify->get_fix_by_id(store_local_id));
    if (!fix_store_local)
      error->all(FLERR, "Pair style mca store/local: fix {} is not a fix STORE/LOCAL", store_local_id);
    const int nvalues = (int) store_local_values.size();
    if (fix_store_local->size_local_cols != (nvalues > 1 ? nvalues : 0))
      error->all(FLERR, "Pair style mca store/local: fix {} stores {} values, the pair style "
                 "records {}: let the pair style create it, or give it {} values", store_local_id,
                 std::max(fix_store_local->size_local_cols, 1), nvalues, nvalues);
    fix_store_local->nvalues = nvalues;
    store_local_row.resize(store_local_values.size());
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "pair mca: {}{}{}\n", any_plastic ? "plasticity, " : "",
                   any_fracture ? "fracture, " : "",
                   any_contact ? "contacts of unbonded pairs" : "bonded pairs only");
}

void PairMCA::init_list(int id, NeighList *ptr)
{
  if (id == 0) list = ptr;
  else list_full = ptr;
}

double PairMCA::init_one(int i, int j)
{
  if (!setflag[i][j]) error->all(FLERR, "All pair coeffs are not set");
  return maxrad[i] + maxrad[j];
}

/* ----------------------------------------------------------------------
   Explicit stability: dt <= C d_min / c_max, c_max = max(c_p, 1.6 c_s), c_p = sqrt((K + 4G/3)/rho),
   c_s = sqrt(G/rho). The shear and rotational modes limit the step when c_s is close to c_p
   (nu <= 0); C (dtfactor, 0.4 by default) and the factor 1.6 are measured for this scheme
   (doc/pair_style_mca.md). Above the limit the run is refused.
------------------------------------------------------------------------- */

void PairMCA::check_timestep()
{
  double dmin = 1e300, cmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    if (type_material[t] < 0) continue;
    dmin = std::min(dmin, 2.0 * atom->radius[i]);
    const double cp = std::sqrt(library.materials[type_material[t]].p_modulus() / type_rho[t]);
    const double cs = std::sqrt(type_G[t] / type_rho[t]);
    cmax = std::max(cmax, std::max(cp, 1.6 * cs));
  }
  MPI_Allreduce(MPI_IN_PLACE, &dmin, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(MPI_IN_PLACE, &cmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (cmax == 0.0) return;
  dt_critical = dt_factor * dmin / cmax;
  if (comm->me == 0)
    utils::logmesg(lmp, "pair mca: d_min = {:.6g}, max(c_p, 1.6 c_s) = {:.6g}, critical time step "
                   "= {:.6g} ({} x d_min/c); timestep = {:.6g}\n", dmin, cmax, dt_critical,
                   dt_factor, update->dt);
  if (update->dt > dt_critical)
    error->all(FLERR, "Time step {:.6g} exceeds the critical time step {:.6g} of pair style mca "
               "({} x d_min/c with d_min = {:.6g}, c = max(c_p, 1.6 c_s) = {:.6g})", update->dt,
               dt_critical, dt_factor, dmin, cmax);
}

/* ----------------------------------------------------------------------
   history of the pair seen from j: vectors from i to j change sign, scalars stay
------------------------------------------------------------------------- */

void PairMCA::transfer_history(double *source, double *target, int, int)
{
  for (int k = 0; k < H_SIZE; k++) target[k] = source[k];
  for (int k = 0; k < 3; k++) {
    target[H_DOLD + k] = -source[H_DOLD + k];
    target[H_TAU + k] = -source[H_TAU + k];
  }
}

/* ---------------------------------------------------------------------- */

void PairMCA::destroy_work_arrays()
{
  memory->destroy(atom_work);
  memory->destroy(stress_sum);
  destroy_face_tables();
  memory->destroy(return_scale);
  memory->destroy(return_mean);
  memory->destroy(return_alpha);
  memory->destroy(trial_intensity);
  memory->destroy(yield_violation);
  memory->destroy(broken_work);
}

// the cell faces are needed only while bonds are made: allocated for it, then freed
void PairMCA::destroy_face_tables()
{
  memory->destroy(face_count);
  memory->destroy(face_tag);
  memory->destroy(face_area);
}

void PairMCA::grow_work_arrays()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  destroy_work_arrays();
  memory->create(return_scale, nmax, "pair:return_scale");
  memory->create(return_mean, nmax, "pair:return_mean");
  memory->create(return_alpha, nmax, "pair:return_alpha");
  memory->create(trial_intensity, nmax, "pair:trial_intensity");
  memory->create(yield_violation, nmax, "pair:yield_violation");
  for (int i = 0; i < nmax; i++) yield_violation[i] = 0.0;
  memory->create(atom_work, nmax, "pair:atom_work");
  memory->create(broken_work, nmax, "pair:broken_work");
  memory->create(stress_sum, nmax, 6, "pair:stress_sum");
}

/* ----------------------------------------------------------------------
   Bonding, at the first run of elements whose cell volume is still 0: pairs within the gap
   tolerance whose interface allows it. The bond area S_ij and the cell volume V_i come from the
   Laguerre (radical) cell of each element cut by its bonded partners (compute_cells()).
------------------------------------------------------------------------- */

void PairMCA::create_bonds()
{
  const int nlocal = atom->nlocal;
  int need = 0;
  for (int i = 0; i < nlocal; i++)
    if (type_material[atom->type[i]] >= 0 && avec->volume[i] == 0.0) need = 1;
  MPI_Allreduce(MPI_IN_PLACE, &need, 1, MPI_INT, MPI_MAX, world);
  if (!need) {
    count_bonds();
    return;
  }

  const int nall = atom->nlocal + atom->nghost;
  memory->create(face_count, nall, "pair:face_count");
  memory->create(face_tag, nall, MAXFACE, "pair:face_tag");
  memory->create(face_area, nall, MAXFACE, "pair:face_area");
  compute_cells();

  double **x = atom->x;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *type = atom->type;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (touch[jj]) continue;
      if (!setflag[type[i]][type[j]] && !setflag[type[j]][type[i]]) continue;
      double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double r = std::sqrt(dot3(d, d));
      const double gap = r - radius[i] - radius[j];
      if (gap > tolerance * 2.0 * std::min(radius[i], radius[j])) continue;
      if (!type_bondable[type[i]][type[j]]) continue;
      if (face_count[i] < 0 && face_count[j] < 0) continue;    // neither is new
      // the face seen from both cells; a face one cell lacks (shadowed) counts from the other
      const double ai = face_area_of(i, tag[j]), aj = face_area_of(j, tag[i]);
      const double area = (ai > 0.0 && aj > 0.0) ? 0.5 * (ai + aj) : std::max(ai, aj);
      if (area <= 0.0) continue;
      double *h = &allhistory[H_SIZE * jj];
      for (int k = 0; k < H_SIZE; k++) h[k] = 0.0;
      for (int k = 0; k < 3; k++) h[H_DOLD + k] = d[k];
      h[H_ROLD] = r;
      h[H_AREA] = area;
      h[H_STATE] = BONDED;
      touch[jj] = 1;
    }
  }
  destroy_face_tables();
  count_bonds();
}

// face area of element i (owned or ghost) toward the element with tag t, 0 if none
double PairMCA::face_area_of(int i, tagint t) const
{
  for (int k = 0; k < std::abs(face_count[i]); k++)
    if ((tagint) face_tag[i][k] == t) return face_area[i][k];
  return 0.0;
}

/* ----------------------------------------------------------------------
   Laguerre cell of each new owned element, cut by the radical planes of the partners it will
   bond with. At a free surface the cell would be open: there it is closed by mirror images of
   the partners on the inner side (reflected through the plane normal to the mean bond
   direction), which is exact for faces and edges of sc, fcc and hcp packings. Sets V_i, the
   mass rho V_i, and the face table that create_bonds() reads, then sends both to the ghosts.
   face_count < 0 marks an element that already had its geometry (not new).
------------------------------------------------------------------------- */

void PairMCA::compute_cells()
{
  grow_work_arrays();
  neighbor->build_one(list_full);
  double **x = atom->x;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  double *volume = avec->volume;
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int MIRROR = -100;
  double max_residual = 0.0;
  bigint nsurface = 0, nopen = 0;

  for (int i = 0; i < nlocal + atom->nghost; i++) face_count[i] = 0;

  std::vector<double> rel, areas, normals, weights;
  std::vector<int> ids;
  for (int ii = 0; ii < list_full->inum; ii++) {
    const int i = list_full->ilist[ii];
    if (type_material[type[i]] < 0) continue;
    if (volume[i] != 0.0) {
      face_count[i] = -1;
      continue;
    }
    // partners this element will bond with
    rel.clear();
    int *jlist = list_full->firstneigh[i];
    for (int jj = 0; jj < list_full->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!setflag[std::min(type[i], type[j])][std::max(type[i], type[j])]) continue;
      if (!type_bondable[type[i]][type[j]]) continue;
      double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double r = std::sqrt(dot3(d, d));
      if (r < COINCIDENT * radius[i]) coincident_error(i, j);
      if (r - radius[i] - radius[j] > tolerance * 2.0 * std::min(radius[i], radius[j])) continue;
      rel.insert(rel.end(), {d[0], d[1], d[2], radius[j], (double) tag[j]});
    }
    const double Ri = radius[i];
    const double L = 2.0 * Ri;
    const double Lz = domain->dimension == 2 ? 0.5 * thickness : L;    // 2d: a prism
    voro::voronoicell_neighbor cell;
    cell.init(-L, L, -L, L, -Lz, Lz);
    double s[3] = {0.0, 0.0, 0.0};
    const int np = (int) rel.size() / 5;
    for (int p = 0; p < np; p++) {
      const double *d = &rel[5 * p];
      const double rsq = dot3(d, d);
      cell.nplane(d[0], d[1], d[2], rsq + Ri * Ri - d[3] * d[3], (int) d[4]);
      const double r = std::sqrt(rsq);
      for (int k = 0; k < 3; k++) s[k] += d[k] / r;
    }
    const double slen = std::sqrt(dot3(s, s));
    double u[3] = {0.0, 0.0, 0.0};    // outward normal of a surface element
    // a surface element is one whose partners leave its cell open (faces on the bounding box,
    // voro++ ids -1..-6; in 2d the prism's ends -5, -6 are not openings): in an irregular
    // packing the bond directions of an interior element need not cancel
    const int nwalls = domain->dimension == 2 ? 4 : 6;
    cell.neighbors(ids);
    const bool surface = slen > 1e-6 &&
        std::any_of(ids.begin(), ids.end(), [&](int id) { return id < 0 && id >= -nwalls; });
    if (surface) {
      nsurface++;
      for (int k = 0; k < 3; k++) u[k] = -s[k] / slen;
      for (int p = 0; p < np; p++) {
        const double *d = &rel[5 * p];
        // partners in the surface plane (du zero up to round-off) are not mirrored: their image
        // would take their face
        const double du = dot3(d, u);
        if (du >= -1e-9 * std::sqrt(dot3(d, d))) continue;
        double m[3] = {d[0] - 2.0 * du * u[0], d[1] - 2.0 * du * u[1], d[2] - 2.0 * du * u[2]};
        cell.nplane(m[0], m[1], m[2], dot3(m, m) + Ri * Ri - d[3] * d[3], MIRROR);
      }
    }
    // A cell still bounded by a wall of the box (voro++ ids -1..-6 for -x, +x, ... +z; in 2d the
    // prism's ends -5, -6 belong there) is open on that side: at corners and edges that the mean
    // normal does not close, mirror the partners through the plane normal to that axis too; a
    // side without any partner to mirror (a body one element thick, a loose element) is closed
    // at one radius, as a cube of the element's diameter would be.
    for (int stage = 0; stage < 2; stage++) {
      cell.neighbors(ids);
      bool open[6] = {false, false, false, false, false, false};
      bool any = false;
      for (int id : ids)
        if (id < 0 && id >= -nwalls) open[-id - 1] = any = true;
      if (!any) break;
      if (stage == 1) nopen++;
      for (int w = 0; w < nwalls; w++) {
        if (!open[w]) continue;
        const int axis = w / 2;
        const double side = (w % 2) ? 1.0 : -1.0;
        if (stage == 1) {
          double m[3] = {0.0, 0.0, 0.0};
          m[axis] = 2.0 * Ri * side;
          cell.nplane(m[0], m[1], m[2], dot3(m, m), MIRROR);
          continue;
        }
        for (int p = 0; p < np; p++) {
          const double *d = &rel[5 * p];
          if (d[axis] * side >= -1e-9 * std::sqrt(dot3(d, d))) continue;
          double m[3] = {d[0], d[1], d[2]};
          m[axis] = -m[axis];
          cell.nplane(m[0], m[1], m[2], dot3(m, m) + Ri * Ri - d[3] * d[3], MIRROR);
        }
      }
    }
    volume[i] = cell.volume();
    rmass[i] = type_rho[type[i]] * volume[i];
    cell.neighbors(ids);
    cell.face_areas(areas);
    // bonded faces: partner tag, area, unit normal and fabric weight q S / V
    int nf = 0;
    normals.clear();
    weights.clear();
    for (size_t f = 0; f < ids.size(); f++) {
      if (ids[f] <= 0) continue;    // walls of the bounding box and mirror faces: free surface
      if (nf == MAXFACE) error->one(FLERR, "Element {} has more than {} bonded faces", tag[i], MAXFACE);
      for (int p = 0; p < np; p++)
        if ((int) rel[5 * p + 4] == ids[f]) {
          const double *d = &rel[5 * p];
          const double r = std::sqrt(dot3(d, d));
          normals.insert(normals.end(), {d[0] / r, d[1] / r, d[2] / r});
          weights.push_back(surface_distance(r, Ri, d[3]) * areas[f] / volume[i]);
        }
      face_tag[i][nf] = ids[f];
      face_area[i][nf] = areas[f];
      nf++;
    }
    const double factor =
        surface ? surface_area_factor(nf, weights.data(), normals.data(), u, domain->dimension) : 1.0;
    double fabric[6] = {0, 0, 0, 0, 0, 0};
    const double zero[3] = {0, 0, 0};
    for (int f = 0; f < nf; f++) {
      if (surface && std::fabs(dot3(&normals[3 * f], u)) < TANGENT_COS) {
        face_area[i][f] *= factor;
        weights[f] *= factor;
      }
      double t6[6];
      pair_stress_tensor(1.0, &normals[3 * f], 1.0, zero, t6);
      for (int k = 0; k < 6; k++) fabric[k] += weights[f] * t6[k];
    }
    face_count[i] = nf;
    // residual of (1/V) sum q S n n = I, for interior elements (open faces make it differ)
    if (!surface) max_residual = std::max(max_residual, fabric_deviation(fabric, domain->dimension));
  }

  commflag = COMM_GEOMETRY;
  comm->forward_comm(this);

  MPI_Allreduce(MPI_IN_PLACE, &max_residual, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(MPI_IN_PLACE, &nsurface, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &nopen, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nopen > 0 && comm->me == 0)
    utils::logmesg(lmp, "pair mca: {} elements have a side without partners (loose elements, "
                   "bodies one element thick): closed at one radius\n", nopen);
  if (comm->me == 0)
    utils::logmesg(lmp, "pair mca: cell geometry of new elements: {} surface elements closed by "
                   "mirror planes; max |(1/V) sum q S n n - I| of interior elements = {:.3g}\n",
                   nsurface, max_residual);
}

void PairMCA::count_bonds()
{
  bigint n = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *touch = fix_history->firstflag[i];
    const double *allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++)
      if (touch[jj] && allhistory[H_SIZE * jj + H_STATE] == BONDED) {
        const int j = list->firstneigh[i][jj] & NEIGHMASK;
        // with newton off, a pair with a ghost is listed on two ranks: count it where i < j by tag
        if (j < atom->nlocal || force->newton_pair || atom->tag[i] < atom->tag[j]) n++;
      }
  }
  bigint local[3] = {n, nbroken_local, nformed_local}, sum[3];
  MPI_Allreduce(local, sum, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  nbroken_local = nformed_local = 0;
  const bigint expected = nbonds_total - sum[1] + sum[2];
  if (nbonds_total > 0 && sum[0] < expected)
    error->all(FLERR, "Pair style mca lost {} bonds: they stretched beyond the neighbor list "
               "(r > Ri + Rj + skin; increase the neighbor skin) or their atoms were lost",
               expected - sum[0]);
  nbonds_total = sum[0];
}

/* ----------------------------------------------------------------------
   Mean-stress increment of every element over this step (the a_i dsigma_mean^i of (6)).
   KINEMATIC: K_i times the trace of the element's averaged strain increment,
   (1/V_i) sum_j S_ij dq_ij, from this step's pair displacements, dq_ij being element i's share
   of dr_ij (q_ij dr_ij / r_ij between like materials); it makes the ensemble's bulk response
   exact for any nu, and keeps a stiff element's mean stress from following the strain of its
   soft neighbours (which made inclusions of 100x contrast unstable). LAGGED: the paper's
   previous-step value.
------------------------------------------------------------------------- */

void PairMCA::mean_stress_increments()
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
    double **x = atom->x;
    double *radius = atom->radius;
    const int *type = atom->type;
    const int nall = nlocal + atom->nghost;
    const int newton_pair = force->newton_pair;
    for (int i = 0; i < nall; i++) atom_work[i] = 0.0;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      const int *touch = fix_history->firstflag[i];
      const double *allhistory = fix_history->firstvalue[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        if (!touch[jj]) continue;
        const double *h = &allhistory[H_SIZE * jj];
        if (h[H_STATE] == SEPARATED) continue;    // bonds and contacts carry the strain
        const int j = jlist[jj] & NEIGHMASK;
        const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        const double rsq = dot3(d, d), dr = std::sqrt(rsq) - h[H_ROLD];
        // each side takes its share of dr as a spring of length q and p-wave modulus M in series
        // with the other: q_i/r of dr for like materials, little for a stiff side. The shares are
        // taken in units of 2 r q_i = r^2 + R_i^2 - R_j^2, which needs no 1/r.
        const double qi2r = rsq + radius[i] * radius[i] - radius[j] * radius[j];
        const double ci = qi2r * type_pmod[type[j]], cj = (2.0 * rsq - qi2r) * type_pmod[type[i]];
        const double w = h[H_AREA] * dr / (ci + cj);
        atom_work[i] += ci * w;
        if (newton_pair || j < nlocal) atom_work[j] += cj * w;
      }
    }
    if (newton_pair) {
      commflag = COMM_SCALAR;
      comm->reverse_comm(this);
    }
    for (int i = 0; i < nlocal; i++) {
      const int t = atom->type[i];
      const double trace = (type_material[t] >= 0 && avec->volume[i] > 0.0) ? atom_work[i] / avec->volume[i] : 0.0;
      if (coupling == KINEMATIC) dmean[i] = type_Kmean[t] * trace;
      if (planar) avec->szz[i] += type_lambda_zz[t] * trace;
    }
  }
  commflag = COMM_DMEAN;
  comm->forward_comm(this);
}

/* ---------------------------------------------------------------------- */

void PairMCA::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_work_arrays();
  if (update->setupflag) create_bonds();
  else if (neighbor->ago == 0) count_bonds();

  mean_stress_increments();

  // the averaged stress enters the dynamics only with the lagged coupling or plasticity;
  // otherwise it is evaluated when asked for (compute mca/atom), and the elastic loop does not
  // pay for it. Plasticity splits the loop: trial stresses, radial return, corrected forces.
  // Fracture adds a pass after the averaged stress is known: the criteria (11) of every bond
  // need the averaged stress of both elements, and the forces follow the breaking.
  if (coupling == LAGGED) remember_means();
  if (any_plastic || any_fracture) {
    if (any_contact) eval<1, 1, 1>(eflag);
    else eval<1, 1, 0>(eflag);
    if (any_plastic) {
      plastic_return();
      apply_corrected_forces(!any_fracture);
    }
    if (any_fracture) break_bonds_and_apply_forces();
  } else if (coupling == LAGGED) {
    if (any_contact) eval<1, 0, 1>(eflag);
    else eval<1, 0, 0>(eflag);
  } else {
    if (any_contact) eval<0, 0, 1>(eflag);
    else eval<0, 0, 0>(eflag);
  }

  if (vflag_fdotr) virial_fdotr_compute();
}

template <int STRESS, int TRIAL, int CONTACTS> void PairMCA::eval(int eflag)
{
  double **x = atom->x;
  double **omega = atom->omega;
  double *radius = atom->radius;
  int *type = atom->type;
  double *dmean = avec->dmean;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  // the elements turn by omega dt over a step; a setup call (no step taken: the positions are
  // those of the last step, or displaced by a command) must not turn them
  const double dt_turn = update->setupflag ? 0.0 : update->dt;

  if (STRESS) zero_stress_sums();

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    int *jlist = list->firstneigh[i];
    int *touch = fix_history->firstflag[i];
    double *allhistory = fix_history->firstvalue[i];
    const double ai_dmi = type_a[itype] * dmean[i];

    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      double *h = &allhistory[H_SIZE * jj];
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (!touch[jj]) {
        // elements that were never bonded start a contact when their spheres touch
        if (!CONTACTS || !setflag[std::min(itype, jtype)][std::max(itype, jtype)]) continue;
        const double d0[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        const double rsq = dot3(d0, d0), rsum = radius[i] + radius[j];
        if (rsq >= rsum * rsum) continue;
        if (rsq < COINCIDENT * COINCIDENT * radius[i] * radius[i]) coincident_error(i, j);
        start_contact(i, j, h, d0, std::sqrt(rsq));
        touch[jj] = 1;
      }
      if (!CONTACTS && h[H_STATE] != BONDED) continue;
      const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};

      // pair geometry now and at the last step (minimum-image vector, so that affine box
      // deformation and periodic images are seen as the pair's own deformation)
      const double r = std::sqrt(dot3(d, d)), rinv = 1.0 / r;
      const double n[3] = {d[0] * rinv, d[1] * rinv, d[2] * rinv};
      double *dold = &h[H_DOLD];
      if (CONTACTS && h[H_STATE] == SEPARATED) {
        const double r0 = h[H_RZERO];
        if (r >= r0) continue;
        // closes again: the normal stress grows from zero at the distance r0
        for (int k = 0; k < 3; k++) dold[k] = d[k] * r0 * rinv;
        h[H_ROLD] = r0;
        h[H_STATE] = CONTACT;
        h[H_THETA] = pair_friction[type_index(itype, jtype)].initial_state();
      }
      const double rold = h[H_ROLD];
      const double qi = surface_distance(r, rinv, radius[i], radius[j]);
      const double qj = r - qi;

      // relative displacement of the two sides of the interaction surface over the step; the
      // elements' rotation acts on the mid-step pair vector, which makes a rigid rotation
      // produce no displacement to second order in the step's angle
      double rot[3], du[3], dmid[3], rxn[3];
      for (int k = 0; k < 3; k++) {
        rot[k] = (qi * omega[i][k] + qj * omega[j][k]) * dt_turn * rinv;
        dmid[k] = 0.5 * (d[k] + dold[k]);
      }
      cross3(rot, dmid, rxn);
      for (int k = 0; k < 3; k++) du[k] = d[k] - dold[k] - rxn[k];
      const double dun = dot3(du, n);
      double dut[3] = {du[0] - dun * n[0], du[1] - dun * n[1], du[2] - dun * n[2]};

      // stored tangential stress turns with the pair (rigid rotation adds no stress)
      double *tau = &h[H_TAU];
      double wsum[3] = {omega[i][0] + omega[j][0], omega[i][1] + omega[j][1], omega[i][2] + omega[j][2]};
      rotate_with_pair(dold, rold, n, 0.5 * dot3(wsum, n) * dt_turn, tau);

      const double S = h[H_AREA];
      const double sigma_old = h[H_SIGMA];
      double tau_mid[3] = {tau[0], tau[1], tau[2]};
      double kt;
      h[H_SIGMA] += split_pair_increment(r - rold, type_G[itype], qi, ai_dmi, type_G[jtype], qj,
                                         type_a[jtype] * dmean[j], kt);
      for (int k = 0; k < 3; k++) {
        tau[k] += kt * dut[k];
        tau_mid[k] = 0.5 * (tau_mid[k] + tau[k]);
        dold[k] = d[k];
      }
      h[H_ROLD] = r;
      const double sigma_trial = h[H_SIGMA];
      if (CONTACTS && h[H_STATE] == CONTACT) {
        if (!update_contact(i, j, h, r, kt)) continue;    // opened: no force
      } else {
        // work stored in the bond over the step (trapezoidal rule: exact for a linear
        // response), the potential energy conserved with the kinetic energy of an elastic body
        h[H_WORK] += S * (0.5 * (sigma_old + sigma_trial) * (r - rold) + dot3(tau_mid, dut));
      }
      if (eflag) {
        if (eflag_global) eng_vdwl += (newton_pair || j < nlocal) ? h[H_WORK] : 0.5 * h[H_WORK];
        if (eflag_atom) {
          eatom[i] += 0.5 * h[H_WORK];
          if (newton_pair || j < nlocal) eatom[j] += 0.5 * h[H_WORK];
        }
      }

      const double sigma = h[H_SIGMA];
      if (STRESS) add_pair_stress(i, j, qi, qj, S, n, sigma, tau);
      // with plasticity or fracture the forces follow the return and the criteria
      if (!TRIAL) apply_pair_force(i, j, qi, qj, S, n, d, sigma, tau);
    }
  }

  if (STRESS) {
    reverse_stress_sums();
    finish_averaged_stress(coupling == LAGGED && !TRIAL);
  }
}

// two elements at (nearly) the same position have no pair direction: a duplicated atom in the
// input, or a run that has blown up
void PairMCA::coincident_error(int i, int j) const
{
  const double *xi = atom->x[i];
  error->one(FLERR, "Pair style mca: elements {} and {} are at the same position ({:.8g} {:.8g} {:.8g}); "
             "delete one of them (delete_atoms overlap) or reduce the time step",
             atom->tag[i], atom->tag[j], xi[0], xi[1], xi[2]);
}

/* ----------------------------------------------------------------------
   Unbonded pairs (contacts). A contact of two elements that were never bonded starts when the
   spheres touch, with the area min(V_i/d_i, V_j/d_j) (the face of a simple cubic packing) and
   zero stress at r0 = R_i + R_j. Broken bonds keep their Laguerre face.
------------------------------------------------------------------------- */

void PairMCA::start_contact(int i, int j, double *h, const double *d, double r)
{
  const double *radius = atom->radius, *volume = avec->volume;
  const double r0 = radius[i] + radius[j];
  for (int k = 0; k < H_SIZE; k++) h[k] = 0.0;
  for (int k = 0; k < 3; k++) h[H_DOLD + k] = d[k] * r0 / r;
  h[H_ROLD] = r0;
  h[H_AREA] = std::min(volume[i] / (2.0 * radius[i]), volume[j] / (2.0 * radius[j]));
  h[H_STATE] = CONTACT;
  h[H_RZERO] = r0;
  h[H_THETA] = pair_friction[type_index(atom->type[i], atom->type[j])].initial_state();
}

// A contact carries no tension (it opens, and remembers the distance r0 at which its normal
// stress vanished), its tangential stress is limited by the friction law, and it may weld.
// kn: the pair's normal stiffness (stress per distance). Returns false if the pair opened.
bool PairMCA::update_contact(int i, int j, double *h, double r, double kn)
{
  const double dt = update->dt;
  double *tau = &h[H_TAU];
  if (h[H_SIGMA] > 0.0) {
    h[H_RZERO] = r - h[H_SIGMA] / kn;
    for (int k = 0; k < 3; k++) tau[k] = 0.0;
    h[H_SIGMA] = h[H_WORK] = h[H_CLOCK] = 0.0;
    h[H_STATE] = SEPARATED;
    return false;
  }
  const int t = type_index(atom->type[i], atom->type[j]);
  const double slip_rate = slip(h, kn, pair_friction[t]);
  // elastic energy of the contact (its slip is dissipated)
  h[H_WORK] = 0.5 * h[H_AREA] * (h[H_SIGMA] * h[H_SIGMA] + dot3(tau, tau)) / kn;
  if (pair_forming[t].advance(h[H_CLOCK], h[H_SIGMA], slip_rate, dt)) {
    h[H_STATE] = BONDED;
    h[H_CLOCK] = 0.0;
    if (j < atom->nlocal || force->newton_pair || atom->tag[i] < atom->tag[j]) nformed_local++;
  }
  return true;
}

// Friction of a contact over the step: the tangential stress slides back onto the friction law
// at the slip rate that law gives, and the rate-and-state variable evolves with that rate.
// kn: the pair's tangential (= normal) stiffness, stress per distance. Returns the slip rate.
double PairMCA::slip(double *h, double kn, const FrictionLaw &friction)
{
  // a setup step has no motion: the contact keeps its state
  if (update->setupflag) return 0.0;
  const double dt = update->dt;
  double *tau = &h[H_TAU];
  const double trial = std::sqrt(dot3(tau, tau));
  const double rate = trial > 0.0 ? friction.slip_rate(trial, -h[H_SIGMA], kn * dt, h[H_THETA]) : 0.0;
  if (rate > 0.0) {
    const double scale = std::max(0.0, 1.0 - kn * dt * rate / trial);
    for (int k = 0; k < 3; k++) tau[k] *= scale;
  }
  h[H_THETA] = friction.evolve_state(h[H_THETA], rate, dt);
  return rate;
}

/* ----------------------------------------------------------------------
   Fracture (11): every bond is checked on both sides with the averaged stress of the current
   step, in the pair's frame; a broken bond becomes a contact (if compressed) or opens. Then the
   forces of all bonds and contacts.
------------------------------------------------------------------------- */

void PairMCA::break_bonds_and_apply_forces()
{
  commflag = COMM_AVERAGED;
  comm->forward_comm(this);
  double **x = atom->x;
  double *radius = atom->radius;
  double **stress = avec->stress;
  int *type = atom->type;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) broken_work[i] = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *touch = fix_history->firstflag[i];
    double *allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      double *h = &allhistory[H_SIZE * jj];
      if (!touch[jj] || h[H_STATE] == SEPARATED) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const PairGeometry g(x, radius, i, j);
      const double *d = g.d, *n = g.n, r = g.r, qi = g.qi;
      if (h[H_STATE] == BONDED) {
        const FractureCriterion &ci = side_criterion[type_index(type[i], type[j])];
        const FractureCriterion &cj = side_criterion[type_index(type[j], type[i])];
        const double fi = failure_ratio(ci, stress[i], n, h[H_SIGMA], &h[H_TAU]);
        const double fj = failure_ratio(cj, stress[j], n, h[H_SIGMA], &h[H_TAU]);
        if (fi >= 1.0 || fj >= 1.0) {
          const FractureCriterion &c = fi >= fj ? ci : cj;
          break_bond(i, j, h, n, qi, r, c.kind, break_mode(c, h[H_SIGMA], &h[H_TAU]));
          if (h[H_STATE] == SEPARATED) continue;
        }
      }
      apply_pair_force(i, j, qi, r - qi, h[H_AREA], n, d, h[H_SIGMA], &h[H_TAU]);
    }
  }
  if (force->newton_pair) {
    commflag = COMM_BROKEN;
    comm->reverse_comm(this);
  }
  for (int i = 0; i < nlocal; i++) avec->damage[i] += broken_work[i];
  if (coupling == LAGGED)
    for (int i = 0; i < nlocal; i++) avec->dmean[i] = mean_stress(stress[i]) - previous_mean[i];
}

void PairMCA::break_bond(int i, int j, double *h, const double *n, double qi, double r,
                         int criterion, int mode)
{
  const int nlocal = atom->nlocal;
  const bool counted = j < nlocal || force->newton_pair || atom->tag[i] < atom->tag[j];
  if (counted) {
    nbroken_local++;
    if (fix_store_local) {
      const double *xi = atom->x[i];
      for (size_t v = 0; v < store_local_values.size(); v++) {
        double &out = store_local_row[v];
        switch (store_local_values[v]) {
          case SL_ID1: out = (double) atom->tag[i]; break;
          case SL_ID2: out = (double) atom->tag[j]; break;
          case SL_TIME: out = update->atime + (update->ntimestep - update->atimestep) * update->dt; break;
          case SL_X: case SL_Y: case SL_Z: {
            const int k = store_local_values[v] - SL_X;
            out = xi[k] + qi * n[k];    // on the interaction surface
            break;
          }
          case SL_CRITERION: out = criterion; break;
          case SL_MODE: out = mode; break;
          case SL_SIGMA: out = h[H_SIGMA]; break;
          case SL_TAU: out = std::sqrt(dot3(&h[H_TAU], &h[H_TAU])); break;
        }
      }
      fix_store_local->add_data(store_local_row.data(), i, j);
    }
  }
  broken_work[i] += 1.0;
  if (force->newton_pair || j < nlocal) broken_work[j] += 1.0;

  const int ti = atom->type[i], tj = atom->type[j];
  double kn;
  split_pair_increment(0.0, type_G[ti], qi, 0.0, type_G[tj], r - qi, 0.0, kn);
  const FrictionLaw &friction = pair_friction[type_index(ti, tj)];
  double *tau = &h[H_TAU];
  h[H_RZERO] = r - h[H_SIGMA] / kn;
  h[H_CLOCK] = 0.0;
  if (h[H_SIGMA] > 0.0) {
    for (int k = 0; k < 3; k++) tau[k] = 0.0;
    h[H_SIGMA] = h[H_WORK] = 0.0;
    h[H_STATE] = SEPARATED;
    return;
  }
  h[H_STATE] = CONTACT;
  h[H_THETA] = friction.initial_state();
  slip(h, kn, friction);
  h[H_WORK] = 0.5 * h[H_AREA] * (h[H_SIGMA] * h[H_SIGMA] + dot3(tau, tau)) / kn;
}

// force and torque of a bond on both elements (3), and the virial
inline void PairMCA::apply_pair_force(int i, int j, double qi, double qj, double S, const double *n,
                                      const double *d, double sigma, const double *tau)
{
  double **f = atom->f;
  double **torque = atom->torque;
  const int nlocal = atom->nlocal;
  double F[3], Ft[3], ti[3];
  for (int k = 0; k < 3; k++) {
    Ft[k] = S * tau[k];
    F[k] = S * sigma * n[k] + Ft[k];
  }
  cross3(n, Ft, ti);
  for (int k = 0; k < 3; k++) {
    f[i][k] += F[k];
    torque[i][k] += qi * ti[k];
  }
  if (force->newton_pair || j < nlocal) {
    for (int k = 0; k < 3; k++) {
      f[j][k] -= F[k];
      torque[j][k] += qj * ti[k];
    }
  }
  if (evflag) ev_tally_xyz(i, j, nlocal, force->newton_pair, 0.0, 0.0, F[0], F[1], F[2], -d[0], -d[1], -d[2]);
}

// mean stress of each element before the step, for the lagged coupling's increment
void PairMCA::remember_means()
{
  previous_mean.resize(atom->nlocal);
  for (int i = 0; i < atom->nlocal; i++) previous_mean[i] = mean_stress(avec->stress[i]);
}

/* ----------------------------------------------------------------------
   Plasticity (9): radial return of every plastic element from its trial averaged stress; the
   scale M_i and the trial mean stress go to the ghosts for the pair consistency (10).
------------------------------------------------------------------------- */

void PairMCA::plastic_return()
{
  double **stress = avec->stress;
  double *epl = avec->epl;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    return_scale[i] = return_alpha[i] = 1.0;
    return_mean[i] = mean_stress(stress[i]);
    trial_intensity[i] = stress_intensity(stress[i]);
    if (type_material[t] < 0 || avec->volume[i] <= 0.0) continue;
    const Material &m = library.materials[type_material[t]];
    if (!m.plastic()) continue;
    if (domain->dimension == 2 && plane == PLANE_STRESS) {
      // szz stays 0: the in-plane mean relaxes too (alpha), about the in-plane mean
      const double *s = stress[i];
      const PlaneStressReturn ps =
          plane_stress_return(s[0], s[1], s[3], type_G[t], m.E(), m.nu(), epl[i], m.plasticity);
      return_scale[i] = ps.beta;
      return_alpha[i] = ps.alpha;
      return_mean[i] = 0.5 * (s[0] + s[1]);
      epl[i] += ps.depl;
      continue;
    }
    const RadialReturn rr = radial_return(trial_intensity[i], type_G[t], epl[i], m.plasticity);
    return_scale[i] = rr.scale;
    epl[i] += rr.depl;
    // 2d plane strain: the out-of-plane stress returns with the in-plane pairs (9)
    if (domain->dimension == 2) avec->szz[i] = (avec->szz[i] - return_mean[i]) * rr.scale + return_mean[i];
  }
  commflag = COMM_RETURN;
  comm->forward_comm(this);
}

// (10): each bond and contact takes the smaller M of its elements, about that element's mean
// stress; then the forces (unless the fracture pass applies them), and the averaged stress after
// the correction, whose distance from the yield surface measures how far the Wilkins conditions
// hold. The owned sums of the trial pass are kept and only the corrected pairs add their change,
// so pairs of two elastic elements cost nothing here unless the forces are applied.
void PairMCA::apply_corrected_forces(bool forces)
{
  double **x = atom->x;
  double *radius = atom->radius;
  zero_stress_sums(atom->nlocal);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *touch = fix_history->firstflag[i];
    double *allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      double *h = &allhistory[H_SIZE * jj];
      if (!touch[jj] || h[H_STATE] == SEPARATED) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const int k = return_scale[i] <= return_scale[j] ? i : j;
      const bool corrected = return_scale[k] < 1.0;
      if (!corrected && !forces) continue;
      const PairGeometry g(x, radius, i, j);
      const double *d = g.d, *n = g.n, r = g.r, qi = g.qi;
      if (corrected) {
        double *tau = &h[H_TAU];
        const double sigma_trial = h[H_SIGMA], tau_trial[3] = {tau[0], tau[1], tau[2]};
        correct_pair_stress(return_scale[k], return_alpha[k], return_mean[k], h[H_SIGMA], tau);
        if (h[H_STATE] == CONTACT) h[H_SIGMA] = std::min(h[H_SIGMA], 0.0);    // no tension
        const double dtau[3] = {tau[0] - tau_trial[0], tau[1] - tau_trial[1], tau[2] - tau_trial[2]};
        add_pair_stress(i, j, qi, r - qi, h[H_AREA], n, h[H_SIGMA] - sigma_trial, dtau);
      }
      if (forces) apply_pair_force(i, j, qi, r - qi, h[H_AREA], n, d, h[H_SIGMA], &h[H_TAU]);
    }
  }
  reverse_stress_sums();
  finish_averaged_stress(false);
  double **stress = avec->stress;
  for (int i = 0; i < atom->nlocal; i++) {
    yield_violation[i] = 0.0;
    if (return_scale[i] >= 1.0) continue;
    const Material &m = library.materials[type_material[atom->type[i]]];
    const double sy = m.plasticity.yield_stress(avec->epl[i]);
    yield_violation[i] = (stress_intensity(stress[i]) - sy) / sy;
  }
  if (coupling == LAGGED && forces)
    for (int i = 0; i < atom->nlocal; i++) avec->dmean[i] = mean_stress(stress[i]) - previous_mean[i];
}

/* ----------------------------------------------------------------------
   averaged stress (4): sums of q S sym(n (x) T) over the bonds of each element, divided by V
------------------------------------------------------------------------- */

// from: the first atom index to zero (atom->nlocal: the ghosts only)
void PairMCA::zero_stress_sums(int from)
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = from; i < nall; i++)
    for (int k = 0; k < 6; k++) stress_sum[i][k] = 0.0;
}

// inlined into the pair loops: as a call, its small temporaries went through the stack with
// stalled store forwarding, which cost more than the rest of the trial pass
inline void PairMCA::add_pair_stress(int i, int j, double qi, double qj, double S, const double *n,
                                     double sigma, const double *tau)
{
  double t6[6];
  pair_stress_tensor(S, n, sigma, tau, t6);
  double *si = stress_sum[i];
  for (int k = 0; k < 6; k++) si[k] += qi * t6[k];
  if (force->newton_pair || j < atom->nlocal) {
    double *sj = stress_sum[j];
    for (int k = 0; k < 6; k++) sj[k] += qj * t6[k];
  }
}

void PairMCA::reverse_stress_sums()
{
  if (force->newton_pair) {
    commflag = COMM_STRESS;
    comm->reverse_comm(this);
  }
}

// divides the sums by V_i; lagged_increment: also sets the mean-stress increment of the step
void PairMCA::finish_averaged_stress(bool lagged_increment)
{
  const bool planar = domain->dimension == 2;
  double **stress = avec->stress;
  double *dmean = avec->dmean;
  for (int i = 0; i < atom->nlocal; i++) {
    const double V = avec->volume[i];
    if (type_material[atom->type[i]] < 0 || V <= 0.0) continue;
    for (int k = 0; k < 6; k++) stress[i][k] = stress_sum[i][k] / V;
    if (planar) stress[i][2] = avec->szz[i];
    if (lagged_increment) dmean[i] = mean_stress(stress[i]) - previous_mean[i];
  }
  stress_step = update->ntimestep;
}

// Sums of q S sym(n (x) T) over the bonds (and contacts) of every owned element in the current geometry, with
// T the traction of the bond's stresses, or with unit normal stress (fabric: the sum is then
// sum q S n n). Collective.
void PairMCA::sum_bond_tensors(bool fabric)
{
  grow_work_arrays();
  zero_stress_sums();
  double **x = atom->x;
  double *radius = atom->radius;
  const double zero[3] = {0.0, 0.0, 0.0};
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *touch = fix_history->firstflag[i];
    const double *allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const double *h = &allhistory[H_SIZE * jj];
      // the fabric is that of the bonds; the stress also has the contacts'
      if (!touch[jj] || h[H_STATE] == SEPARATED || (fabric && h[H_STATE] != BONDED)) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const PairGeometry g(x, radius, i, j);
      const double *n = g.n, r = g.r, qi = g.qi;
      if (fabric) add_pair_stress(i, j, qi, r - qi, h[H_AREA], n, 1.0, zero);
      else add_pair_stress(i, j, qi, r - qi, h[H_AREA], n, h[H_SIGMA], &h[H_TAU]);
    }
  }
  reverse_stress_sums();
}

// The averaged stress of the current state, for output (collective). With the lagged coupling
// the force loop has just computed it.
void PairMCA::update_averaged_stress()
{
  if (coupling == LAGGED && stress_step == update->ntimestep) return;
  sum_bond_tensors(false);
  finish_averaged_stress(false);
}

// Residual of the identity (1/V_i) sum_j q_ij S_ij n n = I that (4) relies on, per owned element:
// the largest deviation of a component (collective). 0 for sc, fcc, hcp interiors; elements at a
// free surface lack their outer bonds and show it.
void PairMCA::fabric_residual(double *residual)
{
  sum_bond_tensors(true);
  for (int i = 0; i < atom->nlocal; i++) {
    residual[i] = 0.0;
    const double V = avec->volume[i];
    if (type_material[atom->type[i]] < 0 || V <= 0.0) continue;
    double fabric[6];
    for (int k = 0; k < 6; k++) fabric[k] = stress_sum[i][k] / V;
    residual[i] = fabric_deviation(fabric, domain->dimension);
  }
}

/* ---------------------------------------------------------------------- */

void PairMCA::bonds_per_atom(double *count)
{
  grow_work_arrays();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) atom_work[i] = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *touch = fix_history->firstflag[i];
    const double *allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (!touch[jj] || allhistory[H_SIZE * jj + H_STATE] != BONDED) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      atom_work[i] += 1.0;
      if (force->newton_pair || j < nlocal) atom_work[j] += 1.0;
    }
  }
  if (force->newton_pair) {
    commflag = COMM_SCALAR;
    comm->reverse_comm(this);
  }
  for (int i = 0; i < nlocal; i++) count[i] = atom_work[i];
}

// intact bonds, broken bonds (half the elements' broken counts, kept through restarts) and
// unbonded pairs in contact, over all ranks
void PairMCA::global_bond_counts(double *counts)
{
  double local[3] = {0.0, 0.0, 0.0};
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *touch = fix_history->firstflag[i];
    const double *allhistory = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (!touch[jj]) continue;
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (!(j < atom->nlocal || force->newton_pair || atom->tag[i] < atom->tag[j])) continue;
      const double state = allhistory[H_SIZE * jj + H_STATE];
      if (state == BONDED) local[0] += 1.0;
      else if (state == CONTACT) local[2] += 1.0;
    }
  }
  for (int i = 0; i < atom->nlocal; i++) local[1] += 0.5 * avec->damage[i];
  MPI_Allreduce(local, counts, 3, MPI_DOUBLE, MPI_SUM, world);
}

/* ---------------------------------------------------------------------- */

int PairMCA::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int j = list_[ii];
    if (commflag == COMM_DMEAN) {
      buf[m++] = avec->dmean[j];
    } else if (commflag == COMM_AVERAGED) {
      for (int k = 0; k < 6; k++) buf[m++] = avec->stress[j][k];
    } else if (commflag == COMM_RETURN) {
      buf[m++] = return_scale[j];
      buf[m++] = return_alpha[j];
      buf[m++] = return_mean[j];
    } else {
      buf[m++] = avec->volume[j];
      buf[m++] = face_count[j];
      for (int k = 0; k < std::max(face_count[j], 0); k++) {
        buf[m++] = face_tag[j][k];
        buf[m++] = face_area[j][k];
      }
    }
  }
  return m;
}

void PairMCA::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (commflag == COMM_DMEAN) {
      avec->dmean[i] = buf[m++];
    } else if (commflag == COMM_AVERAGED) {
      for (int k = 0; k < 6; k++) avec->stress[i][k] = buf[m++];
    } else if (commflag == COMM_RETURN) {
      return_scale[i] = buf[m++];
      return_alpha[i] = buf[m++];
      return_mean[i] = buf[m++];
    } else {
      avec->volume[i] = buf[m++];
      face_count[i] = (int) buf[m++];
      for (int k = 0; k < std::max(face_count[i], 0); k++) {
        face_tag[i][k] = buf[m++];
        face_area[i][k] = buf[m++];
      }
    }
  }
}

int PairMCA::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (commflag == COMM_SCALAR) buf[m++] = atom_work[i];
    else if (commflag == COMM_BROKEN) buf[m++] = broken_work[i];
    else
      for (int k = 0; k < 6; k++) buf[m++] = stress_sum[i][k];
  }
  return m;
}

void PairMCA::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int j = list_[ii];
    if (commflag == COMM_SCALAR) atom_work[j] += buf[m++];
    else if (commflag == COMM_BROKEN) broken_work[j] += buf[m++];
    else
      for (int k = 0; k < 6; k++) stress_sum[j][k] += buf[m++];
  }
}

double PairMCA::memory_usage()
{
  return (double) nmax * sizeof(double) * (7 + 6);    // per-atom work scalars and stress sums
}

void *PairMCA::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "dt_critical") == 0) return (void *) &dt_critical;
  return nullptr;
}
