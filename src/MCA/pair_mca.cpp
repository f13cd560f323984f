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
#include "fix_mca_pressure.h"
#include "fix_store_local.h"
#include "force.h"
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
#include <map>
#include <unordered_map>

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
    Pair(lmp), type_G(nullptr), type_K(nullptr), type_a(nullptr), type_rho(nullptr),
    type_pmod(nullptr), type_Kmean(nullptr), type_lambda_zz(nullptr), type_bondable(nullptr),
    any_fracture(0), any_contact(0), any_plastic(0), any_forming(0), any_friction_state(0),
    type_stride(0), maxrad(nullptr), store(nullptr), list_bonding(nullptr), avec(nullptr),
    stress_step(-1), violation_step(-1), natoms_checked(-1), nmax(0), atom_work(nullptr),
    fabric_sums(nullptr), side_sums(nullptr), stress_sums_wanted(false), face_round_first(0),
    commflag(COMM_DMEAN), bond_events(nullptr), fix_store_local(nullptr),
    store_local_created(false), store_local_every(0), element_return(nullptr),
    yield_violation(nullptr), violations_wanted(false), logged_ghost_cutoff(0.0)
{
  if (lmp->citeme) lmp->citeme->add(cite_mca);
  single_enable = 0;
  restartinfo = 0;    // like pair eam: pair_style and pair_coeff are given again after read_restart
  manybody_flag = 1;
  one_coeff = 1;
  finitecutflag = 1;
  // the largest forward message: volume, new flag, offset, face count and a round of faces of
  // a cell
  comm_forward = 6 + 5 * FACES_PER_COMM;
  comm_reverse = 6;
  set_defaults();
  surface_offsets = false;
  store = FixMCAPairs::instance(lmp);
}

PairMCA::~PairMCA()
{
  if (store_local_created && modify->get_fix_by_id(store_local_id))
    modify->delete_fix(store_local_id);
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

void PairMCA::set_defaults()
{
  tolerance = 0.01;
  coupling = KINEMATIC;
  dt_factor = 0.4;
  free_surface_trace = true;
  use_surface_offset = true;
  plane = PLANE_STRAIN;
  thickness = 1.0;
  contact_setting = CONTACT_AUTO;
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
   Given again, the command starts from the defaults.
------------------------------------------------------------------------- */

void PairMCA::settings(int narg, char **arg)
{
  static const std::map<std::string, int> STORE_LOCAL_VALUES = {
      {"id1", SL_ID1},     {"id2", SL_ID2}, {"time", SL_TIME},           {"x", SL_X},
      {"y", SL_Y},         {"z", SL_Z},     {"criterion", SL_CRITERION}, {"mode", SL_MODE},
      {"sigma", SL_SIGMA}, {"tau", SL_TAU}};
  set_defaults();
  if (store_local_created && modify->get_fix_by_id(store_local_id))
    modify->delete_fix(store_local_id);
  store_local_created = false;
  store_local_id.clear();
  store_local_values.clear();
  fix_store_local = nullptr;

  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "store/local") {
      // broken-bond records, as the BPM bond styles keep them: a fix STORE/LOCAL that
      // dump local outputs
      if (iarg + 4 > narg)
        error->all(FLERR,
                   "Illegal pair_style mca store/local: expected FIX_ID N and at least "
                   "one value");
      store_local_id = arg[iarg + 1];
      store_local_every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (store_local_every <= 0)
        error->all(FLERR, "Illegal pair_style mca store/local N {}: must be > 0", arg[iarg + 2]);
      store_local_values.clear();
      iarg += 3;
      for (; iarg < narg; iarg++) {
        auto v = STORE_LOCAL_VALUES.find(arg[iarg]);
        if (v == STORE_LOCAL_VALUES.end()) break;
        store_local_values.push_back(v->second);
      }
      if (store_local_values.empty())
        error->all(FLERR,
                   "Illegal pair_style mca store/local: no value given (id1 id2 time x y "
                   "z criterion mode sigma tau)");
      continue;
    }
    if (iarg + 2 > narg)
      error->all(FLERR, "Illegal pair_style mca command: missing value for {}", key);
    const std::string value = arg[iarg + 1];
    if (key == "tolerance") {
      tolerance = utils::numeric(FLERR, value, false, lmp);
      if (tolerance < 0.0 || tolerance >= 1.0)
        error->all(FLERR, "Illegal pair_style mca tolerance {}: must be in [0, 1)", tolerance);
    } else if (key == "coupling") {
      if (value == "kinematic")
        coupling = KINEMATIC;
      else if (value == "lagged")
        coupling = LAGGED;
      else
        error->all(FLERR, "Illegal pair_style mca coupling {}: use kinematic or lagged", value);
    } else if (key == "plane") {
      if (value == "strain")
        plane = PLANE_STRAIN;
      else if (value == "stress")
        plane = PLANE_STRESS;
      else
        error->all(FLERR, "Illegal pair_style mca plane {}: use strain or stress", value);
    } else if (key == "thickness") {
      thickness = utils::numeric(FLERR, value, false, lmp);
      if (thickness <= 0.0)
        error->all(FLERR, "Illegal pair_style mca thickness {}: must be > 0", thickness);
    } else if (key == "contact") {
      if (value == "auto")
        contact_setting = CONTACT_AUTO;
      else if (value == "yes")
        contact_setting = CONTACT_ON;
      else if (value == "no")
        contact_setting = CONTACT_OFF;
      else
        error->all(FLERR, "Illegal pair_style mca contact {}: use auto, yes or no", value);
    } else if (key == "surface_offset") {
      use_surface_offset = utils::logical(FLERR, value, false, lmp);
    } else if (key == "surface_trace") {
      if (value == "free")
        free_surface_trace = true;
      else if (value == "measured")
        free_surface_trace = false;
      else
        error->all(FLERR, "Illegal pair_style mca surface_trace {}: use free or measured", value);
    } else if (key == "dtfactor") {
      dt_factor = utils::numeric(FLERR, value, false, lmp);
      if (dt_factor <= 0.0)
        error->all(FLERR, "Illegal pair_style mca dtfactor {}: must be > 0", dt_factor);
    } else {
      error->all(FLERR, "Unknown pair_style mca keyword: {}", key);
    }
    iarg += 2;
  }
  if (!store_local_id.empty() && !modify->get_fix_by_id(store_local_id)) {
    modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", store_local_id, store_local_every,
                                store_local_values.size()));
    store_local_created = true;
  }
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

  read_material_file(arg[2]);

  type_material.assign(ntypes + 1, -1);
  for (int t = 1; t <= ntypes; t++) {
    const std::string name = arg[2 + t];
    if (name == "NULL") continue;
    const Material *m = library.find(name);
    if (!m)
      error->all(FLERR, "Material {} for atom type {} is not in material file {}", name, t, arg[2]);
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
    type_Kmean[t] = (planar && plane == PLANE_STRESS) ? m->K * 2.0 * m->G / (lambda + 2.0 * m->G)
                                                      : m->K;
    type_lambda_zz[t] = (planar && plane == PLANE_STRAIN) ? lambda : 0.0;
  }
  any_plastic = 0;
  for (int t = 1; t <= ntypes; t++)
    if (type_material[t] >= 0 && library.materials[type_material[t]].plastic()) any_plastic = 1;
  moduli_alike = true;
  every_type_interacts = true;
  for (int t = 1, first = 0; t <= ntypes; t++) {
    if (type_material[t] < 0) {
      every_type_interacts = false;
      continue;
    }
    if (!first) first = t;
    moduli_alike = moduli_alike && type_G[t] == type_G[first] && type_a[t] == type_a[first] &&
        type_pmod[t] == type_pmod[first];
  }
  type_stride = ntypes + 1;
  side_criterion.assign(type_stride * type_stride, FractureCriterion{});
  pair_friction.assign(type_stride * type_stride, FrictionLaw{});
  pair_forming.assign(type_stride * type_stride, BondForming{});
  any_fracture = any_forming = any_friction_state = 0;
  int unbonded_physics = 0;
  int count = 0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      // a NULL material does not interact: standalone its pairs are set (without interaction),
      // under pair_style hybrid they are left to the other sub-styles
      setflag[i][j] = force->pair == this ? 1 : 0;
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
      if (f && f->friction.kind != FrictionLaw::NONE)
        fr = f->friction;
      else if (&mi == &mj || mj.friction.kind == FrictionLaw::NONE)
        fr = mi.friction;
      else if (mi.friction.kind == FrictionLaw::NONE)
        fr = mj.friction;
      else if (mi.friction.kind == FrictionLaw::COULOMB && mj.friction.kind == FrictionLaw::COULOMB)
        fr = mi.friction.mu <= mj.friction.mu ? mi.friction : mj.friction;
      else
        error->all(FLERR,
                   "Materials {} and {} have different friction laws: give their interface "
                   "a friction line in {}",
                   mi.name, mj.name, arg[2]);
      // welding: the interface's, else a material's with itself; unlike materials do not weld
      BondForming bf;
      if (f && f->forming.given)
        bf = f->forming;
      else if (&mi == &mj)
        bf = mi.forming;
      pair_friction[type_index(i, j)] = pair_friction[type_index(j, i)] = fr;
      pair_forming[type_index(i, j)] = pair_forming[type_index(j, i)] = bf;
      if (side_criterion[type_index(i, j)].kind != FractureCriterion::NONE ||
          side_criterion[type_index(j, i)].kind != FractureCriterion::NONE)
        any_fracture = 1;
      if (fr.kind != FrictionLaw::NONE || bf.enabled || !type_bondable[i][j]) unbonded_physics = 1;
      if (bf.enabled) any_forming = 1;
      if (fr.has_state()) any_friction_state = 1;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "Incorrect args for pair_style mca coefficients: all types NULL");
  // unbonded pairs interact (contact) only in scenes that can have them, so that a single
  // bonded body runs the bonded loop alone
  if (contact_setting == CONTACT_OFF && any_fracture)
    error->all(FLERR,
               "Pair style mca contact no: material file {} gives fracture criteria, whose "
               "broken bonds are contacts",
               arg[2]);
  any_contact = contact_setting == CONTACT_ON ||
      (contact_setting == CONTACT_AUTO && (any_fracture || unbonded_physics));
}

