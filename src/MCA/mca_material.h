/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   Material files (potentials/NAME.mca) and their parser.

   # comment
   UNITS: si
   material steel
     density 7800
     E 2.1e11          (or K and G)
     nu 0.3
     yield 3.5e8       (von Mises yield stress; omit for an elastic material)
     hardening linear 1e9     | hardening ludwik K n | hardening table FILE
     fracture mises SC | fracture drucker ST SC | fracture normal SN TS   (bond strength)
     friction coulomb MU | friction dieterich MU0 A B V0 DC               (unbonded pairs)
     bond/form PRESSURE TIME VSLIP                                         (welding)
   interface steel rubber
     bonded no
     fracture ... | friction ... | bond/form PRESSURE TIME VSLIP | bond/form no
------------------------------------------------------------------------- */

#ifndef LMP_MCA_MATERIAL_H
#define LMP_MCA_MATERIAL_H

#include "mca_fracture.h"
#include "mca_friction.h"
#include "mca_hardening.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace MCA {

struct Material {
  std::string name;
  double density = 0.0;
  double K = 0.0, G = 0.0;    // bulk and shear moduli
  Hardening plasticity;
  FractureCriterion fracture;
  FrictionLaw friction;
  BondForming forming;
  bool plastic() const { return plasticity.yield0 > 0.0; }
  double E() const { return 9.0 * K * G / (3.0 * K + G); }
  double nu() const { return (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G)); }
  double p_modulus() const { return K + 4.0 * G / 3.0; }
};

struct Interface {
  std::string a, b;
  bool bonded = true;    // pairs of these materials are bonded at the start
  // each one, if given, replaces the materials' own for pairs of these two materials
  FractureCriterion fracture;
  FrictionLaw friction;
  BondForming forming;
};

struct MaterialLibrary {
  std::vector<Material> materials;
  std::vector<Interface> interfaces;
  const Material *find(const std::string &name) const;
  // interface of two materials (either order), nullptr if none is defined
  const Interface *find_interface(const std::string &a, const std::string &b) const;
};

// Error in a material file, with the line it was found on.
class MaterialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the file at path into text; false if it cannot be read.
using FileReader = std::function<bool(const std::string &path, std::string &text)>;
bool read_text_file(const std::string &path, std::string &text);
// whether path names a regular file (not a directory, a device or a pipe)
bool is_regular_file(const std::string &path);
// text without the UTF-8 byte-order mark some editors write at its start (lines may also end in
// CR LF: the parsers read whitespace-separated words)
std::string without_byte_order_mark(const std::string &text);

// Parses the text of a material file (the UNITS: line is skipped here; the pair style checks
// it against the run's units). Hardening tables named in it are read by read_file from
// directory (or as given, if absolute). Throws MaterialError on any malformed or inconsistent
// input.
MaterialLibrary parse_materials(const std::string &text, const std::string &directory = "",
                                const FileReader &read_file = read_text_file);

// Table of (equivalent plastic strain, yield stress) rows, '#' comments; strain from 0 and
// strictly increasing, stress > 0 and not decreasing.
void parse_hardening_table(const std::string &text, Hardening &h);

}    // namespace MCA

#endif
