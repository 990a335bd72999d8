#pragma once
// The penalty law of a particle body against a master surface (docs/physics.md
// §7), shared by the rigid-wall and the particle-shell contact: the one
// place its defaults live (the [[contact]] keys take them from here), the
// spring's stiffness rule and how its force splits into spring, damper and
// friction for the energy budget.
#include <algorithm>
#include <cmath>
#include <limits>

namespace foisph::contact {

/// How the penalty spring's stiffness follows the time step.
enum class Stiffness {
  /// k = SF m / dt^2 with each step's dt (LS-DYNA SOFT = 1): the spring's
  /// period stays 2 pi dt / sqrt(SF), but k changes with dt, so the spring
  /// is not conservative (a contact held while dt changes gains or loses
  /// energy).
  time_step,
  /// k = SF m / dt_ref^2 with dt_ref the first stable step of the run, kept
  /// (like LS-DYNA's DTSTIF): a conservative spring; the time step then
  /// obeys the spring's own limit (PenaltyParams::spring_time_step).
  fixed,
};

struct PenaltyParams {
  double penalty_scale = 0.1;  ///< SF in k = SF m / dt^2 (docs/physics.md §7), (0, 1]
  double friction = 0.0;       ///< Coulomb coefficient, >= 0
  /// Fraction of critical damping of the normal spring, [0, 1]. 0 by
  /// default: a damper lowers the peaks it is meant to measure (C1's 10 us
  /// peak by 20% at 0.25, docs/contact/README.md), and the undamped budget
  /// closes without it; a scene that wants one writes it.
  double damping = 0.0;
  /// Time step by default: it stiffens with the shock, where the fixed
  /// spring, softer there, lets C1's first-layer pressure drop to 0.75 P_H
  /// (docs/contact/README.md). What it gains when dt falls while it is
  /// loaded (2.7% of the initial kinetic energy in undamped C1 at 8 mm) is
  /// booked as the budget's contact_stiffening line; a scene that wants a
  /// conservative spring writes stiffness = "fixed".
  Stiffness stiffness = Stiffness::time_step;
  double reference_dt = 0.0;  ///< s, fixed stiffness: the dt_ref of k (0 until the run sets it)

  /// k / m for a step of dt.
  double stiffness_per_mass(double dt) const {
    const double t = stiffness == Stiffness::fixed && reference_dt > 0.0 ? reference_dt : dt;
    return penalty_scale / (t * t);
  }
  /// The fixed spring's own stability limit, omega dt <= 1 with omega =
  /// sqrt(k/m): dt <= sqrt(m/k) = dt_ref / sqrt(SF). omega dt = 1 is what the
  /// time-step spring runs at with the largest SF (1), well inside the
  /// central-difference limit omega dt < 2. Infinity for a time-step spring.
  double spring_time_step() const {
    if (stiffness != Stiffness::fixed || reference_dt <= 0.0) return std::numeric_limits<double>::infinity();
    return reference_dt / std::sqrt(penalty_scale);
  }
};

/// The normal penalty force on a particle of (reduced) mass m at
/// penetration d > 0 with normal velocity vn (positive: leaving the
/// surface), and where its work goes.
struct NormalPenalty {
  double force = 0.0;         ///< N, >= 0: the force never pulls
  double stored = 0.0;        ///< J, the spring's energy k d^2 / 2
  double damper_power = 0.0;  ///< W, >= 0: what the damper takes out
};

/// fn = max(0, k d - c vn), c = 2 zeta sqrt(k m). The damper's part of
/// the force is fn - k d (= -c vn, or -k d where the clip to zero acts,
/// which happens only when leaving, vn > 0), so its power
/// -(fn - k d) vn is never negative; it is zero at zeta = 0.
inline NormalPenalty normal_penalty(const PenaltyParams& p, double m, double stiffness_per_mass, double d, double vn) {
  const double spring = m * stiffness_per_mass * d;
  const double damper_per_mass = 2.0 * p.damping * std::sqrt(stiffness_per_mass);
  const double fn = std::max(0.0, spring - m * damper_per_mass * vn);
  return {fn, 0.5 * spring * d, -(fn - spring) * vn};
}

/// Coulomb friction on tangential velocity vt_speed > 0: the force's
/// magnitude, limited to what stops the motion in one step.
inline double friction_force(const PenaltyParams& p, double fn, double m, double vt_speed, double dt) {
  return std::min(p.friction * fn, m * vt_speed / dt);
}

}  // namespace foisph::contact