// The material file is read on rank 0 with the hardening tables it names, and the texts are
// broadcast; every rank parses the same texts.
void PairMCA::read_material_file(const std::string &file)
{
  std::string text;
  if (comm->me == 0) {
    int unit_convert = 0;
    FILE *fp = utils::open_potential(file, lmp, &unit_convert);
    if (!fp)
      error->one(FLERR, "Cannot open pair_style mca material file {}: {}", file,
                 utils::getsyserror());
    if (unit_convert) {
      fclose(fp);
      error->one(FLERR, "Material file {} is not in the units of this run ({})", file,
                 update->unit_style);
    }
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
    fclose(fp);
    // LAMMPS reads the UNITS: tag of a potential file from its first line only
    if (text.substr(0, text.find('\n')).find("UNITS:") == std::string::npos)
      error->one(FLERR,
                 "Material file {} has no 'UNITS:' tag on its first line; begin it with "
                 "e.g. '# UNITS: si'",
                 file);
  }
  const auto slash = file.find_last_of('/');
  const std::string directory = slash == std::string::npos ? "." : file.substr(0, slash);
  // rank 0 collects the tables (a parse error is reported below, by every rank)
  std::map<std::string, std::string> tables;
  if (comm->me == 0) {
    try {
      parse_materials(text, directory, [&](const std::string &path, std::string &table) {
        if (!read_text_file(path, table)) return false;
        tables[path] = table;
        return true;
      });
    } catch (MaterialError &) {
    }
  }
  std::string packed;
  if (comm->me == 0) {
    packed = text + '\0';
    for (const auto &t : tables) packed += t.first + '\0' + t.second + '\0';
  }
  int len = (int) packed.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  packed.resize(len);
  MPI_Bcast(&packed[0], len, MPI_CHAR, 0, world);
  size_t pos = packed.find('\0');
  text = packed.substr(0, pos);
  tables.clear();
  while (pos + 1 < packed.size()) {
    const size_t key_end = packed.find('\0', pos + 1), value_end = packed.find('\0', key_end + 1);
    tables[packed.substr(pos + 1, key_end - pos - 1)] =
        packed.substr(key_end + 1, value_end - key_end - 1);
    pos = value_end;
  }
  try {
    library = parse_materials(text, directory, [&](const std::string &path, std::string &table) {
      const auto t = tables.find(path);
      if (t == tables.end()) return false;
      table = t->second;
      return true;
    });
  } catch (MaterialError &e) {
    error->all(FLERR, "Error in material file {}: {}", file, e.what());
  }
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

  // the largest reverse message: the bonded sides of fix mca/pressure (9), or with newton off
  // the ghosts' forces, torques, energy and virial (13)
  comm_reverse = force->newton_pair ? 9 : 13;
  pressure_fixes.clear();
  for (Fix *fix : modify->get_fix_by_style("^mca/pressure"))
    pressure_fixes.push_back(dynamic_cast<FixMCAPressure *>(fix));
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Pair style mca requires an atom map: use atom_modify map yes");
  store = FixMCAPairs::instance(lmp);
  fit_record_size();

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
    if (type_material[atom->type[i]] >= 0 && atom->radius[i] <= 0.0)
      error->one(FLERR, "Pair style mca requires atoms with a positive radius (atom {})",
                 atom->tag[i]);

  check_sizes();
  check_timestep();
  set_ghost_cutoff();

  fix_store_local = nullptr;
  if (!store_local_id.empty()) {
    fix_store_local = dynamic_cast<FixStoreLocal *>(modify->get_fix_by_id(store_local_id));
    if (!fix_store_local)
      error->all(FLERR, "Pair style mca store/local: fix {} is not a fix STORE/LOCAL",
                 store_local_id);
    const int nvalues = (int) store_local_values.size();
    if (fix_store_local->size_local_cols != (nvalues > 1 ? nvalues : 0))
      error->all(FLERR,
                 "Pair style mca store/local: fix {} stores {} values, the pair style "
                 "records {}: let the pair style create it, or give it {} values",
                 store_local_id, std::max(fix_store_local->size_local_cols, 1), nvalues, nvalues);
    fix_store_local->nvalues = nvalues;
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "pair mca: {}{}{}\n", any_plastic ? "plasticity, " : "",
                   any_fracture ? "fracture, " : "",
                   any_contact ? "contacts of unbonded pairs" : "bonded pairs only");
}

void PairMCA::init_list(int id, NeighList *ptr)
{
  if (id == 0) list = ptr;
  list_bonding = ptr;
}

// The partner of a record must be a ghost on the rank of the record: the ghosts reach at least
// the longest pair plus the skin (as PERI sizes them by its bonds). Returns whether the cutoff
// grew. Collective.
bool PairMCA::set_ghost_cutoff()
{
  double longest = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = store->first[i]; k < store->first[i] + store->count[i]; k++)
      if (interacts(store->record(k))) longest = std::max(longest, store->record(k)[H_ROLD]);
  MPI_Allreduce(MPI_IN_PLACE, &longest, 1, MPI_DOUBLE, MPI_MAX, world);
  double pair_cut = 0.0;
  for (int t = 1; t <= atom->ntypes; t++) pair_cut = std::max(pair_cut, 2.0 * maxrad[t]);
  const double needed = longest + neighbor->skin;
  if (longest <= pair_cut || needed <= comm->cutghostuser) return false;
  comm->cutghostuser = needed;
  // a bond stretched by a few percent is no news, nor is a cutoff that creeps up run by run
  if (longest > 1.05 * pair_cut && needed > 1.05 * logged_ghost_cutoff) {
    if (comm->me == 0)
      utils::logmesg(lmp, "pair mca: communication cutoff {:.6g} (longest pair {:.6g} plus skin)\n",
                     needed, longest);
    logged_ghost_cutoff = needed;
  }
  return true;
}

// Between two reneighborings a pair grows by at most the skin (each atom moves at most half
// of it): a cutoff of the longest pair plus the skin, set before the atoms migrate, keeps every
// partner a ghost until the next one. LAMMPS sets up the ghost exchange again only when the box
// changes; this does it when the cutoff grows.
void PairMCA::grow_ghost_cutoff()
{
  if (set_ghost_cutoff()) comm->setup();
}

double PairMCA::init_one(int i, int j)
{
  // a NULL material does not interact (no cutoff); under pair_style hybrid its pairs are not
  // mapped to this style at all
  if (type_material[i] < 0 || type_material[j] < 0) return 0.0;
  return maxrad[i] + maxrad[j];
}

/* ----------------------------------------------------------------------
   The element sizes against the box and the neighbor skin, with messages that name the cause:
   elements larger than the box (create_atoms makes diameter 1 in any units), a skin too small
   to find the pairs to bond, and one so large that every element lists far more neighbours
   than it bonds with.
------------------------------------------------------------------------- */

