/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   Hardening laws of the von Mises plasticity: the yield stress as a function of the
   accumulated equivalent plastic strain.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_HARDENING_H
#define LMP_MCA_HARDENING_H

#include <vector>

namespace MCA {

// Yield stress as a function of the accumulated equivalent plastic strain.
struct Hardening {
  enum Law { PERFECT, LINEAR, LUDWIK, TABLE } law = PERFECT;
  double yield0 = 0.0;                      // initial yield stress; 0: the material is elastic
  double modulus = 0.0;                     // LINEAR: sigma_y = yield0 + modulus epl
  double strength = 0.0, exponent = 1.0;    // LUDWIK: sigma_y = yield0 + strength epl^exponent
  std::vector<double> strain, stress;       // TABLE: piecewise linear, constant past the end
  double yield_stress(double epl) const;
  double slope(double epl) const;    // d sigma_y / d epl
};

}    // namespace MCA

#endif
