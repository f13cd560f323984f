// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// Cells and bonds through LAMMPS: periodic boxes one cell wide, elements added next to a bonded
// body, cells that cannot be built, a pair_style given again, hardening tables, and the
// principal stresses of compute mca/atom.
#include "mca_scenes.h"

#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "variable.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

using namespace mca_test;

namespace {

double equal(Lammps &L, const std::string &expr)
{
  return L.lmp()->input->variable->compute_equal(expr);
}

}    // namespace

TEST(Cells, PeriodicBoxOneUnitCellWide)
{
  // a 1x1x1 fcc box: each element sees 4 images of each of the 3 others; every image is a face
  // of its own, so the fabric is exact and the cells fill the box
  Lammps L;
  build_scene(L, {"fcc", "", 1, 1, 1}, 0.3);
  L.cmds({"compute vsum all reduce sum c_mca[9]", "run 0 post no"});
  EXPECT_LT(equal(L, "c_resid"), 1e-12);
  EXPECT_NEAR(equal(L, "c_vsum") / equal(L, "vol"), 1.0, 1e-12);
  EXPECT_NEAR(equal(L, "c_mean[8]"), 12.0, 1e-12);    // bonds per element
  EXPECT_EQ(equal(L, "c_mean[7]"), 0.0);
}

TEST(Cells, ElementsAddedBetweenRunsBondWithTheirOwnFaces)
{
  // A simple cubic block bonded in a first run; then a layer of new elements on its top. The
  // old elements have no face table any more: the bonds to the new ones take the new cells'
  // faces (d^2), so the former top layer, interior now, has the exact fabric again.
  Lammps L;
  const auto file = material_file(2e11, 0.3);
  L.cmds({"units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary f f f",
          "lattice sc " + num(ELEMENT_D),
          "region box block -1 5 -1 5 -1 6",
          "create_box 1 box",
          "region body block 0 3.5 0 3.5 0 3.5",
          "create_atoms 1 region body",
          "set type 1 diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "pair_style mca",
          "pair_coeff * * " + file + " m",
          "fix nve all nve/sphere",
          "timestep 1e-8",
          "compute mca all mca/atom resid nbond",
          "compute bonds all mca/bonds",
          "thermo_style custom step c_bonds[1]",
          "run 0 post no"});
  EXPECT_EQ(equal(L, "c_bonds[1]"), 3 * 3 * 4 * 4.0);
  L.cmds({"region layer block 0 3.5 0 3.5 3.5 4.5", "create_atoms 1 region layer",
          "set type 1 diameter " + num(ELEMENT_D), "group old region body",
          "region inner block 0.5 2.5 0.5 2.5 2.5 3.5", "group formertop region inner",
          "compute resid formertop reduce max c_mca[1]", "compute nb formertop reduce min c_mca[2]",
          "run 0 post no"});
  EXPECT_EQ(equal(L, "c_bonds[1]"), 3 * 3 * 4 * 4.0 + 2 * 3 * 4 + 4 * 4);
  EXPECT_EQ(equal(L, "c_nb"), 6.0);
  EXPECT_LT(equal(L, "c_resid"), 1e-12);
}

TEST(Cells, ACellThatCannotBeBuiltIsAnError)
{
  // a small element deep inside a large one; one rank stops (error->one), which a test on
  // several ranks cannot catch
  if (nranks() > 1) GTEST_SKIP() << "serial only";
  Lammps L;
  const auto file = material_file(2e11, 0.3);
  L.cmds({"units si", "atom_style mca", "boundary f f f",
          "region box block -0.01 0.01 -0.01 "
          "0.01 -0.01 0.01",
          "create_box 1 box", "create_atoms 1 single 0 0 0", "create_atoms 1 single 2e-4 0 0",
          "set atom 1 diameter 1e-3", "set atom 2 diameter 1e-2", "comm_modify vel yes",
          "neighbor 1e-3 bin", "pair_style mca", "pair_coeff * * " + file + " m",
          "fix nve all nve/sphere", "timestep 1e-9"});
  EXPECT_LAMMPS_ERROR(L, "run 0 post no", "element 1 .* has no valid cell: its partners cut");
}

// Two elements that overlap, with a small one between them whose radical planes cut their
// common face away: the pair is not bonded, and the log says so and names it.
TEST(Cells, PairsWithoutACommonFaceAreNamedInTheLog)
{
  Lammps L;
  const auto file = material_file(2e11, 0.3);
  const auto log = temp_path("faceless.log");
  L.cmds({"units si",
          "atom_style mca",
          "boundary f f f",
          "region box block -0.01 0.01 -0.01 0.01 -0.01 0.01",
          "create_box 1 box",
          "create_atoms 1 single 0 0 0",
          "create_atoms 1 single 0.99e-3 0 0",
          "create_atoms 1 single 0.495e-3 0 0",
          "set atom 1*2 diameter 1e-3",
          "set atom 3 diameter 2e-4",
          "comm_modify vel yes",
          "neighbor 1e-4 bin",
          "pair_style mca",
          "pair_coeff * * " + file + " m",
          "fix nve all nve/sphere",
          "timestep 1e-9",
          "compute b all mca/bonds",
          "thermo_style custom step c_b[1]",
          "log " + log,
          "run 0 post no",
          "log none"});
  EXPECT_EQ(equal(L, "c_b[1]"), 2.0);    // each big element with the small one
  if (rank() == 0) {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text,
                ::testing::ContainsRegex("pair mca: 1 pairs within the tolerance share no "
                                         "cell face .* 1 of them overlap \\(e.g. "
                                         "elements 1 and 2\\)"));
  }
}

