// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// The cell of an element (mca_cell.h), without LAMMPS: the Laguerre cells of sc, fcc and hcp
// packings, surface, edge and corner cells closed by mirrors, several periodic images of one
// partner, and cells that cannot be built.
#include "mca_cell.h"
#include "mca_physics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace MCA;

namespace {

const double SQ2 = std::sqrt(2.0), SQ3 = std::sqrt(3.0);

// partners at the given lattice vectors (in units of the diameter d), all of diameter d
std::vector<CellPartner> partners_at(const std::vector<std::array<double, 3>> &vectors, double d,
                                     int64_t first_tag = 2)
{
  std::vector<CellPartner> p;
  int64_t tag = first_tag;
  for (const auto &v : vectors) p.push_back({{v[0] * d, v[1] * d, v[2] * d}, 0.5 * d, tag++});
  return p;
}

std::vector<std::array<double, 3>> sc_neighbours()
{
  return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}

std::vector<std::array<double, 3>> fcc_neighbours()
{
  std::vector<std::array<double, 3>> v;
  for (int a = 0; a < 3; a++)
    for (double s : {1.0, -1.0})
      for (double t : {1.0, -1.0}) {
        std::array<double, 3> w = {0, 0, 0};
        w[a] = s / SQ2;
        w[(a + 1) % 3] = t / SQ2;
        v.push_back(w);
      }
  return v;
}

// the 12 neighbours of an hcp site: 6 in its close-packed layer, 3 above and 3 below
std::vector<std::array<double, 3>> hcp_neighbours()
{
  std::vector<std::array<double, 3>> v;
  for (int k = 0; k < 6; k++) v.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.0});
  const double h = std::sqrt(2.0 / 3.0);
  for (int k = 0; k < 3; k++) {
    const double phi = M_PI / 6 + k * 2 * M_PI / 3;
    const double x = std::cos(phi) / SQ3, y = std::sin(phi) / SQ3;
    v.push_back({x, y, h});
    v.push_back({x, y, -h});
  }
  return v;
}

}    // namespace

TEST(Cell, SimpleCubicIsTheCube)
{
  const double d = 2e-3;
  const ElementCell c = laguerre_cell(0.5 * d, partners_at(sc_neighbours(), d), 3, 0.0);
  EXPECT_NEAR(c.volume, d * d * d, 1e-12 * d * d * d);
  ASSERT_EQ(c.faces.size(), 6u);
  for (const auto &f : c.faces) EXPECT_NEAR(f.area, d * d, 1e-12 * d * d);
  EXPECT_FALSE(c.surface);
  EXPECT_FALSE(c.closed_at_radius);
  EXPECT_LT(c.fabric_residual, 1e-12);
}

TEST(Cell, FccAndHcpAreTheirDodecahedra)
{
  const double d = 1e-3, V = d * d * d / SQ2;
  for (const auto &neighbours : {fcc_neighbours(), hcp_neighbours()}) {
    const ElementCell c = laguerre_cell(0.5 * d, partners_at(neighbours, d), 3, 0.0);
    EXPECT_NEAR(c.volume, V, 1e-12 * V);
    ASSERT_EQ(c.faces.size(), 12u);
    // 12 faces of area d^2/(2 sqrt2) for both: the rhombic and the trapezo-rhombic dodecahedron
    for (const auto &f : c.faces) EXPECT_NEAR(f.area, d * d / (2 * SQ2), 1e-12 * d * d);
    EXPECT_FALSE(c.surface);
    EXPECT_LT(c.fabric_residual, 1e-12);
  }
}

TEST(Cell, UnequalSpheresCutAtTheRadicalPlane)
{
  // a sphere of radius R between two of radius 2R on the x axis at distance 3R: the radical
  // plane is at q = (r^2 + R^2 - (2R)^2)/(2r) = R from the centre
  const double R = 1.0;
  std::vector<CellPartner> p = {{{3 * R, 0, 0}, 2 * R, 2}, {{-3 * R, 0, 0}, 2 * R, 3}};
  const ElementCell c = laguerre_cell(R, p, 3, 0.0);
  // closed at one radius on the four open sides: a box 2R x 2R x 2R
  EXPECT_TRUE(c.closed_at_radius);
  EXPECT_NEAR(c.volume, 8 * R * R * R, 1e-12);
}

