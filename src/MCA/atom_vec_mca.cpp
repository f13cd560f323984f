/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   atom_style mca
------------------------------------------------------------------------- */

#include "atom_vec_mca.h"

#include "atom.h"
#include "error.h"
#include "fix_mca_pairs.h"
#include "memory.h"

#include <algorithm>

using namespace LAMMPS_NS;

static constexpr const char *MCA_FIELDS[] = {"mca_stress",      "mca_dmean",  "mca_epl",
                                             "mca_volume",      "mca_damage", "mca_szz",
                                             "mca_trace_scale", "mca_ptrace"};

/* ---------------------------------------------------------------------- */

AtomVecMCA::AtomVecMCA(LAMMPS *lmp) :
    AtomVec(lmp), stress(nullptr), dmean(nullptr), epl(nullptr), volume(nullptr), damage(nullptr),
    szz(nullptr), trace_scale(nullptr), ptrace(nullptr)
{
  mass_type = PER_ATOM;
  molecular = Atom::ATOMIC;
  atom->radius_flag = atom->rmass_flag = atom->omega_flag = atom->torque_flag = 1;

  register_field("mca_stress", &stress, 6);
  register_field("mca_dmean", &dmean, 0);
  register_field("mca_epl", &epl, 0);
  register_field("mca_volume", &volume, 0);
  register_field("mca_damage", &damage, 0);
  register_field("mca_szz", &szz, 0);
  register_field("mca_trace_scale", &trace_scale, 0);
  register_field("mca_ptrace", &ptrace, 0);

  // Ghosts need geometry and stress (fracture criteria read the partner's averaged stress);
  // per-step values the pair style needs on ghosts are communicated inside its compute().
  fields_grow = {"radius",  "rmass",      "omega",      "torque",  "mca_stress",      "mca_dmean",
                 "mca_epl", "mca_volume", "mca_damage", "mca_szz", "mca_trace_scale", "mca_ptrace"};
  fields_copy = {"radius",     "rmass",      "omega",   "mca_stress",      "mca_dmean", "mca_epl",
                 "mca_volume", "mca_damage", "mca_szz", "mca_trace_scale", "mca_ptrace"};
  fields_comm_vel = {"omega"};
  fields_reverse = {"torque"};
  fields_border = {"radius", "rmass", "mca_stress", "mca_volume"};
  fields_border_vel = {"radius", "rmass", "omega", "mca_stress", "mca_volume"};
  fields_exchange = fields_copy;
  fields_restart = fields_copy;
  fields_create = fields_copy;
  // Data files hold what is not derived: geometry, mass, the cell (volume and trace scale),
  // plastic strain, the out-of-plane stress of 2d elements, the strain trace that surface
  // pressures have given the element (fix mca/pressure). The averaged stress, its increment
  // and the damage follow from the bond state, which the pair style keeps; and read_data's
  // 256-character line limit leaves no room for them at full precision anyway.
  fields_data_atom = {"id",      "type",    "radius",     "rmass", "mca_volume", "mca_trace_scale",
                      "mca_epl", "mca_szz", "mca_ptrace", "x"};
  fields_data_vel = {"id", "v", "omega"};
}

/* ----------------------------------------------------------------------
   LAMMPS reads an atom's restart values in the order of the style's fields without checking
   their number, so a file of a version with other fields would be read shifted, silently. The
   atom's count must split into this version's fields plus the fixes' blocks, each of which
   starts with its own length.
------------------------------------------------------------------------- */

int AtomVecMCA::unpack_restart(double *buf)
{
  int fields = 11;    // count, x, tag, type, mask, image, v
  for (int nn = 0; nn < nrestart; nn++) fields += mrestart.cols[nn] ? mrestart.cols[nn] : 1;
  const int total = static_cast<int>(buf[0]);
  int m = fields;
  while (m < total && buf[m] >= 1.0) m += static_cast<int>(buf[m]);
  if (m != total)
    error->one(FLERR,
               "Restart file holds {} values for atom {}, which do not split into the {} of "
               "atom_style mca and its fixes' data: it was written by a version of the MCA "
               "package with other per-atom fields: continue it with that version, or write a "
               "data file with it (write_data) and read that (doc/atom_style_mca.md)",
               total, (tagint) ubuf(buf[4]).i, fields);
  return AtomVec::unpack_restart(buf);
}

/* ----------------------------------------------------------------------
   LAMMPS 4Feb2025 has no hook for plugins to add per-atom fields, so the style appends its own
   entries to Atom::peratom and removes them again when it is destroyed (a later atom_style
   command or "clear"), so that no entry points at freed memory.
------------------------------------------------------------------------- */

void AtomVecMCA::register_field(const char *name, void *address, int cols)
{
  auto &peratom = atom->peratom;
  peratom.erase(std::remove_if(peratom.begin(), peratom.end(),
                               [name](const Atom::PerAtom &p) {
                                 return p.name == name;
                               }),
                peratom.end());
  atom->add_peratom(name, address, Atom::DOUBLE, cols);
}

