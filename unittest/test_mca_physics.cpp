// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// The pure functions of the formalism: splits (7)-(8), the mean-stress coefficient, objectivity
// of the stored tangential stress, the averaged stress, the step of a pair, the contact life
// cycle, principal stresses, the fracture criteria (11)-(12), the friction laws and the
// material file parser.
#include "mca_contact.h"
#include "mca_fracture.h"
#include "mca_material.h"
#include "mca_physics.h"
#include "mca_plasticity.h"
#include "mca_principal_stress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace MCA;

TEST(Physics, MeanStressCoefficientIsThreeNuOverOnePlusNu)
{
  for (double nu : {0.0, 0.1, 0.25, 0.3, 0.45, 0.499}) {
    const double E = 1.0, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
    EXPECT_NEAR(mean_stress_coefficient(K, G), 3 * nu / (1 + nu), 1e-12) << nu;
  }
}

TEST(Physics, NormalSplitSatisfiesBothConditionsOfEq7)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  for (int n = 0; n < 100; n++) {
    const double Gi = u(rng), Gj = u(rng), qi = u(rng), qj = u(rng), ai = u(rng), aj = u(rng);
    const double dr = u(rng) - 1.5;
    double kt, kt_swapped;
    const double ds = split_pair_increment(dr, Gi, qi, ai, Gj, qj, aj, kt);
    // recover the element strains: 2G e + a dm = ds on each side; they must add up to dr
    const double ei = (ds - ai) / (2 * Gi), ej = (ds - aj) / (2 * Gj);
    EXPECT_NEAR(ei * qi + ej * qj, dr, 1e-12);
    EXPECT_NEAR(ds, split_pair_increment(dr, Gj, qj, aj, Gi, qi, ai, kt_swapped),
                1e-12);    // i <-> j
    EXPECT_DOUBLE_EQ(kt, kt_swapped);
  }
}

TEST(Physics, ShearSplitSatisfiesEq8)
{
  const double Gi = 2.0, Gj = 0.5, qi = 0.7, qj = 1.3, dut = 1e-3;
  double kt;
  split_pair_increment(0.0, Gi, qi, 0.0, Gj, qj, 0.0, kt);
  const double dtau = kt * dut;
  const double gi = dtau / (2 * Gi), gj = dtau / (2 * Gj);
  EXPECT_NEAR(gi * qi + gj * qj, dut, 1e-15);
}

TEST(Physics, EqualElementsReduceToPrototype)
{
  // equal material and size: d sigma = G dr / q + a dm_mean, d tau = G du / q
  const double G = 3.0, q = 0.5, a = 0.4;
  double kt;
  EXPECT_DOUBLE_EQ(split_pair_increment(1e-3, G, q, a * 2.0, G, q, a * 2.0, kt),
                   G * 1e-3 / q + a * 2.0);
  EXPECT_DOUBLE_EQ(kt, G / q);
}

