#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace foisph::tools {

/// One snapshot group of a run's particles.h5 (written by `foisph run`):
/// /snapshot_NNNNNN with attributes time [s] and step, datasets id, position
/// (N×3), velocity (N×3), mass, material, density, pressure, energy;
/// velocity, material, density, pressure and energy are optional here (empty
/// when absent). Read by the fragments and compare commands.
struct ParticleSnapshot {
  std::size_t index = 0;  ///< NNNNNN of the group name
  std::string name;       ///< group name
  double time = 0.0;      ///< [s]
  std::int64_t step = 0;
  std::vector<std::uint32_t> id;
  std::vector<Eigen::Vector3d> position;  ///< [m]
  std::vector<Eigen::Vector3d> velocity;  ///< [m/s]
  std::vector<double> mass;               ///< [kg]
  std::vector<std::int32_t> material;
  std::vector<double> density;   ///< [kg/m^3]
  std::vector<double> pressure;  ///< [Pa]
  std::vector<double> energy;    ///< specific internal energy [J/kg]
};

/// Read access to particles.h5. Throws std::runtime_error naming the file
/// and the group or dataset when something is missing or malformed.
class ParticleFile {
 public:
  explicit ParticleFile(const std::string& path);
  ~ParticleFile();
  ParticleFile(const ParticleFile&) = delete;
  ParticleFile& operator=(const ParticleFile&) = delete;

  /// Snapshot group names, in ascending snapshot index.
  const std::vector<std::string>& snapshot_names() const { return names_; }
  ParticleSnapshot read(const std::string& name) const;

 private:
  std::string path_;
  std::int64_t file_ = -1;  // hid_t
  std::vector<std::string> names_;
};

}  // namespace foisph::tools
