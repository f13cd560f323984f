/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   the bonding of new elements for pair_style mca
------------------------------------------------------------------------- */

#include "bonding_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mca_pairs.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include "mca_pair.h"
#include "mca_physics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

using namespace LAMMPS_NS;
using namespace MCA;

/* ----------------------------------------------------------------------
   Bonding of elements whose cell volume is 0 (new, or opened after they lost partners): pairs
   within the gap tolerance whose interface allows it. The bond area S_ij and the cell volume
   V_i come from the Laguerre (radical) cell of each element cut by its bonded partners
   (compute_cells()); a bond that exists takes the area of the new cells.
------------------------------------------------------------------------- */

bool BondingMCA::bond_new_elements(const Settings &settings, const TypeTable &types,
                                   FixMCAPairs *store, NeighList *list)
{
  const int nlocal = atom->nlocal;
  int need = 0;
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
  for (int i = 0; i < nlocal; i++)
    if (types.has_material(atom->type[i]) && avec->volume[i] == 0.0) need = 1;
  MPI_Allreduce(MPI_IN_PLACE, &need, 1, MPI_INT, MPI_MAX, world);
  if (!need) return false;
  gather_neighbors(list);
  compute_cells(settings, types);
  // bonds at free surfaces get their offsets: every rank's records take all values
  int offsets = 0;
  for (size_t m = 0; m < cell_offset.size() && !offsets; m++) offsets = cell_offset[m] != 0.0;
  MPI_Allreduce(MPI_IN_PLACE, &offsets, 1, MPI_INT, MPI_MAX, world);
  if (offsets) store->hold_offsets();

  double **x = atom->x;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  int *type = atom->type;
  // pairs within the tolerance whose cells share no face (a third element lies between them)
  bigint faceless[2] = {0, 0};    // apart, overlapping
  tagint faceless_overlap[2] = {0, 0};
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = neighbor_first[i]; m < neighbor_first[i + 1]; m++) {
      const int j = neighbor_index[m];
      if (!cell_is_new[i] && !cell_is_new[j]) continue;
      if (!types.interacting(type[i], type[j]) || !types.bondable[types.index(type[i], type[j])])
        continue;
      const PairGeometry g(x[i], x[j]);
      if (!FixMCAPairs::owns_pair(tag[i], tag[j], g.d)) continue;
      const double r = std::sqrt(g.rsq);
      const double gap = r - radius[i] - radius[j];
      if (gap > settings.tolerance * 2.0 * std::min(radius[i], radius[j])) continue;
      // the face seen from both cells; a face one cell lacks (shadowed) counts from the other
      const double dji[3] = {-g.d[0], -g.d[1], -g.d[2]};
      const double ai = face_area_toward(&cell_faces[face_begin[i]], face_count[i], tag[j], g.d);
      const double aj = face_area_toward(&cell_faces[face_begin[j]], face_count[j], tag[i], dji);
      const double area = (ai > 0.0 && aj > 0.0) ? 0.5 * (ai + aj) : std::max(ai, aj);
      if (area <= 0.0) {
        faceless[gap < 0.0]++;
        if (gap < 0.0 && !faceless_overlap[0]) {
          faceless_overlap[0] = tag[i];
          faceless_overlap[1] = tag[j];
        }
        continue;
      }
      const double n[3] = {g.d[0] / r, g.d[1] / r, g.d[2] / r};
      if (double *h = store->find_record(i, j)) {
        if (h[H_STATE] != BONDED) continue;
        h[H_AREA] = area;
        // an element whose cell is not new has no offset to give
        if (offsets && cell_is_new[i] && cell_is_new[j])
          pair_offset(&cell_offset[3 * i], &cell_offset[3 * j], n, &h[H_OFFSET]);
        continue;
      }
      double *h = store->add_record(i, tag[j], j);
      for (int k = 0; k < 3; k++) h[H_DOLD + k] = g.d[k];
      h[H_ROLD] = r;
      h[H_AREA] = area;
      h[H_STATE] = BONDED;
      if (offsets) pair_offset(&cell_offset[3 * i], &cell_offset[3 * j], n, &h[H_OFFSET]);
    }
  release();
  // the records, grown one by one, in atom order and without spare capacity
  store->compact();
  MPI_Allreduce(MPI_IN_PLACE, faceless, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  // an overlapping pair of the first rank that has one, to name in the log
  int example_rank = faceless_overlap[0] ? comm->me : comm->nprocs;
  MPI_Allreduce(MPI_IN_PLACE, &example_rank, 1, MPI_INT, MPI_MIN, world);
  tagint example[2] = {faceless_overlap[0], faceless_overlap[1]};
  if (example_rank < comm->nprocs) MPI_Bcast(example, 2, MPI_LMP_TAGINT, example_rank, world);
  if ((faceless[0] || faceless[1]) && comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: {} pairs within the tolerance share no cell face (another element "
                   "lies between them) and are not bonded; {} of them overlap{}\n",
                   faceless[0] + faceless[1], faceless[1],
                   faceless[1] ? fmt::format(" (e.g. elements {} and {})", example[0], example[1])
                               : "");
  return true;
}

// The neighbours of every owned element (CSR over local indices) from the list, which holds
// a pair of two owned elements once and a pair with a ghost with the owned element.
void BondingMCA::gather_neighbors(NeighList *list)
{
  if (list->occasional) neighbor->build_one(list);
  const int nlocal = atom->nlocal;
  neighbor_first.assign(nlocal + 1, 0);
  auto each_listed = [list, nlocal](auto &&visit) {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        visit(i, j);
        if (j < nlocal) visit(j, i);
      }
    }
  };
  each_listed([this](int i, int) {
    neighbor_first[i + 1]++;
  });
  for (int i = 0; i < nlocal; i++) neighbor_first[i + 1] += neighbor_first[i];
  neighbor_index.resize(neighbor_first[nlocal]);
  std::vector<int> filled(neighbor_first.begin(), neighbor_first.end() - 1);
  each_listed([&](int i, int j) {
    neighbor_index[filled[i]++] = j;
  });
}

