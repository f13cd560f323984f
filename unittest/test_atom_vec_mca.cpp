// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// atom_style mca: every field survives data and restart files bit for bit, migrates with its
// atom between ranks, reaches ghosts where the style says so, and bad data files are errors.
#include "mca_testing.h"

#include "atom.h"
#include "comm.h"
#include "lammps.h"

#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

// x v omega radius rmass stress[6] dmean epl volume damage type szz trace_scale ptrace
constexpr int NCOLS = 3 + 3 + 3 + 1 + 1 + 6 + 1 + 1 + 1 + 1 + 1 + 1 + 1 + 1;

// A deterministic, non-round value for field c of atom t: bit-exact comparisons are meaningful.
double field_value(long t, int c)
{
  return std::sin(0.37 * t + 1.13 * c) * std::pow(10.0, (c % 5) - 2);
}

void build_system(Lammps &L)
{
  L.cmds({"atom_style mca", "atom_modify map array", "boundary p p p", "lattice sc 1.0",
          "region box block 0 4 0 3 0 3", "create_box 2 box", "create_atoms 1 box",
          "set type 1 type/fraction 2 0.5 4711", "comm_modify vel yes"});
  auto *lmp = L.lmp();
  ASSERT_STREQ(lmp->atom->atom_style, "mca");
  MCAFields m(lmp);
  auto *avec = &m;
  auto *a = lmp->atom;
  for (int i = 0; i < a->nlocal; ++i) {
    const long t = a->tag[i];
    for (int k = 0; k < 3; ++k) {
      a->v[i][k] = field_value(t, 3 + k);
      a->omega[i][k] = field_value(t, 6 + k);
    }
    a->radius[i] = 0.5 + 0.1 * std::fabs(field_value(t, 9));
    a->rmass[i] = 1.0 + std::fabs(field_value(t, 10));
    for (int k = 0; k < 6; ++k) avec->stress[i][k] = field_value(t, 11 + k);
    avec->dmean[i] = field_value(t, 17);
    avec->epl[i] = std::fabs(field_value(t, 18));
    avec->volume[i] = 1.0 + std::fabs(field_value(t, 19));
    avec->damage[i] = std::fabs(field_value(t, 20)) / 10.0;
    avec->szz[i] = field_value(t, 22);
    avec->trace_scale[i] = 0.5 + std::fabs(field_value(t, 23));
    avec->ptrace[i] = field_value(t, 24);
  }
}

std::vector<double> pack_fields(LAMMPS_NS::LAMMPS *lmp, int n)
{
  auto *a = lmp->atom;
  MCAFields m(lmp);
  auto *avec = &m;
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) out.push_back(a->x[i][k]);
    for (int k = 0; k < 3; ++k) out.push_back(a->v[i][k]);
    for (int k = 0; k < 3; ++k) out.push_back(a->omega[i][k]);
    out.push_back(a->radius[i]);
    out.push_back(a->rmass[i]);
    for (int k = 0; k < 6; ++k) out.push_back(avec->stress[i][k]);
    out.push_back(avec->dmean[i]);
    out.push_back(avec->epl[i]);
    out.push_back(avec->volume[i]);
    out.push_back(avec->damage[i]);
    out.push_back((double) a->type[i]);
    out.push_back(avec->szz[i]);
    out.push_back(avec->trace_scale[i]);
    out.push_back(avec->ptrace[i]);
  }
  return out;
}

std::map<long, std::vector<double>> snapshot(Lammps &L)
{
  return gather_by_tag(L.lmp(), pack_fields(L.lmp(), L.lmp()->atom->nlocal), NCOLS);
}

// columns of the state derived from bonds, which data files do not carry, and the cell (volume
// and trace scale) with the pressure's strain trace: a data file without pair records (no "MCA
// Pairs" section) makes its elements new ones (volume 0), which bond afresh
bool derived_column(int c)
{
  return (c >= 11 && c <= 17) || c == 19 || c == 20 || c == 23 || c == 24;
}

void expect_bitwise_equal(const std::map<long, std::vector<double>> &a,
                          const std::map<long, std::vector<double>> &b, bool with_derived)
{
  ASSERT_EQ(a.size(), b.size());
  for (const auto &[tag, va] : a) {
    const auto &vb = b.at(tag);
    for (int c = 0; c < NCOLS; ++c) {
      if (with_derived || !derived_column(c))
        EXPECT_EQ(va[c], vb[c]) << "atom " << tag << " column " << c;
      else
        EXPECT_EQ(vb[c], 0.0) << "atom " << tag << " column " << c;
    }
  }
}

}    // namespace

TEST(AtomVecMCA, DataFileRoundTripIsBitExact)
{
  const auto file = temp_path("system.data");
  std::map<long, std::vector<double>> before, after;
  {
    Lammps L;
    build_system(L);
    before = snapshot(L);
    L.cmd("write_data " + file);
  }
  {
    Lammps L;
    L.cmds({"atom_style mca", "atom_modify map array", "comm_modify vel yes", "read_data " + file});
    after = snapshot(L);
  }
  expect_bitwise_equal(before, after, false);
  if (rank() == 0) std::remove(file.c_str());
}

