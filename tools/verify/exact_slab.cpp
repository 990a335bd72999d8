#include "tools/verify/exact_slab.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace foisph::verify {

SlabImpact symmetric_slab_impact(const SlabMaterial& m, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument("slab impact: closing speed v must be > 0, got " + std::to_string(v));
  if (!(m.rho0 > 0.0) || !(m.C > 0.0) || !std::isfinite(m.S))
    throw std::invalid_argument("slab impact: need rho0 > 0 and C > 0");
  const double up = 0.5 * v;
  const double us = m.C + m.S * up;
  if (!(us > up)) throw std::invalid_argument("slab impact: U_s = C + S u_p must exceed u_p (S too small)");
  return {up, us, m.rho0 * us * up, m.rho0 * us / (us - up)};
}

FlowState slab_impact_at(const SlabMaterial& m, double v, double x, double t, double x0, double t_contact) {
  const SlabImpact s = symmetric_slab_impact(m, v);
  const double dt = t - t_contact;
  const double front = dt > 0.0 ? (s.shock_speed - s.particle_velocity) * dt : 0.0;
  if (std::abs(x - x0) < front) return {s.density, 0.0, s.pressure, 0.5 * s.particle_velocity * s.particle_velocity};
  return {m.rho0, x < x0 ? s.particle_velocity : -s.particle_velocity, 0.0, 0.0};
}

}  // namespace foisph::verify
