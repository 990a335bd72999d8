#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cases/scene_identity.h"
#include "cases/simulation.h"

namespace foisph::cases {

/// Everything a run needs to continue exactly where it was (a restarted
/// run repeats an uninterrupted one bit for bit with the same thread
/// count): the scene it came from, every particle array in double
/// precision and in its current order, the run's scalars, its history and
/// the neighbour list's reference state (positions and h_max at the last
/// build, from which the restored list lists the same pairs in the same
/// order).
struct RestartData {
  std::string scene_path;
  std::vector<std::string> overrides;
  SceneIdentity scene;          ///< the scene as loaded when the restart was written
  std::uint64_t snapshots = 0;  ///< snapshots written up to this state
  sph::ParticleSet particles;
  RunState state;
  History history;
  std::vector<sph::Vec3> neighbour_reference;
  double neighbour_h_max = 0.0;
  std::uint64_t neighbour_builds = 0;
  /// Scenes with [[shell]] parts or [[probe]] tables: every part's element,
  /// ply, node and preload state, the contacts' and the monitors', and the
  /// probes' tracks and crossings (Simulation::stage_state()).
  shells::NamedArrays stage_state;
};

/// Writes `path` through a temporary file that is synced and renamed, so a
/// stopped run or a failed write always leaves the previous or the new
/// restart file, never half of one. The file carries the scene's identity
/// and a checksum of every array. Throws OutputFailed naming the file.
void write_restart(const std::filesystem::path& path, const Simulation& sim, const std::string& scene_path,
                   const std::vector<std::string>& overrides, const SceneIdentity& scene, std::uint64_t snapshots);

/// Throws std::runtime_error naming the file and what is missing, damaged
/// (checksum) or of another format.
RestartData read_restart(const std::filesystem::path& path);

/// Only the scene identity of a restart file (cheap: no arrays are read).
/// Throws std::runtime_error when the file cannot be read.
SceneIdentity read_restart_scene(const std::filesystem::path& path);

}  // namespace foisph::cases