AtomVecMCA::~AtomVecMCA()
{
  auto &peratom = atom->peratom;
  peratom.erase(std::remove_if(peratom.begin(), peratom.end(),
                               [](const Atom::PerAtom &p) {
                                 return std::find_if(std::begin(MCA_FIELDS), std::end(MCA_FIELDS),
                                                     [&p](const char *f) {
                                                       return p.name == f;
                                                     }) != std::end(MCA_FIELDS);
                               }),
                peratom.end());
  memory->destroy(stress);
  memory->destroy(dmean);
  memory->destroy(epl);
  memory->destroy(volume);
  memory->destroy(damage);
  memory->destroy(szz);
  memory->destroy(trace_scale);
  memory->destroy(ptrace);
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::process_args(int narg, char **arg)
{
  if (narg > 0) error->all(FLERR, "Illegal atom_style mca command: it takes no arguments");
  setup_fields();
  // the pair records name their partners by atom ID
  if (atom->map_style == Atom::MAP_NONE) atom->map_style = Atom::MAP_YES;
  // read_data must find the fix of the pair records, to read them from a data file
  FixMCAPairs::instance(lmp);
}

void AtomVecMCA::grow_pointers()
{
  radius = atom->radius;
  rmass = atom->rmass;
  omega = atom->omega;
}

/* ----------------------------------------------------------------------
   create_atoms: unit diameter and unit mass; pair mca sets the cell volume and the mass
   (material density times cell volume) when it first bonds the packing.
------------------------------------------------------------------------- */

void AtomVecMCA::create_atom_post(int ilocal)
{
  radius[ilocal] = 0.5;
  rmass[ilocal] = 1.0;
}

/* ----------------------------------------------------------------------
   Atoms section: atom-ID atom-type diameter mass volume trace_scale epl szz ptrace x y z
------------------------------------------------------------------------- */

void AtomVecMCA::data_atom_post(int ilocal)
{
  radius[ilocal] *= 0.5;
  if (radius[ilocal] <= 0.0)
    error->one(FLERR, "Invalid diameter {} for atom {} in Atoms section of data file (must be > 0)",
               2.0 * radius[ilocal], atom->tag[ilocal]);
  if (rmass[ilocal] <= 0.0)
    error->one(FLERR, "Invalid mass {} for atom {} in Atoms section of data file (must be > 0)",
               rmass[ilocal], atom->tag[ilocal]);
  if (volume[ilocal] < 0.0)
    error->one(FLERR, "Invalid volume {} for atom {} in Atoms section of data file (must be >= 0)",
               volume[ilocal], atom->tag[ilocal]);
  if (volume[ilocal] > 0.0 && !(trace_scale[ilocal] > 0.0))
    error->one(FLERR,
               "Invalid trace scale {} for atom {} in Atoms section of data file (must be > 0 "
               "where the volume is given)",
               trace_scale[ilocal], atom->tag[ilocal]);
  if (epl[ilocal] < 0.0)
    error->one(FLERR,
               "Invalid plastic strain {} for atom {} in Atoms section of data file "
               "(must be >= 0)",
               epl[ilocal], atom->tag[ilocal]);
  omega[ilocal][0] = omega[ilocal][1] = omega[ilocal][2] = 0.0;
  for (int k = 0; k < 6; k++) stress[ilocal][k] = 0.0;
  dmean[ilocal] = damage[ilocal] = 0.0;
}

void AtomVecMCA::pack_data_pre(int ilocal)
{
  radius_one = radius[ilocal];
  radius[ilocal] *= 2.0;
}

void AtomVecMCA::pack_data_post(int ilocal)
{
  radius[ilocal] = radius_one;
}

/* ----------------------------------------------------------------------
   LAMMPS writes scalar doubles with 16 significant digits, which does not always round-trip.
   The MCA state must survive write_data/read_data exactly, so every double is written in its
   shortest exact form. Types are written as numbers (read_data accepts them with type labels
   defined too, and LabelMap keeps its labels to itself).
------------------------------------------------------------------------- */

void AtomVecMCA::write_data(FILE *fp, int n, double **buf)
{
  for (int i = 0; i < n; i++) {
    utils::print(fp, "{}", ubuf(buf[i][0]).i);
    int j = 1;
    for (int nn = 1; nn < ndata_atom; nn++) {
      const int datatype = mdata_atom.datatype[nn];
      const int cols = mdata_atom.cols[nn] ? mdata_atom.cols[nn] : 1;
      for (int m = 0; m < cols; m++, j++) {
        if (datatype == Atom::DOUBLE)
          utils::print(fp, " {}", buf[i][j]);
        else
          utils::print(fp, " {}", ubuf(buf[i][j]).i);
      }
    }
    utils::print(fp, " {} {} {}\n", ubuf(buf[i][j]).i, ubuf(buf[i][j + 1]).i,
                 ubuf(buf[i][j + 2]).i);
  }
}