TEST(Physics, SurfaceDistanceIsRadicalPlane)
{
  EXPECT_DOUBLE_EQ(surface_distance(2.0, 1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(surface_distance(3.0, 1.0, 2.0), 1.0);    // touching: q = R
  EXPECT_DOUBLE_EQ(surface_distance(3.3, 1.0, 2.0) + surface_distance(3.3, 2.0, 1.0), 3.3);
}

// Files keep the order of values they always had: an unbonded pair's Dieterich state at slot 12,
// its bond-forming clock at 13; a bond's contact-point offset in slots 12-14 as in the record,
// and its cohesive law in slots 15-16 wherever the record keeps it
TEST(Physics, FilesKeepTheRecordOrderOfEarlierVersions)
{
  for (const int law : {0, (int) H_LAW, (int) H_LAW_AFTER_OFFSETS}) {
    double contact[H_SIZE] = {};
    contact[H_STATE] = CONTACT;
    contact[H_CLOCK] = 3e-7;
    contact[H_THETA] = 5e-4;
    to_file_order(contact, law);
    EXPECT_EQ(contact[12], 5e-4);
    EXPECT_EQ(contact[13], 3e-7);
    from_file_order(contact, law);
    EXPECT_EQ(contact[H_CLOCK], 3e-7);
    EXPECT_EQ(contact[H_THETA], 5e-4);
  }
  double bond[H_SIZE] = {};
  bond[H_STATE] = BONDED;
  for (int k = 0; k < 3; k++) bond[H_OFFSET + k] = k + 1.0;
  bond[H_LAW_AFTER_OFFSETS + LAW_SLOPE] = 2e20;
  bond[H_LAW_AFTER_OFFSETS + LAW_STRENGTH] = 1e7;
  to_file_order(bond, H_LAW_AFTER_OFFSETS);
  for (int k = 0; k < 3; k++) EXPECT_EQ(bond[12 + k], k + 1.0);
  EXPECT_EQ(bond[15], 2e20);
  EXPECT_EQ(bond[16], 1e7);
  // a scene whose bonds have no offsets keeps the law in their place
  double softening_bond[H_SIZE] = {};
  softening_bond[H_STATE] = BONDED;
  softening_bond[H_LAW + LAW_SLOPE] = 2e20;
  softening_bond[H_LAW + LAW_STRENGTH] = 1e7;
  to_file_order(softening_bond, H_LAW);
  EXPECT_EQ(softening_bond[12], 0.0);
  EXPECT_EQ(softening_bond[13], 0.0);
  EXPECT_EQ(softening_bond[15], 2e20);
  EXPECT_EQ(softening_bond[16], 1e7);
  from_file_order(softening_bond, H_LAW);
  EXPECT_EQ(softening_bond[H_LAW + LAW_SLOPE], 2e20);
  EXPECT_EQ(softening_bond[H_LAW + LAW_STRENGTH], 1e7);
}

TEST(Physics, RotateWithPairIsARotation)
{
  // a pair turning by an angle: the in-plane tangential part turns with it, the out-of-plane
  // part stays, exactly (the old axis is given unscaled, with its length)
  const double a[3] = {2.5, 0, 0}, la = 2.5;
  for (const double angle : {0.01, 1.0}) {
    const double c = std::cos(angle), s = std::sin(angle);
    const double b[3] = {c, s, 0};
    double v[3] = {0, 2, 1};
    rotate_with_pair(a, la, b, 0.0, v);
    EXPECT_NEAR(v[0], -2 * s, 1e-14);
    EXPECT_NEAR(v[1], 2 * c, 1e-14);
    EXPECT_NEAR(v[2], 1, 1e-14);
    EXPECT_NEAR(dot3(v, b), 0.0, 1e-15);
  }
  // spin about the pair axis, by the angle to its third order (psi^3/12 = 8e-11)
  const double psi = 1e-3, axis[3] = {1, 0, 0};
  double w[3] = {0, 1, 0};
  rotate_with_pair(axis, 1.0, axis, psi, w);
  EXPECT_NEAR(w[1], std::cos(psi), 1e-12);
  EXPECT_NEAR(w[2], std::sin(psi), 1e-10);
  // a component along the old axis (round-off of earlier steps) does not survive the turn: the
  // result is tangential to the new axis, so no normal part accumulates over the steps
  const double b[3] = {0.6, 0.8, 0.0};
  double u[3] = {1e-3, 2.0, 1.0};
  rotate_with_pair(a, la, b, 0.02, u);
  EXPECT_NEAR(dot3(u, b), 0.0, 1e-15);
}

TEST(Physics, SurfaceAreaFactorIsExactForCubicFaces)
{
  const double u[3] = {0, 0, 1};    // outward normal of a (001) face
  // fcc: 4 bonds in the face plane and 4 below, weight qS/V = 1/4 each
  std::vector<double> n, w;
  const double h = 1 / std::sqrt(2.0);
  for (const auto &v : std::vector<std::array<double, 3>>{{h, h, 0},
                                                          {h, -h, 0},
                                                          {-h, h, 0},
                                                          {-h, -h, 0},
                                                          {h, 0, -h},
                                                          {-h, 0, -h},
                                                          {0, h, -h},
                                                          {0, -h, -h}}) {
    n.insert(n.end(), v.begin(), v.end());
    w.push_back(0.25);
  }
  EXPECT_NEAR(surface_area_factor(8, w.data(), n.data(), u), 1.5, 1e-14);
  // sc: 4 bonds in the face plane and 1 below, weight 1/2 each: nothing is missing in-plane
  n = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, -1};
  w = {0.5, 0.5, 0.5, 0.5, 0.5};
  EXPECT_NEAR(surface_area_factor(5, w.data(), n.data(), u), 1.0, 1e-14);
}

TEST(Physics, BalancedSurfaceFacesCarryAStressAlongTheSurfaceInBalance)
{
  // an fcc (001) face cell after its area factor: 4 faces in the plane of area 0.75, weight
  // 0.375, and 4 below of area 0.5, weight 0.25; one inner face larger (an irregular packing)
  // leaves the bonded faces a tangential area vector, which the balance cancels in the plane's
  // faces, keeping their tangential fabric sum; a regular cell is left as it is
  const double u[3] = {0, 0, 1}, h = 1 / std::sqrt(2.0);
  const std::vector<std::array<double, 3>> normals = {{h, h, 0},   {h, -h, 0}, {-h, h, 0},
                                                      {-h, -h, 0}, {h, 0, -h}, {-h, 0, -h},
                                                      {0, h, -h},  {0, -h, -h}};
  std::vector<double> n;
  for (const auto &v : normals) n.insert(n.end(), v.begin(), v.end());
  const bool tangential[8] = {true, true, true, true, false, false, false, false};
  auto sums = [&](const std::vector<double> &area, const std::vector<double> &weight,
                  double *vector, double &fabric) {
    vector[0] = vector[1] = vector[2] = fabric = 0.0;
    for (int f = 0; f < 8; f++) {
      for (int k = 0; k < 3; k++) vector[k] += area[f] * n[3 * f + k];
      if (tangential[f]) fabric += weight[f] * (1.0 - n[3 * f + 2] * n[3 * f + 2]);
    }
  };
  std::vector<double> area = {0.75, 0.75, 0.75, 0.75, 0.5, 0.5, 0.5, 0.5};
  std::vector<double> weight = {0.375, 0.375, 0.375, 0.375, 0.25, 0.25, 0.25, 0.25};
  EXPECT_FALSE(balance_tangential_areas(8, area.data(), weight.data(), n.data(), tangential, u));
  EXPECT_EQ(area[0], 0.75);
  area[4] = 0.6;    // the face below towards +x
  weight[4] = 0.3;
  double before[3], after[3], fabric_before, fabric_after;
  sums(area, weight, before, fabric_before);
  EXPECT_GT(std::fabs(before[0]), 0.05);
  EXPECT_TRUE(balance_tangential_areas(8, area.data(), weight.data(), n.data(), tangential, u));
  sums(area, weight, after, fabric_after);
  EXPECT_NEAR(after[0], 0.0, 1e-14);
  EXPECT_NEAR(after[1], 0.0, 1e-14);
  EXPECT_NEAR(after[2], before[2], 1e-14);    // the normal part: the faces below are kept
  EXPECT_NEAR(fabric_after, fabric_before, 1e-14);
  // the faces of the plane towards +x shrink, those towards -x grow
  EXPECT_LT(area[0], 0.75);
  EXPECT_GT(area[2], 0.75);
}

TEST(Physics, EdgeAreaFactorRestoresTheFabricAlongTheEdge)
{
  // the edge along z of an fcc block: 5 bonds of weight 1/4, 4 of them with n_z^2 = 1/2
  const double r = 1.0 / std::sqrt(2.0), e[3] = {0, 0, 1};
  std::vector<double> n = {-r, -r, 0, -r, 0, r, -r, 0, -r, 0, -r, r, 0, -r, -r};
  std::vector<double> w(5, 0.25);
  EXPECT_NEAR(edge_area_factor(5, w.data(), n.data(), e), 2.0, 1e-14);
  // sc: the two bonds along the edge carry it as in the bulk
  n = {0, 0, 1, 0, 0, -1, -1, 0, 0, 0, -1, 0};
  w = {0.5, 0.5, 0.5, 0.5};
  EXPECT_NEAR(edge_area_factor(4, w.data(), n.data(), e), 1.0, 1e-14);
}

TEST(Physics, SurfaceTraceScaleGivesTheTraceOfTheSurfaceStrain)
{
  for (double nu : {-0.3, 0.0, 0.25, 0.3, 0.45}) {
    const double bulk[3] = {1, 1, 1}, corner[3] = {0.5, 0.5, 0.5};
    EXPECT_EQ(surface_trace_scale(bulk, 0, nu), 1.0);
    EXPECT_EQ(surface_trace_scale(corner, 3, nu), 1.0);
    // a face with the normal fabric l0: plane stress, equal strains e in the plane; its fabric
    // weighs the normal contraction -2 nu/(1 - nu) e by l0
    for (double l0 : {0.5, 0.7}) {
      const double l[3] = {l0, 1.0, 1.0}, e = 1e-3;
      const double ezz = -2.0 * nu / (1.0 - nu) * e;
      EXPECT_NEAR(surface_trace_scale(l, 1, nu) * (l[1] * e + l[2] * e + l0 * ezz), 2 * e + ezz,
                  1e-15)
          << nu << " " << l0;
    }
    // an edge with fabric (1/2, 3/4) across it and 1 along it, stretched along it (uniaxial)
    const double l[3] = {0.5, 0.75, 1.0}, e = 1e-3;
    EXPECT_NEAR(surface_trace_scale(l, 2, nu) * (l[2] * e - nu * e * (l[0] + l[1])),
                (1 - 2 * nu) * e, 1e-15)
        << nu;
  }
  // the (100) fcc face at nu = 0.3: the measured trace is 1.375 times the true one
  const double face[3] = {0.5, 1.0, 1.0};
  EXPECT_NEAR(surface_trace_scale(face, 1, 0.3), 1.0 / 1.375, 1e-14);
}

TEST(Physics, PressurePushesAlongTheSurfaceNormal)
{
  // a cell's open area vector tilted by 15 degrees against the surface normal z: the push is its
  // normal component, along z; one parallel to the normal is pushed by p A; no normal, no push
  const double p = 2.0e6, t = std::tan(15.0 * M_PI / 180.0);
  const double tilted[3] = {0.3 * t, 0.0, 0.3}, normal[3] = {0.0, 0.0, 5.0};
  double force[3];
  surface_push(tilted, normal, p, force);
  EXPECT_DOUBLE_EQ(force[0], 0.0);
  EXPECT_DOUBLE_EQ(force[1], 0.0);
  EXPECT_DOUBLE_EQ(force[2], p * 0.3);
  const double along[3] = {0.0, 0.0, 0.3};
  surface_push(along, normal, p, force);
  EXPECT_DOUBLE_EQ(force[2], p * 0.3);
  const double none[3] = {0.0, 0.0, 0.0};
  surface_push(tilted, none, p, force);
  EXPECT_TRUE(force[0] == 0.0 && force[1] == 0.0 && force[2] == 0.0);
  // neighbours on one surface: within 37 degrees; across an fcc edge (45) or a cube edge (90) not,
  // and a cell without an open side on none
  const double near[3] = {std::tan(30.0 * M_PI / 180.0), 0.0, 1.0};
  const double edge[3] = {1.0, 0.0, 1.0}, side[3] = {1.0, 0.0, 0.0};
  EXPECT_TRUE(same_surface(along, near));
  EXPECT_FALSE(same_surface(along, edge));
  EXPECT_FALSE(same_surface(along, side));
  EXPECT_FALSE(same_surface(along, none));
}

TEST(Physics, SurfaceFabricCountsTheOpenDirectionsFromTheNormal)
{
  // the fabric of an fcc block's elements (Voigt, as pair_style mca scales their areas): an edge
  // along x with its outward diagonal normal, a corner, a (001) face
  const double r = 1.0 / std::sqrt(2.0), s = 1.0 / std::sqrt(3.0);
  const double edge[6] = {0.875, 0.5625, 0.5625, 0, 0, 0.0625}, edge_u[3] = {0, -r, -r};
  const double corner[6] = {0.3125, 0.3125, 0.3125, 0.078125, 0.078125, 0.078125};
  const double corner_u[3] = {-s, -s, -s};
  const double face[6] = {1.0625, 1.0625, 0.5, 0, 0, 0}, face_u[3] = {0, 0, -1};
  double l[3];
  ASSERT_EQ(surface_fabric(edge, edge_u, l), 2);
  EXPECT_NEAR(l[0], 0.625, 1e-15);
  EXPECT_NEAR(l[1], 0.5, 1e-15);
  EXPECT_NEAR(l[2], 0.875, 1e-15);
  EXPECT_EQ(surface_fabric(corner, corner_u, l), 3);
  ASSERT_EQ(surface_fabric(face, face_u, l), 1);
  EXPECT_NEAR(l[0], 0.5, 1e-15);
  EXPECT_NEAR(l[1] + l[2], 2.125, 1e-15);
  // an irregular face of a conforming packing, tilted: tangential fabric 0.8 and 1.2, normal
  // 0.6, all in a frame turned about z; its eigenvalues 0.6 and 0.8 would make it an edge
  const double c = std::cos(0.3), n = std::sin(0.3);
  const double u[3] = {0, -c, -n}, t[3] = {0, -n, c}, w[3] = {1, 0, 0};
  double irregular[6];
  for (int k = 0; k < 6; k++) {
    const int a[6] = {0, 1, 2, 0, 0, 1}, b[6] = {0, 1, 2, 1, 2, 2};
    irregular[k] = 0.6 * u[a[k]] * u[b[k]] + 0.8 * t[a[k]] * t[b[k]] + 1.2 * w[a[k]] * w[b[k]];
  }
  ASSERT_EQ(surface_fabric(irregular, u, l), 1);
  EXPECT_NEAR(l[0], 0.6, 1e-14);
  EXPECT_NEAR(l[1], 0.8, 1e-14);
  EXPECT_NEAR(l[2], 1.2, 1e-14);
  // 2d: the in-plane eigenvalues, open below 0.9 (the normal is not needed): an edge of a
  // hexagonal packing along x, and a corner
  const double edge2d[6] = {1.0, 0.5, 0, 0, 0, 0}, corner2d[6] = {0.5, 0.5, 0, 0.1, 0, 0};
  ASSERT_EQ(surface_open_directions(edge2d, face_u, true, l), 1);
  EXPECT_EQ(l[0], 0.5);
  EXPECT_EQ(l[1], 1.0);
  EXPECT_EQ(surface_open_directions(corner2d, face_u, true, l), 2);
  EXPECT_EQ(surface_open_directions(edge, edge_u, false, l), 2);
}

TEST(Physics, PlanarSurfaceTraceScaleGivesTheInPlaneTraceOfTheEdgeStrain)
{
  // an edge of a 2d body stretched along it (uniaxial): the strain across it is -nu2 e, which
  // its fabric weighs by l0; nu2 = nu in plane stress, nu/(1 - nu) in plane strain
  for (double nu : {-0.3, 0.0, 0.25, 0.3, 0.45})
    for (double nu2 : {nu, nu / (1 - nu)})
      for (double l0 : {0.5, 0.7}) {
        const double l[2] = {l0, 1.0}, e = 1e-3;
        EXPECT_NEAR(planar_surface_trace_scale(l, 1, nu2) * (e - nu2 * e * l0), (1 - nu2) * e,
                    1e-15);
      }
  const double bulk[2] = {1.0, 1.0}, corner[2] = {0.5, 0.5};
  EXPECT_EQ(planar_surface_trace_scale(bulk, 0, 0.3), 1.0);
  EXPECT_EQ(planar_surface_trace_scale(corner, 2, 0.3), 1.0);
}

TEST(Physics, StressIntensityOfUniaxialAndShear)
{
  const double uni[6] = {5, 0, 0, 0, 0, 0}, shear[6] = {0, 0, 0, 1, 0, 0};
  EXPECT_DOUBLE_EQ(stress_intensity(uni), 5.0);
  EXPECT_DOUBLE_EQ(stress_intensity(shear), std::sqrt(3.0));
}

// (bit for bit in LAMMPS' baseline build; a build that contracts into FMA may round otherwise)
TEST(Physics, TensorSumsInVectorRegistersAreThePlainSums)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; trial++) {
    double a[6], b[6], plain[6];
    for (int k = 0; k < 6; k++) a[k] = plain[k] = 1e8 * u(rng);
    for (double &v : b) v = u(rng);
    const double w = 1e-3 * u(rng);
    add_scaled_tensor(a, w, b);
    for (int k = 0; k < 6; k++) plain[k] += w * b[k];
    for (int k = 0; k < 6; k++) EXPECT_DOUBLE_EQ(a[k], plain[k]);
  }
}

TEST(Physics, AveragedStressOfFccShellIsIsotropic)
{
  // (1/V) sum q S n n over the 12 fcc neighbours with V = d^3/sqrt2, S = d^2/(2 sqrt2), q = d/2
  const double d = 1.0, V = d * d * d / std::sqrt(2.0), S = d * d / (2 * std::sqrt(2.0));
  double s6[6] = {0, 0, 0, 0, 0, 0};
  const double zero[3] = {0, 0, 0};
  const int nb[12][3] = {{1, 1, 0},  {1, -1, 0},  {-1, 1, 0}, {-1, -1, 0}, {1, 0, 1},  {1, 0, -1},
                         {-1, 0, 1}, {-1, 0, -1}, {0, 1, 1},  {0, 1, -1},  {0, -1, 1}, {0, -1, -1}};
  for (const auto &v : nb) {
    const double n[3] = {v[0] / std::sqrt(2.0), v[1] / std::sqrt(2.0), v[2] / std::sqrt(2.0)};
    double t6[6];
    pair_stress_tensor(S, n, 1.0, zero, t6);
    for (int k = 0; k < 6; k++) s6[k] += 0.5 * d / V * t6[k];
  }
  for (int k = 0; k < 3; k++) EXPECT_NEAR(s6[k], 1.0, 1e-14);
  for (int k = 3; k < 6; k++) EXPECT_NEAR(s6[k], 0.0, 1e-14);
}

