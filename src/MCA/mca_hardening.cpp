/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#include "mca_hardening.h"

#include <algorithm>
#include <cmath>

using namespace MCA;

double Hardening::yield_stress(double epl) const
{
  switch (law) {
    case LINEAR:
      return yield0 + modulus * epl;
    case LUDWIK:
      return yield0 + strength * std::pow(epl, exponent);
    case TABLE: {
      if (epl >= strain.back()) return stress.back();
      const auto k = std::upper_bound(strain.begin(), strain.end(), epl) - strain.begin();
      const double t = (epl - strain[k - 1]) / (strain[k] - strain[k - 1]);
      return stress[k - 1] + t * (stress[k] - stress[k - 1]);
    }
    default:
      return yield0;
  }
}

double Hardening::slope(double epl) const
{
  switch (law) {
    case LINEAR:
      return modulus;
    case LUDWIK:
      return epl > 0.0 ? strength * exponent * std::pow(epl, exponent - 1.0)
                       : (exponent < 1.0 ? 1e300 : (exponent == 1.0 ? strength : 0.0));
    case TABLE: {
      if (epl >= strain.back()) return 0.0;
      const auto k = std::upper_bound(strain.begin(), strain.end(), epl) - strain.begin();
      return (stress[k] - stress[k - 1]) / (strain[k] - strain[k - 1]);
    }
    default:
      return 0.0;
  }
}
