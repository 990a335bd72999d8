#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sph/particles.h"

namespace foisph::cases {

/// Particle snapshots in one HDF5 file, one group per snapshot
/// (/snapshot_000000, ...; attributes time [s] and step), with an XDMF
/// index ParaView opens as a time series of point clouds. Datasets:
/// id, position, mass, material always; the scene's extra fields
/// (velocity, density, pressure, energy, smoothing_length, sound_speed,
/// acceleration) on request. Each snapshot is added to a copy of the file
/// (particles.h5.tmp), which is synced and renamed over the old one, and
/// the XDMF is replaced the same way: a run stopped at any point, or by a
/// failed write, leaves the last complete file, never a truncated one.
/// (The copy costs one file's worth of I/O per snapshot; a run directory
/// stays at tens of MB for the scenes in cases/scenes.)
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
  std::size_t count() const { return snapshots_.size(); }

 private:
  void write_xdmf() const;

  std::filesystem::path h5_path_, xdmf_path_;
  std::vector<std::string> fields_;
  std::vector<Entry> snapshots_;
};

}  // namespace foisph::cases