TEST(PairStep, TranslationAndRotationAddNoStressAStretchAddsTheSplit)
{
  // two like elements (G, radius R) bonded along x at r = 2R
  const double G = 8e10, R = 1.0 / 2048, dt = 1e-7;    // positions exact in binary
  double h[H_SIZE] = {};
  h[H_STATE] = BONDED;
  h[H_AREA] = 4 * R * R;
  h[H_ROLD] = 2 * R;
  h[H_DOLD] = 2 * R;
  const double still[3] = {0, 0, 0};
  const double xi[3] = {0.25, 0.5, 0.125};
  // a translation of both: no stress, no work
  {
    const double xj[3] = {xi[0] + 2 * R, xi[1], xi[2]};
    PairGeometry g(xi, xj);
    g.finish(R, R);
    PairStep step;
    advance_pair(h, g, {G, 0.0, still}, {G, 0.0, still}, dt, step);
    add_bond_work(h, step);
    EXPECT_EQ(h[H_SIGMA], 0.0);
    EXPECT_EQ(h[H_TAU] * h[H_TAU] + h[H_TAU + 1] * h[H_TAU + 1] + h[H_TAU + 2] * h[H_TAU + 2], 0.0);
    EXPECT_EQ(h[H_WORK], 0.0);
    EXPECT_NEAR(step.stiffness, 2 * G / (2 * R), 1e-14 * G / R);
  }
  // the pair turns about z by the angle w dt together with both elements: no stress
  {
    const double w = 1e3, a = w * dt;
    const double spin[3] = {0, 0, w};
    const double xj[3] = {xi[0] + 2 * R * std::cos(a), xi[1] + 2 * R * std::sin(a), xi[2]};
    PairGeometry g(xi, xj);
    g.finish(R, R);
    PairStep step;
    advance_pair(h, g, {G, 0.0, spin}, {G, 0.0, spin}, dt, step);
    EXPECT_NEAR(h[H_SIGMA], 0.0, 1e-12 * G);
    // third order in the angle: the rotation's own error
    for (int k = 0; k < 3; k++) EXPECT_NEAR(h[H_TAU + k], 0.0, 1e-8 * G * a);
  }
  // a stretch dr: sigma grows by 2G dr / r at the middle of the step, and the stored work is
  // sigma dr / 2 S
  {
    double hs[H_SIZE] = {};
    hs[H_STATE] = BONDED;
    hs[H_AREA] = 4 * R * R;
    hs[H_ROLD] = 2 * R;
    hs[H_DOLD] = 2 * R;
    const double dr = 1e-9, origin[3] = {0, 0, 0};
    const double xj[3] = {2 * R + dr, 0, 0};
    PairGeometry g(origin, xj);
    g.finish(R, R);
    PairStep step;
    advance_pair(hs, g, {G, 0.0, still}, {G, 0.0, still}, dt, step);
    add_bond_work(hs, step);
    EXPECT_NEAR(hs[H_SIGMA], 2 * G * dr / (2 * R + 0.5 * dr), 1e-9 * hs[H_SIGMA]);
    EXPECT_NEAR(hs[H_WORK], 0.5 * hs[H_SIGMA] * dr * hs[H_AREA], 1e-6 * hs[H_WORK]);
  }
}

TEST(PairStep, ABondStretchedAndReleasedThroughTheSameLengthsCarriesNoStress)
{
  // the stiffness at the middle of each step makes a step and its reverse cancel, for like and
  // unlike elements: a bond that vibrates keeps no stress (taken at the step's end, the stiffness
  // 2G/r left -G dr^2/r^2 per step, a pressure growing in any vibrating body)
  const double still[3] = {0, 0, 0}, R = 1.0 / 2048, dr = 2e-9;
  for (const bool alike : {true, false}) {
    const double Rj = alike ? R : 1.5 * R, Gj = alike ? 8e10 : 2e10;
    double h[H_SIZE] = {};
    h[H_STATE] = BONDED;
    h[H_AREA] = 4 * R * R;
    h[H_ROLD] = R + Rj;
    h[H_DOLD] = R + Rj;
    const double xi[3] = {0, 0, 0};
    double peak = 0.0;
    for (int n = 1; n <= 200; n++) {
      const int out = n <= 100 ? n : 200 - n;
      const double xj[3] = {R + Rj + out * dr, 0, 0};
      PairGeometry g(xi, xj);
      g.finish(R, Rj, alike);
      PairStep step;
      advance_pair(h, g, {8e10, 0.0, still}, {Gj, 0.0, still}, 1e-8, step, nullptr, alike);
      peak = std::max(peak, h[H_SIGMA]);
    }
    EXPECT_GT(peak, 5e6);
    EXPECT_NEAR(h[H_SIGMA], 0.0, 1e-13 * peak) << (alike ? "alike" : "unlike");
  }
}

TEST(PairStep, PassesAfterTheStepTakeItsGeometryFromTheRecord)
{
  // after advance_pair() the record holds the pair's length of the step: the later passes'
  // geometry from it is bit for bit the geometry from the positions; a contact that was not
  // advanced (contacts not interacting in the scene) takes its length anew
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double still[3] = {0, 0, 0}, Ri = 0.5e-3, Rj = 0.6e-3;
  for (int trial = 0; trial < 100; trial++) {
    double h[H_SIZE] = {};
    h[H_STATE] = trial % 2 ? BONDED : CONTACT;
    h[H_AREA] = 1e-6;
    const double xi[3] = {u(rng), u(rng), u(rng)};
    const double xj[3] = {xi[0] + 1e-3 * (1 + 0.01 * u(rng)), xi[1] + 1e-5 * u(rng),
                          xi[2] + 1e-5 * u(rng)};
    for (int k = 0; k < 3; k++) h[H_DOLD + k] = xj[k] - xi[k];
    h[H_ROLD] = std::sqrt(dot3(&h[H_DOLD], &h[H_DOLD]));
    const double xj_now[3] = {xj[0] + 1e-7 * u(rng), xj[1] + 1e-7 * u(rng), xj[2]};
    PairGeometry g(xi, xj_now);
    g.finish(Ri, Rj);
    PairStep step;
    advance_pair(h, g, {8e10, 0.0, still}, {7e10, 0.0, still}, 1e-8, step);
    for (const bool all_advanced : {true, false}) {
      PairGeometry later(xi, xj_now);
      finish_advanced_geometry(later, h, Ri, Rj, all_advanced);
      EXPECT_EQ(later.r, g.r);
      EXPECT_EQ(later.qi, g.qi);
      for (int k = 0; k < 3; k++) EXPECT_EQ(later.n[k], g.n[k]);
    }
    // a contact the step did not advance: its record's length is an older one
    h[H_STATE] = CONTACT;
    h[H_ROLD] = 2.0 * g.r;
    PairGeometry unadvanced(xi, xj_now);
    finish_advanced_geometry(unadvanced, h, Ri, Rj, false);
    EXPECT_EQ(unadvanced.r, g.r);
  }
}

TEST(PairStep, LikeElementsTakeTheSymmetricFormsToRoundOff)
{
  // two elements of one radius and one material, a general motion (stretch, shear, both spins,
  // mean-stress terms): the forms for like elements (alike) give what the general ones give
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double G = 8e10, R = 5e-4, dt = 1e-7, M = 2.7e11;
  for (int n = 0; n < 50; n++) {
    double h[2][H_SIZE] = {};
    h[0][H_STATE] = BONDED;
    h[0][H_AREA] = 4 * R * R;
    h[0][H_ROLD] = 2 * R;
    h[0][H_DOLD] = 2 * R;
    h[0][H_SIGMA] = 1e6 * u(rng);
    h[0][H_TAU + 1] = 1e6 * u(rng);
    h[0][H_TAU + 2] = 1e6 * u(rng);
    std::copy(h[0], h[0] + H_SIZE, h[1]);
    const double xi[3] = {0, 0, 0},
                 xj[3] = {2 * R * (1 + 1e-4 * u(rng)), 1e-4 * R * u(rng), 1e-4 * R * u(rng)};
    const double wi[3] = {1e3 * u(rng), 1e3 * u(rng), 1e3 * u(rng)};
    const double wj[3] = {1e3 * u(rng), 1e3 * u(rng), 1e3 * u(rng)};
    const double dmi = 1e3 * u(rng), dmj = 1e3 * u(rng);
    double share[2][2], force[2][4][3] = {}, F[3];
    for (const bool alike : {false, true}) {
      PairGeometry g(xi, xj);
      g.finish(R, R, alike);
      EXPECT_NEAR(g.qi, g.qj, 1e-15 * R);
      strain_trace_shares(h[alike], g.r, R, R, M, M, share[alike][0], share[alike][1], 0.0, alike);
      PairStep step;
      advance_pair(h[alike], g, {G, dmi, wi}, {G, dmj, wj}, dt, step, nullptr, alike);
      double *f[2] = {force[alike][0], force[alike][1]}, *t[2] = {force[alike][2], force[alike][3]};
      add_pair_force({f, t, nullptr, 2}, 0, 1, g, h[alike][H_AREA], h[alike][H_SIGMA],
                     &h[alike][H_TAU], F, nullptr, alike);
    }
    for (int k = 0; k < 2; k++)
      EXPECT_NEAR(share[1][k], share[0][k], 1e-12 * std::fabs(share[0][k]));
    for (int k = 0; k < H_BOND_SIZE; k++)
      EXPECT_NEAR(h[1][k], h[0][k], 1e-12 * (std::fabs(h[0][k]) + 1e-3 * R)) << "record " << k;
    for (int side = 0; side < 4; side++)
      for (int k = 0; k < 3; k++)
        EXPECT_NEAR(force[1][side][k], force[0][side][k], 1e-12 * 1e6 * 4 * R * R)
            << "force/torque " << side << " " << k;
  }
  double kt_general, kt_alike;
  EXPECT_NEAR(split_alike_increment(1e-9, G, 1.0 / (2 * R), 3.0, 5.0, kt_alike),
              split_pair_increment(1e-9, G, R, 3.0, G, R, 5.0, kt_general), 1e-12 * 1e3);
  EXPECT_NEAR(kt_alike, kt_general, 1e-15 * kt_general);
}

