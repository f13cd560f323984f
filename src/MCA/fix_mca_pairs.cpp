/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   fix MCA/PAIRS: the persistent pair records of pair_style mca
------------------------------------------------------------------------- */

#include "fix_mca_pairs.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_mca.h"
#include "tokenizer.h"

#include "mca_pair.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr const char *SECTION = "MCA Pairs";
static constexpr const char *HEADER = "mca pairs";
// a record goes into a data file as two lines: read_data reads lines of at most 256 characters
static constexpr int FIRST_LINE_VALUES = 7;

/* ---------------------------------------------------------------------- */

FixMCAPairs *FixMCAPairs::instance(LAMMPS *lmp)
{
  auto fix = dynamic_cast<FixMCAPairs *>(lmp->modify->get_fix_by_id(ID));
  // read_restart makes the atom style, and so this fix, before it reads the fixes' per-atom
  // data: made again, the fix takes its records from there (Modify::add_fix)
  if (fix && !(lmp->modify->nfix_restart_peratom > 0 && !fix->restart_reset)) return fix;
  // LAMMPS 4Feb2025 allows only a fixed list of fix styles before the box exists
  // (Modify::add_fix), and read_data needs this fix before it creates the box. The fix
  // itself does not depend on the box.
  Domain *domain = lmp->domain;
  const int box_exist = domain->box_exist;
  domain->box_exist = 1;
  fix = dynamic_cast<FixMCAPairs *>(lmp->modify->add_fix(std::string(ID) + " all MCA/PAIRS"));
  domain->box_exist = box_exist;
  return fix;
}

FixMCAPairs::FixMCAPairs(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), first(nullptr), count(nullptr), bonds_expected(nullptr),
    known_tag(nullptr), stride(MCA::H_SIZE), rearranged(false), layout_changes(0), nmax_atoms(0),
    nrecords_total(0), data_section_read(false), data_records_total(0), unbonded_from_data(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix MCA/PAIRS command: it takes no arguments");
  restart_peratom = 1;
  create_attribute = 1;
  // a data file gets the records once there are any (init()): until then it is a plain one
  wd_header = wd_section = 0;
  maxexchange_dynamic = 1;
  comm_forward = 1;
  grow_arrays(atom->nmax);
  update_maxexchange();
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixMCAPairs::~FixMCAPairs()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(first);
  memory->destroy(count);
  memory->destroy(bonds_expected);
  memory->destroy(known_tag);
}

/* ---------------------------------------------------------------------- */

void FixMCAPairs::grow_arrays(int nmax)
{
  memory->grow(first, nmax, "mca/pairs:first");
  memory->grow(count, nmax, "mca/pairs:count");
  memory->grow(bonds_expected, nmax, "mca/pairs:bonds_expected");
  memory->grow(known_tag, nmax, "mca/pairs:known_tag");
  for (int i = nmax_atoms; i < nmax; i++) {
    first[i] = count[i] = 0;
    bonds_expected[i] = -1.0;
    known_tag[i] = ubuf((tagint) 0).d;
  }
  nmax_atoms = nmax;
}

void FixMCAPairs::copy_arrays(int i, int j, int)
{
  records_moved();
  first[j] = first[i];
  count[j] = count[i];
  bonds_expected[j] = bonds_expected[i];
  known_tag[j] = known_tag[i];
}

// A new element has no records. Elements of a data file get those of its "MCA Pairs" section;
// without one, their cells are made anew (volume 0) and they bond afresh.
void FixMCAPairs::set_arrays(int i)
{
  first[i] = count[i] = 0;
  bonds_expected[i] = -1.0;
  known_tag[i] = ubuf(atom->tag[i]).d;
  auto stored = data_records.find(i);
  if (stored != data_records.end()) {
    const std::vector<double> &values = stored->second;
    for (size_t m = 0; m < values.size(); m += 1 + MCA::H_SIZE)
      add_file_record(i, (tagint) ubuf(values[m]).i, &values[m + 1]);
    data_records.erase(stored);
  }
  auto avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
  if (!data_section_read && avec && avec->volume[i] > 0.0) {
    avec->volume[i] = avec->trace_scale[i] = 0.0;
    unbonded_from_data++;
  }
  if (i == atom->nlocal - 1) data_section_read = false;
}

bigint FixMCAPairs::take_unbonded_from_data()
{
  bigint n = unbonded_from_data;
  unbonded_from_data = 0;
  data_section_read = false;
  MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return n;
}

/* ---------------------------------------------------------------------- */

