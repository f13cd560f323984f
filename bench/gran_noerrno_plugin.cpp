/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   Benchmark reference only: LAMMPS' own pair_style gran/hooke/history, its source from the
   LAMMPS tree compiled with -fno-math-errno (scripts/benchmark.sh), registered as
   gran/hooke/history/noerrno, to show how much the peer's speed owes to that one flag, which
   LAMMPS' CMake build does not set. Built with hidden visibility, so that its copy of the class
   stays apart from the one in liblammps.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "pair_gran_hooke_history.h"
#include "version.h"

using namespace LAMMPS_NS;

static Pair *gran_noerrno_creator(LAMMPS *lmp)
{
  return new PairGranHookeHistory(lmp);
}

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                          void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "gran/hooke/history/noerrno";
  plugin.info = "LAMMPS' gran/hooke/history built with -fno-math-errno (benchmark reference)";
  plugin.author = "MCA for LAMMPS developers";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &gran_noerrno_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
}
