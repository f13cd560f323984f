/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   The cell of an element: its Laguerre (radical) cell cut by the partners it bonds with, closed
   at free surfaces, with the areas of its bonded faces. Pure geometry (voro++, no LAMMPS
   state), unit-tested in unittest/test_mca_cell.cpp.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_CELL_H
#define LMP_MCA_CELL_H

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace MCA {

// A partner the element will bond with: the vector from the element to it (one periodic image
// per entry: a small box may hold several images of one partner), its radius and atom ID.
struct CellPartner {
  double d[3];
  double radius;
  int64_t tag;
};

// A bonded face of a cell: the partner's ID, the face area (corrected at free surfaces) and the
// unit vector toward that partner image.
struct CellFace {
  int64_t tag;
  double area;
  double normal[3];
};

struct ElementCell {
  double volume = 0.0;
  bool surface = false;             // the partners leave the cell open: closed by mirror planes
  bool closed_at_radius = false;    // a side without any partner, closed at one radius
  double fabric_residual = 0.0;     // max |(1/V) sum q S n n - I| (interior cells only, else 0)
  double fabric[6] = {0, 0, 0, 0, 0, 0};    // (1/V) sum q S n n of the faces (Voigt), as scaled
  double normal[3] = {0, 0, 0};    // a surface cell's outward normal: minus the mean bond direction
  // the offset of a surface cell's contact points: SURFACE_OFFSET R along the outward normal, or
  // EDGE_OFFSET R along each open axis at the edges and corners of a block; in 2d
  // PLANAR_SURFACE_OFFSET R along the normal (mca_physics.h)
  double offset[3] = {0, 0, 0};
  std::vector<CellFace> faces;
};

// A cell that cannot be built: the partners cut it away, or it has too many faces.
class CellError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// faces of one cell at most (a Laguerre cell of a dense packing has 12-16)
constexpr int MAX_CELL_FACES = 64;

// The cell of an element of radius R with these partners. 3d: bounded by a cube of side 4R
// until the partners close it; 2d (dimension 2): a prism of height thickness with faces normal
// to z only. At a free surface (the partners leave the cell open) the cell is closed by mirror
// images of the partners through the plane normal to the mean bond direction, which is exact
// for the faces of sc, fcc and hcp packings; at the edges and corners of an axis-aligned block
// (two or three axes with partners on one side only) by the mirrors through those axis planes
// and their compounds, exact for sc and fcc; where this leaves a side open, by mirrors through
// the open axes; a side without any partner is closed at one radius. The areas of the faces in
// the tangent plane of a face are then scaled by surface_area_factor(), of those along an edge
// by edge_area_factor(); with balance_faces, in 3d, a face's are balanced by
// balance_tangential_areas().
ElementCell laguerre_cell(double R, const std::vector<CellPartner> &partners, int dimension,
                          double thickness, bool balance_faces = false);

// Area of the face of cell toward the partner image with this ID in the direction d (not
// normalised) from the element; 0 if the cell has no such face. Among several images of one
// partner the face whose normal is nearest to d is taken.
double face_area_toward(const CellFace *faces, int nfaces, int64_t tag, const double *d);

}    // namespace MCA

#endif
