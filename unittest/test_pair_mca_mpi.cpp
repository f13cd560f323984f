// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// pair_style mca in parallel: 1, 2 and 4 ranks give the trajectory of a serial run, newton off
// gives that of newton on, and a restart mid-run continues the run.
#include "mca_scenes.h"

#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

using namespace mca_test;

namespace {

std::map<long, std::vector<double>> run_block(MPI_Comm comm, const std::string &newton, int steps,
                                              const std::string &material = "m",
                                              std::vector<double> *bond_counts = nullptr)
{
  Lammps L(true, comm);
  perturbed_block(L, newton, material);
  L.cmds({"compute b all mca/bonds", "thermo_style custom step c_b[1] c_b[2] c_b[3]",
          "run " + std::to_string(steps) + " post no"});
  if (bond_counts)
    for (const char *c : {"c_b[1]", "c_b[2]", "c_b[3]"})
      bond_counts->push_back(L.lmp()->input->variable->compute_equal(c));
  return trajectory_state(L.lmp());
}

}    // namespace

TEST(PairMCAParallel, RanksGiveTheSerialTrajectory)
{
  const auto serial = run_block(MPI_COMM_SELF, "on", 200);
  const auto parallel = run_block(MPI_COMM_WORLD, "on", 200);
  expect_same_trajectory(serial, parallel, 1e-9, std::to_string(nranks()) + " ranks vs serial");
  // the run is not trivial: the body moved and carries forces
  double fmax = 0;
  for (const auto &[tag, v] : serial) fmax = std::max(fmax, std::fabs(v[9]));
  EXPECT_GT(fmax, 0.0);
}

TEST(PairMCAParallel, NewtonOffGivesNewtonOn)
{
  const auto on = run_block(MPI_COMM_WORLD, "on", 200);
  const auto off = run_block(MPI_COMM_WORLD, "off", 200);
  expect_same_trajectory(on, off, 1e-9, "newton off vs on");
}

// The fabric-corrected stress (compute mca/atom cxx ... cyz) of the perturbed block after a
// run: per component the sum and the sum of squares over the elements
static std::vector<double> corrected_stress_sums(MPI_Comm comm, const std::string &newton)
{
  Lammps L(true, comm);
  perturbed_block(L, newton);
  L.cmds({"run 100 post no", "compute c all mca/atom cxx cyy czz cxy cxz cyz"});
  std::string thermo = "thermo_style custom step";
  for (int k = 1; k <= 6; k++) {
    const std::string n = std::to_string(k), c = "c_c[" + n + "]";
    L.cmds({"variable sq" + n + " atom " + c + "^2",
            "compute s" + n + " all reduce sum " + c + " v_sq" + n});
    thermo += " c_s" + n + "[1] c_s" + n + "[2]";
  }
  L.cmds({thermo, "run 0 post no"});
  std::vector<double> sums;
  for (int k = 1; k <= 6; k++)
    for (int m = 1; m <= 2; m++)
      sums.push_back(L.lmp()->input->variable->compute_equal("c_s" + std::to_string(k) + "[" +
                                                             std::to_string(m) + "]"));
  return sums;
}

TEST(PairMCAParallel, FabricCorrectedStressOnRanksAndWithNewtonOffIsTheSerialOne)
{
  const auto serial = corrected_stress_sums(MPI_COMM_SELF, "on");
  const auto parallel = corrected_stress_sums(MPI_COMM_WORLD, "on");
  const auto off = corrected_stress_sums(MPI_COMM_WORLD, "off");
  EXPECT_GT(serial[1], 0.0);    // the block is stressed
  // the sums to round-off: of a component against the root of its sum of squares
  for (size_t k = 0; k < serial.size(); k += 2) {
    const double sum_tolerance = 1e-7 * std::sqrt(serial[k + 1]),
                 squares_tolerance = 1e-7 * serial[k + 1];
    EXPECT_NEAR(parallel[k], serial[k], sum_tolerance) << "component " << k / 2;
    EXPECT_NEAR(off[k], serial[k], sum_tolerance) << "component " << k / 2;
    EXPECT_NEAR(parallel[k + 1], serial[k + 1], squares_tolerance) << "component " << k / 2;
    EXPECT_NEAR(off[k + 1], serial[k + 1], squares_tolerance) << "component " << k / 2;
  }
}

