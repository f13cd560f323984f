/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   fix mca/pressure
------------------------------------------------------------------------- */

#include "fix_mca_pressure.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mca_pairs.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include "mca_pair.h"
#include "mca_physics.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace MCA;

FixMCAPressure::FixMCAPressure(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), store(nullptr), avec(nullptr), pressure(0.0),
    pressure_ivar(-1), nmax(0), side_sums(nullptr), stress_per_pressure(nullptr),
    trace_per_pressure(nullptr), surface_normal(nullptr),
    reverse_normals(false), total_force{0.0, 0.0, 0.0}, total_force_all{0.0, 0.0, 0.0},
    total_known(false)
{
  if (narg > 4 && strcmp(arg[4], "carried") == 0)
    error->all(FLERR,
               "Fix mca/pressure keyword 'carried' is obsolete: the elements carry the strain "
               "trace of their pressure themselves (atom_style mca, column ptrace of data files)");
  if (narg > 4) error->all(FLERR, "Unknown fix mca/pressure keyword: {}", arg[4]);
  if (narg != 4)
    error->all(FLERR,
               "Illegal fix mca/pressure command: expected fix ID group mca/pressure P "
               "(P a number or v_name of an equal-style variable)");
  if (utils::strmatch(arg[3], "^v_"))
    pressure_var = arg[3] + 2;
  else
    pressure = utils::numeric(FLERR, arg[3], false, lmp);
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  comm_reverse = 9;
  comm_forward = 3;
}

FixMCAPressure::~FixMCAPressure()
{
  memory->destroy(side_sums);
  memory->destroy(stress_per_pressure);
  memory->destroy(trace_per_pressure);
  memory->destroy(surface_normal);
}

int FixMCAPressure::setmask()
{
  return PRE_FORCE | POST_FORCE;
}

void FixMCAPressure::init()
{
  pair = find_interaction(force);
  if (!pair) error->all(FLERR, "Fix mca/pressure requires pair style mca (or mca/omp)");
  pair->add_surface_load(this);
  store = FixMCAPairs::instance(lmp);
  avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
  if (!pressure_var.empty()) {
    pressure_ivar = input->variable->find(pressure_var.c_str());
    if (pressure_ivar < 0)
      error->all(FLERR, "Variable {} for fix mca/pressure does not exist", pressure_var);
    if (!input->variable->equalstyle(pressure_ivar))
      error->all(FLERR, "Variable {} for fix mca/pressure is not equal-style", pressure_var);
  }
}

void FixMCAPressure::evaluate_pressure()
{
  if (pressure_ivar < 0) return;
  modify->clearstep_compute();
  pressure = input->variable->compute_equal(pressure_ivar);
  // an equal-style variable has one value on every rank: all of them stop
  if (!std::isfinite(pressure))
    error->all(FLERR,
               "Fix mca/pressure: variable {} is {} at step {}: the pressure must be a number",
               pressure_var, pressure, update->ntimestep);
  modify->addstep_compute(update->ntimestep + 1);
}

void FixMCAPressure::setup_pre_force(int vflag)
{
  pre_force(vflag);
}

// Before the pair forces: this step's pressure.
void FixMCAPressure::pre_force(int)
{
  evaluate_pressure();
}

// Each element's open sides in the current geometry (they turn and deform with the body); pair
// style mca calls it in every force evaluation once its pair records know their partners, before
// it reads pressure_trace() and add_averaged_stress() (collective).
void FixMCAPressure::update_open_sides()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(side_sums);
    memory->destroy(stress_per_pressure);
    memory->destroy(trace_per_pressure);
    memory->destroy(surface_normal);
    memory->create(side_sums, nmax, 9, "mca/pressure:side_sums");
    memory->create(surface_normal, nmax, 3, "mca/pressure:surface_normal");
    memory->create(stress_per_pressure, nmax, 6, "mca/pressure:stress_per_pressure");
    memory->create(trace_per_pressure, nmax, "mca/pressure:trace_per_pressure");
  }
  sum_bonded_sides();
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) &&
        !open_side_response(i, side_sums[i], stress_per_pressure[i], trace_per_pressure[i]))
      for (int k = 0; k < 3; k++) side_sums[i][k] = 0.0;    // no open side to push on
  sum_surface_normals();
}

// An irregular cell's open area vector is tilted against the surface: pushing along it would
// shear the surface layer. Summed with its neighbours' on the same surface, the tilts average
// out.
void FixMCAPressure::sum_surface_normals()
{
  comm->forward_comm(this);
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 3; k++) surface_normal[i][k] = i < nlocal ? side_sums[i][k] : 0.0;
  const int *mask = atom->mask;
  store->for_each_pair(0, nlocal, [&](int i, int j, const double *h) {
    if (h[H_STATE] != BONDED || !(mask[i] & groupbit) || !(mask[j] & groupbit)) return;
    if (!same_surface(side_sums[i], side_sums[j])) return;
    for (int k = 0; k < 3; k++) {
      surface_normal[i][k] += side_sums[j][k];
      surface_normal[j][k] += side_sums[i][k];
    }
  });
  reverse_normals = true;
  comm->reverse_comm(this);
  reverse_normals = false;
}

