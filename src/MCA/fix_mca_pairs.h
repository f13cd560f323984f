/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   the persistent pair records of pair_style mca
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(MCA/PAIRS,FixMCAPairs);
// clang-format on
#else

#ifndef LMP_FIX_MCA_PAIRS_H
#define LMP_FIX_MCA_PAIRS_H

#include "fix.h"

#include <map>
#include <vector>

namespace LAMMPS_NS {

// The records (mca_pair.h) of the bonds and contacts of pair_style mca, kept with the elements
// as fix peri/neigh and the BPM styles keep theirs: each pair once, on the element with the
// smaller atom ID, with the partner's ID. They move with their element between ranks, go
// through restart files and, as section "MCA Pairs", through write_data and read_data (fix
// MCA_PAIRS "mca pairs" "MCA Pairs"). The records of the owned elements lie in one array in the
// order of the atoms, element i's from first[i] on: the pair loops read them in sequence.
class FixMCAPairs : public Fix {
 public:
  static constexpr const char *ID = "MCA_PAIRS";
  // the fix of this LAMMPS instance, created before the box if need be (read_data must find it)
  static FixMCAPairs *instance(class LAMMPS *);

  FixMCAPairs(class LAMMPS *, int, char **);
  ~FixMCAPairs() override;
  int setmask() override;
  void init() override;
  void pre_exchange() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm_size(int, int) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  void read_data_header(char *) override;
  void read_data_section(char *, int, char *, tagint) override;
  bigint read_data_skip_lines(char *) override;
  void write_data_header(FILE *, int) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;

  // per owned element: its records are k = first[i] .. first[i] + count[i] - 1, with the
  // partner's atom ID partner_tag[k] and its local index partner_index[k] (resolve())
  int *first, *count;
  // bonds of each element, both sides, as counted when last checked, plus the bonds formed and
  // minus those broken since (-1: not known yet); a drop means partners were removed
  double *bonds_expected;
  // the atom ID of each element when its records were last resolved: delete_atoms compress yes
  // gives elements new IDs, and the records name their partners by the old ones
  double *known_tag;
  std::vector<double> records;
  std::vector<tagint> partner_tag;
  std::vector<int> partner_index;

  double *record(int k) { return &records[(size_t) k * stride]; }
  // values held per record (mca_pair.h): H_SIZE with surface bonds, else with contacts
  // H_STATEFUL_CONTACT_SIZE if a friction law has a state and H_CONTACT_SIZE if not, else
  // H_BOND_SIZE (pair_style mca decides in init, and when surface bonds are made); restart and
  // data files always hold H_SIZE
  int record_size() const { return stride; }
  void set_record_size(int values);
  // a new record of owned element i (all zero); moves i's records to the end of the array
  double *add_record(int i, tagint partner, int partner_local);
  // removes record k of element i (the last one takes its place)
  void remove_record(int i, int k);
  // stores the records of the owned elements in atom order, without gaps, if they are not
  void compact();
  // compact() when moved records leave more than a quarter of the array unused (new contacts
  // move their element's records to the end, and a bonded scene may not reneighbor for long)
  void compact_if_fragmented();
  // elements read from a data file without the "MCA Pairs" section since the last call
  bigint take_unbonded_from_data();
  // the known IDs of the ghosts (forward communication)
  void send_known_tags();
  // records to hand to the elements of other ranks: per local index (owned or ghost) partner ID
  // and record values, sent to the owners by hand_over(), which gives each owned element those
  // that reached it
  std::vector<std::vector<double>> handed_over;
  void hand_over();
  bigint total_records();
  // counts the changes of the records' layout (records added, removed or moved, partners
  // resolved anew, elements moved): what is derived from the layout is valid while it stays
  bigint layout_version() const { return layout_changes; }
  // the partners' local indices were set anew
  void partners_resolved() { layout_changes++; }

 private:
  int stride;
  bool rearranged;    // records moved, added or removed, or atoms moved, since compact()
  bigint layout_changes;
  void records_moved()
  {
    rearranged = true;
    layout_changes++;
  }
  int nmax_atoms;
  bigint nrecords_total;    // over all ranks, at the last init()
  // records of the data file being read, by local index of their owner, until set_arrays()
  std::map<int, std::vector<double>> data_records;
  bool data_section_read;
  bigint data_records_total;
  bigint unbonded_from_data;
  void update_maxexchange();
  int max_count() const;
  // a record of H_SIZE values from a file, which widens the store if it holds values it lacks
  void add_file_record(int i, tagint partner, const double *file_values);
  // file: all H_SIZE values in the order of files (restart), else the values the records hold
  int pack_records(int i, double *buf, bool file);
  int unpack_records(int nlocal, const double *buf, bool file);
};

}    // namespace LAMMPS_NS

#endif
#endif
