/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   the settings of pair_style mca and the checks of a scene against them
------------------------------------------------------------------------- */

#include "settings_mca.h"

#include "atom.h"
#include "broken_bonds_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace MCA;

/* ----------------------------------------------------------------------
   pair_style mca [tolerance T] [coupling kinematic|lagged] [dtfactor C] [plane strain|stress]
     [thickness T] [contact auto|yes|no] [surface_offset yes|no] [surface_trace free|measured]
     [surface_balance yes|no] [store/local FIX_ID N value ...]
   Given again, the command starts from the defaults.
------------------------------------------------------------------------- */

void SettingsMCA::parse(LAMMPS *lmp, int narg, char **arg, BrokenBondsMCA &broken_log)
{
  *this = SettingsMCA();
  broken_log.reset();
  Error *error = lmp->error;

  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "store/local") {
      iarg = broken_log.parse(narg, arg, iarg);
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
    } else if (key == "surface_balance") {
      balance_surface_cells = utils::logical(FLERR, value, false, lmp);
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
  broken_log.create_fix();
}

/* ----------------------------------------------------------------------
   The element sizes against the box and the neighbor skin, with messages that name the cause:
   elements larger than the box (create_atoms makes diameter 1 in any units), a skin too small
   to find the pairs to bond, and one so large that every element lists far more neighbours
   than it bonds with.
------------------------------------------------------------------------- */

void SettingsMCA::check_sizes(LAMMPS *lmp, const TypeTable &table, bool any_contact) const
{
  Atom *atom = lmp->atom;
  Domain *domain = lmp->domain;
  Neighbor *neighbor = lmp->neighbor;
  Error *error = lmp->error;
  MPI_Comm world = lmp->world;
  double dmax = 0.0, dmin = 1e300;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!table.has_material(atom->type[i])) continue;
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
  // a skin given as tolerance x d is enough: compared beyond the rounding of that product
  if (needed > neighbor->skin * (1.0 + 1e-12))
    error->all(FLERR,
               "Pair style mca tolerance {} times the largest diameter ({:.6g}) exceeds "
               "the neighbor skin {}: pairs to be bonded would be missed; increase the skin "
               "(neighbor command) to at least {:.6g}",
               tolerance, dmax, neighbor->skin, needed);
  // a softening bond can carry its fracture energy only if its law softens slower than the bond
  // unloads: slope t0^2/(2 GF) below the pair stiffness, about 4 G / d (mca_fracture.h)
  if (table.any_softening && lmp->comm->me == 0) {
    double finest = 1e300;
    for (int ti = 1; ti <= table.ntypes; ti++)
      for (int tj = 1; tj <= table.ntypes; tj++) {
        const FractureCriterion &c = table.side_criterion[table.index(ti, tj)];
        if (c.energy > 0.0 && table.has_material(ti) && table.has_material(tj))
          finest = std::min(finest,
                            4.0 * std::min(table.G[ti], table.G[tj]) * c.energy /
                                (c.tensile * c.tensile));
      }
    if (dmax > finest)
      error->warning(FLERR,
                     "Pair style mca: elements of diameter up to {:.6g} are too coarse for the "
                     "fracture energy of some bonds, which then open at once (snap-back) "
                     "instead of dissipating it: their process zone needs diameters below "
                     "{:.6g} (4 G GF / tensile strength^2)",
                     dmax, finest);
  }
  // beyond half a diameter the contact list holds the second neighbours too (a bonded scene
  // without contacts has no list during a run)
  if (any_contact && neighbor->skin > 0.5 * dmin && lmp->comm->me == 0)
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

void SettingsMCA::check_timestep(LAMMPS *lmp, const TypeTable &table) const
{
  Atom *atom = lmp->atom;
  Update *update = lmp->update;
  Error *error = lmp->error;
  MPI_Comm world = lmp->world;
  double dmin = 1e300, cmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    if (!table.has_material(t)) continue;
    dmin = std::min(dmin, 2.0 * atom->radius[i]);
    const double cp = std::sqrt(table.pmod[t] / table.rho[t]);
    const double cs = std::sqrt(table.G[t] / table.rho[t]);
    cmax = std::max(cmax, std::max(cp, 1.6 * cs));
  }
  MPI_Allreduce(MPI_IN_PLACE, &dmin, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(MPI_IN_PLACE, &cmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (cmax == 0.0) return;
  const double dt_critical = dt_factor * dmin / cmax;
  if (lmp->comm->me == 0)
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
