#pragma once
// The figures of one run, from its `summary.json`.
#include <filesystem>
#include <optional>
#include <string>

namespace foisph::verify {

struct RunSummary {
  std::string scene;
  std::string status;  ///< "ok" for a finished run
  double particles = 0.0;
  double steps = 0.0;
  double wall_s = 0.0;
  double ns_per_particle_step = 0.0;
  double sim_time_s = 0.0;
  double mass_kg = 0.0;
  double impulse_Ns = 0.0;
  double peak_force_N = 0.0;
  std::optional<double> peak_force_filtered_N;
};

/// Parses summary.json; missing numeric keys read 0 (peak_force_filtered_N
/// stays empty). Throws std::runtime_error if unreadable or not JSON.
RunSummary read_summary(const std::filesystem::path& path);

/// True if `path` exists, parses, and has "status": "ok" (a finished run a
/// resumed sweep may reuse).
bool summary_is_ok(const std::filesystem::path& path);

}  // namespace foisph::verify