// The conforming cube of unittest/data (irregular faces) with its face cells balanced
// (pair_style mca surface_balance yes), set moving: the trajectory after 100 steps
static std::map<long, std::vector<double>> run_balanced_cube(MPI_Comm comm,
                                                             const std::string &newton)
{
  const std::string material = material_file(2e11, 0.35, "balanced_cube");
  Lammps L(true, comm);
  L.cmds({"units si", "newton " + newton, "atom_style mca", "atom_modify map array",
          "boundary f f f", "comm_modify vel yes",
          "read_data " MCA_SOURCE_DIR "/unittest/data/conforming_cube.data", "neighbor 1e-3 bin",
          "pair_style mca tolerance 0.66 surface_balance yes", "pair_coeff * * " + material + " m",
          "fix nve all nve/sphere", "timestep 2e-8", "variable vx atom 0.5*sin(3000*y)",
          "variable vy atom 0.3*cos(2000*x)", "variable vz atom 0.2*sin(1000*(x+y))",
          "velocity all set v_vx v_vy v_vz", "run 100 post no"});
  return trajectory_state(L.lmp());
}

TEST(PairMCAParallel, BalancedFaceCellsOnRanksAndWithNewtonOffGiveTheSerialTrajectory)
{
  const auto serial = run_balanced_cube(MPI_COMM_SELF, "on");
  expect_same_trajectory(serial, run_balanced_cube(MPI_COMM_WORLD, "on"), 1e-9,
                         std::to_string(nranks()) + " ranks vs serial");
  expect_same_trajectory(serial, run_balanced_cube(MPI_COMM_WORLD, "off"), 1e-9,
                         "newton off vs on");
}

TEST(PairMCAParallel, RestartContinuesTheRun)
{
  const auto file = temp_path("mid.restart");
  std::map<long, std::vector<double>> straight, restarted;
  {
    Lammps L;
    perturbed_block(L, "on");
    L.cmd("run 100 post no");
    L.cmd("write_restart " + file);
    L.cmd("run 100 post no");
    straight = trajectory_state(L.lmp());
  }
  {
    Lammps L;
    L.cmds({"read_restart " + file, "neighbor 1e-5 bin", "pair_style mca",
            "pair_coeff * * " + block_material() + " m", "fix nve all nve/sphere",
            "run 100 post no"});
    restarted = trajectory_state(L.lmp());
  }
  expect_same_trajectory(straight, restarted, 1e-9, "restarted vs straight run");
  if (rank() == 0) std::remove(file.c_str());
}

TEST(PairMCAParallel, PlasticFlowOnRanksGivesTheSerialTrajectory)
{
  const auto serial = run_block(MPI_COMM_SELF, "on", 200, "p");
  const auto parallel = run_block(MPI_COMM_WORLD, "on", 200, "p");
  expect_same_trajectory(serial, parallel, 1e-9, "plastic, ranks vs serial");
  const auto off = run_block(MPI_COMM_WORLD, "off", 200, "p");
  expect_same_trajectory(serial, off, 1e-9, "plastic, newton off vs serial");
}

TEST(PairMCAParallel, RestartInPlasticFlowContinuesTheRun)
{
  const auto file = temp_path("plastic.restart");
  std::map<long, std::vector<double>> straight, restarted;
  double epl_straight = 0, epl_restarted = 0;
  {
    Lammps L;
    perturbed_block(L, "on", "p");
    L.cmds({"compute e all mca/atom epl", "compute es all reduce sum c_e",
            "thermo_style custom step c_es", "run 100 post no", "write_restart " + file,
            "run 100 post no"});
    straight = trajectory_state(L.lmp());
    epl_straight = L.lmp()->input->variable->compute_equal("c_es");
  }
  ASSERT_GT(epl_straight, 0.0);    // the block flowed
  {
    Lammps L;
    L.cmds({"read_restart " + file, "neighbor 1e-5 bin", "pair_style mca",
            "pair_coeff * * " + block_material() + " p", "fix nve all nve/sphere",
            "compute e all mca/atom epl", "compute es all reduce sum c_e",
            "thermo_style custom step c_es", "run 100 post no"});
    restarted = trajectory_state(L.lmp());
    epl_restarted = L.lmp()->input->variable->compute_equal("c_es");
  }
  expect_same_trajectory(straight, restarted, 1e-9, "plastic, restarted vs straight run");
  EXPECT_NEAR(epl_restarted, epl_straight, 1e-9 * epl_straight);
  if (rank() == 0) std::remove(file.c_str());
}

