// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// Bonds live with the elements (fix MCA/PAIRS): elements removed by delete_atoms (compress yes
// and no), retyped to a NULL material, evaporated or lost through a boundary leave surface
// elements with closed cells; partners seen through several periodic images; a pair longer than
// the ghost cutoff is an error that names it.
#include "mca_scenes.h"

#include "atom.h"
#include "compute.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "variable.h"

#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

double equal(Lammps &L, const std::string &expr)
{
  return L.lmp()->input->variable->compute_equal(expr);
}

constexpr double PLATE_CELLS = 12, HOLE_RADIUS = 3.5e-3;

// a periodic fcc plate (12 x 12 x 2 cells) stretched by 0.1% along x, with a cylindrical hole
// cut through it once bonded, relaxed with damping
void plate_with_hole(Lammps &L, const std::string &compress)
{
  const std::string cells = num(PLATE_CELLS);
  L.cmds({"units si",
          "atom_style mca",
          "boundary p p p",
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          "region box block 0 " + cells + " 0 " + cells + " 0 2",
          "create_box 1 box",
          "create_atoms 1 box",
          "set type 1 diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "pair_style mca",
          "pair_coeff * * " + material_file(2e11, 0.3) + " m",
          "fix nve all nve/sphere",
          "timestep 5e-8",
          "compute s all mca/atom sxx syy sxy nbond",
          "compute b all mca/bonds",
          "thermo_style custom step pe c_b[1]",
          "run 0 post no",
          "change_box all x scale 1.001 remap",
          "run 0 post no",
          "variable cx equal lx/2",
          "variable cy equal ly/2",
          "region hole cylinder z ${cx} ${cy} " + num(HOLE_RADIUS) + " INF INF units box",
          "delete_atoms region hole compress " + compress,
          "fix damp all viscous 2e-6",
          "run 3000 post no"});
}

struct EdgeStress {
  double far_sxx;        // mean sxx of the elements far from the hole
  double first_srr;      // mean |radial stress| of the first row around the hole
  double max_hoop;       // largest hoop stress of the first row
  double first_bonds;    // mean bond count of the first row
};

EdgeStress edge_stress(Lammps &L)
{
  auto *lmp = L.lmp();
  auto *s = lmp->modify->get_compute_by_id("s");
  s->compute_peratom();
  double **a = s->array_atom;
  const double cx = equal(L, "v_cx"), cy = equal(L, "v_cy");
  double sums[6] = {0, 0, 0, 0, 0, 0}, hoop = -1e300;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const double dx = lmp->atom->x[i][0] - cx, dy = lmp->atom->x[i][1] - cy;
    const double r = std::sqrt(dx * dx + dy * dy);
    if (r > 2 * HOLE_RADIUS) {
      sums[0] += a[i][0];
      sums[1] += 1;
    } else if (r < HOLE_RADIUS + 0.7 * ELEMENT_D) {
      const double srr = (a[i][0] * dx * dx + a[i][1] * dy * dy + 2 * a[i][2] * dx * dy) / (r * r);
      const double stt = (a[i][0] * dy * dy + a[i][1] * dx * dx - 2 * a[i][2] * dx * dy) / (r * r);
      sums[2] += std::fabs(srr);
      sums[3] += 1;
      sums[4] += a[i][3];
      hoop = std::max(hoop, stt);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 6, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &hoop, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return {sums[0] / sums[1], sums[2] / sums[3], hoop, sums[4] / sums[3]};
}

}    // namespace

