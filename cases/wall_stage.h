#pragma once
// Rigid walls and the penalty contacts of particle bodies against them
// (architecture.md "The step", stage 5).
#include <vector>

#include "cases/stage.h"
#include "cases/step_power.h"
#include "contact/rigid_wall.h"
#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/wall_particles.h"

namespace foisph::cases {

class WallStage : public Stage {
 public:
  /// One contact: a particle body against one of the walls.
  struct Pair {
    std::size_t wall;
    contact::WallContact params;
  };
  /// evaluates_at_step_end: the integrator's evaluation is at the end of
  /// the step (velocity Verlet), which sets how the dampers' power adds up.
  WallStage(std::vector<contact::RigidWall> walls, std::vector<Pair> contacts, bool evaluates_at_step_end);

  /// Walls of boundary particles (Adami et al. 2012): `particles.walls[k]`
  /// is walls()[wall_index[k]]. Their state is extrapolated from the fluid
  /// in evaluate (after the EOS, before the rates, which take them through
  /// particles()); their force is the sum of the rates' wall-particle forces.
  void set_particle_walls(sph::WallParticles particles, std::vector<std::size_t> wall_index,
                          const sph::NeighbourList& list, const std::vector<sph::Material>& materials);
  sph::WallParticles* particles() { return particles_.empty() ? nullptr : &particles_; }

  /// The contacts' own limit (contact::wall_contact_time_step).
  double stable_dt(const sph::ParticleSet& P, const RunState&) const override;
  void evaluate(sph::ParticleSet& P, const RunState& state) override;
  void set_reference_dt(double dt_ref) override;
  /// The springs' stored energy at the step's end positions; the step's
  /// damper and friction losses into state.
  void end_step(sph::ParticleSet& P, RunState& state) override;
  void restore(const RunState& state) override;
  StageEnergy energy() const override { return {.spring = spring_energy_, .time_step_spring = time_step_spring_}; }
  /// Force per wall and disc pressure (history columns), deepest penetration.
  void record(History& H, RunState& state, double& total_force) const override;

  const std::vector<contact::RigidWall>& walls() const { return walls_; }

 private:
  std::vector<contact::RigidWall> walls_;
  std::vector<Pair> contacts_;
  std::vector<contact::WallLoad> loads_;  ///< by wall, last evaluation
  ContactLosses losses_;
  double spring_energy_ = 0.0;     ///< J, at the end of the last step
  double time_step_spring_ = 0.0;  ///< J, the part of it in time-step springs
  sph::WallParticles particles_;
  std::vector<std::size_t> particle_wall_index_;
  const sph::NeighbourList* list_ = nullptr;
  const std::vector<sph::Material>* materials_ = nullptr;
};

}  // namespace foisph::cases
