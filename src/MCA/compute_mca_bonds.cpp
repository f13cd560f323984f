/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   compute mca/bonds
------------------------------------------------------------------------- */

#include "compute_mca_bonds.h"

#include "error.h"
#include "fix_mca_pairs.h"
#include "force.h"
#include "mca_interaction.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeMCABonds::ComputeMCABonds(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), store(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute mca/bonds command: it takes no arguments");
  vector_flag = 1;
  size_vector = 3;
  extvector = 1;
  vector = new double[size_vector];
}

ComputeMCABonds::~ComputeMCABonds()
{
  delete[] vector;
}

void ComputeMCABonds::init()
{
  if (!MCA::find_interaction(force)) error->all(FLERR, "Compute mca/bonds requires pair style mca");
  store = FixMCAPairs::instance(lmp);
}

void ComputeMCABonds::compute_vector()
{
  invoked_vector = update->ntimestep;
  store->bond_totals(vector);
}
