#pragma once
// The figures of one run, as summary.json holds them: one typed record,
// written by the run (cases/run_output) and read by the tools (foisph
// converge, fragments, compare). The JSON carries schema_version; a reader
// refuses a newer one and reads an older file's keys where they exist.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace foisph::cases {

/// Version of the summary.json layout. 2: schema_version and pitch_m added;
/// 3: peak_rss_bytes.
inline constexpr int kSummarySchemaVersion = 3;

/// One particle body as built.
struct BodySummary {
  std::string name;
  std::uint64_t particles = 0;
  double pitch_m = 0.0, particle_mass_kg = 0.0, diameter_m = 0.0, length_m = 0.0, volume_m3 = 0.0;
  double cross_section_m2 = 0.0;  ///< area normal to the direction of flight
};

struct RunSummary {
  int schema_version = kSummarySchemaVersion;
  std::string scene, name;
  std::string status;                 ///< "ok", "aborted" (a guard tripped), "interrupted"
  std::optional<std::string> reason;  ///< why a run did not finish
  // Cost
  std::uint64_t particles = 0, steps = 0, snapshots = 0;
  int threads = 0;
  double wall_s = 0.0, cpu_s = 0.0, ns_per_particle_step = 0.0;
  std::uint64_t peak_rss_bytes = 0;             ///< the process's peak resident memory so far (getrusage)
  std::map<std::string, double> stage_seconds;  ///< wall seconds per stage of the loop
  // What happened
  double sim_time_s = 0.0, mass_kg = 0.0, momentum_Ns = 0.0;
  double pitch_m = 0.0;  ///< the finest particle pitch of the scene's bodies
  double impulse_Ns = 0.0, peak_force_N = 0.0, peak_force_window_s = 0.0, peak_force_windowed_N = 0.0;
  std::optional<double> peak_force_filtered_N, filter_cutoff_Hz;
  std::optional<std::string> filter_skipped;  ///< why the filtered peak is missing, when it is
  double max_wall_pressure_Pa = 0.0, max_particle_pressure_Pa = 0.0, max_penetration_m = 0.0;
  double first_contact_s = -1.0;  ///< -1: no contact
  std::optional<double> impulse_95_after_contact_s;
  double energy_initial_J = 0.0, energy_error = 0.0, energy_error_max = 0.0;
  std::vector<BodySummary> bodies;
  /// The figures the scene's stages add (energy_final_J, removed_*, shells,
  /// ingestion probes, counters), as the stages write them.
  nlohmann::json figures = nlohmann::json::object();
};

/// The summary keys that measure the machine, not the physics (timings,
/// memory, thread count): two runs of one scene agree on every other key.
inline const std::vector<std::string>& cost_keys() {
  static const std::vector<std::string> keys{"wall_s",        "cpu_s",   "ns_per_particle_step",
                                             "stage_seconds", "threads", "peak_rss_bytes"};
  return keys;
}

nlohmann::json to_json(const RunSummary& s);
/// Throws std::runtime_error for a summary of a newer schema, or one whose
/// typed keys have the wrong type.
RunSummary run_summary_from_json(const nlohmann::json& j);
/// Reads summary.json; throws std::runtime_error naming the file when it is
/// missing, not JSON, or not a summary.
RunSummary read_run_summary(const std::filesystem::path& path);

}  // namespace foisph::cases