double *FixMCAPairs::add_record(int i, tagint partner, int partner_local)
{
  records_moved();
  const size_t end = partner_tag.size();
  if ((size_t) (first[i] + count[i]) != end || count[i] == 0) {
    // i's records move to the end, where the new one can follow them
    const int from = first[i];
    first[i] = (int) end;
    for (int k = 0; k < count[i]; k++) {
      partner_tag.push_back(partner_tag[from + k]);
      partner_index.push_back(partner_index[from + k]);
      records.insert(records.end(), records.begin() + (size_t) (from + k) * stride,
                     records.begin() + (size_t) (from + k + 1) * stride);
    }
  }
  partner_tag.push_back(partner);
  partner_index.push_back(partner_local);
  records.resize(records.size() + stride, 0.0);
  count[i]++;
  if (count[i] * (stride + 1) + 4 > maxexchange) update_maxexchange();
  return record(first[i] + count[i] - 1);
}

void FixMCAPairs::add_file_record(int i, tagint partner, const double *file_values)
{
  double values[MCA::H_SIZE];
  std::copy(file_values, file_values + MCA::H_SIZE, values);
  MCA::swap_file_order(values);
  const double *e = &values[MCA::H_OFFSET];
  int needed = 0;
  if (values[MCA::H_STATE] != MCA::BONDED)
    needed = values[MCA::H_THETA] != 0.0 ? MCA::H_STATEFUL_CONTACT_SIZE : MCA::H_CONTACT_SIZE;
  else if (e[0] != 0.0 || e[1] != 0.0 || e[2] != 0.0)
    needed = MCA::H_SIZE;
  if (needed > stride) set_record_size(needed);
  std::copy(values, values + stride, add_record(i, partner, -1));
}

// the values a record keeps stay where they are; new ones are zero (a bond's are not read)
void FixMCAPairs::set_record_size(int values)
{
  if (values == stride) return;
  const size_t n = partner_tag.size();
  std::vector<double> resized(n * values, 0.0);
  const int kept = std::min(values, stride);
  for (size_t k = 0; k < n; k++)
    std::copy(&records[k * stride], &records[k * stride] + kept, &resized[k * values]);
  records.swap(resized);
  stride = values;
  update_maxexchange();
}

void FixMCAPairs::remove_record(int i, int k)
{
  records_moved();
  const int last = first[i] + count[i] - 1;
  if (k != last) {
    partner_tag[k] = partner_tag[last];
    partner_index[k] = partner_index[last];
    std::copy(record(last), record(last) + stride, record(k));
  }
  count[i]--;
}

void FixMCAPairs::compact_if_fragmented()
{
  size_t live = 0;
  for (int i = 0; i < atom->nlocal; i++) live += count[i];
  if (4 * (partner_tag.size() - live) > partner_tag.size()) compact();
}

void FixMCAPairs::compact()
{
  if (!rearranged) return;
  rearranged = false;
  layout_changes++;
  const int nlocal = atom->nlocal;
  std::vector<double> packed;
  std::vector<tagint> tags;
  std::vector<int> index;
  int n = 0;
  for (int i = 0; i < nlocal; i++) n += count[i];
  packed.reserve((size_t) n * stride);
  tags.reserve(n);
  index.reserve(n);
  for (int i = 0; i < nlocal; i++) {
    const int from = first[i];
    first[i] = (int) tags.size();
    for (int k = from; k < from + count[i]; k++) {
      tags.push_back(partner_tag[k]);
      index.push_back(partner_index[k]);
      packed.insert(packed.end(), record(k), record(k) + stride);
    }
  }
  records.swap(packed);
  partner_tag.swap(tags);
  partner_index.swap(index);
}

int FixMCAPairs::max_count() const
{
  int most = 0;
  for (int i = 0; i < atom->nlocal; i++) most = std::max(most, count[i]);
  return most;
}

void FixMCAPairs::update_maxexchange()
{
  // room for a few more records than the most an element has now
  maxexchange = 4 + (max_count() + 8) * (stride + 1);
}

bigint FixMCAPairs::total_records()
{
  bigint n = 0;
  for (int i = 0; i < atom->nlocal; i++) n += count[i];
  MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return n;
}

/* ----------------------------------------------------------------------
   exchange and restart: count, expected bonds, known ID, then (partner ID, record) per record;
   exchanges send the values the records hold, restart files all H_SIZE
------------------------------------------------------------------------- */

int FixMCAPairs::pack_records(int i, double *buf, bool file)
{
  const int values = file ? MCA::H_SIZE : stride;
  int m = 0;
  buf[m++] = count[i];
  buf[m++] = bonds_expected[i];
  buf[m++] = known_tag[i];
  for (int k = first[i]; k < first[i] + count[i]; k++) {
    buf[m++] = ubuf(partner_tag[k]).d;
    for (int v = 0; v < values; v++) buf[m + v] = v < stride ? record(k)[v] : 0.0;
    if (file) MCA::swap_file_order(buf + m);
    m += values;
  }
  return m;
}

