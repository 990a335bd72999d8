#include "contact/rigid_wall.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foisph::contact {

WallLoad& WallLoad::operator+=(const WallLoad& o) {
  force += o.force;
  normal_force += o.normal_force;
  disc_force += o.disc_force;
  max_penetration = std::max(max_penetration, o.max_penetration);
  n_contacts += o.n_contacts;
  return *this;
}

WallLoad apply_wall_contact(sph::ParticleSet& P, const RigidWall& wall, const WallContact& contact, double dt) {
  WallLoad load;
  const Vec3 n = wall.normal;
  const double disc_r2 = wall.pressure_disc_radius * wall.pressure_disc_radius;
  const double stiffness_per_mass = contact.penalty.penalty_scale / (dt * dt);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.body[i] != contact.body) continue;
    const Vec3 rel = P.x[i] - wall.point;
    const double penetration = contact.gap - rel.dot(n);
    if (penetration <= 0.0) continue;
    // Damping removes the elastic rebound of the contact layer: fluid
    // arriving at a rigid wall stops there, it does not bounce.
    const double damping_per_mass = 2.0 * contact.penalty.damping * std::sqrt(stiffness_per_mass);
    const double fn = std::max(0.0, P.m[i] * (stiffness_per_mass * penetration - damping_per_mass * P.v[i].dot(n)));
    if (fn == 0.0) continue;
    Vec3 f = fn * n;
    if (contact.penalty.friction > 0.0) {
      const Vec3 vt = P.v[i] - P.v[i].dot(n) * n;
      const double speed = vt.norm();
      if (speed > 0.0) f -= std::min(contact.penalty.friction * fn, P.m[i] * speed / dt) * (vt / speed);
    }
    P.f_ext[i] += f;
    load.force -= f;
    load.normal_force += fn;
    if (disc_r2 > 0.0 && (rel - rel.dot(n) * n).squaredNorm() <= disc_r2) load.disc_force += fn;
    load.max_penetration = std::max(load.max_penetration, penetration);
    ++load.n_contacts;
  }
  return load;
}

double wall_contact_time_step(const sph::ParticleSet& P, const RigidWall& wall, const WallContact& contact) {
  const double limit = 0.5 * std::sqrt(contact.penalty.penalty_scale) * contact.gap;
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.body[i] == contact.body) {
      const double speed = P.v[i].dot(wall.normal);
      if (speed < 0.0) dt = std::min(dt, limit / -speed);
    }
  return dt;
}

}  // namespace foisph::contact