TEST(AtomVecMCA, RestartRoundTripIsBitExact)
{
  const auto file = temp_path("system.restart");
  std::map<long, std::vector<double>> before, after;
  {
    Lammps L;
    build_system(L);
    before = snapshot(L);
    L.cmd("write_restart " + file);
  }
  {
    Lammps L;
    L.cmd("read_restart " + file);
    EXPECT_STREQ(L.lmp()->atom->atom_style, "mca");
    after = snapshot(L);
  }
  expect_bitwise_equal(before, after, true);
  if (rank() == 0) std::remove(file.c_str());
}

TEST(AtomVecMCA, RestartOfAnEarlierFieldLayoutIsAnError)
{
  // unittest/data/before_trace_scale.restart: 8 bonded sc elements written by an earlier version
  // of the plugin, whose elements had neither mca_trace_scale nor mca_ptrace; LAMMPS alone reads
  // it shifted without an error. error->one on the ranks that own atoms: checked serially
  if (nranks() > 1) return;
  Lammps L;
  EXPECT_LAMMPS_ERROR(L, "read_restart " MCA_SOURCE_DIR "/unittest/data/before_trace_scale.restart",
                      "Restart file holds 121 values for atom [0-9]+, which do not split into "
                      "the 29 of atom_style mca");
}

TEST(AtomVecMCA, FieldsMigrateWithAtomsAndReachGhosts)
{
  Lammps L;
  build_system(L);
  const auto before = snapshot(L);
  // move every atom half a box: with 2 ranks each atom changes owner
  L.cmds({"pair_style zero 1.1", "pair_coeff * *", "neighbor 0.1 bin",
          "displace_atoms all move 2 0 0 units box", "run 0 post no"});
  const auto after = snapshot(L);
  ASSERT_EQ(before.size(), after.size());
  for (const auto &[tag, va] : before) {
    const auto &vb = after.at(tag);
    for (int c = 3; c < NCOLS; ++c) EXPECT_EQ(va[c], vb[c]) << "atom " << tag << " column " << c;
  }
  // ghosts carry the border fields of the atom they image
  auto *a = L.lmp()->atom;
  MCAFields m(L.lmp());
  auto *avec = &m;
  ASSERT_GT(a->nghost, 0);
  for (int i = a->nlocal; i < a->nlocal + a->nghost; ++i) {
    const auto &ref = before.at((long) a->tag[i]);
    EXPECT_EQ(a->radius[i], ref[9]);
    EXPECT_EQ(a->rmass[i], ref[10]);
    EXPECT_EQ(avec->volume[i], ref[19]);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(avec->stress[i][k], ref[11 + k]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a->omega[i][k], ref[6 + k]);
  }
}

TEST(AtomVecMCA, DataFileWithMissingColumnsIsAnError)
{
  const auto file = temp_path("short.data");
  write_file(file,
             format("test\n\n1 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\n"
                    "Atoms # mca\n\n1 1 1.0 1.0 0.5 0.5 0.5\n"));
  Lammps L;
  L.cmd("atom_style mca");
  EXPECT_LAMMPS_ERROR(L, "read_data " + file, "Incorrect format in Atoms section of data file");
  if (rank() == 0) std::remove(file.c_str());
}

TEST(AtomVecMCA, DataFileWithBadValuesIsAnError)
{
  struct Case {
    const char *line, *message;
  };
  const Case cases[] = {
      {"1 1 -1.0 1.0 1.0 1 0 0 0 0.5 0.5 0.5", "Invalid diameter -1"},
      {"1 1 1.0 0.0 1.0 1 0 0 0 0.5 0.5 0.5", "Invalid mass 0"},
      {"1 1 1.0 1.0 -2 1 0 0 0 0.5 0.5 0.5", "Invalid volume -2"},
      {"1 1 1.0 1.0 1.0 0 0 0 0 0.5 0.5 0.5", "Invalid trace scale 0"},
      {"1 1 1.0 1.0 1.0 1 -0.1 0 0 0.5 0.5 0.5", "Invalid plastic strain -0.1"},
  };
  int n = 0;
  for (const auto &c : cases) {
    const auto file = temp_path("bad" + std::to_string(n++) + ".data");
    write_file(file,
               format("test\n\n1 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\n"
                      "Atoms # mca\n\n%s\n",
                      c.line));
    if (nranks() == 1) {    // error->one on the owning rank only: checked serially
      Lammps L;
      L.cmd("atom_style mca");
      EXPECT_LAMMPS_ERROR(L, "read_data " + file, c.message);
    }
    if (rank() == 0) std::remove(file.c_str());
  }
}
