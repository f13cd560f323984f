// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

#include "mca_scenes.h"

#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <map>

namespace mca_test {

std::string material_file(double E, double nu, const std::string &name)
{
  const std::string file = temp_path(name + ".mca");
  write_file(file,
             format("# UNITS: si\nmaterial m\n  density 7800\n  E %.17g\n  nu %.17g\n", E, nu));
  return file;
}

double build_scene(Lammps &L, const Packing &p, double nu, const std::string &pair_settings,
                   double dt_factor)
{
  const double E = 2e11, rho = 7800;
  const double K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const double cp = std::sqrt((K + 4 * G / 3) / rho);
  // lattice constant giving nearest neighbours at distance d
  const std::map<std::string, double> spacing = {
      {"sc", 1.0}, {"fcc", std::sqrt(2.0)}, {"hcp", 1.0}, {"hex", 1.0}, {"sq", 1.0}};
  const bool planar = p.lattice == "hex" || p.lattice == "sq";
  const auto file = material_file(E, nu);
  if (planar) L.cmd("dimension 2");
  const std::string zrange = planar ? std::string(" -0.5 0.5") : " 0 " + std::to_string(p.nz);
  L.cmds({"units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary p p p",
          "lattice " + p.lattice + " " + num(spacing.at(p.lattice) * ELEMENT_D) + " " + p.orient,
          "region box prism 0 " + std::to_string(p.nx) + " 0 " + std::to_string(p.ny) + zrange +
              " 0 0 0",
          "create_box 1 box",
          "create_atoms 1 box",
          "set type 1 diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "pair_style mca " + pair_settings,
          "pair_coeff * * " + file + " m",
          planar ? "fix nve all nve/sphere disc" : "fix nve all nve/sphere",
          "timestep " + num(dt_factor * ELEMENT_D / cp),
          "compute mca all mca/atom sxx syy szz sxy sxz syz p nbond vol resid",
          "compute mean all reduce ave c_mca[1] c_mca[2] c_mca[3] c_mca[4] c_mca[5] c_mca[6] "
          "c_mca[7] c_mca[8] c_mca[9]",
          "compute resid all reduce max c_mca[10]",
          "thermo_style custom step pe ke c_mean[1] c_mean[2] c_mean[3] c_mean[4] c_mean[8]",
          "thermo 1"});
  return cp;
}

double mean_of(Lammps &L, const std::string &quantity)
{
  static const std::map<std::string, int> column = {{"sxx", 1}, {"syy", 2},   {"szz", 3},
                                                    {"sxy", 4}, {"sxz", 5},   {"syz", 6},
                                                    {"p", 7},   {"nbond", 8}, {"vol", 9}};
  return L.lmp()->input->variable->compute_equal("c_mean[" + std::to_string(column.at(quantity)) +
                                                 "]");
}

// The packing of perturbed_block(), written once by a serial instance, so that every run reads
// the same atom IDs (create_atoms numbers atoms differently on different rank counts).
// files of the block per test program and rank count, so that the tests ctest runs at once
// (ctest -j) do not write each other's
static std::string block_file(const std::string &what)
{
  return format("%s_np%d_%s", program_invocation_short_name, nranks(), what.c_str());
}

std::string block_material()
{
  return block_file("block.mca");
}

static std::string block_data()
{
  const std::string data = block_file("block.data");
  write_file(block_material(),
             "# UNITS: si\nmaterial m\n density 7800\n E 2e11\n nu 0.35\n"
             "material p\n density 7800\n E 2e11\n nu 0.35\n yield 5e6\n"
             " hardening linear 1e9\n"
             "material f\n density 7800\n E 2e11\n nu 0.35\n yield 2e7\n"
             " fracture drucker 4e7 4e8\n friction dieterich 0.6 0.01 0.015 0.1 1e-7\n"
             " bond/form 1e6 1e-7 1e-2\n"
             "material g\n density 7800\n E 2e11\n nu 0.35\n yield 2e7\n"
             " fracture drucker 4e7 4e8 energy 20\n friction dieterich 0.6 0.01 0.015 0.1 1e-7\n"
             " bond/form 1e6 1e-7 1e-2\n");
  if (rank() == 0) {
    Lammps L(true, MPI_COMM_SELF);
    L.cmds({"units si", "atom_style mca", "boundary p f p",
            "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D), "region box block 0 4 -1 5 0 4",
            "region body block 0 4 0 4 0 4", "create_box 1 box", "create_atoms 1 region body",
            "set type 1 diameter " + num(ELEMENT_D), "write_data " + data});
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return data;
}

void perturbed_block(Lammps &L, const std::string &newton, const std::string &material,
                     const std::vector<std::string> &before_box, const std::string &pair_style)
{
  const std::string data = block_data();
  L.cmds({"units si", "newton " + newton, "atom_style mca", "atom_modify map array"});
  L.cmds(before_box);
  L.cmds({"read_data " + data, "comm_modify vel yes", "neighbor 1e-5 bin",
          "pair_style " + pair_style, "pair_coeff * * " + block_material() + " " + material,
          "fix nve all nve/sphere", "timestep 2e-8", "thermo 50", "run 0 post no",
          "displace_atoms all random 2e-7 2e-7 2e-7 4711 units box",
          "set group all omega 1000 -500 200", "variable vx atom 0.5*sin(3000*y)",
          "variable vy atom 0.3*cos(2000*x)", "variable vz atom 0.2*sin(1000*(x+y))",
          "velocity all set v_vx v_vy v_vz"});
}

void expect_same_trajectory(const std::map<long, std::vector<double>> &a,
                            const std::map<long, std::vector<double>> &b, double rtol,
                            const std::string &what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  // per field (x v omega f torque) scale
  double scale[5] = {0, 0, 0, 0, 0};
  for (const auto &[tag, va] : a)
    for (int c = 0; c < 15; c++) scale[c / 3] = std::max(scale[c / 3], std::fabs(va[c]));
  int bad = 0;
  for (const auto &[tag, va] : a) {
    const auto &vb = b.at(tag);
    for (int c = 0; c < 15; c++)
      if (std::fabs(va[c] - vb[c]) > rtol * scale[c / 3] && bad++ < 5)
        ADD_FAILURE() << what << ": atom " << tag << " column " << c << ": " << va[c] << " vs "
                      << vb[c];
  }
  EXPECT_EQ(bad, 0) << what;
}

}    // namespace mca_test
