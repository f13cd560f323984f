/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS: the pair kinematics and constitutive splits of the MCA formalism,
   as small pure functions (no LAMMPS state), unit-tested in unittest/test_mca_physics.cpp.
   Equation numbers refer to Psakhie, Shilko, Smolin et al. (see doc/formalism.md).
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PHYSICS_H
#define LMP_MCA_PHYSICS_H

#include <cmath>

namespace MCA {

// Coefficient of the mean-stress term in (6): a = 1 - 2G/(3K) = 3nu/(1+nu). It makes the
// averaged response (4) of (6) Hooke's law, sigma = 2G eps + (K - 2G/3) tr(eps) I, when the
// mean-stress increment is K tr(eps). (The paper prints 1 - 2G/K, which gives the wrong K.)
inline double mean_stress_coefficient(double K, double G)
{
  return 1.0 - 2.0 * G / (3.0 * K);
}

// Distance from the centre of element i to its interaction surface with j: the radical plane
// of the two spheres (the Laguerre face), so q_ij + q_ji = r and q_ij = R_i for spheres in
// contact.
inline double surface_distance(double r, double Ri, double Rj)
{
  return 0.5 * (r * r + Ri * Ri - Rj * Rj) / r;
}

// Normal split (7): increment of the shared normal stress of a pair from the change dr of the
// centre distance, with the strains attributed to each element so that both sides carry the
// same stress (Newton's third law):
//   2Gi ei + ai dmi = 2Gj ej + aj dmj,   ei qi + ej qj = dr.
// Symmetric in i <-> j. ai dmi is the mean-stress term of element i over the step.
inline double normal_stress_increment(double dr, double Gi, double qi, double ai_dmi, double Gj,
                                      double qj, double aj_dmj)
{
  return (4.0 * Gi * Gj * dr + 2.0 * Gj * qi * ai_dmi + 2.0 * Gi * qj * aj_dmj) /
      (2.0 * Gj * qi + 2.0 * Gi * qj);
}

// Shear split (8): Gi gi = Gj gj, gi qi + gj qj = dut; returns 2 Gi gi, the increment of the
// shared tangential stress per unit tangential displacement component (multiply by dut).
inline double shear_stiffness(double Gi, double qi, double Gj, double qj)
{
  return 2.0 * Gi * Gj / (Gj * qi + Gi * qj);
}

inline double dot3(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// Rotate v by the rotation that takes unit vector a to unit vector b (about a x b), exactly
// (Rodrigues), then about b by the angle spin. Keeps a stored tangential stress attached to a
// pair that turns as a rigid body (objectivity), and leaves v tangential to b.
inline void rotate_with_pair(const double *a, const double *b, double spin, double *v)
{
  double axis[3], t[3], w[3];
  cross3(a, b, axis);
  const double s = std::sqrt(dot3(axis, axis));    // sin of the turning angle
  const double c = dot3(a, b);                     // cos of it
  if (s > 1e-300) {
    for (int k = 0; k < 3; k++) axis[k] /= s;
    cross3(axis, v, t);
    const double av = dot3(axis, v);
    for (int k = 0; k < 3; k++) v[k] = v[k] * c + t[k] * s + axis[k] * av * (1.0 - c);
  }
  if (spin != 0.0) {
    cross3(b, v, w);
    const double bv = dot3(b, v), cs = std::cos(spin), sn = std::sin(spin);
    for (int k = 0; k < 3; k++) v[k] = v[k] * cs + w[k] * sn + b[k] * bv * (1.0 - cs);
  }
  // remove the round-off normal component
  const double vn = dot3(v, b);
  for (int k = 0; k < 3; k++) v[k] -= vn * b[k];
}

// Contribution q S sym(n (x) T) of a pair to the volume-weighted averaged stress (4) of one of
// its elements, T = sigma n + tau the traction; Voigt order xx yy zz xy xz yz.
inline void add_pair_stress(double qS, const double *n, double sigma, const double *tau,
                            double *s6)
{
  double T[3];
  for (int k = 0; k < 3; k++) T[k] = sigma * n[k] + tau[k];
  s6[0] += qS * n[0] * T[0];
  s6[1] += qS * n[1] * T[1];
  s6[2] += qS * n[2] * T[2];
  s6[3] += qS * 0.5 * (n[0] * T[1] + n[1] * T[0]);
  s6[4] += qS * 0.5 * (n[0] * T[2] + n[2] * T[0]);
  s6[5] += qS * 0.5 * (n[1] * T[2] + n[2] * T[1]);
}

// Stress intensity (5), the von Mises equivalent stress, of a Voigt tensor.
inline double stress_intensity(const double *s)
{
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

inline double mean_stress(const double *s)
{
  return (s[0] + s[1] + s[2]) / 3.0;
}

// Elastic energy per unit volume of an isotropic element carrying stress s:
// s':s'/(4G) + p^2/(2K).
inline double elastic_energy_density(const double *s, double G, double K)
{
  const double m = mean_stress(s);
  const double dev2 = (s[0] - m) * (s[0] - m) + (s[1] - m) * (s[1] - m) + (s[2] - m) * (s[2] - m) +
      2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
  return dev2 / (4.0 * G) + m * m / (2.0 * K);
}

}    // namespace MCA

#endif