void PairMCA::check_sizes()
{
  double dmax = 0.0, dmin = 1e300;
  for (int i = 0; i < atom->nlocal; i++) {
    if (type_material[atom->type[i]] < 0) continue;
    dmax = std::max(dmax, 2.0 * atom->radius[i]);
    dmin = std::min(dmin, 2.0 * atom->radius[i]);
  }
  MPI_Allreduce(MPI_IN_PLACE, &dmax, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(MPI_IN_PLACE, &dmin, 1, MPI_DOUBLE, MPI_MIN, world);
  if (dmax == 0.0) return;
  double box = std::min(domain->xprd, domain->yprd);
  if (domain->dimension == 3) box = std::min(box, domain->zprd);
  if (dmax > box)
    error->all(FLERR,
               "Pair style mca: element diameter {:.6g} exceeds the box ({:.6g}): set "
               "the diameter of the elements (set type N diameter D); create_atoms makes "
               "diameter 1",
               dmax, box);
  const double needed = tolerance * dmax;
  if (needed > neighbor->skin)
    error->all(FLERR,
               "Pair style mca tolerance {} times the largest diameter ({:.6g}) exceeds "
               "the neighbor skin {}: pairs to be bonded would be missed; increase the skin "
               "(neighbor command) to at least {:.6g}",
               tolerance, dmax, neighbor->skin, needed);
  // beyond half a diameter the contact list holds the second neighbours too (a bonded scene
  // without contacts has no list during a run)
  if (any_contact && neighbor->skin > 0.5 * dmin && comm->me == 0)
    error->warning(FLERR,
                   "Pair style mca: the neighbor skin {:.6g} is {:.0f}% of the smallest "
                   "element diameter {:.6g}: every element lists its second neighbours too, "
                   "which slows the run; the bonding needs a skin of {:.6g} plus the largest "
                   "displacement between reneighborings (e.g. neighbor {:.3g} bin)",
                   neighbor->skin, 100.0 * neighbor->skin / dmin, dmin, needed,
                   std::max(needed, 0.01 * dmin));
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
  const double dt_critical = dt_factor * dmin / cmax;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: d_min = {:.6g}, max(c_p, 1.6 c_s) = {:.6g}, critical time step "
                   "= {:.6g} ({} x d_min/c); timestep = {:.6g}\n",
                   dmin, cmax, dt_critical, dt_factor, update->dt);
  if (update->dt > dt_critical)
    error->all(FLERR,
               "Time step {:.6g} exceeds the critical time step {:.6g} of pair style mca "
               "({} x d_min/c with d_min = {:.6g}, c = max(c_p, 1.6 c_s) = {:.6g})",
               update->dt, dt_critical, dt_factor, dmin, cmax);
}

/* ---------------------------------------------------------------------- */

void PairMCA::destroy_work_arrays()
{
  memory->destroy(atom_work);
  memory->destroy(element_return);
  memory->destroy(yield_violation);
  memory->destroy(bond_events);
}

void PairMCA::grow_work_arrays()
{
  // the plastic return and the bond events have arrays only in scenes that use them; the
  // stress sums are wanted (by pair_style mca/omp's thread copies) where the dynamics sums them,
  // or once output asked for the averaged stress (sum_bond_tensors())
  const bool plastic = any_plastic, events = any_fracture || any_forming;
  const bool violations = plastic && violations_wanted;
  stress_sums_wanted = stress_sums_wanted || plastic || any_fracture || coupling == LAGGED;
  if (atom->nmax <= nmax && plastic == (element_return != nullptr) &&
      violations == (yield_violation != nullptr) && events == (bond_events != nullptr))
    return;
  nmax = atom->nmax;
  destroy_work_arrays();
  if (plastic) memory->create(element_return, nmax, "pair:element_return");
  if (violations) {
    memory->create(yield_violation, nmax, "pair:yield_violation");
    for (int i = 0; i < nmax; i++) yield_violation[i] = 0.0;
    violation_step = -1;
  }
  if (events) memory->create(bond_events, nmax, 2, "pair:bond_events");
  memory->create(atom_work, nmax, "pair:atom_work");
}

/* ----------------------------------------------------------------------
   the pair iterator of every pass, and what the passes share
------------------------------------------------------------------------- */

// defined ahead of the per-atom loops, which inline it
inline bool PairMCA::has_cell(int i) const
{
  return type_material[atom->type[i]] >= 0 && avec->volume[i] > 0.0;
}

template <class Visit>
MCA_LOOP void PairMCA::for_each_pair(int first_atom, int last_atom, Visit &&visit)
{
  const int *first = store->first, *count = store->count;
  const int *partner = store->partner_index.data();
  double *records = store->records.data();
  const size_t stride = store->record_size();
  for (int i = first_atom; i < last_atom; i++) {
    const int end = first[i] + count[i];
    for (int k = first[i]; k < end; k++) visit(i, partner[k], &records[stride * k]);
  }
}

template <class Visit>
MCA_LOOP void PairMCA::for_each_interacting(int first_atom, int last_atom, Visit &&visit)
{
  for_each_pair(first_atom, last_atom, [&](int i, int j, double *h) {
    if (interacts(h)) visit(i, j, h);
  });
}

bool PairMCA::owns_pair(tagint ti, tagint tj, const double *d)
{
  if (ti != tj) return ti < tj;
  if (d[0] != 0.0) return d[0] > 0.0;
  if (d[1] != 0.0) return d[1] > 0.0;
  return d[2] > 0.0;
}

int PairMCA::find_record(int i, int j) const
{
  for (int k = store->first[i]; k < store->first[i] + store->count[i]; k++)
    if (store->partner_index[k] == j) return k;
  return -1;
}

// One sink for all records. Every pair is computed once, by the rank of its record: a ghost's
// share always goes back to its owner (LAMMPS does it for forces with newton on,
// reverse_ghost_forces() with newton off).
void PairMCA::run_pass(const Pass &pass, int)
{
  const PassSink sink{{atom->f, atom->torque, stress_sums(), atom->nlocal},
                      atom_work,
                      bond_events,
                      &eng_vdwl,
                      eatom,
                      virial,
                      vatom,
                      &broken_bonds};
  pass(0, atom->nlocal, sink);
  store_broken_bonds(broken_bonds);
}

void PairMCA::end_force_sums(int, int)
{
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   The records after a reneighboring: in atom order, each with the local index of its partner.
   At the setup of a run, or when atoms were lost, the partners are checked: the records of
   removed partners (delete_atoms, fix evaporate, atoms lost through a boundary, elements retyped
   to a NULL material) are dropped, and elements that lost bonded partners get their cell made
   anew and bond like new elements.
------------------------------------------------------------------------- */

void PairMCA::update_pair_store()
{
  store->compact();
  std::vector<int> lost_partner(atom->nlocal, 0);
  const bool check = update->setupflag || atom->natoms != natoms_checked;
  if (check) follow_renumbered_ids(lost_partner);
  resolve_partners_into(lost_partner, check);
  // partners gone during a run (fix evaporate, atoms lost through a boundary) or beyond the ghosts
  int missing = !missing_records.empty();
  MPI_Allreduce(MPI_IN_PLACE, &missing, 1, MPI_INT, MPI_MAX, world);
  if (check || missing) {
    const bigint unbonded = update->setupflag ? store->take_unbonded_from_data() : 0;
    if (unbonded > 0 && comm->me == 0)
      utils::logmesg(lmp,
                     "pair mca: {} elements come from a data file without the MCA Pairs "
                     "section: they bond afresh\n",
                     unbonded);
    // find_removed_partners() leaves the bond count per element in atom_work; new bonds change it
    find_removed_partners(lost_partner);
    if (create_bonds()) bonds_per_atom(atom_work);
    for (int i = 0; i < atom->nlocal; i++) store->bonds_expected[i] = atom_work[i];
    natoms_checked = atom->natoms;
    for (int i = 0; i < atom->nlocal; i++) store->known_tag[i] = ubuf(atom->tag[i]).d;
  }
  if (any_contact) settle_listed_pairs();
}

// delete_atoms compress yes numbers the atoms anew: each record finds its partner by the
// partner's former ID, takes its new one, and goes to the partner if that has now the smaller ID
void PairMCA::follow_renumbered_ids(std::vector<int> &lost_partner)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  tagint *tag = atom->tag;
  double **x = atom->x;
  int renumbered = 0;
  for (int i = 0; i < nlocal; i++) {
    const tagint known = (tagint) ubuf(store->known_tag[i]).i;
    if (known != 0 && known != tag[i]) renumbered = 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, &renumbered, 1, MPI_INT, MPI_MAX, world);
  if (!renumbered) return;
  store->send_known_tags();
  std::unordered_multimap<tagint, int> by_known_id;
  for (int m = 0; m < nall; m++) by_known_id.emplace((tagint) ubuf(store->known_tag[m]).i, m);
  store->handed_over.assign(nall, {});
  for (int i = 0; i < nlocal; i++) {
    int k = store->first[i];
    while (k < store->first[i] + store->count[i]) {
      double *h = store->record(k);
      int j = -1;
      double best = 0.0;
      const auto range = by_known_id.equal_range(store->partner_tag[k]);
      for (auto m = range.first; m != range.second; ++m) {
        const double dev = image_deviation(i, m->second, &h[H_DOLD]);
        if (j < 0 || dev < best) {
          j = m->second;
          best = dev;
        }
      }
      if (j < 0) {    // removed as well; its former ID may now be another atom's
        if (h[H_STATE] == BONDED) lost_partner[i]++;
        store->remove_record(i, k);
        continue;
      }
      store->partner_tag[k] = tag[j];
      const PairGeometry g(x[i], x[j]);
      if (owns_pair(tag[i], tag[j], g.d)) {
        k++;
        continue;
      }
      // the pair seen from j: its vectors change sign
      std::vector<double> &to = store->handed_over[j];
      to.push_back(ubuf(tag[i]).d);
      for (int v = 0; v < store->record_size(); v++) {
        const bool vector = (v >= H_DOLD && v < H_DOLD + 3) || (v >= H_TAU && v < H_TAU + 3);
        to.push_back(vector ? -h[v] : h[v]);
      }
      store->remove_record(i, k);
    }
  }
  store->hand_over();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: the atoms have new IDs (delete_atoms compress yes): the pair "
                   "records follow them\n");
}

