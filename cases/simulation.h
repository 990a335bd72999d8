#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/ingestion/ingestion_probe.h"
#include "cases/scene.h"
#include "cases/stage_timer.h"
#include "contact/rigid_wall.h"
#include "sph/eos_update.h"
#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/particles.h"
#include "sph/rates.h"

namespace foisph::cases {

class RunOutput;
class ShellStage;

/// One row per step: forces at the step midpoint (where the integrator
/// evaluates them), energies at the end of the step.
struct History {
  std::vector<double> time, dt;
  std::vector<double> force;                              ///< N, total normal force on all walls
  std::vector<std::vector<double>> wall_force;            ///< N, per wall
  std::vector<std::vector<double>> wall_disc_pressure;    ///< Pa, per wall (centre disc)
  std::vector<double> kinetic, internal, contact, total;  ///< J
  // Scenes with [[shell]] parts only:
  std::vector<std::vector<double>> shell_force;   ///< N, per shell part (normal contact force)
  std::vector<std::vector<double>> shell_torque;  ///< N m, per spinning shell part (about its hub axis)
  std::vector<double> shell_kinetic, shell_internal, hourglass, eroded;  ///< J
};

/// The scalars of a run that, with the particles and the history, make up
/// its full state (what a restart file holds).
struct RunState {
  double time = 0.0, dt = 0.0, first_dt = 0.0;
  std::uint64_t steps = 0;
  double external_work = 0.0;  ///< J, work done on particles by contact forces
  double initial_energy = 0.0;
  double max_energy_error = 0.0;
  double max_particle_pressure = 0.0;
  double max_penetration = 0.0;
  double first_contact_time = -1.0;
  double wall_seconds = 0.0;
  double removed_mass = 0.0;
  double removed_energy = 0.0;  ///< J, kinetic + internal energy carried out with removed particles
  std::uint64_t removed_particles = 0;
  double initial_mass = 0.0;
  sph::Vec3 initial_momentum = sph::Vec3::Zero();
  sph::Vec3 removed_momentum = sph::Vec3::Zero();
  std::uint64_t sound_speed_clamps = 0, tension_clips = 0;
};

/// Built bodies, for reporting.
struct BodyInfo {
  std::string name;
  std::size_t count = 0;
  double pitch = 0, particle_mass = 0, diameter = 0, length = 0, volume = 0;
  double cross_section = 0;  ///< m^2, area normal to the direction of flight
};

/// The explicit time loop that composes the modules a scene names
/// (architecture.md "The step"). Stages a scene does not need are absent.
class Simulation {
 public:
  /// Builds materials, particles, walls and contacts. Throws
  /// std::invalid_argument for a scene that cannot be built.
  /// `log` receives progress lines of long set-up work (the shells' preload).
  explicit Simulation(const Scene& scene, const std::function<void(const std::string&)>& log = {});
  ~Simulation();

  /// Runs to the end time. With an output, snapshots, history rows and the
  /// summary go to disk as the run goes. Throws RunAborted when a guard trips
  /// (after the output has been closed cleanly with status "aborted").
  void run(RunOutput* output = nullptr);

  /// Advances one step (exposed for tests).
  void step();

  const Scene& scene() const { return scene_; }
  const sph::ParticleSet& particles() const { return particles_; }
  const std::vector<sph::Material>& materials() const { return materials_; }
  const std::vector<BodyInfo>& bodies() const { return bodies_; }
  const std::vector<contact::RigidWall>& walls() const { return walls_; }
  const History& history() const { return history_; }
  const std::vector<ingestion::IngestionProbe>& probes() const { return probes_; }
  const sph::RateCounters& rate_counters() const { return rate_counters_; }
  const StageTimer& timer() const { return timer_; }
  double time() const { return state_.time; }
  double dt() const { return state_.dt; }
  std::uint64_t steps() const { return state_.steps; }
  const RunState& state() const { return state_; }
  const sph::NeighbourList& neighbour_list() const { return neighbours_; }

  /// Replaces the run's state by a saved one (restart): particles in their
  /// saved order, scalars, history and the neighbour list's reference
  /// positions, so the continued run repeats the uninterrupted one.
  void restore(const sph::ParticleSet& particles, const RunState& state, const History& history,
               const std::vector<sph::Vec3>& neighbour_reference, double neighbour_h_max, std::size_t neighbour_builds);
  /// Shell data allocated for this scene (0 for a scene without shells).
  std::size_t shell_bytes() const;
  /// The shell parts and their contacts; nullptr for a scene without shells.
  const ShellStage* shells() const { return shells_.get(); }
  ShellStage* shells() { return shells_.get(); }

  /// The figures of summary.json (status and reason set by the caller).
  nlohmann::json summary() const;

 private:
  void initialise_rates();
  void evaluate_rates();  // EOS, contact, SPH rates at the current state
  void update_smoothing_lengths();
  void record_history();
  void check_state() const;
  void remove_escaped_particles();
  void update_probes();
  double next_time_step() const;

  Scene scene_;
  std::vector<sph::Material> materials_;
  std::vector<BodyInfo> bodies_;
  std::vector<contact::RigidWall> walls_;
  struct ContactPair {
    std::size_t wall;
    contact::WallContact params;
  };
  std::vector<ContactPair> contacts_;
  sph::ParticleSet particles_;
  sph::NeighbourList neighbours_;
  sph::RateWorkspace rate_workspace_;
  sph::RateCounters rate_counters_;
  sph::EosCounters eos_counters_;
  StageTimer timer_;
  History history_;
  double skin_ = 0.0;
  std::vector<contact::WallLoad> wall_loads_;  // current evaluation
  std::unique_ptr<ShellStage> shells_;         // only with [[shell]] parts
  std::vector<ingestion::IngestionProbe> probes_;

  RunState state_;
};

}  // namespace foisph::cases
