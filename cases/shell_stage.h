#pragma once
// The shell stages of the time loop: the scene's [[shell]] parts, stepped
// kick-drift-kick with the particles, and the particle-shell contacts whose
// master is one of them (architecture.md "The step", stages 4 and 5).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/scene.h"
#include "cases/shell_monitors.h"
#include "cases/snapshot_series.h"
#include "cases/stage.h"
#include "cases/step_power.h"
#include "contact/shell_coupling.h"
#include "shells/shells.h"
#include "sph/particles.h"

namespace foisph::cases {

/// The scene's [[shell]] parts (stage 4 of the step): built, preloaded
/// where they spin, and stepped kick-drift-kick with the particles. Their
/// stable step, times run.shell_dt_factor (TSSFAC, docs/physics.md §2,
/// Eq. 56), limits the run's.
class ShellStage : public Stage {
 public:
  /// One line of progress for the person waiting (the preload can take minutes).
  using Log = std::function<void(const std::string&)>;

  /// Builds every [[shell]] part. Throws std::invalid_argument naming the
  /// table for a part that cannot be built.
  explicit ShellStage(const Scene& scene, const Log& log = {});

  std::size_t n_parts() const { return parts_.size(); }
  const std::string& part_name(std::size_t k) const { return names_[k]; }
  const std::vector<std::string>& part_names() const { return names_; }
  const shells::ShellModel& part(std::size_t k) const { return parts_[k]; }
  shells::ShellModel& part(std::size_t k) { return parts_[k]; }
  std::vector<shells::ShellModel>& parts() { return parts_; }
  const std::vector<shells::ShellModel>& parts() const { return parts_; }
  /// Index of the part named `name`, or -1.
  int find(const std::string& name) const;
  /// The hub each part turns with (omega 0 for parts that do not spin).
  const std::vector<contact::Hub>& hubs() const { return hubs_; }
  bool spinning(std::size_t k) const { return hubs_[k].omega != 0.0; }
  /// Per part: nodes held by a clamp or driven by the hub (1), which count
  /// as infinitely heavy in a contact's reduced mass.
  std::vector<std::uint8_t> fixed_nodes(std::size_t k) const { return fixed_[k]; }

  double stable_dt(const sph::ParticleSet&, const RunState&) const override { return dt_factor_ * stable_time_step(); }
  /// Internal forces of every part (strain increment over dt; 0 on the
  /// first call, before any step).
  void evaluate(sph::ParticleSet&, const RunState& state) override;
  void kick(double dt) override;
  void drift(double dt) override;
  /// Notes each part's first failed layer.
  void end_step(sph::ParticleSet&, RunState& state) override;
  /// Non-finite node states stop the run (RunAborted naming part and node).
  void check(sph::ParticleSet&, RunState& state) override;
  StageEnergy energy() const override;
  void record(History& H, RunState&, double&) const override;
  void summarise(nlohmann::json& j, const RunState&) const override;
  std::size_t bytes() const override;
  /// Per-part figures of summary.json's "shells" array (without the contact's).
  nlohmann::json summary() const;
  /// Clamp, prescribed-node and hub figures of each part (history columns, summary).
  const ShellMonitors& monitors() const { return monitors_; }

  /// Every part's state and the monitors' (a restart keeps them).
  void save_state(shells::NamedArrays& out) const;
  /// Puts a saved state back; throws std::invalid_argument naming what does not fit.
  void restore_state(const shells::NamedArrays& saved);
  /// A restarted run continues <directory>/shells.h5, keeping its first
  /// `count` snapshots. Throws std::runtime_error when the file lacks them.
  void resume_snapshots(const std::filesystem::path& directory, std::size_t count) const;

  /// Smallest stable step over the parts (Eq. 55, no safety factor).
  double stable_time_step() const;
  shells::ShellEnergies energies() const;
  /// Total momentum of the shell nodes, N s.
  sph::Vec3 momentum() const;
  /// Appends a snapshot of every part to <directory>/shells.h5 (+ shells.xdmf,
  /// a spatial collection of quad meshes, cell data: active, section,
  /// von_mises, plastic_strain, damage_ft/fc/mt/mc), creating the files on the
  /// first call.
  void write_snapshot(const std::filesystem::path& directory, double time, std::uint64_t step) const;

 private:
  /// Whether the parts, rather than each part's loops, share the threads.
  bool parts_in_parallel() const;
  /// The XDMF description of one snapshot of every part.
  std::vector<XdmfGrid> snapshot_grids() const;
  double dt_factor_ = 1.0;
  std::vector<std::string> names_;
  std::vector<shells::ShellModel> parts_;
  std::vector<contact::Hub> hubs_;
  std::vector<std::vector<std::uint8_t>> fixed_;
  std::vector<int> preload_steps_;  ///< dynamic-relaxation steps of each part's preload (0: none or from file)
  std::vector<std::uint8_t> preload_from_file_;  ///< preload read from the scene's preload_file
  /// Preloaded blades: largest difference between a spanwise row's twist
  /// when turning and the twist keys, degrees (NaN: not a preloaded blade).
  std::vector<double> running_twist_error_;
  bool forces_initialised_ = false;
  ShellMonitors monitors_;
  mutable std::vector<double> monitor_values_;         // scratch of record()
  mutable std::unique_ptr<SnapshotSeries> snapshots_;  // output only, created on the first snapshot
};

/// The particle-shell contacts of the scene (stage 5 of the step, for
/// shell masters): contact::ShellCoupling on the shell stage's parts.
class ShellContactStage : public Stage {
 public:
  /// The contacts of `scene` whose master is one of the shell stage's parts.
  ShellContactStage(const Scene& scene, ShellStage& shells);

  void evaluate(sph::ParticleSet& P, const RunState& state) override;
  /// Runs after the shells' drift: the node velocities are still those of the half step.
  void drift(double) override { coupling_.store_half_step_power(shells_.parts()); }
  /// The records, and the step's damper and friction losses into state
  /// (trapezoid: shells step with velocity Verlet).
  void end_step(sph::ParticleSet&, RunState& state) override;
  void restore(const RunState& state) override;
  void set_reference_dt(double dt_ref) override { coupling_.set_reference_dt(dt_ref); }
  /// The springs' energy at the last evaluation, the step's end (velocity Verlet).
  StageEnergy energy() const override {
    return {.contact_work = coupling_.contact_work(),
            .spring = coupling_.total_load().spring_energy,
            .time_step_spring = coupling_.time_step_spring_energy()};
  }
  void save_state(shells::NamedArrays& out) const { coupling_.save_state(out); }
  void restore_state(const shells::NamedArrays& saved) { coupling_.restore_state(saved); }
  /// Normal force per part and torque per spinning part (history columns).
  void record(History& H, RunState& state, double& total_force) const override;
  void summarise(nlohmann::json& j, const RunState& state) const override;
  std::size_t bytes() const override { return coupling_.bytes(); }

  const contact::ShellCoupling& coupling() const { return coupling_; }

 private:
  ShellStage& shells_;
  contact::ShellCoupling coupling_;
  ContactLosses losses_{true};
};

}  // namespace foisph::cases
