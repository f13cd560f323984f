// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// Scenes shared by the pair style tests: periodic packings of MCA elements in SI units.
#ifndef MCA_SCENES_H
#define MCA_SCENES_H

#include "mca_testing.h"

#include <map>
#include <string>
#include <vector>

namespace mca_test {

struct Packing {
  std::string lattice;    // sc, fcc, hcp; in 2d (dimension 2, discs): hex, sq
  std::string orient;     // LAMMPS lattice orient keywords, or empty
  int nx, ny, nz;         // box in lattice units (nz unused in 2d)
};

constexpr double ELEMENT_D = 1e-3;    // element diameter (m)

// Writes a material file with one material "m" of the given E, nu, density 7800.
std::string material_file(double E, double nu, const std::string &name = "elastic");

// Creates a periodic (triclinic, zero tilt) box filled with the packing, atom_style mca,
// pair_style mca with the given extra settings, a material of Young's modulus 2e11 and the given
// nu, fix nve/sphere, and a time step of dt_factor d/c_p. Returns c_p.
double build_scene(Lammps &L, const Packing &p, double nu, const std::string &pair_settings = "",
                   double dt_factor = 0.1);

// Global mean of a compute mca/atom quantity over all atoms, evaluated now.
double mean_of(Lammps &L, const std::string &quantity);

// A block with free surfaces in y (periodic in x and z), bonded, then perturbed so that the
// motion is not homogeneous: random displacements, a smooth velocity field and spins. Materials
// (block_material()): m elastic, p elastic-plastic, f with fracture, friction and welding, g as
// f with a fracture energy (softening bonds).
// before_box: commands before read_data (e.g. package omp).
void perturbed_block(Lammps &L, const std::string &newton, const std::string &material = "m",
                     const std::vector<std::string> &before_box = {},
                     const std::string &pair_style = "mca");
// the material file of perturbed_block()
std::string block_material();
// x, v, omega, f and torque of every atom equal to rtol of each field's largest magnitude
void expect_same_trajectory(const std::map<long, std::vector<double>> &a,
                            const std::map<long, std::vector<double>> &b, double rtol,
                            const std::string &what);
}    // namespace mca_test

#endif
