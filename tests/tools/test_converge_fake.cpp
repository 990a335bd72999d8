// `converge` end to end against a stand-in for `foisph run` whose results
// are known: peak force F(h) = 1 MN (1 + 100 h²) (order 2), a 1 ms
// half-sine pulse, N = (0.1/h)³ particles, wall = 1e-3 N^1.3 s.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "tools/verify/commands.h"
#include "tools/verify/history_csv.h"

using namespace foisph::verify;
namespace fs = std::filesystem;

namespace {

// Writes what `foisph run` writes (summary.json, history.csv), logs each
// call, and fails (exit 1, no summary) for pitch 7e-3.
constexpr const char* fake_run = R"(#!/bin/sh
echo "$@" >> "$(dirname "$0")/calls.log"
pitch=""; out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --set) case "$2" in body.bird.pitch=*) pitch="${2#body.bird.pitch=}";; esac; shift 2;;
    --out) out="$2"; shift 2;;
    *) shift;;
  esac
done
[ "$pitch" = "7e-3" ] && exit 1
mkdir -p "$out"
awk -v h="$pitch" 'BEGIN {
  A = 1e6 * (1 + 100 * h * h); dt = h * 1e-4; n = int(1.3e-3 / dt)
  print "time_s,force_N,kinetic_J"
  for (i = 0; i <= n; i++) { t = i * dt; f = (t > 0.1e-3 && t < 1.1e-3) ? A * sin(3.141592653589793 * (t - 0.1e-3) / 1e-3) : 0
    printf "%.17g,%.17g,0\n", t, f }
}' > "$out/history.csv"
awk -v h="$pitch" 'BEGIN {
  N = (0.1 / h) ^ 3; wall = 1e-3 * N ^ 1.3; A = 1e6 * (1 + 100 * h * h)
  printf "{\"scene\": \"fake\", \"particles\": %.17g, \"steps\": %d, \"wall_s\": %.17g, \"ns_per_particle_step\": 1.0,", N, 1.3e-3 / (h * 1e-4), wall
  printf " \"impulse_Ns\": 0, \"peak_force_N\": %.17g, \"status\": \"ok\"}\n", A
}' > "$out/summary.json"
)";

struct Fixture {
  fs::path dir, exe, scene, out;
};

Fixture make_fixture() {
  Fixture f;
  f.dir = fs::path(FOISPH_BINARY_DIR) / "tests" / "tools" / "scratch" / "converge_fake";
  fs::remove_all(f.dir);
  fs::create_directories(f.dir);
  f.exe = f.dir / "fake_foisph";
  std::ofstream(f.exe) << fake_run;
  fs::permissions(f.exe, fs::perms::owner_all);
  f.scene = f.dir / "scene.toml";
  std::ofstream(f.scene) << "# stand-in scene\n";
  f.out = f.dir / "sweep";
  return f;
}

int count_calls(const Fixture& f) {
  std::ifstream in(f.dir / "calls.log");
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

double pitch_force(double h) { return 1e6 * (1.0 + 100.0 * h * h); }

}  // namespace