TEST(Cell, FccSurfaceCellIsClosedByMirrors)
{
  // an element of a (100) fcc surface: its 4 in-plane and 4 lower neighbours; the mirrors of the
  // lower ones close the cell as the bulk cell, and the in-plane faces are scaled by 3/2
  const double d = 1e-3;
  std::vector<std::array<double, 3>> below;
  for (const auto &v : fcc_neighbours())
    if (v[2] <= 0.0) below.push_back(v);
  ASSERT_EQ(below.size(), 8u);
  const ElementCell c = laguerre_cell(0.5 * d, partners_at(below, d), 3, 0.0);
  EXPECT_TRUE(c.surface);
  EXPECT_NEAR(c.volume, d * d * d / SQ2, 1e-12 * d * d * d);
  ASSERT_EQ(c.faces.size(), 8u);
  const double S = d * d / (2 * SQ2);
  for (const auto &f : c.faces) {
    const bool in_plane = std::fabs(f.normal[2]) < TANGENT_COS;
    EXPECT_NEAR(f.area, in_plane ? 1.5 * S : S, 1e-12 * d * d) << f.normal[2];
  }
  EXPECT_EQ(c.fabric_residual, 0.0);    // not reported for surface cells
  // its contact points: SURFACE_OFFSET R along the outward normal
  const double offset[3] = {0.0, 0.0, SURFACE_OFFSET * 0.5 * d};
  for (int k = 0; k < 3; k++) EXPECT_NEAR(c.offset[k], offset[k], 1e-15 * d) << k;
}

TEST(Cell, FccSurfaceFabricHasHalfItsNormalComponent)
{
  // after the scaling, the (100) face's fabric is the bulk one in the plane and 1/2 along the
  // normal: the trace scale of its kinematic mean stress is 2 (1 - 2 nu) / (2 (1 - nu) - nu)
  std::vector<std::array<double, 3>> below;
  for (const auto &v : fcc_neighbours())
    if (v[2] <= 0.0) below.push_back(v);
  const ElementCell c = laguerre_cell(0.5, partners_at(below, 1.0), 3, 0.0);
  const double expected[6] = {1.0, 1.0, 0.5, 0.0, 0.0, 0.0};
  for (int k = 0; k < 6; k++) EXPECT_NEAR(c.fabric[k], expected[k], 1e-12) << k;
}

