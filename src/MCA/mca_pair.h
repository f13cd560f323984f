/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   One pair of elements over a step: the record it keeps between steps, its current geometry,
   the update of its stresses (3), (6)-(8), and what it adds to the forces, torques and stress
   sums of its two elements. Plain functions on plain arrays (no LAMMPS state), so that the
   serial, OpenMP and KOKKOS loops can share them; unit-tested in test_mca_physics.cpp.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_PAIR_H
#define LMP_MCA_PAIR_H

#include "mca_physics.h"

#include <cmath>

namespace MCA {

// The record of a pair, H_SIZE doubles: state, area, length and vector of the pair at the last
// step, normal and tangential stress, stored work (bonds) or elastic energy (contacts); for
// unbonded pairs the centre distance of zero normal stress, the time held under bond-forming
// conditions and the Dieterich state; for a bond at a free surface, in their place, the offset of
// its contact point (surface_offset()). A softening bond's cohesive law (CohesiveLaw) sits in
// the place of the offsets in scenes whose bonds have none (H_LAW), else after them
// (H_LAW_AFTER_OFFSETS, where files keep it). The strain-trace pass reads only the first three,
// which sit together in memory.
enum PairRecord {
  H_STATE = 0,
  H_AREA = 1,
  H_ROLD = 2,
  H_DOLD = 3,
  H_SIGMA = 6,
  H_TAU = 7,
  H_WORK = 10,
  H_RZERO = 11,
  H_CLOCK = 12,
  H_THETA = 13,
  H_OFFSET = 12,
  H_LAW = 12,
  H_LAW_AFTER_OFFSETS = 15,
  H_SIZE = 17,
  // a bond has no contact distance: in its place the strain-trace pass leaves the pair's length
  // of this step for the force pass
  H_LENGTH_NOW = H_RZERO,
  // the values a bond without an offset reads, those a contact reads, and those a contact with
  // a friction law that has a state reads: scenes keep no more than they read (fix MCA/PAIRS)
  H_BOND_SIZE = H_LENGTH_NOW + 1,
  H_CONTACT_SIZE = H_CLOCK + 1,
  H_STATEFUL_CONTACT_SIZE = H_THETA + 1,
  // bonds with an offset; all H_SIZE values: softening bonds with offsets
  H_OFFSET_SIZE = H_OFFSET + 3
};

// The cohesive law of a softening bond (fracture energy; soften_bond()), at a place of its record
// (PairRecord): strength per work and the strength left; 0 for a bond that has not reached its
// criterion.
enum CohesiveLaw { LAW_SLOPE = 0, LAW_STRENGTH = 1, LAW_SIZE = 2 };

// a bond, an unbonded pair in contact, an unbonded pair apart
enum PairState { BONDED = 1, CONTACT = 2, SEPARATED = 3 };

// Restart and data files hold all H_SIZE values of a record: an unbonded pair's Dieterich state
// before its bond-forming clock (the records keep the clock first, so that scenes without
// rate-and-state friction hold one value less), and a bond's cohesive law after its offsets.
// Between record order (the law at `law`, 0 if the records hold none) and file order, of H_SIZE
// values:
inline void to_file_order(double *values, int law)
{
  if (values[H_STATE] != BONDED) {
    const double clock = values[H_CLOCK];
    values[H_CLOCK] = values[H_THETA];
    values[H_THETA] = clock;
  } else if (law == H_LAW) {
    values[H_LAW_AFTER_OFFSETS + LAW_SLOPE] = values[H_LAW + LAW_SLOPE];
    values[H_LAW_AFTER_OFFSETS + LAW_STRENGTH] = values[H_LAW + LAW_STRENGTH];
    for (int k = 0; k < 3; k++) values[H_OFFSET + k] = 0.0;
  }
}
// (a bond with an offset needs the law after it: law H_LAW_AFTER_OFFSETS)
inline void from_file_order(double *values, int law)
{
  if (values[H_STATE] != BONDED) {
    to_file_order(values, law);
  } else if (law == H_LAW) {
    values[H_LAW + LAW_SLOPE] = values[H_LAW_AFTER_OFFSETS + LAW_SLOPE];
    values[H_LAW + LAW_STRENGTH] = values[H_LAW_AFTER_OFFSETS + LAW_STRENGTH];
    values[H_LAW + LAW_SIZE] = 0.0;
  }
}

inline bool interacts(const double *h)
{
  return h[H_STATE] != SEPARATED;
}

// a bond past its criterion, carrying the cohesive law of its fracture energy
inline bool softening(const double *law)
{
  return law[LAW_SLOPE] > 0.0;
}

// A pair as it is now: the minimum-image vector d from i to j and its square; then (finish())
// its length r, 1/r, direction n and the distances qi, qj from the centres to the interaction
// surface (the radical plane, qi + qj = r).
//
// The kernels below take `alike`: the two elements are alike, of one radius and one material
// (shear modulus, mean-stress coefficient, p-wave modulus). Then qi = qj = r/2, and the splits,
// the strain-trace shares and the torques take their symmetric forms, which need a good part
// fewer operations; the passes are compiled with it for scenes whose elements are all alike
// (PairMCA::elements_alike()), where the general forms give the same to round-off.
struct PairGeometry {
  double d[3], rsq, r, rinv, n[3], qi, qj;
  MCA_HOT PairGeometry(const double *xi, const double *xj)
  {
    for (int k = 0; k < 3; k++) d[k] = xj[k] - xi[k];
    rsq = dot3(d, d);
  }
  MCA_HOT void finish(double Ri, double Rj, bool alike = false)
  {
    finish(Ri, Rj, std::sqrt(rsq), alike);
  }
  // with the length sqrt(rsq) known already
  MCA_HOT void finish(double Ri, double Rj, double length, bool alike = false)
  {
    r = length;
    rinv = 1.0 / r;
    for (int k = 0; k < 3; k++) n[k] = d[k] * rinv;
    qi = alike ? 0.5 * r : surface_distance(r, rinv, Ri, Rj);
    qj = r - qi;
  }
};

// The geometry of a pair, with the length of this step that the strain-trace pass left in a bond
// when it ran (length_known).
MCA_HOT void finish_geometry(PairGeometry &g, const double *h, double Ri, double Rj,
                             bool length_known, bool alike = false)
{
  if (length_known && h[H_STATE] == BONDED)
    g.finish(Ri, Rj, h[H_LENGTH_NOW], alike);
  else
    g.finish(Ri, Rj, alike);
}

// The geometry of a pair in a pass after the one that advanced it (advance_pair() leaves the
// pair's length of the step in the record, H_ROLD): bonds always take their steps there, contacts
// where they interact (all_advanced), and an unadvanced contact takes its length anew.
MCA_HOT void finish_advanced_geometry(PairGeometry &g, const double *h, double Ri, double Rj,
                                      bool all_advanced, bool alike = false)
{
  if (all_advanced || h[H_STATE] == BONDED)
    g.finish(Ri, Rj, h[H_ROLD], alike);
  else
    g.finish(Ri, Rj, alike);
}

// The two elements' shares of the pair's contribution S dq to their strain traces over the step
// (the kinematic coupling of doc/formalism.md): each side takes its share of the change dr of
// the pair length as a spring of length q and p-wave modulus M in series with the other, q_i/r
// of dr for like materials and little for a stiff side. The shares are taken in units of
// 2 r q_i = r^2 + R_i^2 - R_j^2, which needs no 1/r, at the middle of the step (mid_step_length()),
// so that an element's strain trace follows the pair lengths to second order in the step.
// r: the pair length now; dr_offset: what the offset of a surface bond's contact point adds to
// the change of the length (offset_motion()), as in its stresses.
MCA_HOT void strain_trace_shares(const double *h, double r, double Ri, double Rj, double Mi,
                                 double Mj, double &share_i, double &share_j,
                                 double dr_offset = 0.0, bool alike = false)
{
  const double rold = h[H_ROLD];
  const double dr = r - rold + dr_offset;
  if (alike) {
    share_i = share_j = 0.5 * h[H_AREA] * dr;
    return;
  }
  const double rmid = 0.5 * (r + rold);
  const double rsq = rmid * rmid;
  const double qi2r = rsq + Ri * Ri - Rj * Rj;
  const double ci = qi2r * Mj, cj = (2.0 * rsq - qi2r) * Mi;
  const double w = h[H_AREA] * dr / (ci + cj);
  share_i = ci * w;
  share_j = cj * w;
}

// The motion over the time dt of a contact point offset by e from the pair axis, relative to the
// pair's axis, when the elements turn at wi and wj: (wj - wi) x e dt.
MCA_HOT void offset_motion(const double *e, const double *wi, const double *wj, double dt,
                           double *moved)
{
  const double w[3] = {(wj[0] - wi[0]) * dt, (wj[1] - wi[1]) * dt, (wj[2] - wi[2]) * dt};
  cross3(w, e, moved);
}

// An element's side of a pair: shear modulus, the mean-stress term a dsigma_mean of (6) over the
// step, and angular velocity.
struct PairSide {
  double G, a_dmean;
  const double *omega;
};

// What advance_pair() leaves for the work and the contact laws: the normal displacement of the
// interaction surface (the change of the pair length, and the offset's share), the normal stress
// before the step, the pair's stiffness (stress per distance, normal and tangential alike), the
// tangential displacement and the mid-step tangential stress.
struct PairStep {
  double dr, sigma_old, stiffness, dut[3], tau_mid[3];
};

// One step of a bond or a touching contact: the relative displacement of the two sides of the
// interaction surface, split between the elements by (7)-(8), updates the pair's normal and
// tangential stresses; the stored tangential stress turns with the pair (a rigid rotation adds
// no stress). The elements' rotation acts on the mid-step pair vector, which makes a rigid
// rotation produce no displacement to second order in the step's angle. dt_turn: the time over
// which the elements turned (0 in a setup call, which takes no step). offset: the offset e of
// the bond's contact point from the pair axis (surface bonds, else nullptr): the relative
// rotation of the elements moves it (offset_motion()), and e turns with the pair.
MCA_HOT void advance_pair(double *h, const PairGeometry &g, const PairSide &si, const PairSide &sj,
                          double dt_turn, PairStep &step, double *offset = nullptr,
                          bool alike = false)
{
  const double *d = g.d, *n = g.n;
  double *dold = &h[H_DOLD];
  const double rold = h[H_ROLD];
  double rot[3], du[3], dmid[3], rxn[3];
  for (int k = 0; k < 3; k++) {
    rot[k] = alike ? (si.omega[k] + sj.omega[k]) * (0.5 * dt_turn)
                   : (g.qi * si.omega[k] + g.qj * sj.omega[k]) * dt_turn * g.rinv;
    dmid[k] = 0.5 * (d[k] + dold[k]);
  }
  cross3(rot, dmid, rxn);
  for (int k = 0; k < 3; k++) du[k] = d[k] - dold[k] - rxn[k];
  step.dr = g.r - rold;
  const double wsum[3] = {si.omega[0] + sj.omega[0], si.omega[1] + sj.omega[1],
                          si.omega[2] + sj.omega[2]};
  const double spin = 0.5 * dot3(wsum, n) * dt_turn;
  if (offset) {
    double moved[3];
    offset_motion(offset, si.omega, sj.omega, dt_turn, moved);
    for (int k = 0; k < 3; k++) du[k] += moved[k];
    step.dr += dot3(moved, n);
    rotate_with_pair(dold, rold, n, spin, offset);
  }
  const double dun = dot3(du, n);
  for (int k = 0; k < 3; k++) step.dut[k] = du[k] - dun * n[k];

  double *tau = &h[H_TAU];
  rotate_with_pair(dold, rold, n, spin, tau);

  step.sigma_old = h[H_SIGMA];
  for (int k = 0; k < 3; k++) step.tau_mid[k] = tau[k];
  // The stiffness 2G/r (like elements) falls as the pair stretches: taken at the middle of the
  // step, the stress follows the pair length to second order in the step; taken at its end, it
  // gained -G dr^2 / r^2 every step, a mean pressure growing with time in any vibrating body at a
  // rate proportional to dt. The distances to the interaction surface change with the length as
  // dqi/dr = qj/r (surface_distance()), which gives them at the middle without a division.
  const double half_dr_rinv = 0.5 * (g.r - rold) * g.rinv;
  h[H_SIGMA] += alike
      ? split_alike_increment(step.dr, si.G, 2.0 / (g.r + rold), si.a_dmean, sj.a_dmean,
                              step.stiffness)
      : split_pair_increment(step.dr, si.G, g.qi - half_dr_rinv * g.qj, si.a_dmean, sj.G,
                             g.qj - half_dr_rinv * g.qi, sj.a_dmean, step.stiffness);
  for (int k = 0; k < 3; k++) {
    tau[k] += step.stiffness * step.dut[k];
    step.tau_mid[k] = 0.5 * (step.tau_mid[k] + tau[k]);
    dold[k] = d[k];
  }
  h[H_ROLD] = g.r;
}

// Work stored in a bond over the step (trapezoidal rule: exact for a linear response), the
// potential energy conserved with the kinetic energy of an elastic body.
MCA_HOT void add_bond_work(double *h, const PairStep &step)
{
  h[H_WORK] +=
      h[H_AREA] * (0.5 * (step.sigma_old + h[H_SIGMA]) * step.dr + dot3(step.tau_mid, step.dut));
}

// Stiffness of a pair (stress per distance) of elements with shear moduli Gi, Gj at the
// distances qi, qj from the interaction surface.
inline double pair_stiffness(double Gi, double qi, double Gj, double qj)
{
  double stiffness;
  split_pair_increment(0.0, Gi, qi, 0.0, Gj, qj, 0.0, stiffness);
  return stiffness;
}

// Where the pair kernels add their results, for owned and ghost elements alike (each pair is
// computed once; the ghosts' shares go back to their owners): forces, torques and the
// stress sums of (4); nlocal: the number of owned elements.
struct Accumulators {
  double **f, **torque, **stress_sum;
  int nlocal;
};

// Force and torque of a pair on both elements (3), the force acting on the interaction surface,
// at the contact point offset by offset (nullptr: on the pair axis); F: the force on i.
MCA_HOT void add_pair_force(const Accumulators &acc, int i, int j, const PairGeometry &g, double S,
                            double sigma, const double *tau, double *F,
                            const double *offset = nullptr, bool alike = false)
{
  double Ft[3], t[3];
  for (int k = 0; k < 3; k++) {
    Ft[k] = S * tau[k];
    F[k] = S * sigma * g.n[k] + Ft[k];
  }
  cross3(g.n, Ft, t);
  // alike: qj = qi exactly (r - r/2), and both torques are one product
  const double qj = alike ? g.qi : g.qj;
  for (int k = 0; k < 3; k++) {
    acc.f[i][k] += F[k];
    acc.torque[i][k] += g.qi * t[k];
  }
  for (int k = 0; k < 3; k++) {
    acc.f[j][k] -= F[k];
    acc.torque[j][k] += qj * t[k];
  }
  if (!offset) return;
  double te[3];
  cross3(offset, F, te);
  for (int k = 0; k < 3; k++) {
    acc.torque[i][k] += te[k];
    acc.torque[j][k] -= te[k];
  }
}

// Whether a record is a bond whose contact point is offset from its axis (a bond at a free
// surface; records with offsets).
inline bool bond_has_offset(const double *h)
{
  return h[H_STATE] == BONDED &&
      (h[H_OFFSET] != 0.0 || h[H_OFFSET + 1] != 0.0 || h[H_OFFSET + 2] != 0.0);
}

// The offset of the contact point of a bond between two elements at a free surface: the mean of
// their offsets oi, oj (surface_offset()), without its component along the pair direction n;
// zero unless both have one.
inline void pair_offset(const double *oi, const double *oj, const double *n, double *e)
{
  const bool both = dot3(oi, oi) > 0.0 && dot3(oj, oj) > 0.0;
  for (int k = 0; k < 3; k++) e[k] = both ? 0.5 * (oi[k] + oj[k]) : 0.0;
  const double en = dot3(e, n);
  for (int k = 0; k < 3; k++) e[k] -= en * n[k];
}

// A pair's contribution S sym(n (x) T) to the stress sums of both elements, with the weights wi,
// wj (q_ij, q_ji for the sums of (4); q/V for the averaged stress itself).
MCA_HOT void add_weighted_pair_stress(const Accumulators &acc, int i, int j, double wi, double wj,
                                      const double *n, double S, double sigma, const double *tau)
{
  double t6[6];
  pair_stress_tensor(S, n, sigma, tau, t6);
  add_scaled_tensor(acc.stress_sum[i], wi, t6);
  add_scaled_tensor(acc.stress_sum[j], wj, t6);
}

// A pair's contribution q S sym(n (x) T) to the stress sums (4) of both elements (alike: one
// weight, qj = qi).
MCA_HOT void add_pair_stress(const Accumulators &acc, int i, int j, const PairGeometry &g, double S,
                             double sigma, const double *tau, bool alike = false)
{
  add_weighted_pair_stress(acc, i, j, g.qi, alike ? g.qi : g.qj, g.n, S, sigma, tau);
}

}    // namespace MCA

#endif