TEST(PairMCAParallel, FractureAndContactsOnRanksGiveTheSerialTrajectory)
{
  // f: bonds break at their strength; g: they soften (a fracture energy)
  for (const char *material : {"f", "g"}) {
    const std::string what = std::string("fracture ") + material;
    std::vector<double> counts_serial, counts_parallel, counts_off;
    const auto serial = run_block(MPI_COMM_SELF, "on", 200, material, &counts_serial);
    if (std::string(material) == "f") {
      // the run breaks bonds, and some broken bonds are contacts
      EXPECT_GT(counts_serial[1], 10.0);
      EXPECT_GT(counts_serial[2], 0.0);
    }
    const auto parallel = run_block(MPI_COMM_WORLD, "on", 200, material, &counts_parallel);
    expect_same_trajectory(serial, parallel, 1e-9, what + ", ranks vs serial");
    EXPECT_EQ(counts_parallel, counts_serial) << what;
    const auto off = run_block(MPI_COMM_WORLD, "off", 200, material, &counts_off);
    expect_same_trajectory(serial, off, 1e-9, what + ", newton off vs serial");
    EXPECT_EQ(counts_off, counts_serial) << what;
  }
}

TEST(PairMCAParallel, RestartWithBrokenBondsAndContactsContinuesTheRun)
{
  // bond states, contact distances and rate-and-state variables go through the restart file
  const auto file = temp_path("fracture.restart");
  std::map<long, std::vector<double>> straight, restarted;
  std::vector<double> counts_straight, counts_restarted;
  // and so do the cohesive laws of softening bonds (material g)
  const std::vector<std::string> output = {
      "compute b all mca/bonds", "compute d all mca/atom damage nsoft",
      "compute ds all reduce sum c_d[1]", "compute ns all reduce sum c_d[2]",
      "thermo_style custom step c_b[1] c_b[2] c_b[3] c_ds c_ns"};
  auto counts = [](Lammps &L) {
    std::vector<double> c;
    for (const char *v : {"c_b[1]", "c_b[2]", "c_b[3]", "c_ds", "c_ns"})
      c.push_back(L.lmp()->input->variable->compute_equal(v));
    return c;
  };
  for (const char *material : {"f", "g"}) {
    const std::string what = std::string("fracture ") + material;
    {
      Lammps L;
      perturbed_block(L, "on", material);
      L.cmds(output);
      L.cmds({"run 100 post no", "write_restart " + file, "run 100 post no"});
      straight = trajectory_state(L.lmp());
      counts_straight = counts(L);
    }
    if (std::string(material) == "f") {
      ASSERT_GT(counts_straight[1], 0.0);
    } else {
      ASSERT_GT(counts_straight[4], 0.0);    // bonds soften
    }
    {
      Lammps L;
      L.cmds({"read_restart " + file, "neighbor 1e-5 bin", "pair_style mca",
              "pair_coeff * * " + block_material() + " " + material, "fix nve all nve/sphere"});
      L.cmds(output);
      L.cmd("run 100 post no");
      restarted = trajectory_state(L.lmp());
      counts_restarted = counts(L);
    }
    expect_same_trajectory(straight, restarted, 1e-9, what + ", restarted vs straight run");
    EXPECT_EQ(counts_restarted, counts_straight) << what;
  }
  if (rank() == 0) std::remove(file.c_str());
}