int FixMCAPressure::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++)
    for (int k = 0; k < 3; k++) buf[m++] = side_sums[list[ii]][k];
  return m;
}

void FixMCAPressure::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < 3; k++) side_sums[i][k] = buf[m++];
}

void FixMCAPressure::sum_bonded_sides()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 9; k++) side_sums[i][k] = 0.0;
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
  store->for_each_pair(0, atom->nlocal, [&](int i, int j, const double *h) {
    if (h[H_STATE] != BONDED || !((mask[i] | mask[j]) & groupbit)) return;
    PairGeometry g(x[i], x[j]);
    g.finish(radius[i], radius[j]);
    if (mask[i] & groupbit) add_side(side_sums[i], g.n, h[H_AREA], g.qi);
    if (mask[j] & groupbit) {
      const double nj[3] = {-g.n[0], -g.n[1], -g.n[2]};
      add_side(side_sums[j], nj, h[H_AREA], g.qj);
    }
  });
  comm->reverse_comm(this);
}

int FixMCAPressure::pack_reverse_comm(int n, int first, double *buf)
{
  double **sums = reverse_normals ? surface_normal : side_sums;
  const int size = reverse_normals ? 3 : 9;
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < size; k++) buf[m++] = sums[i][k];
  return m;
}

void FixMCAPressure::unpack_reverse_comm(int n, int *list, double *buf)
{
  double **sums = reverse_normals ? surface_normal : side_sums;
  const int size = reverse_normals ? 3 : 9;
  int m = 0;
  for (int ii = 0; ii < n; ii++)
    for (int k = 0; k < size; k++) sums[list[ii]][k] += buf[m++];
}

bool FixMCAPressure::open_side_response(int i, const double *sums, double *stress_per_pressure,
                                        double &trace_per_pressure) const
{
  const double V = avec->volume[i];
  const int t = atom->type[i];
  const TypeTable &types = pair->types();
  for (int k = 0; k < 6; k++) stress_per_pressure[k] = 0.0;
  trace_per_pressure = 0.0;
  if (!types.has_material(t) || !(V > 0.0)) return false;
  double fabric[6];
  for (int k = 0; k < 6; k++) fabric[k] = sums[3 + k] / V;
  const bool planar = domain->dimension == 2;
  // the bonded faces of a closed cell have no net area vector (to round-off); an open side has
  // one of about 0.6 V/R (an fcc (100) face 0.71, a hexagonal edge 0.58). The fabric does not
  // tell: the cells of an irregular packing deviate from I by up to 0.2 without an open side.
  const double area = std::sqrt(dot3(sums, sums));
  if (!(area > OPEN_SIDE_AREA * V / atom->radius[i])) return false;
  // the open side's normal: along the bonded faces' net area vector
  const double u[3] = {sums[0] / area, sums[1] / area, sums[2] / area};
  double l[3];
  const int open = surface_open_directions(fabric, u, planar, l);
  for (int k = 0; k < 6; k++) {
    // 2d: the in-plane stress only (szz is the element's own)
    if (planar && (k == 2 || k == 4 || k == 5)) continue;
    stress_per_pressure[k] = (k < 3 ? fabric[k] - 1.0 : fabric[k]);
  }
  const double s = pair->surface_trace_scaled() ? avec->trace_scale[i] : 1.0;
  trace_per_pressure = pressure_trace_coefficient(l, open, s, types.lambda_in_plane[t], types.G[t]);
  return true;
}

double FixMCAPressure::pressure_trace(int i) const
{
  return (atom->mask[i] & groupbit) ? trace_per_pressure[i] * pressure : 0.0;
}

void FixMCAPressure::add_averaged_stress(int i, double *stress) const
{
  if (!(atom->mask[i] & groupbit)) return;
  for (int k = 0; k < 6; k++) stress[k] += pressure * stress_per_pressure[i][k];
}

void FixMCAPressure::setup(int vflag)
{
  post_force(vflag);
}

// The open sides close the cell: their area vector is minus that of the bonded faces,
// sum_j S_ij n_ij (into the body). The pressure pushes with its component along the surface's
// normal (sum_surface_normals()).
void FixMCAPressure::post_force(int)
{
  double **f = atom->f;
  const int *mask = atom->mask;
  total_force[0] = total_force[1] = total_force[2] = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double push[3];
    surface_push(side_sums[i], surface_normal[i], pressure, push);
    for (int k = 0; k < 3; k++) {
      f[i][k] += push[k];
      total_force[k] += push[k];
    }
  }
  total_known = false;
}

// the total force of the pressure on the group
double FixMCAPressure::compute_vector(int n)
{
  if (!total_known) {
    MPI_Allreduce(total_force, total_force_all, 3, MPI_DOUBLE, MPI_SUM, world);
    total_known = true;
  }
  return total_force_all[n];
}

double FixMCAPressure::memory_usage()
{
  return (double) nmax * 19 * sizeof(double);
}
