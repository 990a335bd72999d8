#pragma once
// The short bird-on-plate run the restart tests start, stop and continue
// (12 mm pitch, 0.6 ms, a snapshot and restart point every 0.1 ms), and
// the comparison of two runs' summaries: figures to 1e-12 relative,
// integers exactly (same thread count).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace foisph::test {

inline const std::string kScene = std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/bird_plate.toml";
inline const std::vector<std::string> kShort = {"--set",     "body.bird.pitch=0.012",
                                                "--set",     "run.end_time=0.0006",
                                                "--set",     "output.snapshot_interval=0.0001",
                                                "--set",     "output.plots=false",
                                                "--threads", "2",
                                                "--quiet"};

inline std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

inline nlohmann::json summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

inline void expect_same_figures(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"impulse_Ns", "peak_force_N", "energy_error", "max_particle_pressure_Pa",
                          "max_wall_pressure_Pa", "sim_time_s", "energy_error_max"}) {
    const double x = a[key], y = b[key];
    EXPECT_NEAR(x, y, 1e-12 * std::max(std::abs(x), 1e-300)) << key;
  }
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["particles"], b["particles"]);
  EXPECT_EQ(a["snapshots"], b["snapshots"]);
}

}  // namespace foisph::test
