#pragma once
// The state of a run besides its particles: the per-step history and the
// scalars a restart file holds.
#include <cstdint>
#include <vector>

#include "cases/step_power.h"
#include "sph/particles.h"

namespace foisph::cases {

/// One row per step: forces at the step midpoint (where the integrator
/// evaluates them), energies at the end of the step.
struct History {
  std::vector<double> time, dt;
  std::vector<double> force;                            ///< N, total normal force on all walls
  std::vector<std::vector<double>> wall_force;          ///< N, per wall
  std::vector<std::vector<double>> wall_disc_pressure;  ///< Pa, per wall (centre disc)
  /// J: kinetic and internal energy of the particles; contact: minus the
  /// work of all contact forces; total: the budget, kinetic + internal +
  /// spring + damper + friction + removed (+ the shells' energies).
  std::vector<double> kinetic, internal, contact, total;
  /// J, lines of the energy budget: the contact springs' stored energy, what
  /// the contact dampers and friction took out and the artificial
  /// viscosity's heat (accumulated; a part of internal), energy removed
  /// with particles.
  std::vector<double> spring, damper, friction, viscous_heat, removed;
  /// J, accumulated: what time-step springs gained when their k = SF m /
  /// dt^2 changed with dt while loaded (an input, subtracted in total).
  std::vector<double> stiffening;
  // Scenes with [[shell]] parts only:
  std::vector<std::vector<double>> shell_force;   ///< N, per shell part (normal contact force)
  std::vector<std::vector<double>> shell_torque;  ///< N m, per spinning shell part (about its hub axis)
  std::vector<double> shell_kinetic, shell_internal, hourglass, eroded;  ///< J
  /// The shell parts' monitor columns (cases/shell_monitors.h: clamp force,
  /// prescribed displacement, hub force, ...), in ShellMonitors::column_names() order.
  std::vector<std::vector<double>> shell_monitors;
};

/// The scalars of a run that, with the particles and the history, make up
/// its full state (what a restart file holds).
struct RunState {
  double time = 0.0, dt = 0.0, first_dt = 0.0;
  double contact_reference_dt = 0.0;  ///< s, the dt_ref of fixed-stiffness contacts (the first stable step)
  std::uint64_t steps = 0;
  double external_work = 0.0;  ///< J, work done on particles by contact forces
  double initial_energy = 0.0;
  double max_energy_error = 0.0;
  double max_particle_pressure = 0.0;
  double max_penetration = 0.0;
  double first_contact_time = -1.0;
  double wall_seconds = 0.0;
  double removed_mass = 0.0;
  double removed_energy = 0.0;             ///< J, kinetic + internal energy carried out with removed particles
  double contact_damper_energy = 0.0;      ///< J, taken out by the contact dampers
  double contact_friction_energy = 0.0;    ///< J, taken out by contact friction
  double viscous_heat = 0.0;               ///< J, the artificial viscosity's work (heat, within internal)
  double contact_stiffening_energy = 0.0;  ///< J, put into time-step springs by their k changing with dt
  double time_step_spring_energy = 0.0;    ///< J, time-step springs' stored energy at the last step's end
  /// W, the loss powers of the last evaluation (cases/step_power.h), kept
  /// for a restart: walls' damper and friction, shells' damper and
  /// friction, artificial-viscosity heating.
  ContactLossPowers wall_losses, shell_losses;
  double viscous_heating_power = 0.0;
  std::uint64_t removed_particles = 0;
  double initial_mass = 0.0;
  sph::Vec3 initial_momentum = sph::Vec3::Zero();
  sph::Vec3 removed_momentum = sph::Vec3::Zero();
  std::uint64_t sound_speed_clamps = 0, tension_clips = 0;
};

}  // namespace foisph::cases
