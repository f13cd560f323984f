// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// pair_style mca/omp: one thread is the serial style bit for bit; two threads give the serial
// trajectory to round-off, with the same bond events, energy, virial and broken-bond records,
// alone and on several MPI ranks (ranks x threads); the omp suffix selects it, and it needs
// package omp as every OPENMP style does.
#include "mca_scenes.h"

#include "fix.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "variable.h"

#include <cmath>

using namespace mca_test;

namespace {

struct BlockRun {
  std::map<long, std::vector<double>> state;
  std::vector<double> globals;    // bonds (intact, broken, contacts), pe, pressure components
};

// the block of perturbed_block() with pair_style mca (threads 0), or mca/omp on that many
// threads; pair_settings: keywords of the pair style
void block(Lammps &L, int threads, const std::string &material, const std::string &newton = "on",
           const std::string &pair_settings = "")
{
  std::vector<std::string> before;
  if (threads > 0) before.push_back("package omp " + std::to_string(threads));
  perturbed_block(L, newton, material, before,
                  std::string(threads > 0 ? "mca/omp" : "mca") + pair_settings);
}

BlockRun run_block(MPI_Comm comm, int threads, const std::string &material, int steps,
                   const std::string &newton = "on")
{
  Lammps L(true, comm);
  block(L, threads, material, newton);
  L.cmds({"compute b all mca/bonds", "compute pea all pe/atom", "compute pes all reduce sum c_pea",
          "compute sa all stress/atom NULL", "compute ss all reduce sum c_sa[1] c_sa[2] c_sa[4]",
          "thermo_style custom step pe press pxx pxy c_b[1] c_b[2] c_b[3] c_pes c_ss[1] c_ss[2] "
          "c_ss[3]",
          "run " + std::to_string(steps) + " post no"});
  BlockRun run;
  run.state = trajectory_state(L.lmp());
  for (const char *v :
       {"c_b[1]", "c_b[2]", "c_b[3]", "pe", "pxx", "pxy", "c_pes", "c_ss[1]", "c_ss[2]", "c_ss[3]"})
    run.globals.push_back(L.lmp()->input->variable->compute_equal(v));
  return run;
}

// the bond counts exactly, energies and virials to rtol of their magnitude
void expect_same_globals(const BlockRun &a, const BlockRun &b, double rtol, const std::string &what)
{
  ASSERT_EQ(a.globals.size(), b.globals.size());
  for (int k = 0; k < 3; k++) EXPECT_EQ(a.globals[k], b.globals[k]) << what << ": bond count " << k;
  for (size_t k = 3; k < a.globals.size(); k++)
    EXPECT_NEAR(a.globals[k], b.globals[k], rtol * std::fabs(a.globals[k]) + 1e-300)
        << what << ": global " << k;
}

}    // namespace

TEST(PairMCAOMP, OneThreadIsTheSerialStyleBitForBit)
{
  for (const char *material : {"m", "f", "g"}) {
    const BlockRun serial = run_block(MPI_COMM_WORLD, 0, material, 100);
    const BlockRun threaded = run_block(MPI_COMM_WORLD, 1, material, 100);
    expect_same_trajectory(serial.state, threaded.state, 0.0, std::string("1 thread, ") + material);
    expect_same_globals(serial, threaded, 0.0, std::string("1 thread, ") + material);
  }
}

TEST(PairMCAOMP, TwoThreadsGiveTheSerialTrajectory)
{
  // elastic, elastic-plastic, fracture with contacts and welding, and with softening bonds; on
  // this test's ranks
  for (const char *material : {"m", "p", "f", "g"}) {
    const BlockRun serial = run_block(MPI_COMM_SELF, 0, material, 200);
    if (std::string(material) == "f") {
      EXPECT_GT(serial.globals[1], 10.0);    // bonds broke
      EXPECT_GT(serial.globals[2], 0.0);     // and some are contacts
    }
    const BlockRun threaded = run_block(MPI_COMM_WORLD, 2, material, 200);
    const std::string what =
        std::string("2 threads x ") + std::to_string(nranks()) + " ranks, material " + material;
    expect_same_trajectory(serial.state, threaded.state, 1e-9, what);
    expect_same_globals(serial, threaded, 1e-9, what);
  }
}

TEST(PairMCAOMP, NewtonOffWithThreadsGivesTheSerialTrajectory)
{
  const BlockRun serial = run_block(MPI_COMM_SELF, 0, "f", 200);
  const BlockRun off = run_block(MPI_COMM_WORLD, 2, "f", 200, "off");
  expect_same_trajectory(serial.state, off.state, 1e-9, "2 threads, newton off");
  expect_same_globals(serial, off, 1e-9, "2 threads, newton off");
}

TEST(PairMCAOMP, BrokenBondRowsComeInTheSerialOrder)
{
  // the rows of the bonds broken over 100 steps, as pair_style store/local records them
  auto rows = [](int threads) {
    Lammps L(true, MPI_COMM_SELF);
    block(L, threads, "f", "on", " store/local brk 100 id1 id2 time sigma");
    L.cmds({"run 200 post no"});
    const LAMMPS_NS::Fix *fix = L.lmp()->modify->get_fix_by_id("brk");
    std::vector<double> values;
    for (int r = 0; r < fix->size_local_rows; r++)
      for (int c = 0; c < 4; c++) values.push_back(fix->array_local[r][c]);
    return values;
  };
  const auto serial = rows(0), threaded = rows(2);
  ASSERT_GT(serial.size(), 40u);
  ASSERT_EQ(serial.size(), threaded.size());
  for (size_t k = 0; k < serial.size(); k++)
    if (k % 4 == 3)
      EXPECT_NEAR(serial[k], threaded[k], 1e-9 * std::fabs(serial[k])) << "row " << k / 4;
    else
      EXPECT_EQ(serial[k], threaded[k]) << "row " << k / 4 << " column " << k % 4;
}

TEST(PairMCAOMP, SuffixSelectsTheThreadedStyle)
{
  Lammps L;
  perturbed_block(L, "on", "m", {"package omp 2", "suffix omp"});
  EXPECT_STREQ(L.lmp()->force->pair_style, "mca/omp");
}

TEST(PairMCAOMP, NeedsPackageOmp)
{
  Lammps L;
  L.cmds({"units si", "atom_style mca", "region box block 0 1 0 1 0 1", "create_box 1 box"});
  EXPECT_LAMMPS_ERROR(L, "pair_style mca/omp", "package omp");
}
