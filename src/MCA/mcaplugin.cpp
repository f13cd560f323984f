/* ----------------------------------------------------------------------
   MCA package for LAMMPS: plugin entry point (plugin load mcaplugin.so)
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "lammps.h"
#include "version.h"

using namespace LAMMPS_NS;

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

  // The plugin loader of LAMMPS 4Feb2025 knows pair, fix, compute, ... styles but not atom
  // styles. Atom::avec_map is the factory table atom_style looks names up in, and it is public,
  // so the atom style is entered there directly, once per LAMMPS instance that loads us.
  (*lmp->atom->avec_map)["mca"] = &atom_vec_mca_creator;
}
