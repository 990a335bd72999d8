#pragma once
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace foisph::cases {

class Simulation;
class ParticleSnapshotWriter;

/// The files of one run directory (architecture.md "Output"):
///   summary.json  - the run's figures, written at the end (also on abort);
///   history.csv   - one row per `history_every` steps;
///   particles.h5 + particles.xdmf - snapshots at the scene's interval.
/// Every file is flushed as it grows and summary.json is replaced
/// atomically, so what has been written stays readable if the run stops.
class RunOutput {
 public:
  /// Creates the directory. Throws std::runtime_error if it cannot.
  /// resume_snapshots > 0 continues a restarted run in place: the history
  /// is rewritten from the restored one and the snapshot file keeps its
  /// first resume_snapshots snapshots.
  explicit RunOutput(std::filesystem::path directory, std::size_t resume_snapshots = 0);

  /// Where the scene came from; stored in restart.h5 (written at every
  /// snapshot interval) so `foisph run --restart DIR` can continue the run.
  std::string scene_path;
  std::vector<std::string> scene_overrides;
  ~RunOutput();

  /// Called with the summary before it is written, to add figures
  /// computed outside cases/ (e.g. the filtered peak force).
  std::function<void(nlohmann::json&, const Simulation&)> summary_hook;
  /// Called after every step (progress display, interrupt checks); may
  /// throw RunAborted to stop the run cleanly.
  std::function<void(const Simulation&)> on_step;

  void begin(const Simulation& sim);
  void after_step(const Simulation& sim);
  /// Final snapshot, history flush and summary with status and reason.
  void finish(const Simulation& sim, const std::string& status, const std::string& reason);

  const std::filesystem::path& directory() const { return dir_; }

 private:
  void write_history_header(const Simulation& sim);
  void write_history_rows(const Simulation& sim);
  void write_snapshot(const Simulation& sim);

  std::filesystem::path dir_;
  std::FILE* history_ = nullptr;
  std::size_t history_rows_written_ = 0;
  std::unique_ptr<ParticleSnapshotWriter> snapshots_;
  double next_snapshot_time_ = 0.0;
  double last_snapshot_time_ = -1.0;
  std::size_t resume_snapshots_ = 0;
};

/// Writes `json` to `path` through a temporary file and a rename.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& json);

}  // namespace foisph::cases