int FixMCAPairs::unpack_records(int nlocal, const double *buf, bool file)
{
  int m = 0;
  const int n = (int) buf[m++];
  first[nlocal] = count[nlocal] = 0;
  bonds_expected[nlocal] = buf[m++];
  known_tag[nlocal] = buf[m++];
  for (int k = 0; k < n; k++) {
    const tagint partner = (tagint) ubuf(buf[m++]).i;
    if (file) {
      add_file_record(nlocal, partner, buf + m);
      m += MCA::H_SIZE;
    } else {
      std::copy(buf + m, buf + m + stride, add_record(nlocal, partner, -1));
      m += stride;
    }
  }
  return m;
}

int FixMCAPairs::pack_exchange(int i, double *buf)
{
  records_moved();
  return pack_records(i, buf, false);
}

int FixMCAPairs::unpack_exchange(int nlocal, double *buf)
{
  return unpack_records(nlocal, buf, false);
}

int FixMCAPairs::pack_restart(int i, double *buf)
{
  const int n = pack_records(i, buf + 1, true);
  buf[0] = n + 1;
  return n + 1;
}

void FixMCAPairs::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const double *block = &extra[nlocal][m];
  // a version with records of another size wrote this file
  if (static_cast<int>(block[0]) != 4 + static_cast<int>(block[1]) * (MCA::H_SIZE + 1))
    error->one(FLERR,
               "Fix MCA/PAIRS: the restart file holds pair records of another size than this "
               "version's {} values: continue it with the version that wrote it",
               (int) MCA::H_SIZE);
  unpack_records(nlocal, block + 1, true);
}

int FixMCAPairs::size_restart(int i)
{
  return 4 + count[i] * (MCA::H_SIZE + 1);
}

int FixMCAPairs::maxsize_restart()
{
  int most = max_count();
  MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_INT, MPI_MAX, world);
  return 4 + most * (MCA::H_SIZE + 1);
}

/* ----------------------------------------------------------------------
   renumbered elements: the ghosts' known IDs, and records handed to the ranks of their elements
------------------------------------------------------------------------- */

void FixMCAPairs::send_known_tags()
{
  comm->forward_comm(this);
}

int FixMCAPairs::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int m = 0; m < n; m++) buf[m] = known_tag[list[m]];
  return n;
}

void FixMCAPairs::unpack_forward_comm(int n, int first_ghost, double *buf)
{
  for (int m = 0; m < n; m++) known_tag[first_ghost + m] = buf[m];
}

void FixMCAPairs::hand_over()
{
  handed_over.resize(atom->nlocal + atom->nghost);
  comm->reverse_comm_variable(this);
  for (int i = 0; i < atom->nlocal; i++) {
    const std::vector<double> &values = handed_over[i];
    for (size_t m = 0; m < values.size(); m += 1 + stride) {
      double *h = add_record(i, (tagint) ubuf(values[m]).i, -1);
      std::copy(values.begin() + m + 1, values.begin() + m + 1 + stride, h);
    }
  }
  std::vector<std::vector<double>>().swap(handed_over);
}

int FixMCAPairs::pack_reverse_comm_size(int n, int first_ghost)
{
  int size = 0;
  for (int i = first_ghost; i < first_ghost + n; i++) size += 1 + (int) handed_over[i].size();
  return size;
}

// a ghost's records go to the rank that sent it, where it may be a ghost again: they travel on
// with the later swaps of the reverse communication
int FixMCAPairs::pack_reverse_comm(int n, int first_ghost, double *buf)
{
  int m = 0;
  for (int i = first_ghost; i < first_ghost + n; i++) {
    buf[m++] = (double) handed_over[i].size();
    for (double v : handed_over[i]) buf[m++] = v;
    handed_over[i].clear();
  }
  return m;
}

void FixMCAPairs::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int size = (int) buf[m++];
    std::vector<double> &to = handed_over[list[ii]];
    to.insert(to.end(), buf + m, buf + m + size);
    m += size;
  }
}

double FixMCAPairs::memory_usage()
{
  return (double) nmax_atoms * (2 * sizeof(int) + 2 * sizeof(double)) +
      (double) records.capacity() * sizeof(double) +
      (double) partner_tag.capacity() * sizeof(tagint) +
      (double) partner_index.capacity() * sizeof(int);
}

/* ----------------------------------------------------------------------
   data files: header line "N mca pairs", section "MCA Pairs" with two lines per record:
   ID1 ID2 and the first 7 record values, then the other 8 (mca_pair.h), each double in its
   shortest exact form
------------------------------------------------------------------------- */

int FixMCAPairs::setmask()
{
  return FixConst::PRE_EXCHANGE;
}

