#pragma once
// Rigid walls and the penalty contacts of particle bodies against them
// (architecture.md "The step", stage 5).
#include <vector>

#include "cases/stage.h"
#include "contact/rigid_wall.h"

namespace foisph::cases {

class WallStage : public Stage {
 public:
  /// One contact: a particle body against one of the walls.
  struct Pair {
    std::size_t wall;
    contact::WallContact params;
  };
  WallStage(std::vector<contact::RigidWall> walls, std::vector<Pair> contacts);

  /// The contacts' own limit (contact::wall_contact_time_step).
  double stable_dt(const sph::ParticleSet& P, const RunState&) const override;
  void evaluate(sph::ParticleSet& P, const RunState& state) override;
  /// Force per wall and disc pressure (history columns), deepest penetration.
  void record(History& H, RunState& state, double& total_force) const override;

  const std::vector<contact::RigidWall>& walls() const { return walls_; }

 private:
  std::vector<contact::RigidWall> walls_;
  std::vector<Pair> contacts_;
  std::vector<contact::WallLoad> loads_;  ///< by wall, last evaluation
};

}  // namespace foisph::cases
