/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   The cell of an element (mca_cell.h).
------------------------------------------------------------------------- */

#include "mca_cell.h"

#include "mca_physics.h"

#include <voro++/voro++.hh>

#include <algorithm>
#include <cmath>
#include <string>

using namespace MCA;

namespace {

// voro++ labels the faces of its bounding box -1 (-x), -2 (+x), ... -6 (+z); the faces of
// partner planes get the partner's index + 1 (never the atom ID: a small periodic box holds
// several images of one partner, and IDs need not fit an int), mirror planes MIRROR.
constexpr int MIRROR = -100;

bool is_box_wall(int id, int nwalls)
{
  return id < 0 && id >= -nwalls;
}

// cuts the cell by the plane {x : 2 x.m = position}
void cut(voro::voronoicell_neighbor &cell, const double *m, double position, int id)
{
  if (!cell.nplane(m[0], m[1], m[2], position, id))
    throw CellError("its partners cut its cell away (elements inside one another?)");
}

// the radical plane of the element (radius Ri) and a sphere of radius Rj at m
void cut(voro::voronoicell_neighbor &cell, const double *m, double Ri, double Rj, int id)
{
  cut(cell, m, dot3(m, m) + Ri * Ri - Rj * Rj, id);
}

// Sides of the coordinate axes without any partner, where the other side has some: +1 or -1
// in open_side per axis (0 if both or neither side has partners). Returns how many axes have one.
int open_axis_sides(const std::vector<CellPartner> &partners, int *open_side)
{
  int count = 0;
  for (int k = 0; k < 3; k++) {
    bool plus = false, minus = false;
    for (const CellPartner &p : partners) {
      const double tol = 1e-9 * std::sqrt(dot3(p.d, p.d));
      plus = plus || p.d[k] > tol;
      minus = minus || p.d[k] < -tol;
    }
    open_side[k] = plus == minus ? 0 : (plus ? -1 : 1);
    if (open_side[k]) count++;
  }
  return count;
}

// The cell in the element's own length unit, about its radius: voro++'s tolerance is absolute
// (1e-11), and cells of micrometre elements in si, or of millimetre elements in nano units,
// would meet it in absolute coordinates. The scale is a power of two, so that scaling is exact
// and the cells of elements of any size are the same to the last bit.
ElementCell unit_cell(double Ri, const std::vector<CellPartner> &partners, int dimension,
                      double thickness, bool balance_faces);

}    // namespace

ElementCell MCA::laguerre_cell(double Ri, const std::vector<CellPartner> &partners, int dimension,
                               double thickness, bool balance_faces)
{
  int exponent;
  std::frexp(Ri, &exponent);    // Ri = f 2^exponent, f in [0.5, 1)
  std::vector<CellPartner> scaled(partners);
  for (CellPartner &p : scaled) {
    for (double &c : p.d) c = std::ldexp(c, -exponent);
    p.radius = std::ldexp(p.radius, -exponent);
  }
  ElementCell cell = unit_cell(std::ldexp(Ri, -exponent), scaled, dimension,
                               std::ldexp(thickness, -exponent), balance_faces);
  cell.volume = std::ldexp(cell.volume, 3 * exponent);
  for (CellFace &face : cell.faces) face.area = std::ldexp(face.area, 2 * exponent);
  for (double &c : cell.offset) c = std::ldexp(c, exponent);
  return cell;
}