// A surface bond acts at a contact point offset by e from its axis: turning the elements relative
// to each other about the axis n x e stretches it by (w_j - w_i) x e . n dt, its force gives the
// elements the torques +-e x F, and the work of those torques over the turn is the work stored.
TEST(PairStep, OffsetContactPointStretchesWithTheRelativeRotationAndTakesItsTorque)
{
  const double G = 8e10, R = 1.0 / 2048, dt = 1e-7, w = 1e3;
  const double offset_length = SURFACE_OFFSET * R;
  double h[H_SIZE] = {};
  h[H_STATE] = BONDED;
  h[H_AREA] = 4 * R * R;
  h[H_ROLD] = 2 * R;
  h[H_DOLD] = 2 * R;
  h[H_OFFSET + 2] = offset_length;                               // e along z, the bond along x
  const double still[3] = {0, 0, 0}, turning[3] = {0, -w, 0};    // j turns about -y
  const double xi[3] = {0, 0, 0}, xj[3] = {2 * R, 0, 0};
  PairGeometry g(xi, xj);
  g.finish(R, R);
  PairStep step;
  advance_pair(h, g, {G, 0.0, still}, {G, 0.0, turning}, dt, step, &h[H_OFFSET]);
  add_bond_work(h, step);
  // (0, -w, 0) x (0, 0, e) = (-w e, 0, 0): the contact point moves toward i, the bond shortens
  const double dr = -w * offset_length * dt;
  EXPECT_NEAR(step.dr, dr, 1e-12 * std::fabs(dr));
  EXPECT_NEAR(h[H_SIGMA], step.stiffness * dr, 1e-9 * std::fabs(h[H_SIGMA]));
  // the turn about y leaves the offset where it was (its own turn is second order)
  EXPECT_NEAR(h[H_OFFSET + 2], offset_length, 1e-12 * offset_length);
  // torques: +-e x F, the force acting at the offset point of the interaction surface
  double f[2][3] = {}, t[2][3] = {};
  double *fp[2] = {f[0], f[1]}, *tp[2] = {t[0], t[1]};
  const Accumulators acc{fp, tp, nullptr, 2};
  double F[3];
  add_pair_force(acc, 0, 1, g, h[H_AREA], h[H_SIGMA], &h[H_TAU], F, &h[H_OFFSET]);
  // with the tangential stress the turn gives (its torque q n x S tau about the centres)
  double Ft[3], nxFt[3], exF[3];
  for (int k = 0; k < 3; k++) Ft[k] = h[H_AREA] * h[H_TAU + k];
  cross3(g.n, Ft, nxFt);
  cross3(&h[H_OFFSET], F, exF);
  ASSERT_GT(std::fabs(exF[1]), 0.0);
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(t[0][k], g.qi * nxFt[k] + exF[k], 1e-12 * std::fabs(exF[1])) << k;
    EXPECT_NEAR(t[1][k], g.qj * nxFt[k] - exF[k], 1e-12 * std::fabs(exF[1])) << k;
  }
  // the work of the torque on j over the turn (the stresses grew linearly from 0: half of the
  // final torque) is the work the bond stored
  const double torque_work = -0.5 * dot3(t[1], turning) * dt;
  EXPECT_NEAR(h[H_WORK], torque_work, 1e-9 * std::fabs(h[H_WORK]));
  EXPECT_GT(h[H_WORK], 0.0);
}

// each pair is computed once: its ghost side gets its share too (the owner sums it back)
TEST(PairStep, AccumulatorsWriteBothSidesOfAPair)
{
  double f[2][3] = {}, t[2][3] = {}, s[2][6] = {};
  double *fp[2] = {f[0], f[1]}, *tp[2] = {t[0], t[1]}, *sp[2] = {s[0], s[1]};
  const double xi[3] = {0, 0, 0}, xj[3] = {1, 0, 0}, tau[3] = {0, 2, 0};
  PairGeometry g(xi, xj);
  g.finish(0.5, 0.5);
  const Accumulators acc{fp, tp, sp, 1};    // element 1 is a ghost
  double F[3];
  add_pair_force(acc, 0, 1, g, 3.0, 5.0, tau, F);
  add_pair_stress(acc, 0, 1, g, 3.0, 5.0, tau);
  EXPECT_EQ(F[0], 15.0);
  EXPECT_EQ(F[1], 6.0);
  EXPECT_EQ(t[0][2], 0.5 * 6.0);    // q n x F_t
  EXPECT_EQ(f[1][0], -15.0);
  EXPECT_EQ(t[1][2], 0.5 * 6.0);
  EXPECT_EQ(s[0][0], 0.5 * 15.0);    // q S sigma n n
  EXPECT_EQ(s[1][0], 0.5 * 15.0);
}

TEST(Contact, LifeCycleStartOpenCloseWeld)
{
  FrictionLaw coulomb;
  coulomb.kind = FrictionLaw::COULOMB;
  coulomb.mu = 0.5;
  BondForming weld;
  weld.enabled = true;
  weld.pressure = 1e6;
  weld.time = 2.5e-7;
  weld.slip_rate = 1e-3;
  const double k = 1e14, dt = 1e-7, r0 = 1e-3;
  double h[H_SIZE];
  // start: touching spheres, zero stress at r0
  const double d[3] = {0.999e-3, 0, 0};
  start_contact(h, d, d[0], r0, 1e-6, coulomb);
  EXPECT_EQ(h[H_STATE], CONTACT);
  EXPECT_EQ(h[H_ROLD], r0);
  EXPECT_EQ(h[H_RZERO], r0);
  EXPECT_EQ(h[H_SIGMA], 0.0);
  // compressed and sheared beyond mu p: slips back onto the friction law
  h[H_SIGMA] = -2e7;
  h[H_TAU + 1] = 3e7;
  EXPECT_EQ(update_contact(h, 0.9998e-3, k, dt, true, coulomb, BondForming{}), CONTACT_HELD);
  EXPECT_NEAR(h[H_TAU + 1], 1e7, 1e-3);
  EXPECT_NEAR(h[H_WORK], 0.5 * 1e-6 * (4e14 + 1e14) / k, 1e-20);
  // a setup call (no motion) keeps the tangential stress
  h[H_TAU + 1] = 3e7;
  update_contact(h, 0.9998e-3, k, dt, false, coulomb, BondForming{});
  EXPECT_EQ(h[H_TAU + 1], 3e7);
  // tension opens it; it remembers where its normal stress vanished
  h[H_SIGMA] = 1e6;
  EXPECT_EQ(update_contact(h, 1.0001e-3, k, dt, true, coulomb, weld), CONTACT_OPENED);
  EXPECT_EQ(h[H_STATE], SEPARATED);
  EXPECT_NEAR(h[H_RZERO], 1.0001e-3 - 1e6 / k, 1e-18);
  EXPECT_EQ(h[H_SIGMA], 0.0);
  EXPECT_EQ(h[H_TAU + 1], 0.0);
  // it closes again only within that distance
  const double xi[3] = {0, 0, 0}, far[3] = {1.0001e-3, 0, 0}, near[3] = {0.9999e-3, 0, 0};
  PairGeometry gf(xi, far), gn(xi, near);
  gf.finish(5e-4, 5e-4);
  gn.finish(5e-4, 5e-4);
  EXPECT_FALSE(close_if_touching(h, gf, coulomb));
  EXPECT_TRUE(close_if_touching(h, gn, coulomb));
  EXPECT_EQ(h[H_STATE], CONTACT);
  EXPECT_EQ(h[H_ROLD], h[H_RZERO]);
  // held under pressure without slip, it welds after the forming time
  h[H_SIGMA] = -2e6;
  EXPECT_EQ(update_contact(h, 0.9999e-3, k, dt, true, coulomb, weld), CONTACT_HELD);
  EXPECT_EQ(update_contact(h, 0.9999e-3, k, dt, true, coulomb, weld), CONTACT_HELD);
  EXPECT_EQ(update_contact(h, 0.9999e-3, k, dt, true, coulomb, weld), CONTACT_WELDED);
  EXPECT_EQ(h[H_STATE], BONDED);
  EXPECT_EQ(h[H_CLOCK], 0.0);
}

TEST(Contact, BrokenBondsBecomeContactsOrOpen)
{
  FrictionLaw coulomb;
  coulomb.kind = FrictionLaw::COULOMB;
  coulomb.mu = 0.3;
  const double k = 1e14, dt = 1e-7, r = 1e-3;
  double h[H_SIZE] = {};
  h[H_STATE] = BONDED;
  h[H_SIGMA] = -1e8;
  h[H_TAU] = 5e7;
  h[H_WORK] = 1.0;
  break_into_contact(h, r, k, dt, true, coulomb);
  EXPECT_EQ(h[H_STATE], CONTACT);
  EXPECT_NEAR(h[H_TAU], 3e7, 1e-2);    // onto mu p at once
  EXPECT_NEAR(h[H_RZERO], r + 1e8 / k, 1e-18);
  EXPECT_NEAR(h[H_WORK], 0.5 * h[H_AREA] * (1e16 + 9e14) / k, 1e-30);
  double t[H_SIZE] = {};
  t[H_STATE] = BONDED;
  t[H_SIGMA] = 2e7;
  t[H_TAU + 2] = 1e7;
  break_into_contact(t, r, k, dt, true, coulomb);
  EXPECT_EQ(t[H_STATE], SEPARATED);
  EXPECT_NEAR(t[H_RZERO], r - 2e7 / k, 1e-18);
  EXPECT_EQ(t[H_TAU + 2], 0.0);
}

