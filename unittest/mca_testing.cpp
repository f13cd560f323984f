// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

#include "mca_testing.h"

#include "atom.h"
#include "exceptions.h"
#include "input.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace mca_test {

bool verbose = false;

int rank()
{
  int r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int nranks()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

Lammps::Lammps(bool load_plugin, MPI_Comm comm)
{
  std::vector<const char *> args = {"mca_test", "-log", "none", "-nocite"};
  if (!verbose) {
    args.push_back("-screen");
    args.push_back("none");
  }
  lmp_ = new LAMMPS_NS::LAMMPS(args.size(), const_cast<char **>(args.data()), comm);
  if (load_plugin) cmd(std::string("plugin load ") + MCA_PLUGIN_FILE);
}

Lammps::~Lammps()
{
  delete lmp_;
}

void Lammps::cmd(const std::string &line)
{
  lmp_->input->one(line);
}

void Lammps::cmds(const std::vector<std::string> &lines)
{
  for (const auto &l : lines) cmd(l);
}

std::string Lammps::error_of(const std::string &line)
{
  try {
    lmp_->input->one(line);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

std::map<long, std::vector<double>> gather_by_tag(LAMMPS_NS::LAMMPS *lmp,
                                                  const std::vector<double> &values, int ncols)
{
  const int nlocal = lmp->atom->nlocal;
  const long natoms = (long) lmp->atom->natoms;
  MPI_Comm world = lmp->world;
  std::vector<long> tags(nlocal);
  for (int i = 0; i < nlocal; ++i) tags[i] = (long) lmp->atom->tag[i];
  // dense table indexed by tag, summed over ranks: each atom is owned by exactly one rank
  std::vector<double> table((natoms + 1) * ncols, 0.0), all(table.size());
  std::vector<int> seen(natoms + 1, 0), seen_all(natoms + 1);
  for (int i = 0; i < nlocal; ++i) {
    for (int c = 0; c < ncols; ++c) table[tags[i] * ncols + c] = values[i * ncols + c];
    seen[tags[i]] += 1;
  }
  MPI_Allreduce(table.data(), all.data(), (int) table.size(), MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(seen.data(), seen_all.data(), (int) seen.size(), MPI_INT, MPI_SUM, world);
  std::map<long, std::vector<double>> out;
  for (long t = 1; t <= natoms; ++t) {
    EXPECT_EQ(seen_all[t], 1) << "atom " << t << " owned by " << seen_all[t] << " ranks";
    out[t] = std::vector<double>(all.begin() + t * ncols, all.begin() + (t + 1) * ncols);
  }
  return out;
}

std::map<long, std::vector<double>> trajectory_state(LAMMPS_NS::LAMMPS *lmp)
{
  auto *a = lmp->atom;
  std::vector<double> v;
  for (int i = 0; i < a->nlocal; i++)
    for (double **field : {a->x, a->v, a->omega, a->f, a->torque})
      for (int k = 0; k < 3; k++) v.push_back(field[i][k]);
  return gather_by_tag(lmp, v, 15);
}

void *peratom_field(LAMMPS_NS::LAMMPS *lmp, const std::string &name)
{
  for (const auto &p : lmp->atom->peratom)
    if (p.name == name) return *(void **) p.address;
  ADD_FAILURE() << "no per-atom field " << name;
  return nullptr;
}

MCAFields::MCAFields(LAMMPS_NS::LAMMPS *lmp) :
    stress((double **) peratom_field(lmp, "mca_stress")),
    dmean((double *) peratom_field(lmp, "mca_dmean")),
    epl((double *) peratom_field(lmp, "mca_epl")),
    volume((double *) peratom_field(lmp, "mca_volume")),
    damage((double *) peratom_field(lmp, "mca_damage")),
    szz((double *) peratom_field(lmp, "mca_szz")),
    trace_scale((double *) peratom_field(lmp, "mca_trace_scale")),
    ptrace((double *) peratom_field(lmp, "mca_ptrace"))
{
}

std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string temp_path(const std::string &name)
{
  const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "_" + info->name() + "_" + name;
}

std::string format(const char *fmt, ...)
{
  va_list args, copy;
  va_start(args, fmt);
  va_copy(copy, args);
  std::string out(std::vsnprintf(nullptr, 0, fmt, copy), '\0');
  va_end(copy);
  std::vsnprintf(out.data(), out.size() + 1, fmt, args);
  va_end(args);
  return out;
}

std::string write_file(const std::string &path, const std::string &text)
{
  if (rank() == 0) {
    FILE *fp = std::fopen(path.c_str(), "w");
    if (!fp)
      ADD_FAILURE() << "cannot write " << path;
    else {
      std::fputs(text.c_str(), fp);
      std::fclose(fp);
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

}    // namespace mca_test

// gtest main under MPI: every rank runs every test; only rank 0 prints the report.
int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleMock(&argc, argv);
  if (const char *v = std::getenv("MCA_TEST_VERBOSE")) mca_test::verbose = (std::string(v) == "1");
  if (mca_test::rank() != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int rc = RUN_ALL_TESTS();
  MPI_Allreduce(MPI_IN_PLACE, &rc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return rc;
}
