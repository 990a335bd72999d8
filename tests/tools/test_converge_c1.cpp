// C1 (docs/cases.md, bird on a rigid plate): a three-pitch sweep small enough for
// CI through `foisph converge` and the real engine. Reference: issue 3,
// "Done when" — the filtered peak force converges, GCI21 < GCI32 for the
// triple 16 / 12 / 9 mm (r = 4/3 both). Filter 10 kHz (docs/cases.md C1). The
// run stops at 0.5 ms: the peak comes at first contact (~0.04-0.1 ms), more
// than two cut-off periods before the end, so the filtered peak does not
// depend on where the record ends; a full 2 ms pulse would not fit CI.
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
                                   "run.end_time=0.5e-3", "--cutoff", "10e3", "--threads", "2", "--out", out.string()},
                                  FOISPH_EXE);
  ASSERT_EQ(rc, 0) << "see the logs in " << out;
  const CsvTable t = read_csv(out / "convergence.csv");
  ASSERT_EQ(t.rows(), 3u);
  const double gci21 = t.column("gci21_pct")[2], gci32 = t.column("gci32_pct")[2];
  ASSERT_TRUE(std::isfinite(gci21) && std::isfinite(gci32)) << "no GCI for the triple: see " << out / "convergence.md";
  EXPECT_LT(gci21, gci32);
  // The sweep ran at the requested pitches, coarse → fine, with more
  // particles at each finer pitch.
  EXPECT_DOUBLE_EQ(t.column("pitch_m")[0], 16e-3);
  EXPECT_DOUBLE_EQ(t.column("pitch_m")[2], 9e-3);
  EXPECT_LT(t.column("particles")[0], t.column("particles")[1]);
  EXPECT_LT(t.column("particles")[1], t.column("particles")[2]);
}