TEST(PrincipalStress, LargestDirectionInThePlaneOrInSpace)
{
  // 2d: the in-plane block only, even where the out-of-plane stress is the largest
  const double pure_shear[6] = {-1e6, -1e6, 0.0, 3e6, 0.0, 0.0},
               along_y[6] = {-2e6, 5e6, 9e6, 0, 0, 0};
  double n[3];
  largest_principal_direction(pure_shear, true, n);
  EXPECT_NEAR(n[0], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(n[1], std::sqrt(0.5), 1e-15);
  EXPECT_EQ(n[2], 0.0);
  largest_principal_direction(along_y, true, n);
  EXPECT_NEAR(std::fabs(n[1]), 1.0, 1e-15);
  largest_principal_direction(along_y, false, n);
  EXPECT_NEAR(std::fabs(n[2]), 1.0, 1e-15);
}

TEST(PrincipalStress, AnalyticStates)
{
  double v[3], n[3];
  // uniaxial tension along (1, 2, 2)/3: s1 = 90, s2 = s3 = 0
  const double a[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, T = 90.0;
  const double uni[6] = {T * a[0] * a[0], T * a[1] * a[1], T * a[2] * a[2],
                         T * a[0] * a[1], T * a[0] * a[2], T * a[1] * a[2]};
  principal_stresses(uni, v, n);
  EXPECT_NEAR(v[0], T, 1e-12 * T);
  EXPECT_NEAR(v[1], 0.0, 1e-12 * T);
  EXPECT_NEAR(v[2], 0.0, 1e-12 * T);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(n[k], a[k], 1e-12);
  // pure shear sxy = t: s1 = t along (1,1,0)/sqrt2, s2 = szz, s3 = -t
  const double shear[6] = {0, 0, -5, 7, 0, 0};
  principal_stresses(shear, v, n);
  EXPECT_NEAR(v[0], 7.0, 1e-12);
  EXPECT_NEAR(v[1], -5.0, 1e-12);
  EXPECT_NEAR(v[2], -7.0, 1e-12);
  EXPECT_NEAR(n[0], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(n[1], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(n[2], 0.0, 1e-12);
  // compression: the largest principal stress is the least compressive, sign of n fixed
  const double comp[6] = {-1e8, -3e8, -2e8, 0, 0, 0};
  principal_stresses(comp, v, n);
  EXPECT_NEAR(v[0], -1e8, 1e-4);
  EXPECT_NEAR(v[2], -3e8, 1e-4);
  EXPECT_NEAR(n[0], 1.0, 1e-12);
  // a general state: S n = s1 n, and the trace is kept
  const double g[6] = {3.0, -1.0, 2.0, 0.7, -1.2, 0.4};
  principal_stresses(g, v, n);
  EXPECT_NEAR(v[0] + v[1] + v[2], 4.0, 1e-12);
  EXPECT_GE(v[0], v[1]);
  EXPECT_GE(v[1], v[2]);
  const double Sn[3] = {g[0] * n[0] + g[3] * n[1] + g[4] * n[2],
                        g[3] * n[0] + g[1] * n[1] + g[5] * n[2],
                        g[4] * n[0] + g[5] * n[1] + g[2] * n[2]};
  for (int k = 0; k < 3; k++) EXPECT_NEAR(Sn[k], v[0] * n[k], 1e-12);
}

struct RejectedCase {
  std::string text, message;
};

template <size_t N> void expect_rejected(const RejectedCase (&cases)[N])
{
  for (const auto &c : cases) {
    try {
      parse_materials(c.text);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (MaterialError &e) {
      EXPECT_THAT(e.what(), ::testing::ContainsRegex(c.message)) << c.text;
    } catch (std::exception &e) {
      ADD_FAILURE() << "wrong exception " << e.what() << " for " << c.text;
    }
  }
}

TEST(Materials, ParsesBothElasticForms)
{
  const auto lib = parse_materials("# UNITS: si\nmaterial a\n density 2\n E 3\n nu 0.25\n"
                                   "material b # second\n density 1\n K 2\n G 1\n"
                                   "interface a b\n bonded no\n");
  ASSERT_EQ(lib.materials.size(), 2u);
  EXPECT_DOUBLE_EQ(lib.find("a")->E(), 3.0);
  EXPECT_NEAR(lib.find("a")->nu(), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(lib.find("b")->K, 2.0);
  ASSERT_NE(lib.find_interface("b", "a"), nullptr);
  EXPECT_FALSE(lib.find_interface("b", "a")->bonded);
}

TEST(Materials, BadInputIsRejectedWithTheLine)
{
  const RejectedCase cases[] = {
      {"material a\n density 1\n E 1\n", "line 1: material a: give the elastic constants"},
      {"material a\n density 1\n E 1\n nu 0.5\n", "nu must be in \\(-1, 0.5\\)"},
      {"material a\n density 1\n E -1\n nu 0.3\n", "E must be > 0"},
      {"material a\n density 1\n K 1\n G -1\n", "K and G must be > 0"},
      {"material a\n E 1\n nu 0.3\n", "density must be given and > 0"},
      {"material a\n density 1\n E 1\n nu 0.3\n K 2\n", "either 'E' and 'nu' or 'K' and 'G'"},
      {"material a\n density x\n", "line 2: expected a number for 'density', got 'x'"},
      {"material a\n colour 1\n", "line 2: unknown material keyword 'colour'"},
      {"density 1\n", "line 1: 'density' outside a material or interface block"},
      {"material a\n density 1\n E 1\n nu 0.3\ninterface a b\n",
       "interface names unknown material b"},
      {"# nothing\n", "no material defined"},
  };
  expect_rejected(cases);
}

TEST(Plasticity, HardeningLaws)
{
  Hardening h;
  h.yield0 = 100;
  EXPECT_DOUBLE_EQ(h.yield_stress(0.3), 100);    // perfectly plastic
  h.law = Hardening::LINEAR;
  h.modulus = 50;
  EXPECT_DOUBLE_EQ(h.yield_stress(0.2), 110);
  h.law = Hardening::LUDWIK;
  h.strength = 200;
  h.exponent = 0.5;
  EXPECT_DOUBLE_EQ(h.yield_stress(0.04), 140);
  EXPECT_DOUBLE_EQ(h.slope(0.04), 200 * 0.5 / 0.2);
  parse_hardening_table("# eps sigma\n0 100\n0.1 150\n0.3 170\n", h);
  EXPECT_DOUBLE_EQ(h.yield_stress(0.05), 125);
  EXPECT_DOUBLE_EQ(h.yield_stress(0.2), 160);
  EXPECT_DOUBLE_EQ(h.yield_stress(1.0), 170);    // constant past the end
  EXPECT_DOUBLE_EQ(h.slope(0.05), 500);
}

TEST(Plasticity, RadialReturnLandsOnTheHardenedYieldSurface)
{
  const double G = 1000;
  Hardening lin;
  lin.law = Hardening::LINEAR;
  lin.yield0 = 100;
  lin.modulus = 300;
  // elastic: no change
  auto r = radial_return(90, G, 0.0, lin);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_EQ(r.depl, 0.0);
  // linear hardening: closed form x = (s - s0)/(3G + H)
  r = radial_return(200, G, 0.0, lin);
  EXPECT_NEAR(r.depl, 100.0 / 3300.0, 1e-15);
  EXPECT_NEAR(r.scale * 200, lin.yield_stress(r.depl), 1e-10);
  // nonlinear law: the consistency condition s - 3G x = sigma_y(epl + x) holds
  Hardening lud;
  lud.law = Hardening::LUDWIK;
  lud.yield0 = 100;
  lud.strength = 400;
  lud.exponent = 0.3;
  r = radial_return(250, G, 0.01, lud);
  EXPECT_NEAR(250 - 3 * G * r.depl, lud.yield_stress(0.01 + r.depl), 1e-9);
  EXPECT_NEAR(r.scale * 250, lud.yield_stress(0.01 + r.depl), 1e-9);
}

TEST(Plasticity, PairCorrectionScalesTheDeviatorAboutTheMean)
{
  double sigma = 300, tau[3] = {10, -20, 0};
  // both elements return by 0.5 about a mean of 100: the pair returns as they do
  correct_pair_stress({0.5, 1.0, 100}, {0.5, 1.0, 100}, sigma, tau);
  EXPECT_DOUBLE_EQ(sigma, 200);
  EXPECT_DOUBLE_EQ(tau[0], 5);
  EXPECT_DOUBLE_EQ(tau[1], -10);
  // an elastic partner: the mean of the returned and the unchanged pair stress
  sigma = 300;
  correct_pair_stress({0.5, 1.0, 100}, {1.0, 1.0, -50}, sigma, tau);
  EXPECT_DOUBLE_EQ(sigma, 250);
  EXPECT_DOUBLE_EQ(tau[0], 3.75);
}

TEST(Plasticity, PlaneStressReturnKeepsSzzZeroOnTheYieldSurface)
{
  const double E = 1000, nu = 0.3, G = E / (2 * (1 + nu));
  Hardening h;
  h.law = Hardening::LINEAR;
  h.yield0 = 1;
  h.modulus = 20;
  // pure shear: no in-plane mean, the return is radial and depl = (sint - sy)/(3G + H)
  auto r = plane_stress_return(0, 0, 2.0 / std::sqrt(3.0), G, E, nu, 0.0, h);
  EXPECT_NEAR(r.depl, (2.0 - 1.0) / (3 * G + 20), 1e-12);
  EXPECT_NEAR(r.beta * 2.0, h.yield_stress(r.depl), 1e-10);
  // uniaxial stress trial 3 (yield 1): the returned state is on the hardened surface
  r = plane_stress_return(3, 0, 0, G, E, nu, 0.0, h);
  const double hm = 1.5, dev = 1.5;    // (sxx+syy)/2 and (sxx-syy)/2 of the trial
  const double sxx = r.beta * dev + r.alpha * hm, syy = -r.beta * dev + r.alpha * hm;
  const double sint = std::sqrt(sxx * sxx - sxx * syy + syy * syy);    // von Mises, szz = 0
  EXPECT_NEAR(sint, h.yield_stress(r.depl), 1e-9);
  EXPECT_LT(r.beta, r.alpha);    // the mean relaxes less than the deviator
}

TEST(Materials, HardeningTablesComeThroughTheReader)
{
  // the pair style reads the tables on one rank and hands their texts to every rank's parser
  const std::string text = "material a\n density 1\n E 1e9\n nu 0.3\n hardening table t.txt\n";
  std::vector<std::string> asked;
  const auto lib = parse_materials(text, "tables", [&](const std::string &path, std::string &t) {
    asked.push_back(path);
    t = "0 1e6\n0.5 2e6\n";
    return true;
  });
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(asked[0], "tables/t.txt");
  EXPECT_DOUBLE_EQ(lib.materials[0].plasticity.yield_stress(0.25), 1.5e6);
  EXPECT_THROW(parse_materials(text, "tables",
                               [](const std::string &, std::string &) {
                                 return false;
                               }),
               MaterialError);
}

TEST(Materials, PlasticKeywordsAndTheirErrors)
{
  const auto lib = parse_materials(
      "material a\n density 1\n E 1e9\n nu 0.3\n yield 1e6\n hardening ludwik 2e6 0.4\n");
  EXPECT_TRUE(lib.find("a")->plastic());
  EXPECT_EQ(lib.find("a")->plasticity.law, Hardening::LUDWIK);
  const RejectedCase cases[] = {
      {"material a\n density 1\n E 1 \n nu 0.3\n yield 0\n", "yield stress must be > 0"},
      {"material a\n density 1\n E 1 \n nu 0.3\n yield -5\n", "yield stress must be > 0"},
      {"material a\n density 1\n E 1 \n nu 0.3\n hardening linear 5\n",
       "hardening needs a 'yield' stress"},
      {"material a\n density 1\n E 1 \n nu 0.3\n yield 1\n hardening linear -5\n",
       "hardening modulus must be >= 0"},
      {"material a\n density 1\n E 1 \n nu 0.3\n yield 1\n hardening swift 1 2\n",
       "unknown hardening law 'swift'"},
      {"material a\n density 1\n E 1 \n nu 0.3\n hardening table /nonexistent.tab\n",
       "cannot open hardening table /nonexistent.tab"},
  };
  expect_rejected(cases);
  Hardening h;
  for (const char *bad :
       {"0 100\n0.2 150\n0.1 160\n", "0 100\n0.1 90\n", "0.1 100\n0.2 120\n", "0 100\n"}) {
    EXPECT_THROW(parse_hardening_table(bad, h), MaterialError) << bad;
  }
  try {
    parse_hardening_table("0 100\n0.2 150\n0.1 160\n", h);
  } catch (MaterialError &e) {
    EXPECT_THAT(e.what(), ::testing::ContainsRegex("not monotonic"));
  }
}

namespace {

// a unit vector at random and a random vector tangential to it
void random_pair(std::mt19937 &rng, double *n, double *tau, double scale)
{
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 3; k++) n[k] = g(rng);
  const double len = std::sqrt(dot3(n, n));
  for (int k = 0; k < 3; k++) n[k] /= len;
  for (int k = 0; k < 3; k++) tau[k] = scale * g(rng);
  const double tn = dot3(tau, n);
  for (int k = 0; k < 3; k++) tau[k] -= tn * n[k];
}

// whether one side of a pair fails, from its own invariants: what bond_fails() decides for both
// sides at once; sbar_sint2: stress_intensity_squared(sbar)
bool side_fails(const FractureCriterion &c, const double *sbar, double sbar_sint2, const double *n,
                double sigma, const double *tau)
{
  double sint2 = 0.0, I1 = 0.0;
  if (c.needs_invariants()) pair_frame_invariants(sbar, sbar_sint2, n, sigma, tau, sint2, I1);
  return fails_by_invariants(c, sint2, I1, sigma, tau);
}

// one criterion of each kind: MISES at 1e8, DRUCKER at 1e7 in tension and 1e8 in compression,
// NORMAL at 2e7 normal and 5e7 tangential stress
std::array<FractureCriterion, 3> criteria_of_each_kind()
{
  std::array<FractureCriterion, 3> criteria;
  criteria[0].kind = FractureCriterion::MISES;
  criteria[0].tensile = 1e8;
  criteria[1].kind = FractureCriterion::DRUCKER;
  criteria[1].tensile = 1e7;
  criteria[1].compressive = 1e8;
  criteria[2].kind = FractureCriterion::NORMAL;
  criteria[2].tensile = 2e7;
  criteria[2].shear = 5e7;
  return criteria;
}

}    // namespace

TEST(Fracture, PairFrameStressIsEq12InThePairFrame)
{
  // y along n: the frame tensor has sigma_ij on yy, tau_ij on xy, the element's xx and zz
  const double sbar[6] = {3.0, -7.0, 1.5, 2.0, 0.0, 0.0};
  const double n[3] = {0.0, 1.0, 0.0}, tau[3] = {0.8, 0.0, 0.0};
  const double sigma = 5.0;
  double T[6];
  pair_frame_stress(sbar, n, sigma, tau, T);
  EXPECT_DOUBLE_EQ(T[0], 3.0);
  EXPECT_DOUBLE_EQ(T[1], sigma);
  EXPECT_DOUBLE_EQ(T[2], 1.5);
  EXPECT_DOUBLE_EQ(T[3], 0.8);
  const double eq12 = std::sqrt(0.5 *
                                ((3.0 - sigma) * (3.0 - sigma) + (sigma - 1.5) * (sigma - 1.5) +
                                 (1.5 - 3.0) * (1.5 - 3.0) + 6 * 0.8 * 0.8));
  EXPECT_NEAR(stress_intensity(T), eq12, 1e-12);
}

TEST(Fracture, PairFrameStressIsObjective)
{
  // rotating sbar, n and tau together leaves the intensity unchanged; the pair's own stresses
  // replace the element's on n, whatever the element's normal components were
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 50; trial++) {
    double sbar[6], n[3], tau[3];
    for (double &c : sbar) c = g(rng);
    random_pair(rng, n, tau, 1.0);
    const double sigma = g(rng);
    double T[6];
    pair_frame_stress(sbar, n, sigma, tau, T);
    // n.T.n = sigma, and the traction on n is sigma n + tau
    const double M[3][3] = {{T[0], T[3], T[4]}, {T[3], T[1], T[5]}, {T[4], T[5], T[2]}};
    double Tn[3];
    for (int a = 0; a < 3; a++) Tn[a] = M[a][0] * n[0] + M[a][1] * n[1] + M[a][2] * n[2];
    for (int a = 0; a < 3; a++) EXPECT_NEAR(Tn[a], sigma * n[a] + tau[a], 1e-12);
    // rotate everything about a random axis
    double axis[3], unused[3];
    random_pair(rng, axis, unused, 0.0);
    const double angle = 2.0 * g(rng), c = std::cos(angle), s = std::sin(angle);
    double R[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        R[a][b] = c * (a == b) + (1 - c) * axis[a] * axis[b] +
            s *
                ((a == 1 && b == 0)       ? axis[2]
                     : (a == 0 && b == 1) ? -axis[2]
                     : (a == 0 && b == 2) ? axis[1]
                     : (a == 2 && b == 0) ? -axis[1]
                     : (a == 2 && b == 1) ? axis[0]
                     : (a == 1 && b == 2) ? -axis[0]
                                          : 0.0);
    const double S[3][3] = {
        {sbar[0], sbar[3], sbar[4]}, {sbar[3], sbar[1], sbar[5]}, {sbar[4], sbar[5], sbar[2]}};
    double Sr[3][3] = {}, nr[3] = {}, tr[3] = {};
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        nr[a] += R[a][b] * n[b];
        tr[a] += R[a][b] * tau[b];
        for (int k = 0; k < 3; k++)
          for (int l = 0; l < 3; l++) Sr[a][b] += R[a][k] * S[k][l] * R[b][l];
      }
    const double sbar_r[6] = {Sr[0][0], Sr[1][1], Sr[2][2], Sr[0][1], Sr[0][2], Sr[1][2]};
    double Tr[6];
    pair_frame_stress(sbar_r, nr, sigma, tr, Tr);
    EXPECT_NEAR(stress_intensity(Tr), stress_intensity(T), 1e-10);
  }
}

TEST(Fracture, CriteriaOfASingleBond)
{
  // an element whose only bond is this one: its averaged stress has no tangential block, so the
  // frame tensor is sigma n n + sym(n tau): intensity sqrt(sigma^2 + 3 tau^2)
  const double n[3] = {1.0, 0.0, 0.0}, zero[3] = {0, 0, 0};
  const double sbar[6] = {0, 0, 0, 0, 0, 0};
  FractureCriterion mises;
  mises.kind = FractureCriterion::MISES;
  mises.tensile = 1e8;
  EXPECT_NEAR(failure_ratio(mises, sbar, n, 1e8, zero), 1.0, 1e-14);
  EXPECT_EQ(break_mode(mises, 1e8, zero), TENSILE);
  const double shear[3] = {0.0, 1e8 / std::sqrt(3.0), 0.0};
  EXPECT_NEAR(failure_ratio(mises, sbar, n, 0.0, shear), 1.0, 1e-14);
  EXPECT_EQ(break_mode(mises, 0.0, shear), SHEAR);

  FractureCriterion dp;
  dp.kind = FractureCriterion::DRUCKER;
  dp.tensile = 1e7;
  dp.compressive = 1e8;
  EXPECT_NEAR(failure_ratio(dp, sbar, n, 1e7, zero), 1.0, 1e-14);    // uniaxial tension
  const double uniaxial_compression[6] = {-1e8, 0, 0, 0, 0, 0};
  EXPECT_NEAR(failure_ratio(dp, uniaxial_compression, n, -1e8, zero), 1.0, 1e-14);
  // pure shear: sigma_eq = (sc + st) sqrt3 tau / (2 sc)
  const double tau_dp = 2 * 1e8 * 1e7 / ((1e8 + 1e7) * std::sqrt(3.0));
  const double shear_dp[3] = {0, 0, tau_dp};
  EXPECT_NEAR(failure_ratio(dp, sbar, n, 0.0, shear_dp), 1.0, 1e-14);
  // equal strengths: Drucker-Prager is Huber-Mises
  dp.compressive = dp.tensile = 1e8;
  const double mixed[3] = {0, 3e7, 2e7};
  EXPECT_NEAR(failure_ratio(dp, sbar, n, 4e7, mixed), failure_ratio(mises, sbar, n, 4e7, mixed),
              1e-14);

  FractureCriterion plain;
  plain.kind = FractureCriterion::NORMAL;
  plain.tensile = 2e7;
  plain.shear = 5e7;
  EXPECT_NEAR(failure_ratio(plain, sbar, n, 1e7, mixed), std::sqrt(13.0) * 1e7 / 5e7, 1e-14);
  EXPECT_EQ(break_mode(plain, 1e7, mixed), SHEAR);
  EXPECT_NEAR(failure_ratio(plain, sbar, n, 3e7, zero), 1.5, 1e-14);
  EXPECT_EQ(break_mode(plain, 3e7, zero), TENSILE);
  EXPECT_LT(failure_ratio(plain, sbar, n, -1e12, zero), 1.0);    // compression never breaks it
  EXPECT_EQ(failure_ratio(FractureCriterion{}, sbar, n, 1e12, shear), 0.0);
}

TEST(Fracture, SideFailsExactlyWhereTheFailureRatioReachesOne)
{
  // fails_by_invariants() decides from the invariants of the frame tensor (side_fails(): one
  // side, pair_frame_invariants() and fails_by_invariants()), without forming it and without
  // the square root and division of failure_ratio(): the same answer on both sides of every
  // criterion's surface, here 1e-9 inside and outside it, over random averaged stresses, normals
  // and pair stresses
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::array<FractureCriterion, 3> criteria = criteria_of_each_kind();
  int fails = 0, holds = 0;
  for (int trial = 0; trial < 2000; trial++) {
    double sbar[6], n[3], tau[3];
    for (double &v : sbar) v = 1e8 * u(rng);
    for (double &v : n) v = u(rng);
    const double len = std::sqrt(dot3(n, n));
    for (double &v : n) v /= len;
    for (double &v : tau) v = 5e7 * u(rng);
    const double tn = dot3(tau, n);
    for (int k = 0; k < 3; k++) tau[k] -= tn * n[k];
    const double sigma = 1e8 * u(rng);
    // the invariants are those of the frame tensor itself
    double T[6], sint2, trace;
    pair_frame_stress(sbar, n, sigma, tau, T);
    pair_frame_invariants(sbar, stress_intensity_squared(sbar), n, sigma, tau, sint2, trace);
    EXPECT_NEAR(sint2 / (stress_intensity(T) * stress_intensity(T)), 1.0, 1e-10);
    EXPECT_NEAR(trace / 1e8, (T[0] + T[1] + T[2]) / 1e8, 1e-13);
    for (const FractureCriterion &c : criteria) {
      const double ratio = failure_ratio(c, sbar, n, sigma, tau);
      if (std::fabs(ratio - 1.0) < 1e-9) continue;
      EXPECT_EQ(side_fails(c, sbar, stress_intensity_squared(sbar), n, sigma, tau), ratio >= 1.0)
          << c.kind << " " << ratio;
      (ratio >= 1.0 ? fails : holds)++;
    }
  }
  EXPECT_GT(fails, 100);
  EXPECT_GT(holds, 100);
  const double sbar0[6] = {0, 0, 0, 0, 0, 0}, n0[3] = {1, 0, 0}, zero[3] = {0, 0, 0};
  EXPECT_FALSE(side_fails(FractureCriterion{}, sbar0, 0.0, n0, 1e12, zero));
  // the surfaces themselves (the single-bond strengths above) fail
  EXPECT_TRUE(side_fails(criteria[0], sbar0, 0.0, n0, 1e8, zero));
  EXPECT_TRUE(side_fails(criteria[1], sbar0, 0.0, n0, 1e7, zero));
  EXPECT_TRUE(side_fails(criteria[2], sbar0, 0.0, n0, 2e7, zero));
}

TEST(Fracture, BothSidesAtOnceAreEachSideAtATime)
{
  // bond_fails() takes the invariants of both sides in the two lanes of vector registers: those
  // of one side at a time (bit for bit in LAMMPS' baseline build; to round-off where the build
  // contracts into FMA), and the same answer as side_fails() on either side, for every pair of
  // criteria, with stresses near the strengths
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::array<FractureCriterion, 3> kinds = criteria_of_each_kind();
  const FractureCriterion criteria[4] = {FractureCriterion{}, kinds[0], kinds[1], kinds[2]};
  int fails = 0, holds = 0;
  for (int trial = 0; trial < 2000; trial++) {
    double si[6], sj[6], n[3], tau[3];
    for (double &v : si) v = 5e7 * u(rng);
    for (double &v : sj) v = 5e7 * u(rng);
    random_pair(rng, n, tau, 2e7);
    const double sigma = 5e7 * u(rng);
    const double si_sint2 = stress_intensity_squared(si), sj_sint2 = stress_intensity_squared(sj);
    double sint2[2], trace[2], one_sint2[2], one_trace[2];
    pair_frame_invariants_of_sides(si, sj, si_sint2, sj_sint2, n, sigma, tau, sint2, trace);
    pair_frame_invariants(si, si_sint2, n, sigma, tau, one_sint2[0], one_trace[0]);
    pair_frame_invariants(sj, sj_sint2, n, sigma, tau, one_sint2[1], one_trace[1]);
    // round-off of the terms, of the order of the stresses squared (5e7^2)
    for (int side = 0; side < 2; side++) {
      EXPECT_NEAR(sint2[side], one_sint2[side], 1e-13 * 2.5e15);
      EXPECT_NEAR(trace[side], one_trace[side], 1e-13 * 5e7);
    }
    for (const FractureCriterion &ci : criteria)
      for (const FractureCriterion &cj : criteria) {
        const bool either = side_fails(ci, si, si_sint2, n, sigma, tau) ||
            side_fails(cj, sj, sj_sint2, n, sigma, tau);
        EXPECT_EQ(bond_fails(ci, cj, si, sj, si_sint2, sj_sint2, n, sigma, tau), either)
            << ci.kind << " " << cj.kind;
        (either ? fails : holds)++;
      }
  }
  EXPECT_GT(fails, 1000);
  EXPECT_GT(holds, 1000);
}

TEST(Friction, CoulombAndDieterichLaws)
{
  FrictionLaw coulomb;
  coulomb.kind = FrictionLaw::COULOMB;
  coulomb.mu = 0.4;
  EXPECT_EQ(coulomb.coefficient(0.0, 0.0), 0.4);
  EXPECT_EQ(coulomb.coefficient(10.0, 0.0), 0.4);

  FrictionLaw rs;
  rs.kind = FrictionLaw::DIETERICH;
  rs.mu = 0.6;
  rs.a = 0.01;
  rs.b = 0.015;
  rs.v0 = 1e-6;
  rs.dc = 1e-5;
  for (double v : {1e-8, 1e-6, 1e-3, 1.0}) {
    const double steady = rs.dc / v;
    EXPECT_NEAR(rs.coefficient(v, steady), 0.6 + (rs.a - rs.b) * std::log(v / rs.v0), 1e-12) << v;
    // the aging law relaxes to the steady state and stays there
    EXPECT_NEAR(rs.evolve_state(steady, v, 0.37), steady, 1e-12 * steady);
    EXPECT_NEAR(rs.evolve_state(3 * steady, v, 50 * rs.dc / v), steady, 1e-9 * steady);
  }
  // direct effect of a velocity step at constant state: + a ln(v2/v1)
  EXPECT_NEAR(rs.coefficient(1e-5, rs.dc / 1e-6) - rs.coefficient(1e-6, rs.dc / 1e-6),
              rs.a * std::log(10.0), 1e-12);
  EXPECT_NEAR(rs.initial_state(), rs.dc / rs.v0, 1e-20);
  EXPECT_EQ(rs.coefficient(0.0, 1.0), 0.0);    // regularised: no friction without slip rate
  EXPECT_DOUBLE_EQ(rs.evolve_state(2.0, 0.0, 0.5), 2.5);    // stationary contacts age (heal)

  // slip over a step: the stress after it lies on the law at the slip rate
  const double p = 1e8, k_dt = 1e6;    // pressure; stiffness times step (stress per slip rate)
  EXPECT_EQ(coulomb.slip_rate(3e7, p, k_dt, 0.0), 0.0);    // sticks below mu p
  EXPECT_NEAR(5e7 - k_dt * coulomb.slip_rate(5e7, p, k_dt, 0.0), 0.4 * p, 1e-6);
  const double theta = rs.dc / 1e-3;
  for (double trial : {7e7, 6.2e7, 5e7}) {
    const double v = rs.slip_rate(trial, p, k_dt, theta);
    EXPECT_GT(v, 0.0);
    EXPECT_NEAR(trial - k_dt * v, rs.coefficient(v, theta) * p, 1e-7 * p) << trial;
  }
  // below mu p a rate-and-state contact creeps at the rate where mu(v) p is its stress, instead of
  // losing its friction
  const double creep =
      rs.v0 * std::exp((0.5 - rs.mu - rs.b * std::log(rs.v0 * theta / rs.dc)) / rs.a);
  EXPECT_NEAR(rs.slip_rate(5e7, p, k_dt, theta) / creep, 1.0, 1e-5);
  EXPECT_EQ(rs.evolve_state(1e-6, 1e-27, 1e-8), 1e-6 + 1e-8);    // no cancellation at tiny rates
  FrictionLaw none;
  EXPECT_EQ(none.slip_rate(5e7, p, k_dt, 0.0), 50.0);    // frictionless: all of it slips
}

TEST(Friction, BondFormingNeedsPressureLowSlipAndTime)
{
  BondForming f;
  f.enabled = true;
  f.pressure = 1e6;
  f.time = 1.0;
  f.slip_rate = 1e-3;
  double clock = 0.0;
  EXPECT_FALSE(f.advance(clock, -2e6, 0.0, 0.6));
  EXPECT_TRUE(f.advance(clock, -2e6, 1e-4, 0.6));
  clock = 0.0;
  EXPECT_FALSE(f.advance(clock, -2e6, 0.0, 0.6));
  EXPECT_FALSE(f.advance(clock, -0.5e6, 0.0, 0.6));    // too little pressure resets the clock
  EXPECT_EQ(clock, 0.0);
  EXPECT_FALSE(f.advance(clock, -2e6, 0.0, 0.6));
  EXPECT_FALSE(f.advance(clock, -2e6, 1.0, 0.6));    // sliding resets it too
  EXPECT_FALSE(f.advance(clock, -2e6, 0.0, 0.6));
  f.enabled = false;
  EXPECT_FALSE(f.advance(clock, -1e9, 0.0, 100.0));
}

TEST(Materials, FractureFrictionAndBondFormKeywords)
{
  const auto lib = parse_materials(
      "material a\n density 1\n E 1e9\n nu 0.3\n fracture drucker 1e6 1e7\n friction dieterich 0.6 "
      "0.01 0.015 1e-6 1e-5\n"
      " bond/form 1e6 1e-3 1e-2\n"
      "material b\n density 1\n E 1e9\n nu 0.3\n fracture normal 2e6 3e6\n friction coulomb 0.3\n"
      "interface a b\n bonded no\n fracture mises 5e6\n friction coulomb 0.2\n bond/form no\n");
  const Material &a = *lib.find("a"), &b = *lib.find("b");
  EXPECT_EQ(a.fracture.kind, FractureCriterion::DRUCKER);
  EXPECT_EQ(a.fracture.tensile, 1e6);
  EXPECT_EQ(a.fracture.compressive, 1e7);
  EXPECT_EQ(a.friction.kind, FrictionLaw::DIETERICH);
  EXPECT_EQ(a.friction.dc, 1e-5);
  EXPECT_TRUE(a.forming.enabled);
  EXPECT_EQ(a.forming.slip_rate, 1e-2);
  EXPECT_EQ(b.fracture.kind, FractureCriterion::NORMAL);
  EXPECT_EQ(b.fracture.shear, 3e6);
  const Interface &f = *lib.find_interface("b", "a");
  EXPECT_FALSE(f.bonded);
  EXPECT_EQ(f.fracture.kind, FractureCriterion::MISES);
  EXPECT_EQ(f.friction.mu, 0.2);
  EXPECT_TRUE(f.forming.given);
  EXPECT_FALSE(f.forming.enabled);

  const std::string m = "material a\n density 1\n E 1\n nu 0.3\n";
  const RejectedCase cases[] = {
      {m + " fracture mises -1\n", "line 5: Huber-Mises strength must be > 0, got -1"},
      {m + " fracture drucker 1e6 -1e7\n", "Drucker-Prager compressive strength must be > 0"},
      {m + " fracture drucker 1e7 1e6\n",
       "compressive strength must not be below the tensile strength"},
      {m + " fracture normal 1e6 0\n", "shear strength must be > 0"},
      {m + " fracture griffith 1\n", "unknown fracture criterion 'griffith'"},
      {m + " fracture mises 1\n fracture mises 2\n", "one fracture criterion"},
      {m + " friction coulomb -0.1\n", "friction coefficient must be >= 0, got -0.1"},
      {m + " friction amontons 0.1\n", "unknown friction law 'amontons'"},
      {m + " friction dieterich 0.6 0.01 0.015 0 1e-5\n", "reference slip rate V0 must be > 0"},
      {m + " friction dieterich 0.6 0.01 0.015 1e-6\n", "wrong number of values"},
      {m + " bond/form no\n", "expected 'bond/form PRESSURE TIME VSLIP'"},
      {m + " bond/form -1 1 1\n", "must be >= 0"},
  };
  expect_rejected(cases);
}

TEST(Materials, FractureEnergyOfEveryCriterion)
{
  const auto lib = parse_materials(
      "material a\n density 1\n E 1e9\n nu 0.3\n fracture drucker 1e6 1e7 energy 20\n"
      "material b\n density 1\n E 1e9\n nu 0.3\n fracture normal 2e6 3e6 energy 5\n"
      "material c\n density 1\n E 1e9\n nu 0.3\n fracture mises 4e6\n"
      "interface a b\n fracture mises 5e6 energy 0.5\n");
  EXPECT_EQ(lib.find("a")->fracture.kind, FractureCriterion::DRUCKER);
  EXPECT_EQ(lib.find("a")->fracture.compressive, 1e7);
  EXPECT_EQ(lib.find("a")->fracture.energy, 20.0);
  EXPECT_EQ(lib.find("b")->fracture.shear, 3e6);
  EXPECT_EQ(lib.find("b")->fracture.energy, 5.0);
  EXPECT_EQ(lib.find("c")->fracture.energy, 0.0);
  EXPECT_EQ(lib.find_interface("a", "b")->fracture.energy, 0.5);
  const std::string m = "material a\n density 1\n E 1\n nu 0.3\n";
  const RejectedCase cases[] = {
      {m + " fracture mises 1 energy 0\n", "line 5: fracture energy must be > 0, got 0"},
      {m + " fracture mises 1 energy -2\n", "fracture energy must be > 0"},
      {m + " fracture mises 1 energy\n", "unknown fracture criterion 'mises' or wrong number"},
      {m + " fracture mises 1 energy 2 energy 3\n", "one 'energy GF'"},
      {m + " fracture energy 2\n", "expected 'fracture mises SC'"},
  };
  expect_rejected(cases);
}

// A bond of a 1d spring (stiffness k, no mean-stress terms) pulled past its criterion in steps,
// in tension, in shear and mixed: the work stored in it when its strength is spent is its
// fracture energy GF S whatever the step; unloading keeps the strength, and compression across
// the crack is not limited while the shear with it is.
struct SpringBond {
  double h[H_SIZE] = {};
  double k, dir[2];
  SpringBond(double stiffness, double angle) : k(stiffness), dir{std::cos(angle), std::sin(angle)}
  {
    h[H_STATE] = BONDED;
    h[H_AREA] = 1e-6;
  }
  // one step of displacement du along dir (the normal and tangential parts)
  void step(double du, bool soften)
  {
    PairStep st;
    st.sigma_old = h[H_SIGMA];
    st.dr = du * dir[0];
    st.dut[0] = 0.0;
    st.dut[1] = du * dir[1];
    st.dut[2] = 0.0;
    st.stiffness = k;
    for (int c = 0; c < 3; c++) st.tau_mid[c] = h[H_TAU + c];
    h[H_SIGMA] += k * st.dr;
    h[H_TAU + 1] += k * st.dut[1];
    for (int c = 0; c < 3; c++) st.tau_mid[c] = 0.5 * (st.tau_mid[c] + h[H_TAU + c]);
    if (soften && softening(h + H_LAW)) soften_bond(h, h + H_LAW, st);
    add_bond_work(h, st);
  }
};

TEST(Fracture, CohesiveLawStoresTheFractureEnergyWhenItsStrengthIsSpent)
{
  const double k = 1e14, t0 = 1e7, GF = 20.0;    // stiffness (Pa/m), onset traction, J/m^2
  FractureCriterion c;
  c.kind = FractureCriterion::NORMAL;
  c.energy = GF;
  const double n[3] = {1, 0, 0};
  for (const double angle : {0.0, 0.7, 1.5707963267948966})
    for (const int steps : {20, 100, 1000}) {
      SpringBond b(k, angle);
      const double onset = t0 / k;
      for (int s = 0; s < 10; s++) b.step(0.1 * onset, false);
      ASSERT_TRUE(start_softening(b.h, b.h + H_LAW, c, n, n));
      EXPECT_NEAR(b.h[H_LAW + LAW_STRENGTH], t0, 1e-6 * t0);
      const double du = 2.0 * 2 * GF / t0 / steps;    // twice the crack's opening
      double peak = 0.0;
      int n_steps = 0;
      for (; n_steps < 2 * steps && b.h[H_LAW + LAW_STRENGTH] > 0.0; n_steps++) {
        b.step(du, true);
        peak = std::max(peak, pair_traction(b.h[H_SIGMA], &b.h[H_TAU]));
        if (b.h[H_LAW + LAW_STRENGTH] > 0.0) {
          EXPECT_LE(pair_traction(b.h[H_SIGMA], &b.h[H_TAU]),
                    b.h[H_LAW + LAW_STRENGTH] * (1 + 1e-12));
        }
      }
      EXPECT_EQ(b.h[H_LAW + LAW_STRENGTH], 0.0) << angle << " " << steps;
      EXPECT_LT(n_steps, 2 * steps);
      EXPECT_LE(peak, t0 * (1 + 1e-12));
      // the work of the last step overshoots by less than that step's share
      EXPECT_NEAR(b.h[H_WORK] / (GF * b.h[H_AREA]), 1.0, 2.0 / steps) << angle << " " << steps;
      EXPECT_NEAR(pair_traction(b.h[H_SIGMA], &b.h[H_TAU]), 0.0, 1e-9 * t0);
    }
  // unloading is elastic and keeps the strength; compression is free, its shear limited
  SpringBond b(k, 0.0);
  for (int s = 0; s < 10; s++) b.step(0.1 * t0 / k, false);
  ASSERT_TRUE(start_softening(b.h, b.h + H_LAW, c, n, n));
  b.step(0.2 * GF / t0, true);
  const double kept = b.h[H_LAW + LAW_STRENGTH];
  EXPECT_LT(kept, t0);
  EXPECT_NEAR(b.h[H_SIGMA], kept, 1e-9 * t0);
  b.step(-3.0 * kept / k, true);
  EXPECT_NEAR(b.h[H_SIGMA], -2.0 * kept, 1e-6 * t0);
  EXPECT_EQ(b.h[H_LAW + LAW_STRENGTH], kept);
  SpringBond shear(k, 1.5707963267948966);
  shear.h[H_SIGMA] = -5 * t0;
  shear.h[H_LAW + LAW_SLOPE] = 1.0;
  shear.h[H_LAW + LAW_STRENGTH] = kept;
  shear.step(2.0 * kept / k, true);
  EXPECT_EQ(shear.h[H_SIGMA], -5 * t0);
  EXPECT_LE(std::fabs(shear.h[H_TAU + 1]), kept);
}

// The onset: the fracture energy counts per area of the face projected on the crack; a bond that
// stores its fracture energy already, or lies along the crack, cannot soften.
TEST(Fracture, SofteningStartsWithTheProjectedFaceArea)
{
  double h[H_SIZE] = {};
  h[H_STATE] = BONDED;
  h[H_AREA] = 1e-6;
  h[H_SIGMA] = 1e7;
  h[H_WORK] = 1e-6;
  FractureCriterion c;
  c.kind = FractureCriterion::NORMAL;
  c.energy = 20.0;
  const double n[3] = {std::sqrt(0.5), std::sqrt(0.5), 0.0}, m[3] = {1.0, 0.0, 0.0};
  ASSERT_TRUE(start_softening(h, h + H_LAW, c, n, m));
  EXPECT_TRUE(softening(h + H_LAW));
  EXPECT_EQ(h[H_LAW + LAW_STRENGTH], 1e7);
  EXPECT_NEAR(h[H_LAW + LAW_SLOPE] / (1e14 / (20.0 * std::sqrt(0.5) * 1e-6 - 1e-6)), 1.0, 1e-12);
  double hp[H_SIZE] = {};
  hp[H_AREA] = 1e-6;
  hp[H_SIGMA] = 1e7;
  const double along[3] = {0.0, 1.0, 0.0};
  EXPECT_FALSE(start_softening(hp, hp + H_LAW, c, along, m));
  hp[H_WORK] = 20.0 * 1e-6;
  EXPECT_FALSE(start_softening(hp, hp + H_LAW, c, m, m));
  EXPECT_FALSE(softening(hp + H_LAW));
}

int main(int argc, char **argv)
{
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}

// sym(F s) for a Voigt fabric F and stress s, written out as the matrix product
static std::array<double, 6> symmetric_product(const double *F, const double *s)
{
  const int V[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  std::array<double, 6> out{};
  const int IJ[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int c = 0; c < 6; c++) {
    const int i = IJ[c][0], j = IJ[c][1];
    double v = 0.0;
    for (int k = 0; k < 3; k++) v += F[V[i][k]] * s[V[k][j]] + s[V[i][k]] * F[V[k][j]];
    out[c] = 0.5 * v;
  }
  return out;
}

TEST(Physics, FabricCorrectedStressUndoesTheFabricOfTheAveragedStress)
{
  // random fabrics of open and closed cells (eigenvalues 0.3 .. 1.5) and random stresses: the
  // averaged stress of a uniform stress s is sym(F s), and the correction gives s back
  std::mt19937 rng(4711);
  std::uniform_real_distribution<double> u(-1.0, 1.0), eig(0.3, 1.5);
  for (int trial = 0; trial < 200; trial++) {
    // F = Q diag(l) Q^T with a random rotation Q (Gram-Schmidt of random vectors)
    double q[3][3];
    for (auto &row : q)
      for (double &c : row) c = u(rng);
    for (int a = 0; a < 3; a++) {
      for (int b = 0; b < a; b++) {
        double d = 0.0;
        for (int k = 0; k < 3; k++) d += q[a][k] * q[b][k];
        for (int k = 0; k < 3; k++) q[a][k] -= d * q[b][k];
      }
      const double len = std::sqrt(q[a][0] * q[a][0] + q[a][1] * q[a][1] + q[a][2] * q[a][2]);
      for (int k = 0; k < 3; k++) q[a][k] /= len;
    }
    const double l[3] = {eig(rng), eig(rng), eig(rng)};
    const int IJ[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    double F[6], s[6], back[6];
    for (int c = 0; c < 6; c++) {
      F[c] = 0.0;
      for (int k = 0; k < 3; k++) F[c] += q[k][IJ[c][0]] * l[k] * q[k][IJ[c][1]];
      s[c] = u(rng);
    }
    const auto M = symmetric_product(F, s);
    ASSERT_TRUE(fabric_corrected_stress(F, M.data(), 3, back));
    for (int c = 0; c < 6; c++) EXPECT_NEAR(back[c], s[c], 1e-12);
  }
  // the identity fabric leaves the averaged stress as it is
  const double I[6] = {1, 1, 1, 0, 0, 0}, M[6] = {1, -2, 3, 0.5, -0.25, 0.125};
  double back[6];
  ASSERT_TRUE(fabric_corrected_stress(I, M, 3, back));
  for (int c = 0; c < 6; c++) EXPECT_NEAR(back[c], M[c], 1e-15);
  // 2d: the in-plane components from the in-plane fabric; zz (the element's own), xz, yz kept
  const double F2[6] = {0.5, 1.0, 0.0, 0.1, 0.0, 0.0}, s2[6] = {0.0, 2.0, 0.7, 0.3, 0.0, 0.0};
  auto M2 = symmetric_product(F2, s2);
  M2[2] = 0.7;
  ASSERT_TRUE(fabric_corrected_stress(F2, M2.data(), 2, back));
  for (int c = 0; c < 6; c++) EXPECT_NEAR(back[c], s2[c], 1e-12);
  // a direction without bonds (all bonds in a plane): no correction, the averaged stress kept
  const double flat[6] = {1.0, 1.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_FALSE(fabric_corrected_stress(flat, M, 3, back));
  for (int c = 0; c < 6; c++) EXPECT_EQ(back[c], M[c]);
}
