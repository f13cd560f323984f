/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   reading a material file of pair_style mca on all ranks
------------------------------------------------------------------------- */

#include "material_file_mca.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "update.h"
#include "utils.h"

#include <map>

using namespace LAMMPS_NS;
using namespace MCA;

// The text of the file, or why it cannot be read. A file that is no regular file (a directory,
// a device such as /dev/zero, which has no end, or a pipe) is refused before LAMMPS reads its
// first line for the UNITS: tag.
static std::string read_on_this_rank(LAMMPS *lmp, const std::string &file, std::string &text)
{
  const std::string path = utils::get_potential_file_path(file);
  if (path.empty())
    return fmt::format("Cannot open pair_style mca material file {}: {}", file,
                       utils::getsyserror());
  if (!is_regular_file(path))
    return fmt::format("Pair style mca material file {} ({}) is not a regular file", file, path);
  int unit_convert = 0;
  FILE *fp = utils::open_potential(path, lmp, &unit_convert);
  if (!fp)
    return fmt::format("Cannot open pair_style mca material file {}: {}", file,
                       utils::getsyserror());
  if (unit_convert) {
    fclose(fp);
    return fmt::format("Material file {} is not in the units of this run ({})", file,
                       lmp->update->unit_style);
  }
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
  fclose(fp);
  text = without_byte_order_mark(text);
  // LAMMPS reads the UNITS: tag of a potential file from its first line only
  if (text.substr(0, text.find('\n')).find("UNITS:") == std::string::npos)
    return fmt::format("Material file {} has no 'UNITS:' tag on its first line; begin it with "
                       "e.g. '# UNITS: si'",
                       file);
  return "";
}

// The material file is read on rank 0 with the hardening tables it names, and the texts are
// broadcast; every rank parses the same texts.
MaterialLibrary LAMMPS_NS::read_material_file(LAMMPS *lmp, const std::string &file)
{
  std::string text, failure;
  if (lmp->comm->me == 0) failure = read_on_this_rank(lmp, file, text);
  // every rank stops with rank 0's message
  int failure_len = (int) failure.size();
  MPI_Bcast(&failure_len, 1, MPI_INT, 0, lmp->world);
  failure.resize(failure_len);
  MPI_Bcast(&failure[0], failure_len, MPI_CHAR, 0, lmp->world);
  if (!failure.empty()) lmp->error->all(FLERR, failure);
  const auto slash = file.find_last_of('/');
  const std::string directory = slash == std::string::npos ? "." : file.substr(0, slash);
  // rank 0 collects the tables (a parse error is reported below, by every rank)
  std::map<std::string, std::string> tables;
  if (lmp->comm->me == 0) {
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
  if (lmp->comm->me == 0) {
    packed = text + '\0';
    for (const auto &t : tables) packed += t.first + '\0' + t.second + '\0';
  }
  int len = (int) packed.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, lmp->world);
  packed.resize(len);
  MPI_Bcast(&packed[0], len, MPI_CHAR, 0, lmp->world);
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
    return parse_materials(text, directory, [&](const std::string &path, std::string &table) {
      const auto t = tables.find(path);
      if (t == tables.end()) return false;
      table = t->second;
      return true;
    });
  } catch (MaterialError &e) {
    lmp->error->all(FLERR, "Error in material file {}: {}", file, e.what());
  }
}
