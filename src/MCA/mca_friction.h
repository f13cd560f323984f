/* -*- c++ -*- ----------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   The laws of unbonded pairs in contact: friction (Coulomb, Dieterich rate-and-state) and the
   rule by which a contact welds into a bond. Pure functions.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_FRICTION_H
#define LMP_MCA_FRICTION_H

#include <cmath>

namespace MCA {

// Friction of unbonded pairs in contact, |tau| <= mu |sigma|.
//   COULOMB:   mu constant (Amontons-Coulomb).
//   DIETERICH: rate-and-state friction with the aging law,
//                mu = mu0 + a ln(V/V0) + b ln(V0 theta/Dc),   dtheta/dt = 1 - V theta/Dc,
//              regularised at V -> 0 as mu = a asinh[V/(2 V0) exp((mu0 + b ln(V0 theta/Dc))/a)]
//              (equal to the log form to round-off once V >> V0 exp(-mu0/a)). Steady state
//              theta = Dc/V gives mu_ss = mu0 + (a - b) ln(V/V0). V is the pair's slip rate.
struct FrictionLaw {
  enum Kind { NONE = 0, COULOMB = 1, DIETERICH = 2 } kind = NONE;
  double mu = 0.0;                                // COULOMB: mu; DIETERICH: mu0
  double a = 0.0, b = 0.0, v0 = 0.0, dc = 0.0;    // DIETERICH

  // whether a contact keeps the law's state (H_THETA): only records of scenes with such a law
  // hold that value
  bool has_state() const { return kind == DIETERICH; }
  // state of a new contact: steady state at the reference rate
  double initial_state() const { return kind == DIETERICH ? dc / v0 : 0.0; }

  double coefficient(double slip_rate, double theta) const
  {
    if (kind == COULOMB) return mu;
    if (kind != DIETERICH) return 0.0;
    if (slip_rate <= 0.0) return 0.0;
    const double psi = (mu + b * std::log(v0 * theta / dc)) / a;
    const double lnx = std::log(slip_rate / (2.0 * v0)) + psi;
    return lnx > 20.0 ? a * (lnx + std::log(2.0)) : a * std::asinh(std::exp(lnx));
  }

  // Slip rate of a contact over a step, from its tangential stress without slip (tau_trial >= 0),
  // its normal pressure p = -sigma and its tangential stiffness times the step (stress per slip
  // rate): the rate v >= 0 at which tau_trial - k_dt v is the friction strength mu(v) p, so that
  // the stress after the step lies on the friction law at the rate the contact slips (implicit in
  // v: a loaded rate-and-state contact at rest creeps instead of losing its friction). 0: sticks.
  double slip_rate(double tau_trial, double p, double k_dt, double theta) const
  {
    if (p <= 0.0 || kind == NONE) return tau_trial / k_dt;
    if (kind == COULOMB) return tau_trial > mu * p ? (tau_trial - mu * p) / k_dt : 0.0;
    // tau_trial - k_dt v - mu(v) p falls monotonically from tau_trial > 0 at v = 0 to a negative
    // value at v = tau_trial / k_dt: bisection in log v
    const double vmax = tau_trial / k_dt;
    if (vmax <= 0.0) return 0.0;
    double lo = std::log(vmax) - 700.0, hi = std::log(vmax);
    for (int iter = 0; iter < 64; iter++) {
      const double mid = 0.5 * (lo + hi), v = std::exp(mid);
      if (tau_trial - k_dt * v > coefficient(v, theta) * p)
        lo = mid;
      else
        hi = mid;
    }
    return std::exp(0.5 * (lo + hi));
  }

  // aging law over a step dt at constant slip rate (exact solution), written so that it stays
  // exact for slip rates down to 0 (theta grows by dt: a contact at rest heals)
  double evolve_state(double theta, double slip_rate, double dt) const
  {
    if (kind != DIETERICH) return theta;
    const double x = slip_rate * dt / dc;
    const double growth = x > 1e-8 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;    // (1 - e^-x)/x
    return theta * std::exp(-x) + dt * growth;
  }
};

// Bond formation: an unbonded pair in contact welds into a bond once it has been held at a
// compressive stress of at least `pressure`, with a slip rate of at most `slip_rate`, for a
// continuous time of at least `time`.
struct BondForming {
  bool given = false;    // stated in the block (an interface may state "bond/form no")
  bool enabled = false;
  double pressure = 0.0, time = 0.0, slip_rate = 0.0;

  // advances the pair's clock by dt under stress sigma and slip rate v; true when it bonds
  bool advance(double &clock, double sigma, double v, double dt) const
  {
    if (!enabled || -sigma < pressure || v > slip_rate) {
      clock = 0.0;
      return false;
    }
    clock += dt;
    return clock >= time;
  }
};

}    // namespace MCA

#endif
