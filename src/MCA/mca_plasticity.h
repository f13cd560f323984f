/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: von Mises plasticity of the elements, Wilkins' radial return adapted
   to the discrete elements (eqs. 9-10 of Psakhie, Shilko, Smolin et al.). Pure functions.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PLASTICITY_H
#define LMP_MCA_PLASTICITY_H

#include "mca_material.h"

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
    if (f > 0.0) lo = x;
    else hi = x;
    const double dfdx = -3.0 * G - h.slope(epl + x);
    double next = x - f / dfdx;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    x = next;
  }
  return {h.yield_stress(epl + x) / sint, x};
}

// Corrected pair stresses (9)/(10): the deviatoric part scaled by the smaller M of the two
// elements, around the mean stress of the element that has it (k), so that both sides stay equal.
inline void correct_pair_stress(double scale_k, double mean_k, double &sigma, double *tau)
{
  sigma = (sigma - mean_k) * scale_k + mean_k;
  for (int c = 0; c < 3; c++) tau[c] *= scale_k;
}

}    // namespace MCA

#endif