TEST(Cell, EdgeCellIsTheCube)
{
  // an element on an edge of a simple cubic block: partners along the edge, one on each face;
  // the mirrors through the two open axis planes and their compound close the cube exactly. The
  // faces along the edge carry the force along it as in the bulk: not scaled (factor 1).
  const double d = 1e-3;
  const ElementCell c =
      laguerre_cell(0.5 * d, partners_at({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, d), 3, 0.0);
  EXPECT_TRUE(c.surface);
  EXPECT_NEAR(c.volume, d * d * d, 1e-12 * d * d * d);
  ASSERT_EQ(c.faces.size(), 4u);
  for (const auto &f : c.faces) EXPECT_NEAR(f.area, d * d, 1e-12 * d * d);
}

TEST(Cell, FccEdgeCellIsTheBulkCell)
{
  // the edge along z of an fcc block with (100) faces: 5 partners. The mean bond direction is
  // the diagonal, whose mirror plane gives 7/6 of the bulk cell; the axis mirrors give it
  // exactly. The 4 faces with a component along the edge are scaled by 2, which makes the
  // fabric along the edge 1; across it the fabric is 3/4 (diagonal) and 1/2.
  const double d = 1e-3;
  std::vector<std::array<double, 3>> inside;
  for (const auto &v : fcc_neighbours())
    if (v[0] <= 0.0 && v[1] <= 0.0) inside.push_back(v);
  ASSERT_EQ(inside.size(), 5u);
  const ElementCell c = laguerre_cell(0.5 * d, partners_at(inside, d), 3, 0.0);
  EXPECT_TRUE(c.surface);
  EXPECT_FALSE(c.closed_at_radius);
  EXPECT_NEAR(c.volume, d * d * d / SQ2, 1e-12 * d * d * d);
  ASSERT_EQ(c.faces.size(), 5u);
  const double S = d * d / (2 * SQ2);
  for (const auto &f : c.faces)
    EXPECT_NEAR(f.area, f.normal[2] != 0.0 ? 2.0 * S : S, 1e-12 * d * d) << f.normal[2];
  const double expected[6] = {0.625, 0.625, 1.0, 0.125, 0.0, 0.0};
  for (int k = 0; k < 6; k++) EXPECT_NEAR(c.fabric[k], expected[k], 1e-12) << k;
  // its contact points: EDGE_OFFSET R along each open axis (+x, +y), none along the edge
  const double offset[3] = {EDGE_OFFSET * 0.5 * d, EDGE_OFFSET * 0.5 * d, 0.0};
  for (int k = 0; k < 3; k++) EXPECT_NEAR(c.offset[k], offset[k], 1e-15 * d) << k;
}

TEST(Cell, CornerCellIsTheCube)
{
  // The corner element of a simple cubic block: three partners, open on three sides. The
  // mirrors through the three axis planes and their compounds close it as the cube (the mean
  // normal (1,1,1) would give 9/8 of it); a corner has no tangent direction: no scaling.
  const double d = 1e-3;
  const ElementCell c =
      laguerre_cell(0.5 * d, partners_at({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, d), 3, 0.0);
  EXPECT_TRUE(c.surface);
  EXPECT_FALSE(c.closed_at_radius);
  EXPECT_NEAR(c.volume, d * d * d, 1e-12 * d * d * d);
  ASSERT_EQ(c.faces.size(), 3u);
  for (const auto &f : c.faces) EXPECT_NEAR(f.area, d * d, 1e-12 * d * d);
}

TEST(Cell, FccCornerCellIsTheBulkCell)
{
  const double d = 1e-3;
  std::vector<std::array<double, 3>> inside;
  for (const auto &v : fcc_neighbours())
    if (v[0] <= 0.0 && v[1] <= 0.0 && v[2] <= 0.0) inside.push_back(v);
  ASSERT_EQ(inside.size(), 3u);
  const ElementCell c = laguerre_cell(0.5 * d, partners_at(inside, d), 3, 0.0);
  EXPECT_FALSE(c.closed_at_radius);
  EXPECT_NEAR(c.volume, d * d * d / SQ2, 1e-12 * d * d * d);
}

TEST(Cell, LooseElementIsItsCube)
{
  const double d = 1e-3;
  const ElementCell c = laguerre_cell(0.5 * d, {}, 3, 0.0);
  EXPECT_TRUE(c.closed_at_radius);
  EXPECT_TRUE(c.faces.empty());
  EXPECT_NEAR(c.volume, d * d * d, 1e-12 * d * d * d);
}

TEST(Cell, PlanarCellIsAPrism)
{
  // 2d: a disc of a hexagonal layer, a hexagonal prism of the given thickness
  const double d = 1e-3, t = 5e-3;
  std::vector<std::array<double, 3>> v;
  for (int k = 0; k < 6; k++) v.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.0});
  const ElementCell c = laguerre_cell(0.5 * d, partners_at(v, d), 2, t);
  EXPECT_NEAR(c.volume, SQ3 / 2 * d * d * t, 1e-12 * d * d * t);
  ASSERT_EQ(c.faces.size(), 6u);
  for (const auto &f : c.faces) EXPECT_NEAR(f.area, d / SQ3 * t, 1e-12 * d * t);
  EXPECT_FALSE(c.surface);
  EXPECT_LT(c.fabric_residual, 1e-12);
}

