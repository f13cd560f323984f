// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// Test harness: a LAMMPS instance with the MCA plugin loaded, driven through the C++ API.
#ifndef MCA_TESTING_H
#define MCA_TESTING_H

#include "lammps.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mca_test {

extern bool verbose;    // MCA_TEST_VERBOSE=1 shows LAMMPS screen output

int rank();
int nranks();

// A LAMMPS instance on MPI_COMM_WORLD with the MCA plugin loaded by path.
class Lammps {
 public:
  explicit Lammps(bool load_plugin = true, MPI_Comm comm = MPI_COMM_WORLD);
  ~Lammps();
  void cmd(const std::string &line);
  void cmds(const std::vector<std::string> &lines);
  // runs the command expecting a LAMMPS error; returns the error message (empty: no error)
  std::string error_of(const std::string &line);
  LAMMPS_NS::LAMMPS *lmp() { return lmp_; }

 private:
  LAMMPS_NS::LAMMPS *lmp_;
};

// Per-atom values gathered from all ranks into a map keyed by atom ID.
std::map<long, std::vector<double>> gather_by_tag(LAMMPS_NS::LAMMPS *lmp,
                                                  const std::vector<double> &values, int ncols);

// x, v, omega, f and torque of every atom, by atom ID, gathered over the instance's ranks.
std::map<long, std::vector<double>> trajectory_state(LAMMPS_NS::LAMMPS *lmp);

// Address of a per-atom field registered in Atom::peratom (e.g. "mca_stress").
void *peratom_field(LAMMPS_NS::LAMMPS *lmp, const std::string &name);

// The MCA per-atom arrays of atom_style mca, looked up by their registered names.
struct MCAFields {
  explicit MCAFields(LAMMPS_NS::LAMMPS *lmp);
  double **stress, *dmean, *epl, *volume, *damage, *szz, *trace_scale, *ptrace;
};

// A number written for an input line without loss (std::to_string keeps 6 decimals only).
std::string num(double v);

std::string temp_path(const std::string &name);

// printf-style formatting into a string
std::string format(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

// Writes text to path on rank 0 and waits for all ranks; returns path.
std::string write_file(const std::string &path,
                       const std::string &text);    // per-test file in the working folder

}    // namespace mca_test

#define EXPECT_LAMMPS_ERROR(L, line, regex) \
  EXPECT_THAT((L).error_of(line), ::testing::ContainsRegex(regex)) << "command: " << (line)

#include <gmock/gmock.h>

#endif