namespace {

ElementCell unit_cell(double Ri, const std::vector<CellPartner> &partners, int dimension,
                      double thickness, bool balance_faces)
{
  ElementCell result;
  const double L = 2.0 * Ri;
  const double Lz = dimension == 2 ? 0.5 * thickness : L;    // 2d: a prism
  voro::voronoicell_neighbor cell;
  cell.init(-L, L, -L, L, -Lz, Lz);
  const int np = (int) partners.size();
  double s[3] = {0.0, 0.0, 0.0};
  for (int p = 0; p < np; p++) {
    const double *d = partners[p].d;
    cut(cell, d, Ri, partners[p].radius, p + 1);
    const double r = std::sqrt(dot3(d, d));
    for (int k = 0; k < 3; k++) s[k] += d[k] / r;
  }
  const double slen = std::sqrt(dot3(s, s));
  double *u = result.normal;
  // a surface element is one whose partners leave its cell open (in 2d the prism's ends -5, -6
  // are not openings): in an irregular packing the bond directions of an interior element need
  // not cancel
  const int nwalls = dimension == 2 ? 4 : 6;
  std::vector<int> ids;
  cell.neighbors(ids);
  result.surface = slen > 1e-6 && std::any_of(ids.begin(), ids.end(), [&](int id) {
                     return is_box_wall(id, nwalls);
                   });
  if (result.surface)
    for (int k = 0; k < 3; k++) u[k] = -s[k] / slen;
  int open_side[3] = {0, 0, 0};
  const int nopen = dimension == 3 ? open_axis_sides(partners, open_side) : 0;
  if (result.surface)
    for (int k = 0; k < 3; k++)
      result.offset[k] = Ri *
          (dimension == 2   ? PLANAR_SURFACE_OFFSET * u[k]
               : nopen >= 2 ? EDGE_OFFSET * open_side[k]
                            : SURFACE_OFFSET * u[k]);
  if (result.surface && nopen >= 2) {
    // an edge or corner of an axis-aligned block: the mean normal is a diagonal, and its mirror
    // plane would give the cell the wrong volume (7/6 of the bulk cell at an fcc edge); the
    // mirrors through the open axis planes and their compounds close it as the bulk cell
    for (int subset = 1; subset < 8; subset++) {
      bool usable = true;
      for (int k = 0; k < 3; k++)
        if (((subset >> k) & 1) && !open_side[k]) usable = false;
      if (!usable) continue;
      for (const CellPartner &p : partners) {
        double m[3] = {p.d[0], p.d[1], p.d[2]};
        bool moved = true;
        for (int k = 0; k < 3; k++) {
          if (!((subset >> k) & 1)) continue;
          // a partner in one of the planes has this image from a smaller subset already
          if (std::fabs(m[k]) <= 1e-9 * std::sqrt(dot3(p.d, p.d))) moved = false;
          m[k] = -m[k];
        }
        if (moved) cut(cell, m, Ri, p.radius, MIRROR);
      }
    }
  } else if (result.surface) {
    for (const CellPartner &p : partners) {
      // partners in the surface plane (du zero up to round-off) are not mirrored: their image
      // would take their face
      const double du = dot3(p.d, u);
      if (du >= -1e-9 * std::sqrt(dot3(p.d, p.d))) continue;
      const double m[3] = {p.d[0] - 2.0 * du * u[0], p.d[1] - 2.0 * du * u[1],
                           p.d[2] - 2.0 * du * u[2]};
      cut(cell, m, Ri, p.radius, MIRROR);
    }
  }
  // A cell still bounded by a wall of the box is open on that side: at corners and edges that
  // the mean normal does not close, mirror the partners through the plane normal to that axis
  // too; a side without any partner to mirror (a body one element thick, a loose element) is
  // closed at one radius, as a cube of the element's diameter would be.
  for (int stage = 0; stage < 2; stage++) {
    cell.neighbors(ids);
    bool open[6] = {false, false, false, false, false, false};
    bool any = false;
    for (int id : ids)
      if (is_box_wall(id, nwalls)) open[-id - 1] = any = true;
    if (!any) break;
    if (stage == 1) result.closed_at_radius = true;
    for (int w = 0; w < nwalls; w++) {
      if (!open[w]) continue;
      const int axis = w / 2;
      const double side = (w % 2) ? 1.0 : -1.0;
      if (stage == 1) {
        double m[3] = {0.0, 0.0, 0.0};
        m[axis] = 2.0 * Ri * side;
        cut(cell, m, dot3(m, m), MIRROR);
        continue;
      }
      for (const CellPartner &p : partners) {
        if (p.d[axis] * side >= -1e-9 * std::sqrt(dot3(p.d, p.d))) continue;
        double m[3] = {p.d[0], p.d[1], p.d[2]};
        m[axis] = -m[axis];
        cut(cell, m, Ri, p.radius, MIRROR);
      }
    }
  }
  result.volume = cell.volume();
  if (!(result.volume > 0.0)) throw CellError("its cell has no volume");

  // bonded faces (walls of the bounding box and mirror faces are free surface) with their
  // fabric weights q S / V
  std::vector<double> areas, normals, weights;
  cell.neighbors(ids);
  cell.face_areas(areas);
  for (size_t f = 0; f < ids.size(); f++) {
    if (ids[f] <= 0) continue;
    if ((int) result.faces.size() == MAX_CELL_FACES)
      throw CellError("its cell has more than " + std::to_string(MAX_CELL_FACES) + " faces");
    const CellPartner &p = partners[ids[f] - 1];
    const double r = std::sqrt(dot3(p.d, p.d));
    CellFace face{p.tag, areas[f], {p.d[0] / r, p.d[1] / r, p.d[2] / r}};
    normals.insert(normals.end(), face.normal, face.normal + 3);
    weights.push_back(surface_distance(r, Ri, p.radius) * areas[f] / result.volume);
    result.faces.push_back(face);
  }
  // the faces a surface takes the outer bonds' share from: in the tangent plane of a face, with a
  // component along an edge (a corner has no tangent direction)
  const int nf = (int) result.faces.size();
  double edge[3] = {0.0, 0.0, 0.0};
  double factor = 1.0;
  if (result.surface && nopen == 2) {
    for (int k = 0; k < 3; k++)
      if (!open_side[k]) edge[k] = 1.0;
    factor = edge_area_factor(nf, weights.data(), normals.data(), edge);
  } else if (result.surface && nopen < 2) {
    factor = surface_area_factor(nf, weights.data(), normals.data(), u, dimension);
  }
  bool tangential[MAX_CELL_FACES];
  double area[MAX_CELL_FACES];
  for (int f = 0; f < nf; f++) {
    CellFace &face = result.faces[f];
    const bool scaled = nopen == 2 ? std::fabs(dot3(face.normal, edge)) >= TANGENT_COS
                                   : std::fabs(dot3(face.normal, u)) < TANGENT_COS;
    if (result.surface && scaled) {
      face.area *= factor;
      weights[f] *= factor;
    }
    tangential[f] = scaled;
    area[f] = face.area;
  }
  // asked for (pair_style mca surface_balance yes): a face of a 3d body (not an edge or corner)
  // carries a uniform stress along it in balance
  if (balance_faces && dimension == 3 && result.surface && nopen < 2 &&
      balance_tangential_areas(nf, area, weights.data(), normals.data(), tangential, u))
    for (int f = 0; f < nf; f++) result.faces[f].area = area[f];
  for (int k = 0; k < 6; k++) result.fabric[k] = 0.0;
  const double zero[3] = {0, 0, 0};
  for (int f = 0; f < nf; f++) {
    const CellFace &face = result.faces[f];
    double t6[6];
    pair_stress_tensor(1.0, face.normal, 1.0, zero, t6);
    for (int k = 0; k < 6; k++) result.fabric[k] += weights[f] * t6[k];
  }
  // the identity (1/V) sum q S n n = I of (4) holds for closed interior cells; open faces make
  // a surface cell's fabric differ by design
  if (!result.surface) result.fabric_residual = fabric_deviation(result.fabric, dimension);
  return result;
}

}    // namespace

double MCA::face_area_toward(const CellFace *faces, int nfaces, int64_t tag, const double *d)
{
  double area = 0.0, best = -2.0;
  for (int f = 0; f < nfaces; f++) {
    if (faces[f].tag != tag) continue;
    const double c = dot3(faces[f].normal, d);
    if (c > best) {
      best = c;
      area = faces[f].area;
    }
  }
  return area;
}