/* ----------------------------------------------------------------------
   Laguerre cell of each new owned element, cut by the radical planes of the partners it will
   bond with and closed at free surfaces (laguerre_cell()). Sets V_i, the mass rho V_i and the
   face table that bond_new_elements() reads, then sends them to the ghosts.
------------------------------------------------------------------------- */

void BondingMCA::compute_cells(const Settings &settings, const TypeTable &types)
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
  double **x = atom->x;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  double *volume = avec->volume;
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  double max_residual = 0.0;
  bigint nsurface = 0, nopen = 0, nscaled = 0;

  cell_is_new.assign(nall, 0);
  cell_offset.assign(3 * (size_t) nall, 0.0);
  face_begin.assign(nall, 0);
  face_count.assign(nall, 0);
  cell_faces.clear();

  std::vector<CellPartner> partners;
  std::vector<double> others;    // unit vectors to the listed neighbours that are no partners
  for (int i = 0; i < atom->nlocal; i++) {
    if (!types.has_material(type[i]) || volume[i] != 0.0) continue;
    partners.clear();
    others.clear();
    for (int m = neighbor_first[i]; m < neighbor_first[i + 1]; m++) {
      const int j = neighbor_index[m];
      if (!types.interacting(type[i], type[j])) continue;
      const PairGeometry g(x[i], x[j]);
      const double r = std::sqrt(g.rsq);
      if (types.bondable[types.index(type[i], type[j])] &&
          r - radius[i] - radius[j] <= settings.tolerance * 2.0 * std::min(radius[i], radius[j])) {
        if (r < COINCIDENT * radius[i]) coincident_error(i, j);
        partners.push_back({{g.d[0], g.d[1], g.d[2]}, radius[j], (int64_t) tag[j]});
      } else {
        for (int k = 0; k < 3; k++) others.push_back(g.d[k] / r);
      }
    }
    ElementCell cell;
    try {
      cell = laguerre_cell(radius[i], partners, domain->dimension, settings.thickness,
                           settings.balance_faces);
    } catch (CellError &e) {
      error->one(FLERR,
                 "Pair style mca: element {} at ({:.8g} {:.8g} {:.8g}) has no valid cell: "
                 "{}",
                 tag[i], x[i][0], x[i][1], x[i][2], e.what());
    }
    cell_is_new[i] = 1;
    volume[i] = cell.volume;
    avec->trace_scale[i] = cell_trace_scale(cell, types, type[i], others);
    if (settings.surface_offsets && at_free_surface(cell, others))
      std::copy(cell.offset, cell.offset + 3, &cell_offset[3 * (size_t) i]);
    rmass[i] = types.rho[type[i]] * volume[i];
    face_begin[i] = (int) cell_faces.size();
    face_count[i] = (int) cell.faces.size();
    cell_faces.insert(cell_faces.end(), cell.faces.begin(), cell.faces.end());
    if (cell.surface) nsurface++;
    if (avec->trace_scale[i] != 1.0) nscaled++;
    if (cell.closed_at_radius) nopen++;
    max_residual = std::max(max_residual, cell.fabric_residual);
  }

  send_cells_to_ghosts();

  MPI_Allreduce(MPI_IN_PLACE, &max_residual, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(MPI_IN_PLACE, &nsurface, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &nopen, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &nscaled, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nopen > 0 && comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: {} elements have a side without partners (loose elements, "
                   "bodies one element thick): closed at one radius\n",
                   nopen);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair mca: cell geometry of new elements: {} surface elements closed by "
                   "mirror planes, {} of them with a trace scale (free surfaces); max |(1/V) "
                   "sum q S n n - I| of interior elements = {:.3g}\n",
                   nsurface, nscaled, max_residual);
}

