#pragma once
// The shell stage of the time loop: the scene's [[shell]] parts, stepped
// kick-drift-kick with the particles, and the particle-shell contacts whose
// master is one of them (architecture.md "The step", stages 4 and 5).
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/scene.h"
#include "contact/particle_shell.h"
#include "shells/shells.h"
#include "sph/particles.h"

namespace foisph::cases {

/// Converts a [[shell]] table into the shells module's part spec.
shells::ShellPartSpec to_part_spec(const ShellSpec& spec);

/// Per master part: what contact did to it over the run.
struct ShellPartRecord {
  sph::Vec3 impulse = sph::Vec3::Zero();  ///< N s, integral of the contact force on the part
  double normal_impulse = 0.0;    ///< N s, integral of the normal force
  double contact_work = 0.0;      ///< J, work of the contact forces on the part's nodes
  double peak_normal_force = 0.0; ///< N
  double max_penetration = 0.0;   ///< m
  std::size_t max_far_side = 0;   ///< most particles past a mid-surface at one evaluation
};

class ShellStage {
 public:
  /// Builds every [[shell]] part and the contacts whose master is a shell.
  /// Throws std::invalid_argument naming the table for a part that cannot be built.
  explicit ShellStage(const Scene& scene);

  bool empty() const { return parts_.empty(); }
  std::size_t n_parts() const { return parts_.size(); }
  const std::string& part_name(std::size_t k) const { return names_[k]; }
  const shells::ShellModel& part(std::size_t k) const { return parts_[k]; }
  shells::ShellModel& part(std::size_t k) { return parts_[k]; }
  /// Index of the part named `name`, or -1.
  int find(const std::string& name) const;
  /// Whether the scene's contact number `c` has a shell master.
  bool handles_contact(const ContactSpec& c) const { return find(c.master) >= 0; }
  bool has_contacts() const { return !contacts_.empty(); }

  void kick(double dt_half);
  void drift(double dt);
  /// Internal forces of every part (strain increment over dt; 0 on the
  /// first call, before any step), then the particle-shell contacts, which
  /// add to particles.f_ext and to the parts' node forces. Loads per part in loads().
  void evaluate(sph::ParticleSet& particles, double dt);
  /// After the step's second kick: integrate the loads of the step's
  /// evaluation over dt into the records.
  void end_step(double dt);

  /// Smallest stable step over the parts (Eq. 55, no safety factor).
  double stable_time_step() const;
  shells::ShellEnergies energies() const;
  /// Work of the contact forces on all shell nodes so far, J.
  double contact_work() const;
  const std::vector<contact::ShellLoad>& loads() const { return loads_; }
  const std::vector<ShellPartRecord>& records() const { return records_; }
  /// Total momentum of the shell nodes, N s.
  sph::Vec3 momentum() const;
  std::size_t bytes() const;
  /// Per-part figures for summary.json.
  nlohmann::json summary() const;

 private:
  struct Contact {
    std::size_t part;
    contact::ParticleShellContact contact;
  };
  std::vector<std::string> names_;
  std::vector<shells::ShellModel> parts_;
  std::vector<std::size_t> initial_elements_;
  std::vector<Contact> contacts_;
  std::vector<contact::ShellLoad> loads_;
  std::vector<ShellPartRecord> records_;
  bool forces_initialised_ = false;
};

}  // namespace foisph::cases
