/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#include "mca_principal_stress.h"

#include <Eigen/Eigenvalues>

#include <cmath>

void MCA::principal_stresses(const double *s, double *values, double *direction1)
{
  Eigen::Matrix3d m;
  m << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
  // the iterative solver: the closed form (computeDirect) loses digits of the small principal
  // stresses when they are far apart, as in a near-uniaxial state
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
  const Eigen::Vector3d &ev = solver.eigenvalues();    // ascending
  for (int k = 0; k < 3; k++) values[k] = ev[2 - k];
  Eigen::Vector3d n = solver.eigenvectors().col(2);
  int largest = 0;
  for (int k = 1; k < 3; k++)
    if (std::fabs(n[k]) > std::fabs(n[largest])) largest = k;
  if (n[largest] < 0.0) n = -n;
  for (int k = 0; k < 3; k++) direction1[k] = n[k];
}

void MCA::largest_principal_direction(const double *s, bool planar, double *direction)
{
  if (planar) {
    const double angle = 0.5 * std::atan2(2.0 * s[3], s[0] - s[1]);
    direction[0] = std::cos(angle);
    direction[1] = std::sin(angle);
    direction[2] = 0.0;
    return;
  }
  double values[3];
  principal_stresses(s, values, direction);
}
