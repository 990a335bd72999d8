#pragma once
// The shell stage of the time loop: the scene's [[shell]] parts, stepped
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
#include "contact/particle_shell.h"
#include "shells/shells.h"
#include "sph/particles.h"

namespace foisph::cases {

/// Per master part: what contact did to it over the run.
struct ShellPartRecord {
  sph::Vec3 impulse = sph::Vec3::Zero();                ///< N s, integral of the contact force on the part
  double normal_impulse = 0.0;                          ///< N s, integral of the normal force
  double contact_work = 0.0;                            ///< J, work of the contact forces on the part's nodes
  double peak_normal_force = 0.0;                       ///< N
  double max_penetration = 0.0;                         ///< m
  double max_penetration_time = 0.0;                    ///< s, end of the step where it occurred
  sph::Vec3 max_penetration_point = sph::Vec3::Zero();  ///< m, where
  std::size_t max_far_side = 0;                         ///< most particles past a mid-surface at one evaluation
  // Spinning parts only (omega != 0):
  double angular_impulse = 0.0;  ///< N m s, integral of the contact torque about the hub axis
  /// N s, the contact force integrated in the part's co-rotating basis
  /// (radial, tangential = axis x radial, axial): the impulse as the blade
  /// feels it, where the inertial `impulse` mixes directions the blade
  /// turned through during the contact.
  sph::Vec3 spinning_frame_impulse = sph::Vec3::Zero();
};

/// Shell snapshots in one HDF5 file (/snapshot_000000/<part>/: position,
/// connectivity, active, von_mises, plastic_strain, damage_ft, damage_fc,
/// damage_mt, damage_mc; attributes time and step) with an XDMF index
/// ParaView opens as a time series of quad meshes (cell data).
class ShellSnapshotWriter {
 public:
  ShellSnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path);
  ~ShellSnapshotWriter();
  ShellSnapshotWriter(const ShellSnapshotWriter&) = delete;
  ShellSnapshotWriter& operator=(const ShellSnapshotWriter&) = delete;
  void write(const std::vector<std::string>& names, const std::vector<shells::ShellModel>& parts, double time,
             std::uint64_t step);
  std::size_t count() const { return snapshots_.size(); }

 private:
  struct Entry {
    std::string group;
    double time;
    std::vector<std::pair<std::size_t, std::size_t>> sizes;  ///< nodes, elements per part
  };
  void write_xdmf(const std::vector<std::string>& names) const;
  std::filesystem::path h5_path_, xdmf_path_;
  long long file_ = -1;  // hid_t
  std::vector<Entry> snapshots_;
};

class ShellStage {
 public:
  /// One line of progress for the person waiting (the preload can take minutes).
  using Log = std::function<void(const std::string&)>;

  /// Builds every [[shell]] part and the contacts whose master is a shell.
  /// Throws std::invalid_argument naming the table for a part that cannot be built.
  explicit ShellStage(const Scene& scene, const Log& log = {});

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
  void end_step(double dt, double time);

  /// Smallest stable step over the parts (Eq. 55, no safety factor).
  double stable_time_step() const;
  shells::ShellEnergies energies() const;
  /// Work of the contact forces on all shell nodes so far, J.
  double contact_work() const;
  const std::vector<contact::ShellLoad>& loads() const { return loads_; }
  const std::vector<ShellPartRecord>& records() const { return records_; }
  /// Whether part k turns about a hub (omega != 0).
  bool spinning(std::size_t k) const { return hubs_[k].omega != 0.0; }
  /// Contact torque on part k about its hub axis at the last evaluation, N m (0: not spinning).
  double torque(std::size_t k) const { return torques_[k]; }
  /// Total momentum of the shell nodes, N s.
  sph::Vec3 momentum() const;
  std::size_t bytes() const;
  /// Per-part figures for summary.json.
  nlohmann::json summary() const;
  /// Appends a snapshot of every part to <directory>/shells.h5 (+ shells.xdmf),
  /// creating the files on the first call.
  void write_snapshot(const std::filesystem::path& directory, double time, std::uint64_t step) const;

 private:
  struct Contact {
    std::size_t part;
    contact::ParticleShellContact contact;
  };
  /// The hub a part turns with: at time t its radial direction is `radial`
  /// turned by omega t about `axis` through `centre`.
  struct Hub {
    sph::Vec3 centre = sph::Vec3::Zero(), axis = sph::Vec3::UnitZ(), radial = sph::Vec3::UnitX();
    double omega = 0.0;  ///< rad/s; 0: the part does not spin
  };
  std::vector<std::string> names_;
  std::vector<shells::ShellModel> parts_;
  std::vector<std::size_t> initial_elements_;
  std::vector<int> preload_steps_;  ///< dynamic-relaxation steps of each part's preload (0: none or from file)
  std::vector<std::uint8_t> preload_from_file_;  ///< preload read from the scene's preload_file
  /// Preloaded blades: largest difference between a spanwise row's twist
  /// when turning and the twist keys, degrees (NaN: not a preloaded blade).
  std::vector<double> running_twist_error_;
  std::vector<Contact> contacts_;
  std::vector<contact::ShellLoad> loads_;
  std::vector<ShellPartRecord> records_;
  std::vector<Hub> hubs_;                 ///< by part
  std::vector<double> torques_;           ///< N m, by part, last evaluation
  std::vector<double> power_first_half_;  ///< W, last contact forces . half-step node velocities
  bool forces_initialised_ = false;
  mutable std::unique_ptr<ShellSnapshotWriter> writer_;  // output only, created on the first snapshot
};

}  // namespace foisph::cases