// how far atom m is from where the pair vector d_old of a record of i puts its partner
double PairMCA::image_deviation(int i, int m, const double *d_old) const
{
  double dev = 0.0;
  for (int c = 0; c < 3; c++) {
    const double e = atom->x[m][c] - atom->x[i][c] - d_old[c];
    dev += e * e;
  }
  return dev;
}

// The image of each record's partner: of the atoms with the partner's ID (periodic images), the
// one at the pair vector of the last step. Records of partners that are not there are reported
// in lost_partner (by a negative count) for find_removed_partners(); check: also drop records
// of NULL types. Open pairs beyond the neighbor cutoff are forgotten, as a neighbor list would.
void PairMCA::resolve_partners_into(std::vector<int> &lost_partner, bool check)
{
  double **x = atom->x;
  const int *type = atom->type;
  missing_records.clear();
  for (int i = 0; i < atom->nlocal; i++) {
    int k = store->first[i];
    while (k < store->first[i] + store->count[i]) {
      double *h = store->record(k);
      const double *d_old = &h[H_DOLD];
      int j = -1;
      double best = 0.0;
      for (int m = atom->map(store->partner_tag[k]); m >= 0; m = atom->sametag[m]) {
        const double dev = image_deviation(i, m, d_old);
        if (j < 0 || dev < best) {
          j = m;
          best = dev;
        }
      }
      bool drop = false;
      if (j < 0) {
        missing_records.push_back({i, k});
      } else if (check && !interacting_types(type[i], type[j])) {
        drop = true;
      } else if (h[H_STATE] == SEPARATED) {
        const PairGeometry g(x[i], x[j]);
        drop = g.rsq > cutsq[type[i]][type[j]];
      }
      if (drop) {
        if (h[H_STATE] == BONDED) lost_partner[i]++;
        store->remove_record(i, k);
        continue;
      }
      store->partner_index[k] = j;
      k++;
    }
  }
  store->partners_resolved();
}

// Partners not found among the ghosts: removed atoms, or partners beyond the ghost cutoff (an
// error). Bonded elements that lost partners, on either side of the pair, close their cells anew.
void PairMCA::find_removed_partners(std::vector<int> &lost_partner)
{
  const int nlocal = atom->nlocal;
  // which of the missing partners exist anywhere
  std::vector<tagint> wanted;
  for (const auto &m : missing_records) wanted.push_back(store->partner_tag[m.second]);
  int nwanted = (int) wanted.size(), nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nwanted, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  const int ntotal = displs[nprocs - 1] + counts[nprocs - 1];
  if (ntotal > 0) {
    std::vector<tagint> all(ntotal);
    MPI_Allgatherv(wanted.data(), nwanted, MPI_LMP_TAGINT, all.data(), counts.data(), displs.data(),
                   MPI_LMP_TAGINT, world);
    std::vector<int> exists(ntotal, 0);
    for (int m = 0; m < ntotal; m++) {
      const int local = atom->map(all[m]);
      exists[m] = local >= 0 && local < nlocal;
    }
    MPI_Allreduce(MPI_IN_PLACE, exists.data(), ntotal, MPI_INT, MPI_MAX, world);
    // a partner that exists elsewhere is too far for the ghosts: an error on all ranks
    std::string message;
    for (int n = 0; n < nwanted && message.empty(); n++) {
      if (!exists[displs[comm->me] + n]) continue;
      const int i = missing_records[n].first, k = missing_records[n].second;
      message = fmt::format(
          "Pair style mca: the pair of elements {} and {} reaches beyond the ghost atoms of "
          "this rank ({:.6g} long at the last step): an element was moved far from its bonded "
          "partner (displace_atoms, set), or the communication cutoff {:.6g} is too short "
          "(comm_modify cutoff)",
          atom->tag[i], store->partner_tag[k], store->record(k)[H_ROLD], comm->get_comm_cutoff());
    }
    int first_rank = message.empty() ? nprocs : comm->me;
    MPI_Allreduce(MPI_IN_PLACE, &first_rank, 1, MPI_INT, MPI_MIN, world);
    if (first_rank < nprocs) {
      int len = (int) message.size();
      MPI_Bcast(&len, 1, MPI_INT, first_rank, world);
      message.resize(len);
      MPI_Bcast(&message[0], len, MPI_CHAR, first_rank, world);
      error->all(FLERR, message);
    }
    // records are removed from the back, so that the indices of the others stay valid
    for (int n = nwanted - 1; n >= 0; n--) {
      const int i = missing_records[n].first, k = missing_records[n].second;
      if (store->record(k)[H_STATE] == BONDED) lost_partner[i]++;
      store->remove_record(i, k);
    }
  }
  missing_records.clear();
  // the other side: an element whose bond count fell without a broken bond lost a partner
  // whose record went with it (the counts stay in atom_work for update_pair_store())
  bonds_per_atom(atom_work);
  bigint nlost = 0, ncells = 0;
  for (int i = 0; i < nlocal; i++) {
    if (store->bonds_expected[i] >= 0.0 && atom_work[i] < store->bonds_expected[i])
      lost_partner[i] = std::max(lost_partner[i], 1);
    if (!lost_partner[i]) continue;
    nlost += (bigint) std::lround(std::max(0.0, store->bonds_expected[i] - atom_work[i]));
    ncells++;
    avec->volume[i] = 0.0;
  }
  bigint sums[2] = {nlost, ncells};
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (sums[1] > 0 && comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: {} bonds to removed elements; the cells of {} elements that "
                   "lost partners are closed anew\n",
                   sums[0], sums[1]);
}

// The records keep the values their scene reads: less memory, and less for every pass to move.
// Bonds without offsets read H_BOND_SIZE, contacts H_CONTACT_SIZE (H_STATEFUL_CONTACT_SIZE with
// a friction law that has a state), bonds with offsets H_SIZE.
void PairMCA::fit_record_size()
{
  int kinds[2] = {0, 0};    // unbonded records, bonds with an offset
  const bool wide = store->record_size() == H_SIZE;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = store->first[i]; k < store->first[i] + store->count[i]; k++) {
      const double *h = store->record(k);
      if (h[H_STATE] != BONDED)
        kinds[0] = 1;
      else if (wide && dot3(&h[H_OFFSET], &h[H_OFFSET]) > 0.0)
        kinds[1] = 1;
    }
  MPI_Allreduce(MPI_IN_PLACE, kinds, 2, MPI_INT, MPI_MAX, world);
  surface_offsets = kinds[1];
  const int contact_size = any_friction_state ? H_STATEFUL_CONTACT_SIZE : H_CONTACT_SIZE;
  store->set_record_size(surface_offsets               ? H_SIZE
                             : any_contact || kinds[0] ? contact_size
                                                       : H_BOND_SIZE);
}

// The contact list holds each pair with a ghost on both ranks: a pair is checked for a new
// contact only on the rank owning its record, and only while it has none.
void PairMCA::settle_listed_pairs()
{
  tagint *tag = atom->tag;
  double **x = atom->x;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  pair_settled_first.resize(list->inum + 1);
  int n = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    pair_settled_first[ii] = n;
    n += list->numneigh[list->ilist[ii]];
  }
  pair_settled_first[list->inum] = n;
  pair_settled.assign(n, 1);
  unsettled_rows.clear();
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    bool unsettled = false;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!interacting_types(type[i], type[j])) continue;
      const PairGeometry g(x[i], x[j]);
      const bool i_owns = owns_pair(tag[i], tag[j], g.d);
      const int owner = i_owns ? i : j, partner = i_owns ? j : i;
      if (owner >= nlocal || find_record(owner, partner) >= 0) continue;
      pair_settled[pair_settled_first[ii] + jj] = 0;
      unsettled = true;
    }
    if (unsettled) unsettled_rows.push_back(ii);
  }
}

// unbonded elements that touch start a contact, on the element that owns the pair's record
void PairMCA::start_contacts()
{
  tagint *tag = atom->tag;
  double **x = atom->x;
  double *radius = atom->radius;
  const int *type = atom->type;
  for (const int ii : unsettled_rows) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    char *settled = &pair_settled[pair_settled_first[ii]];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (settled[jj]) continue;
      const int j = jlist[jj] & NEIGHMASK;
      const double rsum = radius[i] + radius[j];
      PairGeometry g(x[i], x[j]);
      if (g.rsq >= rsum * rsum) continue;
      if (g.rsq < COINCIDENT * COINCIDENT * radius[i] * radius[i]) coincident_error(i, j);
      const bool i_owns = owns_pair(tag[i], tag[j], g.d);
      const int owner = i_owns ? i : j, partner = i_owns ? j : i;
      if (!i_owns)
        for (int k = 0; k < 3; k++) g.d[k] = -g.d[k];
      const double area =
          std::min(avec->volume[i] / (2.0 * radius[i]), avec->volume[j] / (2.0 * radius[j]));
      double *h = store->add_record(owner, tag[partner], partner);
      start_contact(h, g.d, std::sqrt(g.rsq), rsum, area,
                    pair_friction[type_index(type[i], type[j])]);
      settled[jj] = 1;
    }
  }
}

/* ----------------------------------------------------------------------
   Bonding of elements whose cell volume is 0 (new, or closed anew after they lost partners):
   pairs within the gap tolerance whose interface allows it. The bond area S_ij and the cell
   volume V_i come from the Laguerre (radical) cell of each element cut by its bonded partners
   (compute_cells()); a bond that exists takes the area of the new cells. Returns whether any
   element was new.
------------------------------------------------------------------------- */