// write_data keeps the pair records (section "MCA Pairs"): a run continued from the data file
// follows the uninterrupted one, with the same bonds, broken bonds and contacts, on any number of
// ranks (written on all ranks, read back on all ranks)
TEST(PairMCAParallel, DataFileWithPairRecordsContinuesTheRun)
{
  const auto file = temp_path("fracture.data");
  std::map<long, std::vector<double>> straight, continued;
  std::vector<double> counts_straight, counts_continued;
  auto counts = [](Lammps &L) {
    std::vector<double> c;
    for (const char *v : {"c_b[1]", "c_b[3]", "c_ns"})
      c.push_back(L.lmp()->input->variable->compute_equal(v));
    return c;
  };
  const std::vector<std::string> output = {
      "compute b all mca/bonds", "compute s all mca/atom nsoft", "compute ns all reduce sum c_s",
      "thermo_style custom step c_b[1] c_b[2] c_b[3] c_ns"};
  // g: softening bonds, whose cohesive laws go through the file too
  for (const char *material : {"f", "g"}) {
    const std::string what = std::string("continued from a data file vs straight, ") + material;
    {
      Lammps L;
      perturbed_block(L, "on", material);
      L.cmds(output);
      L.cmds({"run 100 post no", "write_data " + file, "run 100 post no"});
      straight = trajectory_state(L.lmp());
      counts_straight = counts(L);
    }
    {
      Lammps L;
      L.cmds({"units si", "atom_style mca",
              "read_data " + file + " fix MCA_PAIRS \"mca pairs\" \"MCA Pairs\"",
              "comm_modify vel yes", "neighbor 1e-5 bin", "pair_style mca",
              "pair_coeff * * " + block_material() + " " + material, "fix nve all nve/sphere",
              "timestep 2e-8"});
      L.cmds(output);
      L.cmd("run 100 post no");
      continued = trajectory_state(L.lmp());
      counts_continued = counts(L);
    }
    ASSERT_GT(counts_straight[1], 0.0);    // contacts went through the file too
    if (std::string(material) == "g") {
      ASSERT_GT(counts_straight[2], 0.0);    // and softening bonds
    }
    expect_same_trajectory(straight, continued, 1e-9, what);
    EXPECT_EQ(counts_continued, counts_straight) << what;
  }
  if (rank() == 0) std::remove(file.c_str());
}

// A scene without contacts keeps the values its bonds read (H_BOND_SIZE per record, fix
// MCA/PAIRS; the block's free faces would give its surface bonds offsets, which take all
// values: surface_offset no); when the next run can break bonds, the records widen to H_SIZE, in
// memory, from a restart file and from a data file, and the run goes on as if they had been wide
// throughout (contact yes keeps them so).
TEST(PairMCAParallel, BondsOfAnElasticRunCarryOnIntoFracture)
{
  const auto restart = temp_path("narrow.restart"), data = temp_path("narrow.data");
  const std::string fracture = "pair_coeff * * " + block_material() + " f";
  const std::string style = "pair_style mca surface_offset no";
  const std::vector<std::string> output = {"compute b all mca/bonds",
                                           "thermo_style custom step c_b[1] c_b[2] c_b[3]"};
  auto broken = [](Lammps &L) {
    return L.lmp()->input->variable->compute_equal("c_b[3]");
  };
  std::map<long, std::vector<double>> wide, widened;
  double broken_wide = 0;
  {
    Lammps L;
    perturbed_block(L, "on", "m", {}, "mca contact yes surface_offset no");
    L.cmds(output);
    L.cmd("run 100 post no");
    L.cmds({fracture, "run 100 post no"});
    wide = trajectory_state(L.lmp());
    broken_wide = broken(L);
  }
  ASSERT_GT(broken_wide, 0.0);
  {
    Lammps L;
    perturbed_block(L, "on", "m", {}, "mca surface_offset no");
    L.cmds(output);
    L.cmd("run 100 post no");
    L.cmds({"write_restart " + restart, "write_data " + data, fracture, "run 100 post no"});
    widened = trajectory_state(L.lmp());
    EXPECT_EQ(broken(L), broken_wide);
  }
  expect_same_trajectory(wide, widened, 1e-9, "records widened in memory vs wide throughout");
  {
    Lammps L;
    L.cmds({"read_restart " + restart, "neighbor 1e-5 bin", style, fracture,
            "fix nve all nve/sphere"});
    L.cmds(output);
    L.cmd("run 100 post no");
    expect_same_trajectory(wide, trajectory_state(L.lmp()), 1e-9,
                           "from the narrow records' restart file vs wide throughout");
    EXPECT_EQ(broken(L), broken_wide);
  }
  {
    Lammps L;
    L.cmds({"units si", "atom_style mca",
            "read_data " + data + " fix MCA_PAIRS \"mca pairs\" \"MCA Pairs\"",
            "comm_modify vel yes", "neighbor 1e-5 bin", style, fracture, "fix nve all nve/sphere",
            "timestep 2e-8"});
    L.cmds(output);
    L.cmd("run 100 post no");
    expect_same_trajectory(wide, trajectory_state(L.lmp()), 1e-9,
                           "from the narrow records' data file vs wide throughout");
    EXPECT_EQ(broken(L), broken_wide);
  }
  if (rank() == 0) {
    std::remove(restart.c_str());
    std::remove(data.c_str());
  }
}