TEST(Cell, PlanarSurfaceCellIsTheBulkHexagonWithItsContactPointsOffset)
{
  // 2d: a disc of the top row of a hexagonal packing (rows along x), its 2 in-row and 2 lower
  // neighbours. The mirrors close it as the bulk hexagon; its in-row faces carry the force of
  // the bulk along the row (factor 5/4: (2 x 5/4 + 2 x 1/4) / 3 = 1), and its contact points lie
  // PLANAR_SURFACE_OFFSET R above its centre (1/10 of the row spacing)
  const double d = 1e-3, t = 5e-3;
  std::vector<std::array<double, 3>> v;
  for (int k : {0, 3, 4, 5}) v.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.0});
  const ElementCell c = laguerre_cell(0.5 * d, partners_at(v, d), 2, t);
  EXPECT_TRUE(c.surface);
  EXPECT_NEAR(c.volume, SQ3 / 2 * d * d * t, 1e-12 * d * d * t);
  ASSERT_EQ(c.faces.size(), 4u);
  for (const auto &f : c.faces)
    EXPECT_NEAR(f.area, (std::fabs(f.normal[1]) < 1e-12 ? 1.25 : 1.0) * d / SQ3 * t, 1e-12 * d * t);
  const double offset[3] = {0.0, 0.1 * SQ3 / 2 * d, 0.0};
  for (int k = 0; k < 3; k++) EXPECT_NEAR(c.offset[k], offset[k], 1e-15 * d) << k;
}

TEST(Cell, PeriodicImagesOfOnePartnerAreFacesOfTheirOwn)
{
  // A periodic fcc box of one unit cell: the 12 neighbours of an atom are 4 images each of the
  // 3 other atoms. Each image is a face with its own normal, and the fabric is the bulk's.
  const double d = 1e-3;
  std::vector<CellPartner> p = partners_at(fcc_neighbours(), d);
  for (auto &q : p) {
    // the basis atom an image belongs to: (1/2,1/2,0) -> 2, (1/2,0,1/2) -> 3, (0,1/2,1/2) -> 4
    q.tag = q.d[2] == 0.0 ? 2 : (q.d[1] == 0.0 ? 3 : 4);
  }
  const ElementCell c = laguerre_cell(0.5 * d, p, 3, 0.0);
  ASSERT_EQ(c.faces.size(), 12u);
  EXPECT_LT(c.fabric_residual, 1e-12);
  int per_tag[5] = {0, 0, 0, 0, 0};
  for (const auto &f : c.faces) per_tag[f.tag]++;
  EXPECT_EQ(per_tag[2], 4);
  EXPECT_EQ(per_tag[3], 4);
  EXPECT_EQ(per_tag[4], 4);
  // the face toward one image is found by its direction
  const double S = d * d / (2 * SQ2);
  const double toward[3] = {0.5 * d, -0.5 * d, 0.0};
  EXPECT_NEAR(face_area_toward(c.faces.data(), (int) c.faces.size(), 2, toward), S, 1e-12 * S);
  EXPECT_EQ(face_area_toward(c.faces.data(), (int) c.faces.size(), 7, toward), 0.0);
  EXPECT_EQ(face_area_toward(c.faces.data(), 0, 2, toward), 0.0);    // a cell without a table
}

TEST(Cell, LargeAtomIdsKeepTheirValue)
{
  // atom IDs beyond 32 bits (LAMMPS_BIGBIG) are labels of the faces, never voro++ ids
  const double d = 1e-3;
  const int64_t big = (int64_t(1) << 40) + 5;
  const ElementCell c = laguerre_cell(0.5 * d, partners_at(sc_neighbours(), d, big), 3, 0.0);
  ASSERT_EQ(c.faces.size(), 6u);
  for (const auto &f : c.faces) {
    EXPECT_GE(f.tag, big);
    EXPECT_LT(f.tag, big + 6);
  }
}

TEST(Cell, CellsThatCannotBeBuiltAreErrors)
{
  // a partner inside the element and a larger one around it: the radical plane cuts it away
  const double d = 1e-3;
  std::vector<CellPartner> p = {{{0.1 * d, 0, 0}, 5 * d, 2}};
  EXPECT_THROW(laguerre_cell(0.5 * d, p, 3, 0.0), CellError);
}
