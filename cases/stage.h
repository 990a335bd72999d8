#pragma once
// The stage contract of the time loop (architecture.md "The stage
// contract"): every effect a scene asks for — neighbour search, EOS, SPH
// rates, rigid walls, shells, particle-shell contact, probes, the domain,
// the guards — is a Stage, and Simulation::step only calls this interface,
// in the order the stages were built. A stage the scene does not ask for is
// never constructed; the loop times each stage under its own name.
//
// The calls are per stage and per step (a handful of virtual calls a step),
// never inside a particle or pair loop.
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "cases/run_state.h"
#include "sph/particles.h"

namespace foisph::cases {

/// The energy a stage holds outside the particles' kinetic and internal
/// energy (J), for the run's balance.
struct StageEnergy {
  double kinetic = 0.0;   ///< of the stage's own degrees of freedom (shell nodes)
  double internal = 0.0;  ///< strain energy of its own degrees of freedom, with hourglass and eroded energy
  /// Work the stage's contact forces did on its own degrees of freedom (shell
  /// nodes); with the work on particles it gives what the penalty springs and
  /// dampers hold or took.
  double contact_work = 0.0;
  /// Energy the stage's penalty springs hold at the current state (k d^2 / 2
  /// over the contacts), recoverable.
  double spring = 0.0;
  /// The part of spring held by time-step springs (k = SF m / dt^2, which
  /// change with every step's dt: the budget books what that change puts in).
  double time_step_spring = 0.0;
};

class Stage {
 public:
  explicit Stage(std::string name) : name_(std::move(name)) {}
  virtual ~Stage() = default;
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;

  /// The name it is timed and reported under (stage_seconds).
  const std::string& name() const { return name_; }

  /// The largest time step this stage allows at the current state
  /// (infinity: no limit). `state.steps` is 0 before the first step.
  virtual double stable_dt(const sph::ParticleSet&, const RunState&) const {
    return std::numeric_limits<double>::infinity();
  }
  /// Forces and rates at the current state (the particles' f_ext was zeroed
  /// before the first stage); `dt` is the step being taken.
  virtual void evaluate(sph::ParticleSet&, const RunState&) {}
  /// Stages with degrees of freedom of their own (shell nodes) advance them:
  /// kick(dt/2), drift(dt) before the evaluation, kick(dt/2) after it.
  virtual void kick(double /*dt*/) {}
  virtual void drift(double /*dt*/) {}
  /// A penalty contact with a fixed stiffness takes its k from a step of
  /// dt_ref, the first stable step of the run (before the first evaluation).
  virtual void set_reference_dt(double /*dt_ref*/) {}
  /// After the step (time and step count advanced): integrate what the
  /// step's evaluation did into the stage's records (and the energy the
  /// step's losses took into `state`).
  virtual void end_step(sph::ParticleSet&, RunState&) {}
  /// A restarted run: take back what the stage kept between steps and the
  /// restart file holds in `state` (its set-up evaluated the initial state).
  virtual void restore(const RunState&) {}
  /// After the history row: remove particles, or throw RunAborted when the
  /// state is not sound.
  virtual void check(sph::ParticleSet&, RunState&) {}

  virtual StageEnergy energy() const { return {}; }
  /// Appends this stage's values to the step's history row and adds the
  /// normal force on its target parts to `total_force` (N).
  virtual void record(History&, RunState&, double& /*total_force*/) const {}
  /// Adds this stage's figures to summary.json.
  virtual void summarise(nlohmann::json&, const RunState&) const {}
  /// Bytes this stage allocated.
  virtual std::size_t bytes() const { return 0; }

 private:
  std::string name_;
};

}  // namespace foisph::cases