// a data file written without its pair records (write_data nofix) gives elements that bond
// afresh, and the log says so
TEST(PairMCAParallel, DataFileWithoutPairRecordsBondsAfresh)
{
  const auto file = temp_path("nofix.data");
  const auto log = temp_path("nofix.log");
  double bonds_before = 0;
  {
    Lammps L;
    perturbed_block(L, "on");
    L.cmds({"compute b all mca/bonds", "thermo_style custom step c_b[1]", "run 10 post no",
            "write_data " + file + " nofix"});
    bonds_before = L.lmp()->input->variable->compute_equal("c_b[1]");
  }
  Lammps L;
  L.cmds({"units si", "atom_style mca", "read_data " + file, "comm_modify vel yes",
          "neighbor 1e-5 bin", "pair_style mca", "pair_coeff * * " + block_material() + " m",
          "fix nve all nve/sphere", "timestep 2e-8", "compute b all mca/bonds",
          "thermo_style custom step c_b[1]", "log " + log, "run 0 post no", "log none"});
  EXPECT_EQ(L.lmp()->input->variable->compute_equal("c_b[1]"), bonds_before);
  if (rank() == 0) {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text,
                ::testing::ContainsRegex("pair mca: 288 elements come from a data file "
                                         "without the MCA Pairs section: they bond afresh"));
    std::remove(file.c_str());
  }
}

// A bond stretched in a run past the ghost cutoff set at its start (twice the largest radius
// plus the skin) keeps its partner: the cutoff grows at the reneighborings (the two elements lie
// on two ranks; with one rank there are no ghosts to miss)
TEST(PairMCAParallel, StretchedBondWidensTheGhostCutoff)
{
  const auto log = temp_path("stretch.log");
  Lammps L;
  L.cmds({"units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary f f f",
          "processors * 1 1",
          "comm_modify vel yes",
          "region box block -4e-3 4e-3 -2e-3 2e-3 -2e-3 2e-3 units box",
          "create_box 1 box",
          "create_atoms 1 single -0.5e-3 0 0 units box",
          "create_atoms 1 single 0.5e-3 0 0 units box",
          "set type 1 diameter 1e-3",
          "group moved id 2",
          "neighbor 1e-5 bin",
          "pair_style mca",
          "pair_coeff * * " + material_file(2e11, 0.3) + " m",
          "fix pull moved move linear 15 0 0",
          "timestep 1e-8",
          "compute b all mca/bonds",
          "thermo_style custom step c_b[1]",
          "thermo 500",
          "log " + log,
          "run 2000 post no",
          "log none"});
  auto *var = L.lmp()->input->variable;
  EXPECT_EQ(var->compute_equal("c_b[1]"), 1.0);
  EXPECT_NEAR(var->compute_equal("bound(moved,xmin)"), 0.5e-3 + 15 * 2e-5, 1e-9);
  if (nranks() > 1 && rank() == 0) {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text, ::testing::ContainsRegex("pair mca: communication cutoff"));
  }
  if (rank() == 0) std::remove(log.c_str());
}
