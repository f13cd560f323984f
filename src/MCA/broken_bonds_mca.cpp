/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   the broken-bond records of pair_style mca
------------------------------------------------------------------------- */

#include "broken_bonds_mca.h"

#include "atom.h"
#include "error.h"
#include "fix_store_local.h"
#include "modify.h"
#include "update.h"

#include "mca_physics.h"

#include <algorithm>
#include <cmath>
#include <map>

using namespace LAMMPS_NS;
using namespace MCA;

BrokenBondsMCA::BrokenBondsMCA(LAMMPS *lmp) : Pointers(lmp), fix(nullptr), created(false), every(0)
{
}

BrokenBondsMCA::~BrokenBondsMCA()
{
  if (created && modify->get_fix_by_id(fix_id)) modify->delete_fix(fix_id);
}

void BrokenBondsMCA::reset()
{
  if (created && modify->get_fix_by_id(fix_id)) modify->delete_fix(fix_id);
  created = false;
  fix_id.clear();
  values.clear();
  fix = nullptr;
}

int BrokenBondsMCA::parse(int narg, char **arg, int iarg)
{
  static const std::map<std::string, int> VALUES = {{"id1", ID1},
                                                    {"id2", ID2},
                                                    {"time", TIME},
                                                    {"x", X},
                                                    {"y", Y},
                                                    {"z", Z},
                                                    {"criterion", CRITERION},
                                                    {"mode", MODE},
                                                    {"sigma", SIGMA},
                                                    {"tau", TAU},
                                                    {"work", WORK}};
  if (iarg + 4 > narg)
    error->all(FLERR,
               "Illegal pair_style mca store/local: expected FIX_ID N and at least one value");
  fix_id = arg[iarg + 1];
  every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
  if (every <= 0)
    error->all(FLERR, "Illegal pair_style mca store/local N {}: must be > 0", arg[iarg + 2]);
  values.clear();
  iarg += 3;
  for (; iarg < narg; iarg++) {
    auto v = VALUES.find(arg[iarg]);
    if (v == VALUES.end()) break;
    values.push_back(v->second);
  }
  if (values.empty())
    error->all(FLERR,
               "Illegal pair_style mca store/local: no value given (id1 id2 time x y z criterion "
               "mode sigma tau work)");
  return iarg;
}

void BrokenBondsMCA::create_fix()
{
  if (fix_id.empty() || modify->get_fix_by_id(fix_id)) return;
  modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", fix_id, every, values.size()));
  created = true;
}

void BrokenBondsMCA::init()
{
  fix = nullptr;
  if (fix_id.empty()) return;
  fix = dynamic_cast<FixStoreLocal *>(modify->get_fix_by_id(fix_id));
  if (!fix)
    error->all(FLERR, "Pair style mca store/local: fix {} is not a fix STORE/LOCAL", fix_id);
  const int nvalues = (int) values.size();
  if (fix->size_local_cols != (nvalues > 1 ? nvalues : 0))
    error->all(FLERR,
               "Pair style mca store/local: fix {} stores {} values, the pair style records {}: "
               "let the pair style create it, or give it {} values",
               fix_id, std::max(fix->size_local_cols, 1), nvalues, nvalues);
  fix->nvalues = nvalues;
}

void BrokenBondsMCA::record(Rows &rows, int i, int j, const double *h, const PairGeometry &g,
                            int criterion, int mode) const
{
  const double *xi = atom->x[i];
  rows.atoms.push_back(i);
  rows.atoms.push_back(j);
  for (int value : values) {
    double out = 0.0;
    switch (value) {
      case ID1:
        out = (double) atom->tag[i];
        break;
      case ID2:
        out = (double) atom->tag[j];
        break;
      case TIME:
        out = update->atime + (update->ntimestep - update->atimestep) * update->dt;
        break;
      case X:
      case Y:
      case Z: {
        const int k = value - X;
        out = xi[k] + g.qi * g.n[k];    // on the interaction surface
        break;
      }
      case CRITERION:
        out = criterion;
        break;
      case MODE:
        out = mode;
        break;
      case SIGMA:
        out = h[H_SIGMA];
        break;
      case TAU:
        out = std::sqrt(dot3(&h[H_TAU], &h[H_TAU]));
        break;
      case WORK:
        out = h[H_WORK];    // the work stored in the bond (energy)
        break;
    }
    rows.values.push_back(out);
  }
}

void BrokenBondsMCA::store(Rows &rows)
{
  const size_t nvalues = values.size();
  for (size_t b = 0; b < rows.atoms.size() / 2; b++)
    fix->add_data(&rows.values[b * nvalues], rows.atoms[2 * b], rows.atoms[2 * b + 1]);
  rows.values.clear();
  rows.atoms.clear();
}