TEST(PairMCASettings, GivenAgainTheStyleStartsFromItsDefaults)
{
  Lammps L;
  build_scene(L, {"fcc", "", 2, 2, 2}, 0.3, "tolerance 0.5 store/local BRK 10 id1 id2");
  EXPECT_NE(L.lmp()->modify->get_fix_by_id("BRK"), nullptr);
  EXPECT_LAMMPS_ERROR(L, "run 0 post no", "tolerance 0.5 times the largest diameter .* exceeds");
  // without its keywords: tolerance 0.01 again, and the store/local fix it made is gone
  L.cmd("pair_style mca");
  EXPECT_EQ(L.lmp()->modify->get_fix_by_id("BRK"), nullptr);
  L.cmds({"pair_coeff * * " + material_file(2e11, 0.3) + " m", "run 0 post no"});
  EXPECT_NEAR(equal(L, "c_mean[8]"), 12.0, 1e-12);
  // a STORE/LOCAL fix of the user's own is left alone
  L.cmds({"fix MINE all STORE/LOCAL 10 2", "pair_style mca store/local MINE 10 id1 id2",
          "pair_style mca"});
  EXPECT_NE(L.lmp()->modify->get_fix_by_id("MINE"), nullptr);
}

TEST(PairMCAMaterials, HardeningTableIsReadWithTheFile)
{
  // the table is read on rank 0 and sent with the material file: every rank parses the same
  const std::string table = temp_path("hardening_table.txt");
  write_file(table, "# strain stress\n0 2e8\n0.01 3e8\n");
  const std::string file = temp_path("table_material.mca");
  write_file(file,
             "# UNITS: si\nmaterial m\n density 7800\n E 2e11\n nu 0.3\n"
             " hardening table " +
                 table.substr(table.find_last_of('/') + 1) + "\n");
  Lammps L;
  build_scene(L, {"fcc", "", 2, 2, 2}, 0.3);
  L.cmds({"pair_coeff * * " + file + " m", "run 0 post no"});
  const std::string missing = temp_path("missing_table.mca");
  write_file(missing,
             "# UNITS: si\nmaterial m\n density 7800\n E 2e11\n nu 0.3\n"
             " hardening table no_such_table.txt\n");
  EXPECT_LAMMPS_ERROR(L, "pair_coeff * * " + missing + " m", "cannot open hardening table");
}

TEST(ComputeMCAAtom, PrincipalStressesOfAStretchedBlock)
{
  // uniaxial strain along y: s1 = syy along y, s2 = s3 = the lateral stresses
  Lammps L;
  build_scene(L, {"fcc", "", 3, 3, 3}, 0.3);
  L.cmds({"run 0 post no", "change_box all y scale 1.001 remap",
          "compute pr all mca/atom s1 s2 s3 n1x n1y n1z",
          "compute prmean all reduce ave c_pr[1] c_pr[2] c_pr[3] c_pr[4] c_pr[5] c_pr[6]",
          "thermo_style custom step c_prmean[1] c_mean[2]", "run 0 post no"});
  const double syy = equal(L, "c_mean[2]"), sxx = equal(L, "c_mean[1]");
  ASSERT_GT(syy, 0.0);
  EXPECT_NEAR(equal(L, "c_prmean[1]"), syy, 1e-9 * syy);
  EXPECT_NEAR(equal(L, "c_prmean[2]"), sxx, 1e-9 * syy);
  EXPECT_NEAR(equal(L, "c_prmean[3]"), sxx, 1e-9 * syy);
  EXPECT_NEAR(equal(L, "c_prmean[4]"), 0.0, 1e-9);
  EXPECT_NEAR(equal(L, "c_prmean[5]"), 1.0, 1e-9);
  EXPECT_NEAR(equal(L, "c_prmean[6]"), 0.0, 1e-9);
}

// The cells are exact at any element size, from micrometre grains to metre blocks in si: the
// cell geometry works in the element's own length unit, not against voro++'s absolute
// tolerance in absolute coordinates.
TEST(Cells, ExactAtEveryElementSize)
{
  const std::pair<const char *, double> lattices[] = {
      {"sc", 1.0}, {"fcc", std::sqrt(2.0)}, {"hcp", 1.0}};
  for (double d : {1e-6, 5e-6, 1e-3, 1.0})
    for (const auto &lattice : lattices) {
      Lammps L;
      const std::string file = material_file(2e11, 0.3);
      L.cmds({"units si", "atom_style mca", "boundary p p p",
              std::string("lattice ") + lattice.first + " " + num(lattice.second * d),
              "region box block 0 3 0 3 0 3", "create_box 1 box", "create_atoms 1 box",
              "set type 1 diameter " + num(d), "comm_modify vel yes",
              "neighbor " + num(1e-2 * d) + " bin", "pair_style mca",
              "pair_coeff * * " + file + " m", "fix 1 all nve/sphere", "timestep 1e-12",
              "compute c all mca/atom resid vol", "compute r all reduce max c_c[1]",
              "compute v all reduce sum c_c[2]", "thermo_style custom step c_r c_v",
              "run 0 post no"});
      EXPECT_LT(equal(L, "c_r"), 1e-12) << lattice.first << " d = " << d;
      EXPECT_NEAR(equal(L, "c_v") / equal(L, "vol"), 1.0, 1e-12) << lattice.first << " d = " << d;
    }
}
