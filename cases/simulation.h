#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/ingestion/ingestion_probe.h"
#include "cases/particle_integrator.h"
#include "cases/run_state.h"
#include "cases/run_summary.h"
#include "cases/scene.h"
#include "cases/stage.h"
#include "contact/rigid_wall.h"
#include "shells/part_state.h"
#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/particles.h"
#include "sph/rates.h"

namespace foisph::cases {

class RunOutput;
class NeighbourSearchStage;
class EosStage;
class SphRatesStage;
class WallStage;
class ShellStage;
class ShellContactStage;
class ProbeStage;

/// Built bodies, for reporting.
struct BodyInfo {
  std::string name;
  std::size_t count = 0;
  double pitch = 0, particle_mass = 0, diameter = 0, length = 0, volume = 0;
  double cross_section = 0;  ///< m^2, area normal to the direction of flight
};

/// The explicit time loop over the stages a scene names (stage.h,
/// architecture.md "The step"). Stages a scene does not need are never built.
class Simulation {
 public:
  /// Builds materials, particles and the scene's stages. Throws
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
  /// The rigid walls (empty for a scene without [[wall]]).
  const std::vector<contact::RigidWall>& walls() const;
  const History& history() const { return history_; }
  /// The ingestion probes (empty for a scene without [[probe]]).
  const std::vector<ingestion::IngestionProbe>& probes() const;
  const sph::RateCounters& rate_counters() const;
  /// The stages in the order the loop calls them.
  const std::vector<std::unique_ptr<Stage>>& stages() const { return stages_; }
  /// Wall seconds spent in the stage (or loop part: "integration",
  /// "output") of that name so far; 0 for a name the run does not have.
  double stage_seconds(const std::string& name) const;
  double time() const { return state_.time; }
  double dt() const { return state_.dt; }
  std::uint64_t steps() const { return state_.steps; }
  const RunState& state() const { return state_; }
  const sph::NeighbourList& neighbour_list() const;

  /// Replaces the run's state by a saved one (restart): particles in their
  /// saved order, scalars, history and the neighbour list of the last
  /// build (from its reference positions and h_max), so the continued run
  /// repeats the uninterrupted one bit for bit.
  /// `stage_state`: what stage_state() gave (empty for a scene without
  /// shells or probes). Throws std::invalid_argument when the saved state
  /// does not fit the scene.
  void restore(const sph::ParticleSet& particles, const RunState& state, const History& history,
               const std::vector<sph::Vec3>& neighbour_reference, double neighbour_h_max, std::size_t neighbour_builds,
               const shells::NamedArrays& stage_state = {});
  /// What the stages keep between steps beyond the particles and the run's
  /// scalars: the shell parts' state, their contacts' and monitors', and the
  /// ingestion probes' tracks and crossings (empty for a scene without
  /// shells or probes).
  shells::NamedArrays stage_state() const;
  /// Shell data allocated for this scene (0 for a scene without shells).
  std::size_t shell_bytes() const;
  /// The shell parts; nullptr for a scene without shells.
  const ShellStage* shells() const { return shells_; }
  ShellStage* shells() { return shells_; }
  /// The particle-shell contacts; nullptr for a scene without shells.
  const ShellContactStage* shell_contact() const { return shell_contact_; }

  /// The figures of summary.json (status and reason set by the caller).
  RunSummary run_summary() const;
  /// run_summary() as JSON.
  nlohmann::json summary() const;

 private:
  void build_particles();
  void build_stages(const std::function<void(const std::string&)>& log);
  void initialise();
  void evaluate();  // every stage's forces and rates at the current state
  void record_history();
  /// The smallest of the stages' limits; the next step also grows by at most run.max_dt_growth.
  double stage_time_step() const;
  double next_time_step() const;
  /// Runs f(stage) for every stage, timing each under its name.
  template <class F>
  void for_each_stage(F&& f);
  /// Runs f() and adds its wall time to `seconds`.
  template <class F>
  auto timed(double& seconds, F&& f);

  Scene scene_;
  std::vector<sph::Material> materials_;
  std::vector<BodyInfo> bodies_;
  sph::ParticleSet particles_;
  ParticleIntegrator integrator_;
  std::vector<std::unique_ptr<Stage>> stages_;
  std::vector<double> stage_seconds_;  ///< by stage
  double integration_seconds_ = 0.0, output_seconds_ = 0.0;
  // The stages the loop's own bookkeeping needs (the others are only in stages_).
  NeighbourSearchStage* neighbours_ = nullptr;
  EosStage* eos_ = nullptr;
  SphRatesStage* rates_ = nullptr;
  WallStage* walls_ = nullptr;
  ShellStage* shells_ = nullptr;
  ShellContactStage* shell_contact_ = nullptr;
  ProbeStage* probes_ = nullptr;
  History history_;
  RunState state_;
};

}  // namespace foisph::cases
