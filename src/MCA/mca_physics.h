/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   The pair kinematics and constitutive splits of the MCA formalism,
   as small pure functions (no LAMMPS state), unit-tested in unittest/test_mca_physics.cpp.
   Equation numbers refer to Psakhie, Shilko, Smolin et al. (see doc/formalism.md).
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PHYSICS_H
#define LMP_MCA_PHYSICS_H

#include <algorithm>
#include <cmath>

// The kernels of the pair loops are inlined whatever the compiler's size heuristics say, and
// so are the bodies of the loops over pairs (MCA_LOOP: everything called in it): as calls, the
// small structs they take went through the stack, and the loads stalled on store forwarding.
#if defined(__GNUC__) || defined(__clang__)
#define MCA_HOT inline __attribute__((always_inline))
#define MCA_LOOP __attribute__((flatten))
#else
#define MCA_HOT inline
#define MCA_LOOP
#endif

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
// contact. The first form takes 1/r, which the force loop has at hand.
inline double surface_distance(double r, double rinv, double Ri, double Rj)
{
  return 0.5 * (r * r + Ri * Ri - Rj * Rj) * rinv;
}

inline double surface_distance(double r, double Ri, double Rj)
{
  return surface_distance(r, 1.0 / r, Ri, Rj);
}

// The splits (7) and (8) of a pair's relative displacement between its two elements, such that
// both sides carry the same stresses (Newton's third law):
//   normal (7):  2Gi ei + ai dmi = 2Gj ej + aj dmj,   ei qi + ej qj = dr
//   shear  (8):  Gi gi = Gj gj,                       gi qi + gj qj = dut
// Returns the increment of the shared normal stress for the change dr of the centre distance
// (ai_dmi: the mean-stress term of element i over the step) and sets shear_stiffness, the
// increment of the shared tangential stress per unit tangential displacement. Both are
// symmetric in i <-> j and share one division.
inline double split_pair_increment(double dr, double Gi, double qi, double ai_dmi, double Gj,
                                   double qj, double aj_dmj, double &shear_stiffness)
{
  const double inv = 1.0 / (Gj * qi + Gi * qj);
  shear_stiffness = 2.0 * Gi * Gj * inv;
  return (2.0 * Gi * Gj * dr + Gj * qi * ai_dmi + Gi * qj * aj_dmj) * inv;
}