// at a reneighboring, before the atoms migrate: the ghosts must reach every record's partner
void FixMCAPairs::pre_exchange()
{
  if (auto *pair = dynamic_cast<PairMCA *>(force->pair_match("^mca", 0))) pair->grow_ghost_cutoff();
}

// write_data calls init() on all ranks before it writes the header on rank 0 alone
void FixMCAPairs::init()
{
  nrecords_total = total_records();
  wd_header = wd_section = nrecords_total > 0;
}

// the header line says how to read the section back
void FixMCAPairs::write_data_header(FILE *fp, int)
{
  utils::print(fp, "{} {} (read_data FILE fix {} \"{}\" \"{}\")\n", nrecords_total, HEADER, ID,
               HEADER, SECTION);
}

void FixMCAPairs::write_data_section_size(int, int &nx, int &ny)
{
  // the records name partners by the IDs they had when pair_style mca last ran
  int renumbered = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const tagint known = (tagint) ubuf(known_tag[i]).i;
    if (known != 0 && known != atom->tag[i]) renumbered = 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, &renumbered, 1, MPI_INT, MPI_MAX, world);
  if (renumbered)
    error->all(FLERR,
               "Fix MCA/PAIRS: the atoms have new IDs (delete_atoms compress yes) that the "
               "pair records do not know yet: give 'run 0' before write_data");
  nx = 0;
  for (int i = 0; i < atom->nlocal; i++) nx += count[i];
  ny = 2 + MCA::H_SIZE;
}

void FixMCAPairs::write_data_section_pack(int, double **buf)
{
  int row = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = first[i]; k < first[i] + count[i]; k++, row++) {
      buf[row][0] = ubuf(atom->tag[i]).d;
      buf[row][1] = ubuf(partner_tag[k]).d;
      for (int v = 0; v < MCA::H_SIZE; v++) buf[row][2 + v] = v < stride ? record(k)[v] : 0.0;
      MCA::swap_file_order(&buf[row][2]);
    }
}

void FixMCAPairs::write_data_section_keyword(int, FILE *fp)
{
  utils::print(fp, "\n{}\n\n", SECTION);
}

void FixMCAPairs::write_data_section(int, FILE *fp, int n, double **buf, int)
{
  for (int row = 0; row < n; row++) {
    utils::print(fp, "{} {}", ubuf(buf[row][0]).i, ubuf(buf[row][1]).i);
    for (int v = 0; v < MCA::H_SIZE; v++) {
      utils::print(fp, " {}", buf[row][2 + v]);
      if (v == FIRST_LINE_VALUES - 1) utils::print(fp, "\n");
    }
    utils::print(fp, "\n");
  }
}

void FixMCAPairs::read_data_header(char *line)
{
  try {
    ValueTokenizer words(line);
    data_records_total = words.next_bigint();
  } catch (TokenizerException &e) {
    error->all(FLERR, "Invalid '{}' line in data file: {}", HEADER, e.what());
  }
  if (data_records_total < 0)
    error->all(FLERR, "Invalid '{}' line in data file: negative count", HEADER);
  wd_header = wd_section = data_records_total > 0;
}

bigint FixMCAPairs::read_data_skip_lines(char *)
{
  return 2 * data_records_total;
}

// Every rank reads all lines and keeps the records of the elements it owns; set_arrays() gives
// them to the elements once read_data has made them.
void FixMCAPairs::read_data_section(char *, int n, char *buf, tagint id_offset)
{
  data_section_read = true;
  char *next;
  std::string pair_text;
  for (int line = 0; line < n; line++) {
    next = strchr(buf, '\n');
    *next = '\0';
    if (line % 2 == 0) {
      pair_text = buf;
    } else {
      pair_text += ' ';
      pair_text += buf;
      try {
        ValueTokenizer words(utils::trim_comment(pair_text));
        if (words.count() != (size_t) (2 + MCA::H_SIZE))
          error->all(FLERR, "Section {} of the data file: expected {} values per pair, got {}",
                     SECTION, 2 + MCA::H_SIZE, words.count());
        const tagint id1 = words.next_tagint() + id_offset;
        const tagint id2 = words.next_tagint() + id_offset;
        const int owner = atom->map(id1);
        if (owner >= 0 && owner < atom->nlocal) {
          std::vector<double> &stored = data_records[owner];
          stored.push_back(ubuf(id2).d);
          for (int v = 0; v < MCA::H_SIZE; v++) stored.push_back(words.next_double());
        }
      } catch (TokenizerException &e) {
        error->all(FLERR, "Section {} of the data file: {} in '{}'", SECTION, e.what(), pair_text);
      }
    }
    buf = next + 1;
  }
}
