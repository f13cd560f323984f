/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   the contacts that start between unbonded elements, for pair_style mca
------------------------------------------------------------------------- */

#include "contact_finder_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "bonding_mca.h"
#include "fix_mca_pairs.h"
#include "neigh_list.h"

#include "mca_contact.h"
#include "mca_pair.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace MCA;

void ContactFinderMCA::sort_pairs(NeighList *list, const TypeTable &types, FixMCAPairs *store)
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
      if (!types.interacting(type[i], type[j])) continue;
      const PairGeometry g(x[i], x[j]);
      const bool i_owns = FixMCAPairs::owns_pair(tag[i], tag[j], g.d);
      const int owner = i_owns ? i : j, partner = i_owns ? j : i;
      if (owner >= nlocal || store->find_record(owner, partner)) continue;
      pair_settled[pair_settled_first[ii] + jj] = 0;
      unsettled = true;
    }
    if (unsettled) unsettled_rows.push_back(ii);
  }
}

void ContactFinderMCA::start_contacts(NeighList *list, const TypeTable &types, FixMCAPairs *store,
                                      const BondingMCA &bonding)
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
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
      if (g.rsq < BondingMCA::COINCIDENT * BondingMCA::COINCIDENT * radius[i] * radius[i])
        bonding.coincident_error(i, j);
      const bool i_owns = FixMCAPairs::owns_pair(tag[i], tag[j], g.d);
      const int owner = i_owns ? i : j, partner = i_owns ? j : i;
      if (!i_owns)
        for (int k = 0; k < 3; k++) g.d[k] = -g.d[k];
      const double area =
          std::min(avec->volume[i] / (2.0 * radius[i]), avec->volume[j] / (2.0 * radius[j]));
      double *h = store->add_record(owner, tag[partner], partner);
      start_contact(h, g.d, std::sqrt(g.rsq), rsum, area,
                    types.friction[types.index(type[i], type[j])]);
      settled[jj] = 1;
    }
  }
}

double ContactFinderMCA::memory_usage() const
{
  return (double) pair_settled.capacity() +
      (double) (pair_settled_first.capacity() + unsettled_rows.capacity()) * sizeof(int);
}
