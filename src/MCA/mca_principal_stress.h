/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PRINCIPAL_STRESS_H
#define LMP_MCA_PRINCIPAL_STRESS_H

namespace MCA {

// Principal stresses of a Voigt tensor s (xx yy zz xy xz yz), s1 >= s2 >= s3 (tension
// positive: s1 is the largest tensile stress), and the unit direction of s1, its sign chosen so
// that its component of largest magnitude is positive. A repeated s1 has no unique direction;
// one of its directions is returned.
void principal_stresses(const double *s, double *values, double *direction1);

// The direction of the largest principal stress of s; planar: of its in-plane block (the
// out-of-plane stress of a 2d element is no direction a crack can open in).
void largest_principal_direction(const double *s, bool planar, double *direction);

}    // namespace MCA

#endif
