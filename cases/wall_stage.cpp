#include "cases/wall_stage.h"

#include <algorithm>
#include <limits>
#include <numbers>

namespace foisph::cases {

WallStage::WallStage(std::vector<contact::RigidWall> walls, std::vector<Pair> contacts, bool evaluates_at_step_end)
    : Stage("wall_contact"),
      walls_(std::move(walls)),
      contacts_(std::move(contacts)),
      loads_(walls_.size()),
      losses_(evaluates_at_step_end) {}

void WallStage::set_reference_dt(double dt_ref) {
  for (Pair& c : contacts_) c.params.penalty.reference_dt = dt_ref;
}

void WallStage::end_step(sph::ParticleSet& P, RunState& state) {
  spring_energy_ = time_step_spring_ = 0.0;
  for (const Pair& c : contacts_) {
    const double e = contact::wall_spring_energy(P, walls_[c.wall], c.params, state.dt);
    spring_energy_ += e;
    if (c.params.penalty.stiffness == contact::Stiffness::time_step) time_step_spring_ += e;
  }
  losses_.book(state.dt, state.contact_damper_energy, state.contact_friction_energy, state.wall_losses);
}

void WallStage::restore(const RunState& state) { losses_.restore(state.wall_losses); }

double WallStage::stable_dt(const sph::ParticleSet& P, const RunState&) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const Pair& c : contacts_) dt = std::min(dt, contact::wall_contact_time_step(P, walls_[c.wall], c.params));
  return dt;
}

void WallStage::set_particle_walls(sph::WallParticles particles, std::vector<std::size_t> wall_index,
                                   const sph::NeighbourList& list, const std::vector<sph::Material>& materials) {
  particles_ = std::move(particles);
  particle_wall_index_ = std::move(wall_index);
  list_ = &list;
  materials_ = &materials;
}

void WallStage::evaluate(sph::ParticleSet& P, const RunState& state) {
  std::fill(loads_.begin(), loads_.end(), contact::WallLoad{});
  for (const Pair& c : contacts_) loads_[c.wall] += contact::apply_wall_contact(P, walls_[c.wall], c.params, state.dt);
  double damper = 0.0, friction = 0.0;
  for (const contact::WallLoad& load : loads_) damper += load.damper_power, friction += load.friction_power;
  losses_.evaluated(damper, friction);
  if (!particles_.empty()) sph::update_wall_state(particles_, P, *list_, *materials_, sph::Vec3::Zero());
}

void WallStage::record(History& H, RunState& state, double& total_force) const {
  if (H.wall_force.size() != walls_.size()) {
    H.wall_force.resize(walls_.size());
    H.wall_disc_pressure.resize(walls_.size());
  }
  // Boundary-particle walls: the force of the fluid on them from the last
  // rates (the wall's normal component; a closed box, whose pushes cancel,
  // reports the magnitude of the net force), the disc force the normal
  // forces of its particles within the disc around point.
  std::vector<contact::WallLoad> loads = loads_;
  for (std::size_t k = 0; k < particle_wall_index_.size() && !particles_.wall_force.empty(); ++k) {
    const contact::RigidWall& wall = walls_[particle_wall_index_[k]];
    contact::WallLoad& load = loads[particle_wall_index_[k]];
    const bool plane = wall.normal.squaredNorm() > 0.0;
    load.normal_force = plane ? -particles_.wall_force[k].dot(wall.normal) : particles_.wall_force[k].norm();
    if (!plane || wall.pressure_disc_radius <= 0.0) continue;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      if (particles_.wall[i] != k) continue;
      const sph::Vec3 r = particles_.x[i] - wall.point;
      const sph::Vec3 lateral = r - r.dot(wall.normal) * wall.normal;
      if (lateral.norm() <= wall.pressure_disc_radius) load.disc_force -= particles_.force[i].dot(wall.normal);
    }
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const contact::WallLoad& load = loads[w];
    total_force += load.normal_force;
    H.wall_force[w].push_back(load.normal_force);
    const double r = walls_[w].pressure_disc_radius;
    H.wall_disc_pressure[w].push_back(r > 0.0 ? load.disc_force / (std::numbers::pi * r * r) : 0.0);
    state.max_penetration = std::max(state.max_penetration, load.max_penetration);
  }
}

}  // namespace foisph::cases
