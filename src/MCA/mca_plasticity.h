/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   Von Mises plasticity of the elements, Wilkins' radial return adapted
   to the discrete elements (eqs. 9-10 of Psakhie, Shilko, Smolin et al.). Pure functions.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PLASTICITY_H
#define LMP_MCA_PLASTICITY_H

#include "mca_hardening.h"

#include <cmath>

namespace MCA {

struct RadialReturn {
  double scale;    // M_i of (9): yield radius after the step over the trial stress intensity
  double depl;     // increment of the equivalent plastic strain
};

// Radial return of an element of shear modulus G whose trial stress intensity is sint, at
// accumulated plastic strain epl: the plastic strain increment x solves
//   sint - 3 G x = sigma_y(epl + x)
// (exact for linear hardening; Newton safeguarded by bisection otherwise), and the deviatoric
// stress is scaled onto the yield surface sigma_y(epl + x).
inline RadialReturn radial_return(double sint, double G, double epl, const Hardening &h)
{
  const double sy = h.yield_stress(epl);
  if (sint <= sy) return {1.0, 0.0};
  double lo = 0.0, hi = (sint - sy) / (3.0 * G);
  double x = (sint - sy) / (3.0 * G + h.slope(epl));
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int iter = 0; iter < 60; iter++) {
    const double f = sint - 3.0 * G * x - h.yield_stress(epl + x);
    if (std::fabs(f) <= 1e-14 * sint) break;
    if (f > 0.0)
      lo = x;
    else
      hi = x;
    const double dfdx = -3.0 * G - h.slope(epl + x);
    double next = x - f / dfdx;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    x = next;
  }
  return {h.yield_stress(epl + x) / sint, x};
}

// Return of a 2d plane-stress element (szz = 0 kept): the in-plane stress after the return is
// beta (sigma - h I) + alpha h I, h = (sxx + syy)/2, with beta = 1/(1 + 2G dl) and
// alpha = 1/(1 + E dl/(3(1 - nu))), where the plastic multiplier dl solves
//   sint(dl) = sigma_y(epl + 2/3 dl sint(dl)),
//   sint(dl)^2 = 3/2 [ (sxx+syy)^2 alpha^2 / 6 + ((sxx-syy)^2/2 + 2 sxy^2) beta^2 ]
// (von Mises in plane stress, the flow normal to the yield surface with szz = 0).
struct PlaneStressReturn {
  double beta, alpha;    // scales of the in-plane deviator and of the in-plane mean
  double depl;           // increment of the equivalent plastic strain
};

inline PlaneStressReturn plane_stress_return(double sxx, double syy, double sxy, double G, double E,
                                             double nu, double epl, const Hardening &h)
{
  const double sum2 = (sxx + syy) * (sxx + syy),
               dif2 = 0.5 * (sxx - syy) * (sxx - syy) + 2.0 * sxy * sxy;
  auto state = [&](double dl, double &sint, double &beta, double &alpha) {
    beta = 1.0 / (1.0 + 2.0 * G * dl);
    alpha = 1.0 / (1.0 + E * dl / (3.0 * (1.0 - nu)));
    sint = std::sqrt(1.5 * (sum2 * alpha * alpha / 6.0 + dif2 * beta * beta));
  };
  double sint, beta, alpha;
  state(0.0, sint, beta, alpha);
  if (sint <= h.yield_stress(epl)) return {1.0, 1.0, 0.0};
  // g(dl) = sint(dl) - sigma_y(epl + 2/3 dl sint(dl)) falls from > 0; bracket and bisect
  auto g = [&](double dl) {
    state(dl, sint, beta, alpha);
    return sint - h.yield_stress(epl + 2.0 / 3.0 * dl * sint);
  };
  double lo = 0.0, hi = 1.0 / G;
  while (g(hi) > 0.0) hi *= 2.0;
  for (int iter = 0; iter < 200 && hi - lo > 1e-15 * hi; iter++) {
    const double mid = 0.5 * (lo + hi);
    if (g(mid) > 0.0)
      lo = mid;
    else
      hi = mid;
  }
  const double dl = 0.5 * (lo + hi);
  state(dl, sint, beta, alpha);
  return {beta, alpha, 2.0 / 3.0 * dl * sint};
}

// What an element's radial return (9) does to its stress: the deviator scaled by M, the mean
// by alpha (1, except in 2d plane stress).
struct ElementReturn {
  double scale, alpha, mean;
};

// Corrected pair stresses (10): the mean of the pair stress returned with each element's
// return, about that element's mean stress, so that both sides stay equal.
inline void correct_pair_stress(const ElementReturn &ri, const ElementReturn &rj, double &sigma,
                                double *tau)
{
  const double scale = 0.5 * (ri.scale + rj.scale);
  sigma = scale * sigma + 0.5 * ((ri.alpha - ri.scale) * ri.mean + (rj.alpha - rj.scale) * rj.mean);
  for (int c = 0; c < 3; c++) tau[c] *= scale;
}

}    // namespace MCA

#endif
