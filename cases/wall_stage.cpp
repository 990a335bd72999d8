#include "cases/wall_stage.h"

#include <algorithm>
#include <limits>
#include <numbers>

namespace foisph::cases {

WallStage::WallStage(std::vector<contact::RigidWall> walls, std::vector<Pair> contacts)
    : Stage("wall_contact"), walls_(std::move(walls)), contacts_(std::move(contacts)), loads_(walls_.size()) {}

double WallStage::stable_dt(const sph::ParticleSet& P, const RunState&) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const Pair& c : contacts_) dt = std::min(dt, contact::wall_contact_time_step(P, walls_[c.wall], c.params));
  return dt;
}

void WallStage::evaluate(sph::ParticleSet& P, const RunState& state) {
  std::fill(loads_.begin(), loads_.end(), contact::WallLoad{});
  for (const Pair& c : contacts_) loads_[c.wall] += contact::apply_wall_contact(P, walls_[c.wall], c.params, state.dt);
}

void WallStage::record(History& H, RunState& state, double& total_force) const {
  if (H.wall_force.size() != walls_.size()) {
    H.wall_force.resize(walls_.size());
    H.wall_disc_pressure.resize(walls_.size());
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const contact::WallLoad& load = loads_[w];
    total_force += load.normal_force;
    H.wall_force[w].push_back(load.normal_force);
    const double r = walls_[w].pressure_disc_radius;
    H.wall_disc_pressure[w].push_back(r > 0.0 ? load.disc_force / (std::numbers::pi * r * r) : 0.0);
    state.max_penetration = std::max(state.max_penetration, load.max_penetration);
  }
}

}  // namespace foisph::cases
