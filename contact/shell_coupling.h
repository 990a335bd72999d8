#pragma once
// The particle-shell coupling of a scene: every penalty contact whose
// master is a shell part, the loads each part feels at every evaluation
// and what contact did to each part over the run (impulse, work,
// penetration, torque about a spinning part's hub).
#include <cstddef>
#include <vector>

#include "contact/particle_shell.h"
#include "shells/shell_model.h"
#include "sph/particles.h"

namespace foisph::contact {

/// Per master part: what contact did to it over the run.
struct ShellPartRecord {
  Vec3 impulse = Vec3::Zero();                ///< N s, integral of the contact force on the part
  double normal_impulse = 0.0;                ///< N s, integral of the normal force
  double contact_work = 0.0;                  ///< J, work of the contact forces on the part's nodes
  double peak_normal_force = 0.0;             ///< N
  double max_penetration = 0.0;               ///< m
  double max_penetration_time = 0.0;          ///< s, end of the step where it occurred
  Vec3 max_penetration_point = Vec3::Zero();  ///< m, where
  std::size_t max_far_side = 0;               ///< most particles past a mid-surface at one evaluation
  // Spinning parts only (omega != 0):
  double angular_impulse = 0.0;  ///< N m s, integral of the contact torque about the hub axis
  /// N s, the contact force integrated in the part's co-rotating basis
  /// (radial, tangential = axis x radial, axial): the impulse as the blade
  /// feels it, where the inertial `impulse` mixes directions the blade
  /// turned through during the contact.
  Vec3 spinning_frame_impulse = Vec3::Zero();
};

/// The hub a part turns with: at time t its radial direction is `radial`
/// turned by omega t about `axis` through `centre`.
struct Hub {
  Vec3 centre = Vec3::Zero(), axis = Vec3::UnitZ(), radial = Vec3::UnitX();
  double omega = 0.0;  ///< rad/s; 0: the part does not spin
};

class ShellCoupling {
 public:
  /// One contact: a particle body against shell part `part`.
  struct Pair {
    std::size_t part;
    ParticleShellContact contact;
  };
  /// `hubs` by part (omega 0 for parts that do not spin).
  ShellCoupling(std::vector<Pair> contacts, std::vector<Hub> hubs);

  std::size_t n_parts() const { return hubs_.size(); }
  bool spinning(std::size_t k) const { return hubs_[k].omega != 0.0; }

  /// The contact forces at the current state: added to particles.f_ext and
  /// to the parts' node forces; loads and torques per part.
  void apply(sph::ParticleSet& particles, std::vector<shells::ShellModel>& parts, double dt);
  /// With the node velocities at the half step (after the first kick): the
  /// first half of the step's contact work on the nodes, f_n . v_{n+1/2}.
  void store_half_step_power(const std::vector<shells::ShellModel>& parts);
  /// After the step's second kick: integrate the loads of the step's
  /// evaluation over dt into the records (time: the end of the step).
  void end_step(double dt, double time);

  const std::vector<ShellLoad>& loads() const { return loads_; }
  const std::vector<ShellPartRecord>& records() const { return records_; }
  /// Contact torque on part k about its hub axis at the last evaluation, N m (0: not spinning).
  double torque(std::size_t k) const { return torques_[k]; }
  /// Work of the contact forces on all shell nodes so far, J.
  double contact_work() const;
  /// A fixed stiffness takes its k from a step of dt_ref (PenaltyParams).
  void set_reference_dt(double dt_ref);
  /// Over the parts at the last evaluation: the springs' stored energy (J),
  /// the dampers' and friction's power (W).
  ShellLoad total_load() const;
  /// The part of the stored energy in time-step springs (k = SF m / dt^2), J.
  double time_step_spring_energy() const { return time_step_spring_; }
  std::size_t bytes() const;

  /// The records and each contact's state (a restart keeps them).
  void save_state(shells::NamedArrays& out) const;
  /// Throws std::invalid_argument naming a missing or damaged array.
  void restore_state(const shells::NamedArrays& saved);

 private:
  std::vector<Pair> contacts_;
  std::vector<Hub> hubs_;                 ///< by part
  std::vector<ShellLoad> loads_;          ///< by part, last evaluation
  std::vector<ShellPartRecord> records_;  ///< by part
  std::vector<double> torques_;           ///< N m, by part, last evaluation
  std::vector<double> power_first_half_;  ///< W, last contact forces . half-step node velocities
  double time_step_spring_ = 0.0;         ///< J, time-step springs' stored energy at the last evaluation
};

}  // namespace foisph::contact
