/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   The life of an unbonded pair (a contact): it starts when two elements that were never bonded
   touch, or when a bond breaks; it carries no tension (it opens, and closes again where its
   normal stress vanished); its tangential stress follows a friction law; it may weld into a
   bond. Plain functions on the pair record of mca_pair.h, unit-tested in test_mca_physics.cpp.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_CONTACT_H
#define LMP_MCA_CONTACT_H

#include "mca_friction.h"
#include "mca_pair.h"

#include <algorithm>
#include <cmath>

namespace MCA {

// the friction state of a new contact, in records that hold one
inline void start_friction_state(double *h, const FrictionLaw &friction)
{
  if (friction.has_state()) h[H_THETA] = friction.initial_state();
}

// A contact of two elements that were never bonded, starting when their spheres touch (r < r0
// = R_i + R_j) with zero stress at r0; area: the face of a simple cubic packing, min(V_i/d_i,
// V_j/d_j).
inline void start_contact(double *h, const double *d, double r, double r0, double area,
                          const FrictionLaw &friction)
{
  for (int k = 0; k < H_CONTACT_SIZE; k++) h[k] = 0.0;
  for (int k = 0; k < 3; k++) h[H_DOLD + k] = d[k] * r0 / r;
  h[H_ROLD] = r0;
  h[H_AREA] = area;
  h[H_STATE] = CONTACT;
  h[H_RZERO] = r0;
  start_friction_state(h, friction);
}

// An open pair closes again when its centres come within r0: its normal stress grows from zero
// at r0. Returns false while it stays open.
inline bool close_if_touching(double *h, const PairGeometry &g, const FrictionLaw &friction)
{
  const double r0 = h[H_RZERO];
  if (g.r >= r0) return false;
  for (int k = 0; k < 3; k++) h[H_DOLD + k] = g.d[k] * r0 * g.rinv;
  h[H_ROLD] = r0;
  h[H_STATE] = CONTACT;
  start_friction_state(h, friction);
  return true;
}

// Opens a pair under tension: it keeps the distance r0 at which its normal stress vanished
// (stiffness: stress per distance) and nothing else.
inline void open_pair(double *h, double r, double stiffness)
{
  h[H_RZERO] = r - h[H_SIGMA] / stiffness;
  for (int k = 0; k < 3; k++) h[H_TAU + k] = 0.0;
  h[H_SIGMA] = h[H_WORK] = h[H_CLOCK] = 0.0;
  h[H_STATE] = SEPARATED;
}

// Friction over the step: the tangential stress slides back onto the friction law at the slip
// rate that law gives, and the rate-and-state variable evolves with that rate. A step without
// motion (moving false: a setup call) keeps the contact's state. Returns the slip rate.
inline double contact_slip(double *h, double stiffness, double dt, bool moving,
                           const FrictionLaw &friction)
{
  if (!moving) return 0.0;
  double *tau = &h[H_TAU];
  const double trial = std::sqrt(dot3(tau, tau));
  const double theta = friction.has_state() ? h[H_THETA] : 0.0;
  const double rate = trial > 0.0 ? friction.slip_rate(trial, -h[H_SIGMA], stiffness * dt, theta)
                                  : 0.0;
  if (rate > 0.0) {
    const double scale = std::max(0.0, 1.0 - stiffness * dt * rate / trial);
    for (int k = 0; k < 3; k++) tau[k] *= scale;
  }
  if (friction.has_state()) h[H_THETA] = friction.evolve_state(theta, rate, dt);
  return rate;
}

// elastic energy of a contact (its slip is dissipated)
inline void store_contact_energy(double *h, double stiffness)
{
  const double *tau = &h[H_TAU];
  h[H_WORK] = 0.5 * h[H_AREA] * (h[H_SIGMA] * h[H_SIGMA] + dot3(tau, tau)) / stiffness;
}

enum ContactEvent { CONTACT_HELD, CONTACT_OPENED, CONTACT_WELDED };

// A contact after its stresses were advanced: it opens under tension, else slips by the
// friction law and may weld by the bond-forming rule.
inline ContactEvent update_contact(double *h, double r, double stiffness, double dt, bool moving,
                                   const FrictionLaw &friction, const BondForming &forming)
{
  if (h[H_SIGMA] > 0.0) {
    open_pair(h, r, stiffness);
    return CONTACT_OPENED;
  }
  const double slip_rate = contact_slip(h, stiffness, dt, moving, friction);
  store_contact_energy(h, stiffness);
  if (forming.advance(h[H_CLOCK], h[H_SIGMA], slip_rate, dt)) {
    h[H_STATE] = BONDED;
    h[H_CLOCK] = 0.0;
    return CONTACT_WELDED;
  }
  return CONTACT_HELD;
}

// A bond that breaks keeps its face: compressed, it becomes a contact that slips at once by its
// friction law; in tension it opens.
inline void break_into_contact(double *h, double r, double stiffness, double dt, bool moving,
                               const FrictionLaw &friction)
{
  if (h[H_SIGMA] > 0.0) {
    open_pair(h, r, stiffness);
    return;
  }
  h[H_RZERO] = r - h[H_SIGMA] / stiffness;
  h[H_CLOCK] = 0.0;
  h[H_STATE] = CONTACT;
  start_friction_state(h, friction);
  contact_slip(h, stiffness, dt, moving, friction);
  store_contact_energy(h, stiffness);
}

}    // namespace MCA

#endif