// A hole cut into a stretched plate: the elements of its edge lose their bonds to the removed
// ones and get closed surface cells; relaxed, the edge is free of normal stress (within what the
// first row's cell average of the steep radial stress gives: Kirsch's sigma_rr at a quarter
// element from the edge is up to 0.27 of the remote stress) and carries the hoop stress
// concentration of a hole (Kirsch: 3). Both compress settings give the same plate.
TEST(Removal, HoleInAStressedPlateLeavesATractionFreeEdge)
{
  EdgeStress edge[2];
  double pe[2];
  const char *compress[2] = {"no", "yes"};
  for (int c = 0; c < 2; c++) {
    Lammps L;
    plate_with_hole(L, compress[c]);
    edge[c] = edge_stress(L);
    pe[c] = equal(L, "pe");
  }
  const EdgeStress &e = edge[0];
  EXPECT_GT(e.far_sxx, 1e8);
  EXPECT_LT(e.first_srr, 0.3 * e.far_sxx);
  EXPECT_GT(e.max_hoop, 2.5 * e.far_sxx);
  EXPECT_LT(e.first_bonds, 11.0);    // the first row lost bonds
  EXPECT_NEAR(edge[1].far_sxx, e.far_sxx, 1e-9 * e.far_sxx);
  EXPECT_NEAR(edge[1].first_srr, e.first_srr, 1e-9 * e.far_sxx);
  EXPECT_NEAR(edge[1].max_hoop, e.max_hoop, 1e-9 * e.far_sxx);
  EXPECT_NEAR(pe[1], pe[0], 1e-9 * pe[0]);
}

namespace {

// a periodic fcc block of two atom types, all of type 1 (type 2: NULL material), bonded
void null_ready_block(Lammps &L, const std::string &boundary = "p p p")
{
  L.cmds({"units si",
          "atom_style mca",
          "boundary " + boundary,
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          "region box block 0 4 0 4 0 4",
          "create_box 2 box",
          "create_atoms 1 box",
          "set type * diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "pair_style mca",
          "pair_coeff * * " + material_file(2e11, 0.3) + " m NULL",
          "fix nve all nve/sphere",
          "timestep 5e-8",
          "compute b all mca/bonds",
          "thermo_style custom step pe c_b[1]",
          "region corner block 0 1.5 0 1.5 0 1.5",
          "group corner region corner",
          "velocity all create 1e-3 4321 dist gaussian",
          "run 0 post no",
          "change_box all x scale 1.001 y scale 0.999 remap",
          "run 10 post no"});
}

}    // namespace

// Elements retyped to a NULL material stop interacting: the plate is that of the elements
// deleted, with the same bonds, cells and energy, and the retyped ones feel no force.
TEST(Removal, RetypedToNullIsLikeDeleted)
{
  double bonds[2], pe[2];
  for (int c = 0; c < 2; c++) {
    Lammps L;
    null_ready_block(L);
    L.cmd(c == 0 ? "set group corner type 2" : "delete_atoms group corner");
    L.cmds({"variable fabs atom abs(fx)+abs(fy)+abs(fz)", "compute fc corner reduce max v_fabs",
            "run 20 post no"});
    bonds[c] = equal(L, "c_b[1]");
    pe[c] = equal(L, "pe");
    if (c == 0) { EXPECT_EQ(equal(L, "c_fc"), 0.0); }
  }
  EXPECT_LT(bonds[0], 6.0 * 256);
  EXPECT_EQ(bonds[0], bonds[1]);
  EXPECT_NEAR(pe[0], pe[1], 1e-9 * std::fabs(pe[1]));
}

// fix evaporate removes elements during a run: their bonds go with them, the run goes on
TEST(Removal, EvaporatedElementsTakeTheirBondsAlong)
{
  Lammps L;
  null_ready_block(L);
  const double before = equal(L, "c_b[1]");
  L.cmds({"fix evaporate all evaporate 5 4 corner 4711", "run 21 post no"});
  const double removed = 256.0 - equal(L, "atoms");
  EXPECT_GE(removed, 12.0);
  // each removed element had 12 bonds, some of them with other removed ones
  const double after = equal(L, "c_b[1]");
  EXPECT_LT(after, before - 3.0 * removed);
  EXPECT_GE(after, before - 12.0 * removed);
}

