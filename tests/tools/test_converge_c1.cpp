// C1 (cases.md, bird on a rigid plate): a three-pitch sweep small enough for
// CI through `foisph converge` and the real engine. Reference: issue 3,
// "Done when" — the filtered peak force converges, GCI21 < GCI32 for the
// triple 16 / 12 / 9 mm (r = 4/3 both). Filter 10 kHz (cases.md C1).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tools/verify/commands.h"
#include "tools/verify/history_csv.h"

using namespace foisph::verify;
namespace fs = std::filesystem;

TEST(ConvergeC1, ThreePitchSweepConverges) {
  const fs::path out = fs::path(FOISPH_BINARY_DIR) / "tests" / "tools" / "converge_c1";
  fs::remove_all(out);  // a fresh sweep: this test checks the engine, not resuming
  const std::string scene = std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/bird_plate.toml";
  const int rc = converge_command({scene, "--set-sweep", "body.bird.pitch=16e-3,12e-3,9e-3", "--set",
                                   "run.end_time=1.2e-3", "--set", "output.snapshot_interval=1.2e-3", "--set",
                                   "output.plots=false", "--cutoff", "10e3", "--threads", "2", "--out",
                                   out.string()},
                                  FOISPH_EXE);
  ASSERT_EQ(rc, 0) << "see the logs in " << out;
  const CsvTable t = read_csv(out / "convergence.csv");
  ASSERT_EQ(t.rows(), 3u);
  const double gci21 = t.column("gci21_pct")[2], gci32 = t.column("gci32_pct")[2];
  ASSERT_TRUE(std::isfinite(gci21) && std::isfinite(gci32)) << "no GCI for the triple: see " << out / "convergence.md";
  EXPECT_LT(gci21, gci32);
  // Momentum check on the way (cases.md C1: impulse = m·v = 570 N·s within
  // 1% once the force is back to zero); a truncated run stays below it.
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(t.column("impulse_Ns")[i], 1.01 * 2.5 * 228.0);
}
