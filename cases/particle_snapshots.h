#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cases/snapshot_series.h"
#include "sph/particles.h"

namespace foisph::cases {

/// Particle snapshots (a SnapshotSeries of point clouds). Datasets: id,
/// position, mass, material always; the scene's extra fields (velocity,
/// density, pressure, energy, smoothing_length, sound_speed, acceleration)
/// on request.
class ParticleSnapshotWriter {
 public:
  struct Entry {
    std::string group;
    double time;
    std::size_t n;
  };

  /// resume_count > 0 continues an existing file (restart): it keeps its
  /// first resume_count snapshots and drops later ones at the next write.
  /// Throws std::runtime_error (naming the file) when that file is missing,
  /// unreadable or holds fewer snapshots; nothing is written then.
  ParticleSnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path,
                         std::vector<std::string> fields, std::size_t resume_count = 0);

  /// The first `count` snapshots of `h5_path`, read without writing; throws
  /// std::runtime_error as the constructor does.
  static std::vector<Entry> read_index(const std::filesystem::path& h5_path, std::size_t count);

  /// Throws OutputFailed naming the file and the reason when a write fails.
  void write(const sph::ParticleSet& particles, double time, std::uint64_t step);
  std::size_t count() const { return series_.count(); }

 private:
  std::vector<std::string> fields_;
  SnapshotSeries series_;
};

}  // namespace foisph::cases
