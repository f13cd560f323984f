/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   plugin entry point (plugin load mcaplugin.so)
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "compute_mca_atom.h"
#include "compute_mca_bonds.h"
#include "fix_mca_pairs.h"
#include "fix_mca_pressure.h"
#include "lammps.h"
#include "modify.h"
#include "pair_mca.h"
#include "version.h"
#if defined(MCA_WITH_OPENMP)
#include "pair_mca_omp.h"
#endif

#include <dlfcn.h>

using namespace LAMMPS_NS;

static Pair *pair_mca_creator(LAMMPS *lmp)
{
  return new PairMCA(lmp);
}

#if defined(MCA_WITH_OPENMP)
static Pair *pair_mca_omp_creator(LAMMPS *lmp)
{
  return new PairMCAOMP(lmp);
}
#endif

static Compute *compute_mca_atom_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeMCAAtom(lmp, argc, argv);
}

static Compute *compute_mca_bonds_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeMCABonds(lmp, argc, argv);
}

static Fix *fix_mca_pairs_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixMCAPairs(lmp, argc, argv);
}

static Fix *fix_mca_pressure_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixMCAPressure(lmp, argc, argv);
}

static AtomVec *atom_vec_mca_creator(LAMMPS *lmp)
{
  return new AtomVecMCA(lmp);
}

extern "C" void lammpsplugin_init(void *lmpptr, void *handle, void *regfunc)
{
  auto lmp = (LAMMPS *) lmpptr;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "MCA for LAMMPS developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "mca";
  plugin.info = "MCA many-body elastic pair style";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_mca_creator;
  (*register_plugin)(&plugin, lmp);
#if defined(MCA_WITH_OPENMP)
  plugin.name = "mca/omp";
  plugin.info = "MCA many-body elastic pair style with OpenMP threads";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_mca_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "fix";
  plugin.name = "MCA/PAIRS";
  plugin.info = "persistent pair records of pair style mca (internal)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_mca_pairs_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "mca/pressure";
  plugin.info = "MCA pressure on the open sides of surface elements";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_mca_pressure_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "mca/atom";
  plugin.info = "MCA per-atom element state";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_mca_atom_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "mca/bonds";
  plugin.info = "MCA global bond counts";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_mca_bonds_creator;
  (*register_plugin)(&plugin, lmp);

  // The plugin loader of LAMMPS 4Feb2025 knows pair, fix, compute, ... styles but not atom
  // styles. Atom::avec_map is the factory table atom_style looks names up in, and it is public,
  // so the atom style is entered there directly, once per LAMMPS instance that loads us.
  (*lmp->atom->avec_map)["mca"] = &atom_vec_mca_creator;
  // The atom style makes the fix of the pair records; LAMMPS registers a plugin's styles only
  // with the first of several LAMMPS instances alive at once, so it is entered here too.
  (*lmp->modify->fix_map)["MCA/PAIRS"] = (Modify::FixCreator) &fix_mca_pairs_creator;

  // LAMMPS unloads plugins before it deletes Atom, whose AtomVecMCA has its code in this
  // library: pin the library in memory so that it is never unmapped under a live object.
  Dl_info self;
  if (dladdr((void *) &lammpsplugin_init, &self) && self.dli_fname)
    dlopen(self.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}