TEST(ConvergeCommand, SweepTablesResumeAndFailure) {
  const Fixture f = make_fixture();
  const std::vector<std::string> args{f.scene.string(),
                                      "--set-sweep",
                                      "body.bird.pitch=16e-3,12e-3,9e-3",
                                      "--set",
                                      "run.end_time=1.3e-3",
                                      "--out",
                                      f.out.string(),
                                      "--cutoff",
                                      "10e3",
                                      "--threads",
                                      "2",
                                      "--production",
                                      "12e-3"};
  testing::internal::CaptureStdout();
  ASSERT_EQ(converge_command(args, f.exe.string()), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(count_calls(f), 3);
  EXPECT_TRUE(fs::exists(f.out / "convergence.md"));

  // Rows coarse → fine. Peak (10 kHz filter of a 1 ms pulse: the same
  // relative change at every pitch) keeps the order: p = 2 within 0.05.
  // Impulse of A sin over 1 ms = 2A·1e-3/π by Simpson on the raw history,
  // within 1e-4 (kinks at the pulse ends). Cost law k = 1.3 (exact data, 1e-9).
  const CsvTable t = read_csv(f.out / "convergence.csv");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.column("pitch_m")[0], 16e-3);
  EXPECT_DOUBLE_EQ(t.column("pitch_m")[2], 9e-3);
  for (std::size_t i = 0; i < 3; ++i) {
    const double h = t.column("pitch_m")[i];
    EXPECT_NEAR(t.column("peak_force_N")[i], pitch_force(h), 0.01 * pitch_force(h));
    EXPECT_NEAR(t.column("impulse_Ns")[i], 2e-3 * pitch_force(h) / std::numbers::pi, 1e-4 * pitch_force(h) * 1e-3);
  }
  EXPECT_NEAR(t.column("p")[2], 2.0, 0.05);
  EXPECT_TRUE(std::isnan(t.column("p")[0]));
  EXPECT_LT(t.column("gci21_pct")[2], t.column("gci32_pct")[2]);
  EXPECT_GT(t.column("l2_to_finer_N")[0], t.column("l2_to_finer_N")[1]);
  EXPECT_TRUE(std::isnan(t.column("l2_to_finer_N")[2]));
  EXPECT_EQ(t.column("production")[1], 1.0);
  EXPECT_NE(out.find("k = 1.300"), std::string::npos) << out;

  // Resume: nothing runs again.
  testing::internal::CaptureStdout();
  ASSERT_EQ(converge_command(args, f.exe.string()), 0);
  testing::internal::GetCapturedStdout();
  EXPECT_EQ(count_calls(f), 3);

  // One more pitch whose run fails: exit 3, the three finished runs reused
  // and still tabulated.
  std::vector<std::string> more = args;
  more[2] = "body.bird.pitch=16e-3,12e-3,9e-3,7e-3";
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  EXPECT_EQ(converge_command(more, f.exe.string()), 3);
  testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("7e-3"), std::string::npos) << err;
  EXPECT_EQ(count_calls(f), 4);
  EXPECT_EQ(read_csv(f.out / "convergence.csv").rows(), 3u);

  // The child got the swept value, the other --set, --out and --threads.
  std::ifstream log(f.dir / "calls.log");
  std::string first;
  std::getline(log, first);
  EXPECT_EQ(first, "run " + f.scene.string() + " --set body.bird.pitch=16e-3 --set run.end_time=1.3e-3 --out " +
                       (f.out / "run_16e-3").string() + " --threads 2");
}

TEST(ConvergeCommand, BadArgumentsReturn2) {
  const Fixture f = make_fixture();
  const std::string s = f.scene.string();
  const std::vector<std::vector<std::string>> bad{
      {s},  // no sweep
      {"/nonexistent.toml", "--set-sweep", "body.b.pitch=2e-3,1e-3"},
      {s, "--set-sweep", "body.b.pitch=2e-3"},        // one value
      {s, "--set-sweep", "body.b.velocity=100,200"},  // not a pitch
      {s, "--set-sweep", "body.b.pitch=2e-3,x"},
      {s, "--set-sweep", "body.b.pitch=2e-3,-1e-3"},
      {s, "--set-sweep", "body.b.pitch=2e-3,2e-3"},
      {s, "--set-sweep", "body.b.pitch=2e-3,1e-3", "--set", "novalue"},
      {s, "--set-sweep", "body.b.pitch=2e-3,1e-3", "--threads", "0"},
      {s, "--set-sweep", "body.b.pitch=2e-3,1e-3", "--cutoff", "0"},
      {s, "--set-sweep", "body.b.pitch=2e-3,1e-3", "--production", "3e-3"},
      {s, "--set-sweep", "body.b.pitch=2e-3,1e-3", "--frobnicate"},
  };
  for (const auto& args : bad) {
    testing::internal::CaptureStderr();
    EXPECT_EQ(converge_command(args, f.exe.string()), 2) << args.back();
    testing::internal::GetCapturedStderr();
  }
  EXPECT_EQ(count_calls(f), 0);
}