// an element moved out through a fixed boundary is lost (thermo_modify lost ignore): its
// partners lose their bonds to it and the next run goes on
TEST(Removal, ElementLostThroughABoundary)
{
  Lammps L;
  null_ready_block(L, "p p f");
  L.cmds({"thermo_modify lost ignore", "compute nb all mca/atom nbond",
          "variable lonely atom c_nb*(id==1)", "compute nb1 all reduce sum v_lonely",
          "run 0 post no"});
  const double bonds = equal(L, "c_b[1]"), lost = equal(L, "c_nb1");
  EXPECT_GT(lost, 0.0);
  L.cmds({"group one id 1", "displace_atoms one move 0 0 -1 units box", "run 10 post no"});
  EXPECT_EQ(equal(L, "atoms"), 255.0);
  EXPECT_EQ(equal(L, "c_b[1]"), bonds - lost);
}

// a pair stretched beyond the ghost atoms of its rank is an error that names it and the
// communication cutoff it needs (on one rank every partner is at hand)
TEST(Removal, PairBeyondTheGhostsIsAnError)
{
  if (nranks() != 2) GTEST_SKIP() << "needs two ranks";
  Lammps L;
  // two sub-domains along x, 2 cells each: an element of the middle of one moved to the middle
  // of the other is no ghost of its partners' rank, nor they of its
  L.cmd("processors 2 1 1");
  null_ready_block(L);
  L.cmds({"region middle block 0.9 1.1 -0.1 0.1 -0.1 0.1", "group moved region middle",
          "displace_atoms moved move 2 0 0"});
  EXPECT_LAMMPS_ERROR(L, "run 0 post no",
                      "pair of elements [0-9]+ and [0-9]+ reaches beyond the ghost atoms.*"
                      "displace_atoms.*comm_modify cutoff");
}

// In a periodic box one fcc cell wide every partner is one of 4 atoms, seen through several
// images: each bond keeps its own image across reneighborings, so that the box moves as one
// cell of a box two cells wide does (the same motion per atom).
TEST(Removal, PeriodicBoxOneCellWideAcrossReneighborings)
{
  const double a = std::sqrt(2.0) * ELEMENT_D;
  double pe_per_atom[2];
  for (int c = 0; c < 2; c++) {
    const std::string n = c == 0 ? "1" : "2";
    Lammps L;
    L.cmds({"units si",
            "atom_style mca",
            "boundary p p p",
            "lattice fcc " + num(a),
            "region box block 0 " + n + " 0 " + n + " 0 " + n,
            "create_box 1 box",
            "create_atoms 1 box",
            "set type 1 diameter " + num(ELEMENT_D),
            "comm_modify vel yes",
            "neighbor 1e-5 bin",
            "neigh_modify every 1 delay 0 check no",
            "pair_style mca",
            "pair_coeff * * " + material_file(2e11, 0.3) + " m",
            "fix nve all nve/sphere",
            "timestep 5e-8",
            "variable k equal 2*PI/" + num(a),
            "variable vx atom 0.5*sin(v_k*y)",
            "variable vy atom 0.3*cos(v_k*z)",
            "variable vz atom 0.2*sin(v_k*x)",
            "velocity all set v_vx v_vy v_vz",
            "run 100 post no"});
    pe_per_atom[c] = equal(L, "pe") / equal(L, "atoms");
  }
  EXPECT_GT(pe_per_atom[1], 0.0);
  EXPECT_NEAR(pe_per_atom[0], pe_per_atom[1], 1e-9 * pe_per_atom[1]);
}

// write_data right after delete_atoms compress yes would pair the records with the wrong atoms:
// it is an error until a run has let the records follow the new IDs
TEST(Removal, WriteDataAfterRenumberingNeedsARun)
{
  Lammps L;
  null_ready_block(L);
  const auto file = temp_path("renumbered.data");
  L.cmd("delete_atoms group corner compress yes");
  EXPECT_LAMMPS_ERROR(L, "write_data " + file, "new IDs .* give 'run 0' before write_data");
  L.cmds({"run 0 post no", "write_data " + file});
  if (rank() == 0) std::remove(file.c_str());
}
