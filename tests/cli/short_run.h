#pragma once
// The short bird-on-plate run the restart tests start, stop and continue
// (12 mm pitch, 0.6 ms, a snapshot and restart point every 0.1 ms), and
// the comparison of two runs: every summary figure and every history.csv
// row exactly (same thread count).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/run_summary.h"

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

/// Every figure of two summaries is the same double (==), integers and
/// strings too; only the cost of the run (timings, thread count) may differ.
/// A restart continues the uninterrupted run bit for bit.
inline void expect_same_figures(nlohmann::json a, nlohmann::json b) {
  for (const std::string& cost : foisph::cases::cost_keys()) {
    a.erase(cost);
    b.erase(cost);
  }
  ASSERT_TRUE(a.contains("sim_time_s") && a.contains("impulse_Ns") && a.contains("energy_error_max"));
  EXPECT_EQ(a, b) << "differences (JSON patch from the first to the second):\n" << nlohmann::json::diff(a, b).dump(1);
}

inline std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The two runs' history.csv hold the same rows, byte for byte (every
/// value is printed with 17 significant digits, so equal text is equal
/// doubles); names the first row that differs.
inline void expect_same_history(const std::filesystem::path& a, const std::filesystem::path& b) {
  const std::vector<std::string> x = lines_of(a / "history.csv"), y = lines_of(b / "history.csv");
  ASSERT_GT(x.size(), 2u) << a / "history.csv";
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k)
    ASSERT_EQ(x[k], y[k]) << "history.csv line " << k + 1 << " of " << x.size();
  EXPECT_EQ(x.size(), y.size()) << "history.csv lines";
}

/// Run directory b holds the run of a, bit for bit: summary and history.
inline void expect_same_run(const std::filesystem::path& a, const std::filesystem::path& b) {
  expect_same_figures(summary(a), summary(b));
  expect_same_history(a, b);
}

}  // namespace foisph::test