bool PairMCA::create_bonds()
{
  const int nlocal = atom->nlocal;
  int need = 0;
  for (int i = 0; i < nlocal; i++)
    if (type_material[atom->type[i]] >= 0 && avec->volume[i] == 0.0) need = 1;
  MPI_Allreduce(MPI_IN_PLACE, &need, 1, MPI_INT, MPI_MAX, world);
  if (!need) return false;
  compute_cells();
  // bonds at free surfaces get their offsets: every rank's records take all values
  int offsets = 0;
  for (size_t m = 0; m < cell_offset.size() && !offsets; m++) offsets = cell_offset[m] != 0.0;
  MPI_Allreduce(MPI_IN_PLACE, &offsets, 1, MPI_INT, MPI_MAX, world);
  if (offsets) {
    store->set_record_size(H_SIZE);
    surface_offsets = true;
  }

  double **x = atom->x;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *type = atom->type;
  // pairs within the tolerance whose cells share no face (a third element lies between them)
  bigint faceless[2] = {0, 0};    // apart, overlapping
  tagint faceless_overlap[2] = {0, 0};
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = neighbor_first[i]; m < neighbor_first[i + 1]; m++) {
      const int j = neighbor_index[m];
      if (!cell_is_new[i] && !cell_is_new[j]) continue;
      if (!interacting_types(type[i], type[j]) || !type_bondable[type[i]][type[j]]) continue;
      const PairGeometry g(x[i], x[j]);
      if (!owns_pair(tag[i], tag[j], g.d)) continue;
      const double r = std::sqrt(g.rsq);
      const double gap = r - radius[i] - radius[j];
      if (gap > tolerance * 2.0 * std::min(radius[i], radius[j])) continue;
      // the face seen from both cells; a face one cell lacks (shadowed) counts from the other
      const double dji[3] = {-g.d[0], -g.d[1], -g.d[2]};
      const double ai = face_area_toward(&cell_faces[face_begin[i]], face_count[i], tag[j], g.d);
      const double aj = face_area_toward(&cell_faces[face_begin[j]], face_count[j], tag[i], dji);
      const double area = (ai > 0.0 && aj > 0.0) ? 0.5 * (ai + aj) : std::max(ai, aj);
      if (area <= 0.0) {
        faceless[gap < 0.0]++;
        if (gap < 0.0 && !faceless_overlap[0]) {
          faceless_overlap[0] = tag[i];
          faceless_overlap[1] = tag[j];
        }
        continue;
      }
      const double n[3] = {g.d[0] / r, g.d[1] / r, g.d[2] / r};
      const int existing = find_record(i, j);
      if (existing >= 0) {
        double *h = store->record(existing);
        if (h[H_STATE] != BONDED) continue;
        h[H_AREA] = area;
        // an element whose cell is not new has no offset to give
        if (offsets && cell_is_new[i] && cell_is_new[j])
          pair_offset(&cell_offset[3 * i], &cell_offset[3 * j], n, &h[H_OFFSET]);
        continue;
      }
      double *h = store->add_record(i, tag[j], j);
      for (int k = 0; k < 3; k++) h[H_DOLD + k] = g.d[k];
      h[H_ROLD] = r;
      h[H_AREA] = area;
      h[H_STATE] = BONDED;
      if (offsets) pair_offset(&cell_offset[3 * i], &cell_offset[3 * j], n, &h[H_OFFSET]);
    }
  // the neighbours and the face tables serve the bonding only
  std::vector<int>().swap(neighbor_first);
  std::vector<int>().swap(neighbor_index);
  std::vector<char>().swap(cell_is_new);
  std::vector<int>().swap(face_begin);
  std::vector<int>().swap(face_count);
  std::vector<CellFace>().swap(cell_faces);
  std::vector<double>().swap(cell_offset);
  // the records, grown one by one, in atom order and without spare capacity
  store->compact();
  MPI_Allreduce(MPI_IN_PLACE, faceless, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  // an overlapping pair of the first rank that has one, to name in the log
  int example_rank = faceless_overlap[0] ? comm->me : comm->nprocs;
  MPI_Allreduce(MPI_IN_PLACE, &example_rank, 1, MPI_INT, MPI_MIN, world);
  tagint example[2] = {faceless_overlap[0], faceless_overlap[1]};
  if (example_rank < comm->nprocs) MPI_Bcast(example, 2, MPI_LMP_TAGINT, example_rank, world);
  if ((faceless[0] || faceless[1]) && comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: {} pairs within the tolerance share no cell face (another element "
                   "lies between them) and are not bonded; {} of them overlap{}\n",
                   faceless[0] + faceless[1], faceless[1],
                   faceless[1] ? fmt::format(" (e.g. elements {} and {})", example[0], example[1])
                               : "");
  return true;
}

// The neighbours of every owned element (CSR over local indices) from the bonding's list, which
// holds a pair of two owned elements once and a pair with a ghost with the owned element.
void PairMCA::gather_neighbors()
{
  if (list_bonding->occasional) neighbor->build_one(list_bonding);
  const int nlocal = atom->nlocal;
  neighbor_first.assign(nlocal + 1, 0);
  auto each_listed = [this, nlocal](auto &&visit) {
    for (int ii = 0; ii < list_bonding->inum; ii++) {
      const int i = list_bonding->ilist[ii];
      const int *jlist = list_bonding->firstneigh[i];
      for (int jj = 0; jj < list_bonding->numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        visit(i, j);
        if (j < nlocal) visit(j, i);
      }
    }
  };
  each_listed([this](int i, int) {
    neighbor_first[i + 1]++;
  });
  for (int i = 0; i < nlocal; i++) neighbor_first[i + 1] += neighbor_first[i];
  neighbor_index.resize(neighbor_first[nlocal]);
  std::vector<int> filled(neighbor_first.begin(), neighbor_first.end() - 1);
  each_listed([&](int i, int j) {
    neighbor_index[filled[i]++] = j;
  });
}

/* ----------------------------------------------------------------------
   Laguerre cell of each new owned element, cut by the radical planes of the partners it will
   bond with and closed at free surfaces (laguerre_cell()). Sets V_i, the mass rho V_i and the
   face table that create_bonds() reads, then sends them to the ghosts.
------------------------------------------------------------------------- */

void PairMCA::compute_cells()
{
  gather_neighbors();
  double **x = atom->x;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  double *volume = avec->volume;
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  double max_residual = 0.0;
  bigint nsurface = 0, nopen = 0, nscaled = 0;

  cell_is_new.assign(nall, 0);
  cell_offset.assign(3 * (size_t) nall, 0.0);
  face_begin.assign(nall, 0);
  face_count.assign(nall, 0);
  cell_faces.clear();

  std::vector<CellPartner> partners;
  std::vector<double> others;    // unit vectors to the listed neighbours that are no partners
  for (int i = 0; i < atom->nlocal; i++) {
    if (type_material[type[i]] < 0 || volume[i] != 0.0) continue;
    partners.clear();
    others.clear();
    for (int m = neighbor_first[i]; m < neighbor_first[i + 1]; m++) {
      const int j = neighbor_index[m];
      if (!interacting_types(type[i], type[j])) continue;
      const PairGeometry g(x[i], x[j]);
      const double r = std::sqrt(g.rsq);
      if (type_bondable[type[i]][type[j]] &&
          r - radius[i] - radius[j] <= tolerance * 2.0 * std::min(radius[i], radius[j])) {
        if (r < COINCIDENT * radius[i]) coincident_error(i, j);
        partners.push_back({{g.d[0], g.d[1], g.d[2]}, radius[j], (int64_t) tag[j]});
      } else {
        for (int k = 0; k < 3; k++) others.push_back(g.d[k] / r);
      }
    }
    ElementCell cell;
    try {
      cell = laguerre_cell(radius[i], partners, domain->dimension, thickness);
    } catch (CellError &e) {
      error->one(FLERR,
                 "Pair style mca: element {} at ({:.8g} {:.8g} {:.8g}) has no valid cell: "
                 "{}",
                 tag[i], x[i][0], x[i][1], x[i][2], e.what());
    }
    cell_is_new[i] = 1;
    volume[i] = cell.volume;
    avec->trace_scale[i] = cell_trace_scale(cell, type[i], others);
    if (use_surface_offset && at_free_surface(cell, others))
      std::copy(cell.offset, cell.offset + 3, &cell_offset[3 * (size_t) i]);
    rmass[i] = type_rho[type[i]] * volume[i];
    face_begin[i] = (int) cell_faces.size();
    face_count[i] = (int) cell.faces.size();
    cell_faces.insert(cell_faces.end(), cell.faces.begin(), cell.faces.end());
    if (cell.surface) nsurface++;
    if (avec->trace_scale[i] != 1.0) nscaled++;
    if (cell.closed_at_radius) nopen++;
    max_residual = std::max(max_residual, cell.fabric_residual);
  }

  // the faces go to the ghosts in rounds of FACES_PER_COMM, which keeps LAMMPS' communication
  // buffers (sized by comm_forward for every step) as small as the other modes need
  int most_faces = 0;
  for (int i = 0; i < atom->nlocal; i++) most_faces = std::max(most_faces, face_count[i]);
  MPI_Allreduce(MPI_IN_PLACE, &most_faces, 1, MPI_INT, MPI_MAX, world);
  commflag = COMM_GEOMETRY;
  for (face_round_first = 0; face_round_first == 0 || face_round_first < most_faces;
       face_round_first += FACES_PER_COMM)
    comm->forward_comm(this);

  MPI_Allreduce(MPI_IN_PLACE, &max_residual, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(MPI_IN_PLACE, &nsurface, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &nopen, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &nscaled, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nopen > 0 && comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: {} elements have a side without partners (loose elements, "
                   "bodies one element thick): closed at one radius\n",
                   nopen);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: cell geometry of new elements: {} surface elements closed by "
                   "mirror planes, {} of them with a trace scale (free surfaces); max |(1/V) "
                   "sum q S n n - I| of interior elements = {:.3g}\n",
                   nsurface, nscaled, max_residual);
}

// A surface cell is at a free surface unless listed neighbours that are no partners lie within 60
// degrees of its outward normal (an unbonded interface, which still loads it there).
bool PairMCA::at_free_surface(const ElementCell &cell, const std::vector<double> &others)
{
  if (!cell.surface) return false;
  for (size_t o = 0; o < others.size(); o += 3)
    if (dot3(&others[o], cell.normal) > 0.5) return false;
  return true;
}

// The factor on the kinematic strain trace of an element with this cell (surface_trace_scale(),
// planar_surface_trace_scale() of the in-plane fabric in 2d), where the body ends: no element
// (bonded or not) beyond its open side, which is then free of traction. Inside a packing bonded
// with a small tolerance an element may lack a half space of bonds as well, but its unbonded
// neighbours still load it there: factor 1. others: unit vectors to the listed neighbours that
// are no partners; beyond the open side if within 60 degrees of the cell's outward normal.
double PairMCA::cell_trace_scale(const ElementCell &cell, int itype,
                                 const std::vector<double> &others) const
{
  if (!at_free_surface(cell, others)) return 1.0;
  const double nu = library.materials[type_material[itype]].nu();
  double ascending[3];
  fabric_eigenvalues(cell.fabric, domain->dimension == 2, ascending);
  if (domain->dimension == 2)
    return planar_surface_trace_scale(ascending, plane == PLANE_STRESS ? nu : nu / (1.0 - nu));
  return surface_trace_scale(ascending, nu);
}

// The eigenvalues of a fabric (Voigt) in ascending order: in 2d the two of its in-plane block.
void PairMCA::fabric_eigenvalues(const double *fabric, bool planar, double *ascending)
{
  if (planar) {
    const double mean = 0.5 * (fabric[0] + fabric[1]);
    const double radius =
        std::sqrt(0.25 * (fabric[0] - fabric[1]) * (fabric[0] - fabric[1]) + fabric[3] * fabric[3]);
    ascending[0] = mean - radius;
    ascending[1] = mean + radius;
    return;
  }
  double eigenvalues[3], direction[3];
  principal_stresses(fabric, eigenvalues, direction);
  for (int k = 0; k < 3; k++) ascending[k] = eigenvalues[2 - k];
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

// Each pair's share of its elements' strain traces over the step, summed into atom_work (bonds
// and contacts carry the strain); with OFFSETS, with the motion of the surface bonds' contact
// points by the elements' relative rotation.
template <int OFFSETS, int ALIKE> void PairMCA::strain_trace_pass()
{
  double **x = atom->x;
  double **omega = atom->omega;
  double *radius = atom->radius;
  const int *type = atom->type;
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
          if (OFFSETS && h[H_STATE] == BONDED) {
            double moved[3];
            offset_motion(&h[H_OFFSET], omega[i], omega[j], dt_turn, moved);
            dr_offset = dot3(moved, g.d) / r;
          }
          strain_trace_shares(h, g.rsq, r, radius[i], radius[j], type_pmod[type[i]],
                              type_pmod[type[j]], share_i, share_j, dr_offset, ALIKE);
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
    double *work = atom_work;
    for_atoms(0, nall, [=](int first, int last) {
      std::fill(work + first, work + last, 0.0);
    });
    if (surface_offsets)
      strain_trace_pass<1, ALIKE>();
    else
      strain_trace_pass<0, ALIKE>();
    commflag = COMM_SCALAR;
    comm->reverse_comm(this);
    const double *volume = avec->volume;
    const double *trace_scale = free_surface_trace ? avec->trace_scale : nullptr;
    double *szz = avec->szz;
    for_atoms(0, nlocal, [=](int first, int last) {
      for (int i = first; i < last; i++) {
        const int t = type[i];
        if (!has_cell(i)) {
          if (coupling == KINEMATIC) dmean[i] = 0.0;
          continue;
        }
        double trace = (trace_scale ? trace_scale[i] : 1.0) * work[i] / volume[i];
        for (const FixMCAPressure *fix : pressure_fixes) trace += fix->trace_increment(i);
        if (coupling == KINEMATIC) dmean[i] = type_Kmean[t] * trace;
        if (planar) szz[i] += type_lambda_zz[t] * trace;
      }
    });
    if (coupling == KINEMATIC && !update->setupflag) check_stable_strain();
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
  if (!force->newton_pair) {
    // LAMMPS clears the ghosts' forces, energy and virial only with newton on; this style always
    // writes them
    for (int i = nlocal; i < nall; i++) {
      for (int k = 0; k < 3; k++) atom->f[i][k] = atom->torque[i][k] = 0.0;
      if (eflag_atom) eatom[i] = 0.0;
      if (vflag_atom)
        for (int k = 0; k < 6; k++) vatom[i][k] = 0.0;
    }
  }
  if (update->setupflag || neighbor->ago == 0) update_pair_store();
  for (FixMCAPressure *fix : pressure_fixes) fix->update_open_sides();
  if (any_fracture || any_forming) {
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
  if (any_fracture || any_forming) sum_bond_events();
  if (!force->newton_pair) reverse_ghost_forces();
  // a force that is not a number would only show as nan in the thermo output: at the setup of a
  // run and at every energy evaluation, stop instead, naming an element
  if (update->setupflag || eflag_global) check_finite_forces();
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
  if (any_plastic || any_fracture) {
    if (any_contact)
      eval_offsets<1, 1, 1, ALIKE>(eflag);
    else
      eval_offsets<1, 1, 0, ALIKE>(eflag);
    if (any_plastic) {
      plastic_return();
      apply_corrected_forces<ALIKE>(!any_fracture);
    }
    if (any_fracture) break_bonds_and_apply_forces<ALIKE>();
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

// Whether every interacting element has the radius and the material of every other (then the
// passes take the symmetric forms of the kernels): the moduli from pair_coeff, the radii of
// this step (a command or fix may change them); collective.
bool PairMCA::elements_alike() const
{
  if (!moduli_alike) return false;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  int first = 0;
  while (first < nlocal && !has_material(type[first])) first++;
  // (-smallest, largest) radius of all ranks' interacting elements; a rank with several radii
  // holds (max, max), which no pair (-r, r) matches
  constexpr double most = std::numeric_limits<double>::max();
  double range[2] = {-most, -most};
  if (first < nlocal) {
    const double r0 = radius[first];
    bool several = false;
    if (every_type_interacts)
      several = !all_bitwise_equal(radius + first, nlocal - first, r0);
    else
      for (int i = first; i < nlocal; i++) several |= has_material(type[i]) && radius[i] != r0;
    range[0] = several ? most : -r0;
    range[1] = several ? most : r0;
  }
  MPI_Allreduce(MPI_IN_PLACE, range, 2, MPI_DOUBLE, MPI_MAX, world);
  return -range[0] == range[1];
}

// the smallest of the ranks' atom IDs (MAXTAGINT: none); collective
tagint PairMCA::first_by_atom_id(tagint local_first) const
{
  MPI_Allreduce(MPI_IN_PLACE, &local_first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  return local_first;
}

// A run past its stable time step grows without bound; before its positions are far enough out
// for LAMMPS' binning to fail, some element changes its volume by a large fraction in one step,
// which no stable step does (the strain of a step is of the order of v dt / d). Checked every
// step: a blow-up outruns a check at the reneighborings (atoms are lost first).
void PairMCA::check_stable_strain()
{
  const double *dmean = avec->dmean;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  std::atomic<tagint> first_bad{MAXTAGINT};
  for_atoms(0, atom->nlocal, [&](int first, int last) {
    tagint bad = MAXTAGINT;
    for (int i = first; i < last; i++)
      if (!(std::fabs(dmean[i]) <= UNSTABLE_STEP_STRAIN * std::fabs(type_Kmean[type[i]])))
        bad = std::min(bad, tag[i]);
    tagint seen = first_bad.load();
    while (bad < seen && !first_bad.compare_exchange_weak(seen, bad)) {}
  });
  const tagint bad = first_by_atom_id(first_bad.load());
  if (bad == MAXTAGINT) return;
  error->all(FLERR,
             "Pair style mca: element {} (the first by atom ID) changed its volume by more than "
             "{} in step {}: the run is unstable; the time step must be smaller (pair_style mca "
             "refuses one above its stable limit unless dtfactor is raised)",
             bad, UNSTABLE_STEP_STRAIN, update->ntimestep);
}

void PairMCA::check_finite_forces()
{
  tagint bad = MAXTAGINT;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++)
      if (!std::isfinite(atom->f[i][k]) || !std::isfinite(atom->torque[i][k]))
        bad = std::min(bad, atom->tag[i]);
  bad = first_by_atom_id(bad);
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
  const double dt = update->dt;
  const bool moving = !update->setupflag;
  // the elements turn by omega dt over a step; a setup call (no step taken: the positions are
  // those of the last step, or displaced by a command) must not turn them
  const double dt_turn = moving ? dt : 0.0;

  if (STRESS) zero_stress_sums();
  // elements that were never bonded start a contact when their spheres touch
  if (CONTACTS) {
    start_contacts();
    store->compact_if_fragmented();
  }

  const bool lengths_known = this->lengths_known();
  const int sums = (STRESS ? SUMS_STRESS : 0) | (CONTACTS && any_forming ? SUMS_EVENTS : 0);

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
              !close_if_touching(h, g, pair_friction[type_index(itype, jtype)]))
            return;
          PairStep step;
          advance_pair(h, g, {type_G[itype], type_a[itype] * dmean[i], omega[i]},
                       {type_G[jtype], type_a[jtype] * dmean[j], omega[j]}, dt_turn, step,
                       OFFSETS ? offset_of(h) : nullptr, ALIKE);
          if (CONTACTS && h[H_STATE] == CONTACT) {
            const int t = type_index(itype, jtype);
            const ContactEvent event = update_contact(h, g.r, step.stiffness, dt, moving,
                                                      pair_friction[t], pair_forming[t]);
            if (event == CONTACT_OPENED) return;
            if (event == CONTACT_WELDED) {
              events[i][1]++;
              events[j][1]++;
              h[H_LENGTH_NOW] = g.r;    // a bond now: the later passes of the step take its length
              // it acts on its axis: the slots of the offset held the contact's friction state
              if (surface_offsets) std::fill(&h[H_OFFSET], &h[H_OFFSET] + 3, 0.0);
            }
          } else {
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

// two elements at (nearly) the same position have no pair direction: a duplicated atom in the
// input, or a run that has blown up
void PairMCA::coincident_error(int i, int j) const
{
  const double *xi = atom->x[i];
  error->one(FLERR,
             "Pair style mca: elements {} and {} are at the same position ({:.8g} {:.8g} "
             "{:.8g}); delete one of them (delete_atoms overlap) or reduce the time step",
             atom->tag[i], atom->tag[j], xi[0], xi[1], xi[2]);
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
  double *sint2 = atom_work;
  for_atoms(0, atom->nlocal + atom->nghost, [=](int first, int last) {
    for (int i = first; i < last; i++) sint2[i] = stress_intensity_squared(stress[i]);
  });
  run_pass(
      [=](int first, int last, const PassSink &sink) {
        for_each_interacting(first, last, [=](int i, int j, double *h) {
          PairGeometry g(x[i], x[j]);
          finish_advanced_geometry(g, h, radius[i], radius[j], all_advanced, ALIKE);
          if (h[H_STATE] == BONDED) {
            const FractureCriterion &ci = side_criterion[type_index(type[i], type[j])];
            const FractureCriterion &cj = side_criterion[type_index(type[j], type[i])];
            if (bond_fails(ci, cj, stress[i], stress[j], sint2[i], sint2[j], g.n, h[H_SIGMA],
                           &h[H_TAU])) {
              // the side further beyond its strength breaks it
              const double fi = failure_ratio(ci, stress[i], g.n, h[H_SIGMA], &h[H_TAU]);
              const double fj = failure_ratio(cj, stress[j], g.n, h[H_SIGMA], &h[H_TAU]);
              const FractureCriterion &c = fi >= fj ? ci : cj;
              break_bond(sink, i, j, h, g, c.kind, break_mode(c, h[H_SIGMA], &h[H_TAU]));
              if (h[H_STATE] == SEPARATED) return;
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
    double *expected = store->bonds_expected;
    for (int i = first; i < last; i++) {
      avec->damage[i] += bond_events[i][0];
      if (expected[i] >= 0.0) expected[i] += bond_events[i][1] - bond_events[i][0];
    }
  });
}

// newton off: LAMMPS does not sum the ghosts' forces into their owners
void PairMCA::reverse_ghost_forces()
{
  commflag = COMM_FORCE;
  comm->reverse_comm(this);
}

void PairMCA::break_bond(const PassSink &sink, int i, int j, double *h, const PairGeometry &g,
                         int criterion, int mode) const
{
  if (fix_store_local) record_broken_bond(*sink.broken, i, j, h, g, criterion, mode);
  sink.bond_events[i][0]++;
  sink.bond_events[j][0]++;
  const int ti = atom->type[i], tj = atom->type[j];
  const double stiffness = pair_stiffness(type_G[ti], g.qi, type_G[tj], g.qj);
  break_into_contact(h, g.r, stiffness, update->dt, !update->setupflag,
                     pair_friction[type_index(ti, tj)]);
}

// a row of pair_style store/local for a bond that breaks now
void PairMCA::record_broken_bond(BrokenBonds &broken, int i, int j, const double *h,
                                 const PairGeometry &g, int criterion, int mode) const
{
  const double *xi = atom->x[i];
  broken.atoms.push_back(i);
  broken.atoms.push_back(j);
  for (int value : store_local_values) {
    double out = 0.0;
    switch (value) {
      case SL_ID1:
        out = (double) atom->tag[i];
        break;
      case SL_ID2:
        out = (double) atom->tag[j];
        break;
      case SL_TIME:
        out = update->atime + (update->ntimestep - update->atimestep) * update->dt;
        break;
      case SL_X:
      case SL_Y:
      case SL_Z: {
        const int k = value - SL_X;
        out = xi[k] + g.qi * g.n[k];    // on the interaction surface
        break;
      }
      case SL_CRITERION:
        out = criterion;
        break;
      case SL_MODE:
        out = mode;
        break;
      case SL_SIGMA:
        out = h[H_SIGMA];
        break;
      case SL_TAU:
        out = std::sqrt(dot3(&h[H_TAU], &h[H_TAU]));
        break;
    }
    broken.values.push_back(out);
  }
}

// the rows of the broken bonds to fix STORE/LOCAL, in the order they broke
void PairMCA::store_broken_bonds(BrokenBonds &broken)
{
  const size_t nvalues = store_local_values.size();
  for (size_t b = 0; b < broken.atoms.size() / 2; b++)
    fix_store_local->add_data(&broken.values[b * nvalues], broken.atoms[2 * b],
                              broken.atoms[2 * b + 1]);
  broken.values.clear();
  broken.atoms.clear();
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
    if (!has_cell(i)) continue;
    const Material &m = library.materials[type_material[t]];
    if (!m.plastic()) continue;
    if (domain->dimension == 2 && plane == PLANE_STRESS) {
      // szz stays 0: the in-plane mean relaxes too (alpha), about the in-plane mean
      const double *s = stress[i];
      const PlaneStressReturn ps =
          plane_stress_return(s[0], s[1], s[3], type_G[t], m.E(), m.nu(), epl[i], m.plasticity);
      ret = {ps.beta, ps.alpha, 0.5 * (s[0] + s[1])};
      epl[i] += ps.depl;
      continue;
    }
    const RadialReturn rr =
        radial_return(stress_intensity(stress[i]), type_G[t], epl[i], m.plasticity);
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
  double *inverse_volume = atom_work;
  if (sums) {
    zero_stress_sums(atom->nlocal);
    const double *volume = avec->volume;
    for_atoms(0, atom->nlocal + atom->nghost, [=](int first, int last) {
      for (int i = first; i < last; i++)
        inverse_volume[i] = volume[i] > 0.0 ? 1.0 / volume[i] : 0.0;
    });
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
      const Material &m = library.materials[type_material[atom->type[i]]];
      const double sy = m.plasticity.yield_stress(avec->epl[i]);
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

double **PairMCA::stress_sums() const
{
  return fabric_sums ? fabric_sums : avec->stress;
}

// from: the first atom index to zero (atom->nlocal: the ghosts only)
void PairMCA::zero_stress_sums(int from)
{
  double **sums = stress_sums();
  for_atoms(from, atom->nlocal + atom->nghost, [=](int first, int last) {
    if (last > first) std::fill(&sums[first][0], &sums[last - 1][6], 0.0);
  });
}

void PairMCA::reverse_stress_sums()
{
  commflag = COMM_STRESS;
  comm->reverse_comm(this);
}

// divides the sums by V_i
void PairMCA::finish_averaged_stress()
{
  const bool planar = domain->dimension == 2;
  for_atoms(0, atom->nlocal, [=](int first, int last) {
    double **stress = avec->stress;
    for (int i = first; i < last; i++) {
      if (!has_cell(i)) continue;
      const double volume = avec->volume[i];
      for (int k = 0; k < 6; k++) stress[i][k] /= volume;
      for (const FixMCAPressure *fix : pressure_fixes) fix->add_averaged_stress(i, stress[i]);
      if (planar) stress[i][2] = avec->szz[i];
    }
  });
  stress_step = update->ntimestep;
}

// Sums of q S sym(n (x) T) over the bonds (and contacts) of every owned element in the current
// geometry, with T the traction of the bond's stresses, or with unit normal stress (fabric: the
// sum is then sum q S n n). Collective.
void PairMCA::sum_bond_tensors(bool fabric)
{
  stress_sums_wanted = true;
  grow_work_arrays();
  zero_stress_sums();
  double **x = atom->x;
  double *radius = atom->radius;
  run_pass(
      [=](int first, int last, const PassSink &sink) {
        const double zero[3] = {0.0, 0.0, 0.0};
        for_each_interacting(first, last, [&](int i, int j, const double *h) {
          // the fabric is that of the bonds; the stress also has the contacts'
          if (fabric && h[H_STATE] != BONDED) return;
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

void PairMCA::sum_bonded_sides(int groupbit, double **sums)
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 9; k++) sums[i][k] = 0.0;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  auto add_side = [](double *sum, const double *n, double S, double q) {
    double t6[6];
    const double zero[3] = {0.0, 0.0, 0.0};
    pair_stress_tensor(S, n, 1.0, zero, t6);
    for (int k = 0; k < 3; k++) sum[k] += S * n[k];
    for (int k = 0; k < 6; k++) sum[3 + k] += q * t6[k];
  };
  for_each_pair(0, atom->nlocal, [&](int i, int j, const double *h) {
    if (h[H_STATE] != BONDED || !((mask[i] | mask[j]) & groupbit)) return;
    PairGeometry g(x[i], x[j]);
    g.finish(radius[i], radius[j]);
    if (mask[i] & groupbit) add_side(sums[i], g.n, h[H_AREA], g.qi);
    if (mask[j] & groupbit) {
      const double nj[3] = {-g.n[0], -g.n[1], -g.n[2]};
      add_side(sums[j], nj, h[H_AREA], g.qj);
    }
  });
  side_sums = sums;
  commflag = COMM_SIDES;
  comm->reverse_comm(this);
  side_sums = nullptr;
}

bool PairMCA::open_side_response(int i, const double *sums, double *stress_per_pressure,
                                 double &trace_per_pressure) const
{
  const double V = avec->volume[i];
  const int t = atom->type[i];
  for (int k = 0; k < 6; k++) stress_per_pressure[k] = 0.0;
  trace_per_pressure = 0.0;
  if (!has_cell(i)) return false;
  double fabric[6];
  for (int k = 0; k < 6; k++) fabric[k] = sums[3 + k] / V;
  const bool planar = domain->dimension == 2;
  const int dims = planar ? 2 : 3;
  // the bonded faces of a closed cell have no net area vector (to round-off); an open side has
  // one of about 0.6 V/R (an fcc (100) face 0.71, a hexagonal edge 0.58). The fabric does not
  // tell: the cells of an irregular packing deviate from I by up to 0.2 without an open side.
  if (!(std::sqrt(dot3(sums, sums)) > OPEN_SIDE_AREA * V / atom->radius[i])) return false;
  double ascending[3];
  fabric_eigenvalues(fabric, planar, ascending);
  for (int k = 0; k < 6; k++) {
    // 2d: the in-plane stress only (szz is the element's own)
    if (planar && (k == 2 || k == 4 || k == 5)) continue;
    stress_per_pressure[k] = (k < 3 ? fabric[k] - 1.0 : fabric[k]);
  }
  // the in-plane Lame constant of 2d plane stress, 2 G lambda / (lambda + 2 G)
  const double G = type_G[t], lambda = type_K[t] - 2.0 * G / 3.0;
  const double lambda_in_plane =
      (planar && plane == PLANE_STRESS) ? 2.0 * G * lambda / (lambda + 2.0 * G) : lambda;
  const double s = free_surface_trace ? avec->trace_scale[i] : 1.0;
  trace_per_pressure = pressure_trace_coefficient(ascending, dims, s, lambda_in_plane, G);
  return true;
}

// The averaged stress of the current state, for output (collective). With the lagged coupling
// the force loop has just computed it.
void PairMCA::update_averaged_stress()
{
  if (coupling == LAGGED && stress_step == update->ntimestep) return;
  sum_bond_tensors(false);
  finish_averaged_stress();
}

// Residual of the identity (1/V_i) sum_j q_ij S_ij n n = I that (4) relies on, per owned
// element: the largest deviation of a component (collective). 0 for sc, fcc, hcp interiors;
// elements at a free surface lack their outer bonds and show it.
void PairMCA::fabric_residual(double *residual)
{
  // summed apart: the averaged stress stays as it is
  memory->create(fabric_sums, atom->nlocal + atom->nghost, 6, "pair:fabric_sums");
  sum_bond_tensors(true);
  for (int i = 0; i < atom->nlocal; i++) {
    residual[i] = 0.0;
    if (!has_cell(i)) continue;
    double fabric[6];
    for (int k = 0; k < 6; k++) fabric[k] = fabric_sums[i][k] / avec->volume[i];
    residual[i] = fabric_deviation(fabric, domain->dimension);
  }
  memory->destroy(fabric_sums);
}

/* ---------------------------------------------------------------------- */

void PairMCA::bonds_per_atom(double *count)
{
  grow_work_arrays();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) atom_work[i] = 0.0;
  for_each_interacting(0, nlocal, [&](int i, int j, const double *h) {
    if (h[H_STATE] != BONDED) return;
    atom_work[i] += 1.0;
    atom_work[j] += 1.0;
  });
  commflag = COMM_SCALAR;
  comm->reverse_comm(this);
  for (int i = 0; i < nlocal; i++) count[i] = atom_work[i];
}

// intact bonds, broken bonds (half the elements' broken counts, kept through restarts) and
// unbonded pairs in contact, over all ranks
void PairMCA::global_bond_counts(double *counts)
{
  double local[3] = {0.0, 0.0, 0.0};
  for_each_interacting(0, atom->nlocal, [&](int, int, const double *h) {
    if (h[H_STATE] == BONDED)
      local[0] += 1.0;
    else if (h[H_STATE] == CONTACT)
      local[2] += 1.0;
  });
  for (int i = 0; i < atom->nlocal; i++) local[1] += 0.5 * avec->damage[i];
  MPI_Allreduce(local, counts, 3, MPI_DOUBLE, MPI_SUM, world);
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
      case COMM_GEOMETRY:
        buf[m++] = avec->volume[j];
        buf[m++] = cell_is_new[j];
        for (int k = 0; k < 3; k++) buf[m++] = cell_offset[3 * (size_t) j + k];
        buf[m++] = face_count[j];
        for (int f = face_round_first;
             f < std::min(face_count[j], face_round_first + FACES_PER_COMM); f++) {
          const CellFace &face = cell_faces[face_begin[j] + f];
          buf[m++] = (double) face.tag;
          buf[m++] = face.area;
          for (int k = 0; k < 3; k++) buf[m++] = face.normal[k];
        }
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
      case COMM_GEOMETRY:
        avec->volume[i] = buf[m++];
        cell_is_new[i] = (char) buf[m++];
        for (int k = 0; k < 3; k++) cell_offset[3 * (size_t) i + k] = buf[m++];
        face_count[i] = (int) buf[m++];
        if (face_round_first == 0) {
          face_begin[i] = (int) cell_faces.size();
          cell_faces.resize(cell_faces.size() + face_count[i]);
        }
        for (int f = face_round_first;
             f < std::min(face_count[i], face_round_first + FACES_PER_COMM); f++) {
          CellFace &face = cell_faces[face_begin[i] + f];
          face.tag = (int64_t) buf[m++];
          face.area = buf[m++];
          for (int k = 0; k < 3; k++) face.normal[k] = buf[m++];
        }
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
      case COMM_SCALAR:
        buf[m++] = atom_work[i];
        break;
      case COMM_EVENTS:
        buf[m++] = bond_events[i][0];
        buf[m++] = bond_events[i][1];
        break;
      case COMM_STRESS:
        for (int k = 0; k < 6; k++) buf[m++] = sums[i][k];
        break;
      case COMM_SIDES:
        for (int k = 0; k < 9; k++) buf[m++] = side_sums[i][k];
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
      case COMM_SCALAR:
        atom_work[j] += buf[m++];
        break;
      case COMM_EVENTS:
        bond_events[j][0] += (int) buf[m++];
        bond_events[j][1] += (int) buf[m++];
        break;
      case COMM_STRESS:
        for (int k = 0; k < 6; k++) sums[j][k] += buf[m++];
        break;
      case COMM_SIDES:
        for (int k = 0; k < 9; k++) side_sums[j][k] += buf[m++];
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
  const int plastic = (element_return ? 3 : 0) + (yield_violation ? 1 : 0),
            events = bond_events ? 2 : 0;
  return (double) nmax * (sizeof(double) * (1 + plastic) + sizeof(int) * events) +
      (double) pair_settled.capacity() +
      (double) (pair_settled_first.capacity() + unsettled_rows.capacity()) * sizeof(int);
}