// The same for two like elements (one shear modulus G, one coefficient a, one radius: qi = qj =
// r/2): the stiffness 2G/r and the increment 2G dr/r + (a dmi + a dmj)/2 (rinv: 1/r), without
// the division of the general form.
inline double split_alike_increment(double dr, double G, double rinv, double ai_dmi, double aj_dmj,
                                    double &shear_stiffness)
{
  shear_stiffness = 2.0 * G * rinv;
  return shear_stiffness * dr + 0.5 * (ai_dmi + aj_dmj);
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

// Turn v, a vector tangential to the pair axis a (of any length la), with the pair whose unit
// axis is now b: by the smallest rotation taking a to b, which for v normal to a is
// v - (b.v) (a/la + b) / (1 + a.b/la), exactly; then about b by the angle spin, through the
// Gibbs vector s b (s = spin/2 for tan(spin/2), an angle error of spin^3/12): v + f (s b x v -
// s^2 v) for v normal to b, with f = 2/(1 + s^2) taken as 2(1 - s^2), a rotation to O(s^4).
// Keeps a stored tangential stress attached to a pair that turns as a rigid body (objectivity).
// The result is tangential to b whatever part of v lies along a (b.v - c (a.b + la) = 0, and the
// spin keeps it so), so round-off gives no normal part that could grow over the steps. Taking
// la and the unscaled a spares the force loop a division.
inline void rotate_with_pair(const double *a, double la, const double *b, double spin, double *v)
{
  const double c = dot3(b, v) / (la + dot3(a, b));
  for (int k = 0; k < 3; k++) v[k] -= c * (a[k] + la * b[k]);
  const double s = 0.5 * spin, f = 2.0 * (1.0 - s * s);
  double bv[3];
  cross3(b, v, bv);
  for (int k = 0; k < 3; k++) v[k] += f * (s * bv[k] - s * s * v[k]);
}

// a[k] += w b[k] for the six components of a symmetric tensor (Voigt order), two at a time in
// vector registers (GCC and Clang vector extensions), the plain loop's result (bit for bit
// without FMA contraction): the compiler keeps the stress sums of the pair loops scalar by
// itself. (The same for the forces and torques, three components, made the elastic step faster
// but the elastic-plastic one slower.)
inline void add_scaled_tensor(double *a, double w, const double *b)
{
#if defined(__GNUC__)
  typedef double Two __attribute__((vector_size(2 * sizeof(double))));
  for (int k = 0; k < 6; k += 2) {
    Two ak, bk;
    __builtin_memcpy(&ak, a + k, sizeof ak);
    __builtin_memcpy(&bk, b + k, sizeof bk);
    ak += w * bk;
    __builtin_memcpy(a + k, &ak, sizeof ak);
  }
#else
  for (int k = 0; k < 6; k++) a[k] += w * b[k];
#endif
}

// S sym(n (x) T) of a pair, T = sigma n + tau its traction, Voigt order xx yy zz xy xz yz.
// Times q_ij / V_i it is the pair's contribution to the averaged stress (4) of element i.
inline void pair_stress_tensor(double S, const double *n, double sigma, const double *tau,
                               double *t6)
{
  double T[3];
  for (int k = 0; k < 3; k++) T[k] = S * (sigma * n[k] + tau[k]);
  t6[0] = n[0] * T[0];
  t6[1] = n[1] * T[1];
  t6[2] = n[2] * T[2];
  t6[3] = 0.5 * (n[0] * T[1] + n[1] * T[0]);
  t6[4] = 0.5 * (n[0] * T[2] + n[2] * T[0]);
  t6[5] = 0.5 * (n[1] * T[2] + n[2] * T[1]);
}

// Free surfaces. An element at a free surface lacks the bonds on its outer side, so its bonds in
// the tangent plane carry less in-plane force than the same bonds in the bulk (fcc (100) face:
// 3/4), and a surface layer is too soft in tension and bending. The areas of the faces in the
// tangent plane (|n.u| < TANGENT_COS, u the outward normal) are scaled by the factor that makes
// the tangential trace of the element's fabric, (1/V) sum q S n.(I - u u).n, equal to its bulk
// value: 2 in 3d, 1 in 2d (the tangent space of an edge). Exact for the (100) faces of sc
// (factor 1) and fcc (factor 3/2).
constexpr double TANGENT_COS = 0.2;

// The bonds of an element at a free surface lie at its centre and on its inner side: the outer
// half of its cell has none. The area factors restore their force, but at the centre, so under
// a strain gradient normal to the surface (bending) the surface layer carries too little moment:
// a beam of a few planes is too compliant, by a term falling as 1/planes^2 (doc/
// validation_fem.md, spring_layer_model() of validation/fem/report.py). A bond between two
// surface elements therefore acts at a contact point offset outward (pair_offset(), mca_pair.h),
// by SURFACE_OFFSET times the radius along the outward normal: for the (100) faces of fcc, whose
// bonds taken as springs at their midpoints show the term, the offset 5/36 of the plane spacing
// sqrt2 R removes it. With it, the block's edges (the corners of a beam's section, farthest from
// both axes) leave a term falling as 1/planes^3, which EDGE_OFFSET times the radius along each
// open axis of an edge or corner element, 701/2268 of the plane spacing, removes. In 2d the
// (10) rows of a hexagonal packing show the 1/rows^2 term alike, and PLANAR_SURFACE_OFFSET times
// the radius along the outward normal, 1/10 of the row spacing sqrt3 R, removes it.
constexpr double SURFACE_OFFSET = 5.0 * 1.4142135623730951 / 36.0;
constexpr double EDGE_OFFSET = 701.0 * 1.4142135623730951 / 2268.0;
constexpr double PLANAR_SURFACE_OFFSET = 1.7320508075688772 / 10.0;

// nfaces faces with weights qS/V and unit normals n (3 per face); u: outward surface normal;
// dimension: 2 or 3.
inline double surface_area_factor(int nfaces, const double *weight, const double *n,
                                  const double *u, int dimension = 3)
{
  double tangential = 0.0, other = 0.0;
  for (int f = 0; f < nfaces; f++) {
    const double nu = dot3(&n[3 * f], u);
    const double t = weight[f] * (1.0 - nu * nu);
    if (std::fabs(nu) < TANGENT_COS)
      tangential += t;
    else
      other += t;
  }
  if (tangential <= 0.0) return 1.0;
  const double c = (dimension - 1.0 - other) / tangential;
  return c < 1.0 ? 1.0 : (c > 3.0 ? 3.0 : c);
}

// 3d: a surface cell's bonded faces carry a uniform stress sigma along the surface (sigma.u = 0)
// in balance only if their area vector sum_f S_f n_f is normal to the surface: the sum of the
// tractions S_f sigma.n_f is then sigma.(sum S n) = 0. A regular face's is. On an irregular
// face the mirror closure leaves the bonded faces a tangential part, which the area factor on
// the faces in the tangent plane doubles; the elements are then pushed off a uniform field, and
// a relaxed face layer carries less than the body (doc/validation_surfaces.md). With
// pair_style mca surface_balance yes, the faces in the tangent plane (TANGENTIAL; AREA and
// WEIGHT q S / V as the area factor scaled them) get the factors 1 + mu + lambda.n_f, lambda in
// the tangent plane: the least change that cancels the tangential part and keeps their
// tangential fabric sum w (1 - (n.u)^2), which the area factor set; the factors kept within
// [1/2, 3/2]. A tangential part below RELATIVE_TILT of the area vector (the faces of lattices) is
// left as it is. Returns whether the areas changed. (The edge rows of 2d packings are regular:
// conforming_packing.py builds them so.)
inline bool balance_tangential_areas(int nfaces, double *area, double *weight, const double *n,
                                     const bool *tangential, const double *u)
{
  constexpr double RELATIVE_TILT = 1e-9;
  double A[3] = {0.0, 0.0, 0.0};
  for (int f = 0; f < nfaces; f++)
    for (int k = 0; k < 3; k++) A[k] += area[f] * n[3 * f + k];
  const double Au = dot3(A, u);
  const double At[3] = {A[0] - Au * u[0], A[1] - Au * u[1], A[2] - Au * u[2]};
  const double norm = std::sqrt(dot3(A, A)), tilt = std::sqrt(dot3(At, At));
  if (!(norm > 0.0) || tilt <= RELATIVE_TILT * norm) return false;
  // the tangent plane: t along the tangential part, w normal to it
  const double t[3] = {At[0] / tilt, At[1] / tilt, At[2] / tilt};
  double w[3];
  cross3(u, t, w);
  // M x = b for x = (mu, lambda.t, lambda.w); rows: the tangential fabric kept, the area vector
  // along t and along w cancelled
  double M[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  for (int f = 0; f < nfaces; f++) {
    if (!tangential[f]) continue;
    const double nu = dot3(&n[3 * f], u);
    const double c[3] = {1.0, dot3(&n[3 * f], t), dot3(&n[3 * f], w)};
    const double row[3] = {weight[f] * (1.0 - nu * nu), area[f] * c[1], area[f] * c[2]};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) M[i][j] += row[i] * c[j];
  }
  const double b[3] = {0.0, -tilt, 0.0};
  auto det3 = [](const double(*a)[3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
        a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
        a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double det = det3(M);
  const double scale = std::max({std::fabs(M[0][0]), std::fabs(M[1][1]), std::fabs(M[2][2])});
  // faces that do not span the tangent plane cannot cancel it
  if (!(std::fabs(det) > 1e-12 * scale * scale * scale)) return false;
  double x[3];
  for (int k = 0; k < 3; k++) {    // Cramer's rule
    double Mk[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) Mk[i][j] = j == k ? b[i] : M[i][j];
    x[k] = det3(Mk) / det;
  }
  for (int f = 0; f < nfaces; f++) {
    if (!tangential[f]) continue;
    const double factor = 1.0 + x[0] + x[1] * dot3(&n[3 * f], t) + x[2] * dot3(&n[3 * f], w);
    const double bounded = std::min(1.5, std::max(0.5, factor));
    area[f] *= bounded;
    weight[f] *= bounded;
  }
  return true;
}

// The edge of an axis-aligned block (unit direction e) lacks the bonds of two sides, and its
// bonds with a component along e carry less of the force along the edge than in the bulk (fcc:
// 1/2). Their areas (|n.e| >= TANGENT_COS) are scaled by the factor that makes the element's
// fabric along the edge, (1/V) sum q S (n.e)^2, equal to its bulk value 1: 2 for fcc, 1 for sc.
inline double edge_area_factor(int nfaces, const double *weight, const double *n, const double *e)
{
  double along = 0.0, other = 0.0;
  for (int f = 0; f < nfaces; f++) {
    const double ne = dot3(&n[3 * f], e);
    if (std::fabs(ne) >= TANGENT_COS)
      along += weight[f] * ne * ne;
    else
      other += weight[f] * ne * ne;
  }
  if (along <= 0.0) return 1.0;
  const double c = (1.0 - other) / along;
  return c < 1.0 ? 1.0 : (c > 3.0 ? 3.0 : c);
}

// The kinematic mean stress K (1/V) sum q S n.deps.n = K F:deps of an element whose fabric F
// lacks its outer bonds overestimates the trace of its strain: its open sides are free of
// traction, and the strain normal to them is the Poisson contraction, which F weighs by less
// than 1 (a (100) fcc face: F = diag(1, 1, 1/2), the trace 1.375 times too large at nu = 0.3).
// The factor on F:deps that gives the true trace for the stress state of the surface, from the
// fabric l0, l1, l2 along its open directions first (surface_fabric()): one open direction (a
// face, plane stress in the l1-l2 plane, equibiaxial weighting)
// 2 (1 - 2 nu) / ((1 - nu)(l1 + l2) - 2 nu l0); two (an edge, uniaxial stress along l2)
// (1 - 2 nu) / (l2 - nu (l0 + l1)); none (the bulk, F = I) and three (a corner) 1.
inline double surface_trace_scale(const double *l, int open, double nu)
{
  if (open == 1) return 2.0 * (1.0 - 2.0 * nu) / ((1.0 - nu) * (l[1] + l[2]) - 2.0 * nu * l[0]);
  if (open == 2) return (1.0 - 2.0 * nu) / (l[2] - nu * (l[0] + l[1]));
  return 1.0;
}

// An eigenvalue of a 2d fabric below PARTIAL_FABRIC is an open direction (1/2 across the edges
// of hexagonal packings).
constexpr double PARTIAL_FABRIC = 0.9;
// 3d: a direction in the tangent plane of a surface cell is open where the fabric along it is
// below OPEN_TANGENT_FABRIC: 1/2 across the edges and at the corners of sc and fcc blocks. On an
// irregular face (a conforming packing) the tangential fabric scatters down to about 0.8, which
// an eigenvalue threshold of 0.9 would count as an edge for half of its elements.
constexpr double OPEN_TANGENT_FABRIC = 0.7;

// 3d: the fabric of a surface cell (Voigt) seen from its outward normal u: l[0] = u.F.u, then
// the two eigenvalues of F in the plane normal to u, ascending. Returns the number of open
// directions, u and the tangential ones below OPEN_TANGENT_FABRIC (which come first in l).
inline int surface_fabric(const double *fabric, const double *u, double *l)
{
  const double F[3][3] = {{fabric[0], fabric[3], fabric[4]},
                          {fabric[3], fabric[1], fabric[5]},
                          {fabric[4], fabric[5], fabric[2]}};
  // an orthonormal basis t, w of the tangent plane
  const int least = (std::fabs(u[0]) <= std::fabs(u[1]) && std::fabs(u[0]) <= std::fabs(u[2]))
      ? 0
      : (std::fabs(u[1]) <= std::fabs(u[2]) ? 1 : 2);
  double axis[3] = {0.0, 0.0, 0.0};
  axis[least] = 1.0;
  double t[3], w[3];
  cross3(u, axis, t);
  const double tlen = std::sqrt(dot3(t, t));
  for (double &c : t) c /= tlen;
  cross3(u, t, w);
  auto along = [&F](const double *a, const double *b) {
    double sum = 0.0;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) sum += a[i] * F[i][j] * b[j];
    return sum;
  };
  const double tt = along(t, t), ww = along(w, w), tw = along(t, w);
  const double mean = 0.5 * (tt + ww), half = std::sqrt(0.25 * (tt - ww) * (tt - ww) + tw * tw);
  l[0] = along(u, u);
  l[1] = mean - half;
  l[2] = mean + half;
  return 1 + (l[1] < OPEN_TANGENT_FABRIC) + (l[2] < OPEN_TANGENT_FABRIC);
}

// 2d, the in-plane trace: an edge of the body (one open direction of the in-plane fabric,
// eigenvalues l0 <= l1) in uniaxial stress along it contracts across it by nu2 times the strain
// along it, with nu2 = nu in plane stress and nu/(1 - nu) in plane strain: the factor
// (1 - nu2)/(l1 - nu2 l0); 1 in the bulk and at corners.
inline double planar_surface_trace_scale(const double *l, int open, double nu2)
{
  return open == 1 ? (1.0 - nu2) / (l[1] - nu2 * l[0]) : 1.0;
}

// The fabric of a surface cell along its open directions, which come first in l, and how many
// there are: in 3d surface_fabric() (u the outward normal); in 2d the two eigenvalues of the
// in-plane fabric, ascending, open below PARTIAL_FABRIC.
inline int surface_open_directions(const double *fabric, const double *u, bool planar, double *l)
{
  if (!planar) return surface_fabric(fabric, u, l);
  const double mean = 0.5 * (fabric[0] + fabric[1]);
  const double radius =
      std::sqrt(0.25 * (fabric[0] - fabric[1]) * (fabric[0] - fabric[1]) + fabric[3] * fabric[3]);
  l[0] = mean - radius;
  l[1] = mean + radius;
  return (l[0] < PARTIAL_FABRIC) + (l[1] < PARTIAL_FABRIC);
}

// A pressure p on the open sides of a surface element (fix mca/pressure) loads them normal to
// themselves, and the strain there is then not the traction-free contraction the trace scale s
// assumes: across its open directions (their fabric l[0 .. open-1], lo the mean) it is smaller
// by p open/(open lambda + 2G) in sum, of which F weighs lo. The true trace is then
// s F:deps + c dp with c = -open (1 - s lo)/(open lambda + 2G); exact where s is (one open
// direction with l1 = l2 = 1 in 3d, an edge in 2d; uniaxial strain normal to a pressed fcc (100)
// face). lambda: in 2d the in-plane one of plane stress or strain.
inline double pressure_trace_coefficient(const double *l, int open, double s, double lambda,
                                         double G)
{
  if (open == 0) return 0.0;
  double sum = 0.0;
  for (int k = 0; k < open; k++) sum += l[k];
  return -open * (1.0 - s * sum / open) / (open * lambda + 2.0 * G);
}

// Whether two surface elements' open area vectors a and b (fix mca/pressure) belong to one
// surface: within 37 degrees (cosine 0.8). An irregular cell's own one tilts against the surface;
// across an edge or a corner two differ by 45 degrees or more.
inline bool same_surface(const double *a, const double *b)
{
  constexpr double SAME_SURFACE = 0.8;
  return dot3(a, b) > SAME_SURFACE * std::sqrt(dot3(a, a) * dot3(b, b));
}

// The force of a pressure p on an element's open sides of area vector A: its component along the
// surface's normal m (any length; the sum of A over the element and its neighbours on the same
// surface), p (A.m) m/|m|^2; zero without a normal.
inline void surface_push(const double *A, const double *m, double p, double *force)
{
  const double m2 = dot3(m, m);
  const double along = m2 > 0.0 ? dot3(A, m) / m2 : 0.0;
  for (int k = 0; k < 3; k++) force[k] = p * along * m[k];
}

// Largest component of (1/V) sum q S n n - I (Voigt fabric), the identity being the in-plane one
// in 2d (where no bond has a z component).
inline double fabric_deviation(const double *fabric, int dimension)
{
  double dev = 0.0;
  for (int k = 0; k < 6; k++) {
    if (dimension == 2 && (k == 2 || k == 4 || k == 5)) continue;
    dev = std::max(dev, std::fabs(fabric[k] - (k < 3 ? 1.0 : 0.0)));
  }
  return dev;
}

// The averaged stress (4), (1/V) sum q S sym(n (x) T), is sym(F s) under a uniform stress s
// whose tractions T = s n the bonds carry, F = (1/V) sum q S n n their fabric: s itself only where
// F = I (closed cells of sc, fcc, hcp). Solves sym(F s) = M for s (Voigt xx yy zz xy xz yz; in
// 2d the in-plane components, zz xz yz of M kept): the stress of any cell, open or closed, from
// its bonds, exact for a uniform stress. False where F has a direction without bonds (fewer than
// three bond directions in 3d, two in 2d); s is then M.
inline bool fabric_corrected_stress(const double *F, const double *M, int dimension, double *s)
{
  // the components solved for, and sym(F E) for each unit Voigt tensor E, row by row
  static constexpr int IJ[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  static constexpr int PLANAR[3] = {0, 1, 3};
  static constexpr int SPATIAL[6] = {0, 1, 2, 3, 4, 5};
  const int n = dimension == 2 ? 3 : 6;
  const int *comp = dimension == 2 ? PLANAR : SPATIAL;
  auto f = [F](int i, int j) {
    static constexpr int VOIGT[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
    return F[VOIGT[i][j]];
  };
  double A[6][7];
  for (int r = 0; r < n; r++) {
    const int i = IJ[comp[r]][0], j = IJ[comp[r]][1];
    for (int c = 0; c < n; c++) {
      // (F E + E F^T)/2 at (i, j), E the symmetric unit tensor of component comp[c]
      const int k = IJ[comp[c]][0], l = IJ[comp[c]][1];
      double v = 0.0;
      if (j == l) v += f(i, k);
      if (j == k && k != l) v += f(i, l);
      if (i == l) v += f(k, j);
      if (i == k && k != l) v += f(l, j);
      A[r][c] = 0.5 * v;
    }
    A[r][n] = M[comp[r]];
  }
  for (int k = 0; k < 6; k++) s[k] = M[k];
  // Gaussian elimination with partial pivoting; the fabric's scale is 1
  constexpr double SINGULAR = 1e-6;
  for (int c = 0; c < n; c++) {
    int pivot = c;
    for (int r = c + 1; r < n; r++)
      if (std::fabs(A[r][c]) > std::fabs(A[pivot][c])) pivot = r;
    if (!(std::fabs(A[pivot][c]) > SINGULAR)) return false;
    for (int k = 0; k <= n; k++) std::swap(A[c][k], A[pivot][k]);
    for (int r = c + 1; r < n; r++) {
      const double factor = A[r][c] / A[c][c];
      for (int k = c; k <= n; k++) A[r][k] -= factor * A[c][k];
    }
  }
  for (int r = n - 1; r >= 0; r--) {
    double v = A[r][n];
    for (int c = r + 1; c < n; c++) v -= A[r][c] * s[comp[c]];
    s[comp[r]] = v / A[r][r];
  }
  return true;
}

// Stress intensity (5), the von Mises equivalent stress, of a Voigt tensor, and its square.
inline double stress_intensity_squared(const double *s)
{
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return 0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
}

inline double stress_intensity(const double *s)
{
  return std::sqrt(stress_intensity_squared(s));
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