// A surface cell is at a free surface unless listed neighbours that are no partners lie within 60
// degrees of its outward normal (an unbonded interface, which still loads it there).
bool BondingMCA::at_free_surface(const ElementCell &cell, const std::vector<double> &others)
{
  if (!cell.surface) return false;
  for (size_t o = 0; o < others.size(); o += 3)
    if (dot3(&others[o], cell.normal) > 0.5) return false;
  return true;
}

// The factor on the kinematic strain trace of an element with this cell (surface_trace_scale(),
// planar_surface_trace_scale() of the in-plane fabric in 2d), where the body ends: no element
// (bonded or not) beyond its open side, which is then free of traction. Inside a packing bonded
// with a small tolerance an element may lack a half space of bonds as well, but its unbonded
// neighbours still load it there: factor 1. others: unit vectors to the listed neighbours that
// are no partners; beyond the open side if within 60 degrees of the cell's outward normal.
double BondingMCA::cell_trace_scale(const ElementCell &cell, const TypeTable &types, int itype,
                                    const std::vector<double> &others) const
{
  if (!at_free_surface(cell, others)) return 1.0;
  const bool planar = domain->dimension == 2;
  double l[3];
  const int open = surface_open_directions(cell.fabric, cell.normal, planar, l);
  return planar ? planar_surface_trace_scale(l, open, types.surface_nu[itype])
                : surface_trace_scale(l, open, types.surface_nu[itype]);
}

// The volume, offset and faces of the new cells to the ghosts (the bonds of a pair with a ghost
// read both cells' faces), in rounds of FACES_PER_COMM faces.
void BondingMCA::send_cells_to_ghosts()
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->style_match("mca"));
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  int most_faces = 0;
  for (int i = 0; i < nlocal; i++) most_faces = std::max(most_faces, face_count[i]);
  MPI_Allreduce(MPI_IN_PLACE, &most_faces, 1, MPI_INT, MPI_MAX, world);
  constexpr int HEAD = 6, FACE = 5, WIDTH = HEAD + FACE * FACES_PER_COMM;
  double **rows;
  memory->create(rows, std::max(nall, 1), WIDTH, "mca/bonding:rows");
  for (int round = 0; round == 0 || round < most_faces; round += FACES_PER_COMM) {
    for (int i = 0; i < nlocal; i++) {
      double *row = rows[i];
      row[0] = avec->volume[i];
      row[1] = cell_is_new[i];
      for (int k = 0; k < 3; k++) row[2 + k] = cell_offset[3 * (size_t) i + k];
      row[5] = face_count[i];
      for (int f = round; f < std::min(face_count[i], round + FACES_PER_COMM); f++) {
        const CellFace &face = cell_faces[face_begin[i] + f];
        double *v = row + HEAD + FACE * (f - round);
        v[0] = (double) face.tag;
        v[1] = face.area;
        for (int k = 0; k < 3; k++) v[2 + k] = face.normal[k];
      }
    }
    comm->forward_comm_array(WIDTH, rows);
    for (int i = nlocal; i < nall; i++) {
      const double *row = rows[i];
      avec->volume[i] = row[0];
      cell_is_new[i] = (char) row[1];
      for (int k = 0; k < 3; k++) cell_offset[3 * (size_t) i + k] = row[2 + k];
      face_count[i] = (int) row[5];
      if (round == 0) {
        face_begin[i] = (int) cell_faces.size();
        cell_faces.resize(cell_faces.size() + face_count[i]);
      }
      for (int f = round; f < std::min(face_count[i], round + FACES_PER_COMM); f++) {
        CellFace &face = cell_faces[face_begin[i] + f];
        const double *v = row + HEAD + FACE * (f - round);
        face.tag = (int64_t) v[0];
        face.area = v[1];
        for (int k = 0; k < 3; k++) face.normal[k] = v[2 + k];
      }
    }
  }
  memory->destroy(rows);
}

// the neighbours and the face tables serve the bonding only
void BondingMCA::release()
{
  std::vector<int>().swap(neighbor_first);
  std::vector<int>().swap(neighbor_index);
  std::vector<char>().swap(cell_is_new);
  std::vector<int>().swap(face_begin);
  std::vector<int>().swap(face_count);
  std::vector<CellFace>().swap(cell_faces);
  std::vector<double>().swap(cell_offset);
}

void BondingMCA::coincident_error(int i, int j) const
{
  const double *xi = atom->x[i];
  error->one(FLERR,
             "Pair style mca: elements {} and {} are at the same position ({:.8g} {:.8g} "
             "{:.8g}); delete one of them (delete_atoms overlap) or reduce the time step",
             atom->tag[i], atom->tag[j], xi[0], xi[1], xi[2]);
}
