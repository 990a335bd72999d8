#pragma once
// Symmetric impact of two identical slabs of a material with the linear
// shock-velocity law U_s = C + S u_p (docs/physics.md Eq. 32, the Mie-Grüneisen
// Hugoniot): meeting at ±v/2, the contact plane stays at rest, so the
// particle velocity jump is u_p = v/2 and each slab carries a shock away from
// the contact at U_s − u_p relative to the ground. Behind it (momentum and
// mass jump conditions): p = rho0 U_s u_p, rho = rho0 U_s / (U_s − u_p),
// at rest. Valid until a shock reaches a free face.
#include "tools/verify/flow_state.h"

namespace foisph::verify {

struct SlabMaterial {
  double rho0 = 1000.0;  ///< [kg/m^3] water (docs/physics.md §3)
  double C = 1480.0;     ///< [m/s]
  double S = 1.92;       ///< bird default (docs/physics.md §3)
};

struct SlabImpact {
  double particle_velocity;  ///< u_p = v/2
  double shock_speed;        ///< U_s = C + S u_p, relative to the unshocked slab
  double pressure;           ///< rho0 U_s u_p
  double density;            ///< rho0 U_s / (U_s − u_p)
};

/// Throws std::invalid_argument for v ≤ 0 or non-positive rho0 or C.
SlabImpact symmetric_slab_impact(const SlabMaterial& m, double v);

/// The state at x and time t of slabs moving at +v/2 (x < x0) and −v/2
/// (x > x0) that touched at x0 at time t_contact (before it: the initial
/// state). Pressure relative to the unshocked material (p = 0); e behind the
/// shock is the Hugoniot energy jump u_p²/2.
FlowState slab_impact_at(const SlabMaterial& m, double v, double x, double t, double x0, double t_contact = 0.0);

}  // namespace foisph::verify
