#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/run_summary.h"

#include "cases/scene_identity.h"

namespace foisph::cases {

class Simulation;
class ParticleSnapshotWriter;

/// The files of one run directory (architecture.md "Output"):
///   summary.json  - the run's figures, written at the end (also on abort);
///   history.csv   - one row per `history_every` steps;
///   particles.h5 + particles.xdmf - snapshots at the scene's interval;
///   restart.h5    - the state a continued run starts from (write_restart).
/// history.csv is written to history.csv.tmp and renamed into place at the
/// start of the run, then grows (flushed every 200 steps and at every
/// snapshot); every other file is written to a temporary file that is
/// synced and renamed, so an existing file is never truncated before its
/// replacement is complete. A failed write throws OutputFailed (exit 4).
class RunOutput {
 public:
  /// Creates the directory. Throws std::runtime_error if it cannot.
  /// resume_snapshots > 0 continues a restarted run in place: the history
  /// is rewritten from the restored one and the snapshot file keeps its
  /// first resume_snapshots snapshots; a snapshot file that is missing or
  /// holds fewer throws std::runtime_error here, before anything is written.
  explicit RunOutput(std::filesystem::path directory, std::size_t resume_snapshots = 0);

  /// Where the scene came from and what it was; stored in restart.h5
  /// (written at every output.restart_every-th snapshot, at the end and at
  /// an interrupt) so `foisph run --restart DIR` can continue the run and
  /// refuse a changed scene.
  std::string scene_path;
  std::vector<std::string> scene_overrides;
  SceneIdentity scene_identity;
  ~RunOutput();

  /// Called with the summary before it is written, to add figures
  /// computed outside cases/ (e.g. the filtered peak force).
  std::function<void(RunSummary&, const Simulation&)> summary_hook;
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
  /// The snapshot of a step that reached the next snapshot time; false if none was due.
  bool write_snapshot_if_due(const Simulation& sim);
  void flush_history();
  /// restart.h5 of the current state, counting the snapshots written so far.
  void write_restart(const Simulation& sim);
  /// Moves the next snapshot time past `time`, one interval at a time.
  void schedule_snapshot_after(double time, double interval);

  std::filesystem::path dir_;
  std::FILE* history_ = nullptr;
  std::size_t history_rows_written_ = 0;
  std::unique_ptr<ParticleSnapshotWriter> snapshots_;
  double next_snapshot_time_ = 0.0;
  double last_snapshot_time_ = -1.0;
  std::size_t resume_snapshots_ = 0;
  std::size_t snapshots_since_restart_ = 0;
  std::uint64_t restart_step_ = ~std::uint64_t{0};  ///< step of the state restart.h5 holds; none yet
};

/// Writes `json` to `path` through a temporary file, synced and renamed.
/// Throws OutputFailed.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& json);

}  // namespace foisph::cases
