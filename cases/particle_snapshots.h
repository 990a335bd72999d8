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
/// acceleration) on request. The file is flushed after every snapshot and
/// the XDMF rewritten atomically, so a stopped run leaves both readable.
class ParticleSnapshotWriter {
 public:
  /// resume_count > 0 reopens an existing file (restart), keeps its first
  /// resume_count snapshots and drops later ones.
  ParticleSnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path,
                         std::vector<std::string> fields, std::size_t resume_count = 0);
  ~ParticleSnapshotWriter();
  ParticleSnapshotWriter(const ParticleSnapshotWriter&) = delete;
  ParticleSnapshotWriter& operator=(const ParticleSnapshotWriter&) = delete;

  void write(const sph::ParticleSet& particles, double time, std::uint64_t step);
  std::size_t count() const { return snapshots_.size(); }

 private:
  struct Entry {
    std::string group;
    double time;
    std::size_t n;
  };
  void write_xdmf() const;

  std::filesystem::path h5_path_, xdmf_path_;
  std::vector<std::string> fields_;
  long long file_ = -1;  // hid_t
  std::vector<Entry> snapshots_;
};

}  // namespace foisph::cases
