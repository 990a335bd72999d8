// The gci and filter subcommands: exit codes and output (issue 3).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "tests/tools/scratch_dir.h"
#include "tools/verify/commands.h"
#include "tools/verify/history_csv.h"

using namespace foisph::verify;
using foisph::test::scratch_dir;

// docs/physics.md §8 bird numbers with r = 2, 2: exit 0 and the table shows
// p = 3.540, GCI21 = 0.409%, GCI32 = 4.932% (hand values, 4 s.f.).
TEST(GciCommand, BirdNumbers) {
  testing::internal::CaptureStdout();
  const int rc = gci_command({"--phi", "572502,552574,784335", "--r", "2,2"});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("3.5398"), std::string::npos) << out;
  EXPECT_NE(out.find("0.4093"), std::string::npos) << out;
  EXPECT_NE(out.find("4.9321"), std::string::npos) << out;
  EXPECT_NE(out.find("oscillatory"), std::string::npos) << out;
}

// Celik's worked example from particle counts in 2-D: p = 1.534 (Table 1).
TEST(GciCommand, CountsAndDimension) {
  testing::internal::CaptureStdout();
  const int rc = gci_command({"gci", "--phi=6.063,5.972,5.863", "--n", "18000,8000,4500", "--dim", "2"});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("1.5340"), std::string::npos) << out;
}

TEST(GciCommand, BadArgumentsReturn2) {
  const std::vector<std::vector<std::string>> bad{
      {},                                 // nothing to compute
      {"--phi", "1,2"},                   // two values
      {"--phi", "1,2,x", "--r", "2,2"},   // not a number
      {"--phi", "572502,552574,784335"},  // no ratios
      {"--phi", "572502,552574,784335", "--r", "2,2", "--n", "1,2,3"},
      {"--phi", "572502,552574,784335", "--r", "0.5,2"},        // r ≤ 1
      {"--phi", "572502,552574,784335", "--n", "10,100,1000"},  // counts in the wrong order
      {"--phi", "572502,552574,784335", "--n", "1000,100,10", "--dim", "4"},
      {"--phi", "1,1,2", "--r", "2,2"},                  // ε21 = 0
      {"--phi", "1,2,3", "--r", "2,2", "--bogus", "1"},  // unknown option
      {"--csv", "/nonexistent/convergence.csv"},
  };
  for (const auto& args : bad) {
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    EXPECT_EQ(gci_command(args), 2) << (args.empty() ? "(none)" : args.front());
    testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("foisph gci: "), std::string::npos) << err;  // a message, not silence
  }
}

// gci --csv on a three-row sweep table (the columns convergence.csv has):
// ratios from pitch_m, the bird triple → p = 3.540 as with --r 2,2.
TEST(GciCommand, FromCsv) {
  const auto dir = scratch_dir("gci_csv");
  std::ofstream(dir / "convergence.csv") << "pitch_m,particles,peak_force_N\n"
                                            "0.004,42381,552574\n0.008,5261,784335\n0.002,339809,572502\n";
  testing::internal::CaptureStdout();
  const int rc = gci_command({"--csv", (dir / "convergence.csv").string()});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("3.5398"), std::string::npos) << out;
  // From the particle counts instead (--dim 3): p = 3.5286 (see test_gci.cpp).
  testing::internal::CaptureStdout();
  EXPECT_EQ(gci_command({"--csv", (dir / "convergence.csv").string(), "--dim", "3"}), 0);
  const std::string out_n = testing::internal::GetCapturedStdout();
  EXPECT_NE(out_n.find("3.5286"), std::string::npos) << out_n;
  testing::internal::CaptureStderr();
  EXPECT_EQ(gci_command({"--csv", (dir / "convergence.csv").string(), "--column", "impulse_Ns"}), 2);
  testing::internal::GetCapturedStderr();
}

// gci --csv with a value that is not a number in the column it uses: exit 2
// like --phi (issue 17 item 12: it exited 0). NaN in other columns (p, GCI of
// the coarse rows in convergence.csv) is fine.
TEST(GciCommand, CsvWithNaNReturns2) {
  const auto dir = scratch_dir("gci_csv_nan");
  std::ofstream(dir / "nan.csv") << "pitch_m,particles,peak_force_N,p\n"
                                    "0.004,42381,nan,nan\n0.008,5261,784335,nan\n0.002,339809,572502,3.5\n";
  std::ofstream(dir / "ok.csv") << "pitch_m,particles,peak_force_N,p\n"
                                   "0.004,42381,552574,nan\n0.008,5261,784335,nan\n0.002,339809,572502,3.5\n";
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  EXPECT_EQ(gci_command({"--csv", (dir / "nan.csv").string()}), 2);
  testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("peak_force_N is nan, not a finite number"), std::string::npos) << err;
  EXPECT_NE(err.find("data row 1"), std::string::npos) << err;
  testing::internal::CaptureStdout();
  EXPECT_EQ(gci_command({"--csv", (dir / "ok.csv").string()}), 0);
  testing::internal::GetCapturedStdout();
}

// filter on a 2 kHz + 40 kHz history: both files written, the filtered peak
// within 1% of the 2 kHz amplitude, 2 kHz and 40 kHz among the dominant
// frequencies printed.
TEST(FilterCommand, WritesFilteredAndSpectrum) {
  const auto dir = scratch_dir("filter");
  {
    std::ofstream h(dir / "history.csv");
    h << "# test history\ntime_s,force_N,kinetic_J\n";
    h.precision(17);
    for (int i = 0; i < 5000; ++i) {
      const double t = i * 1e-6;
      h << t << ',' << 1e5 * std::sin(2 * std::numbers::pi * 2e3 * t) + 5e4 * std::sin(2 * std::numbers::pi * 40e3 * t)
        << ",0\n";
    }
  }
  testing::internal::CaptureStdout();
  const int rc = filter_command({(dir / "history.csv").string(), "--column", "force_N", "--cutoff", "10e3"});
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0) << out;
  const CsvTable f = read_csv(dir / "history_filtered.csv");
  const CsvTable s = read_csv(dir / "history_spectrum.csv");
  EXPECT_EQ(f.rows(), 5000u);
  EXPECT_TRUE(f.has("force_N_filtered"));
  EXPECT_TRUE(s.has("frequency_Hz"));
  double peak = 0.0;
  for (double v : f.column("force_N_filtered")) peak = std::max(peak, v);
  EXPECT_NEAR(peak, 1e5, 1e3);
  EXPECT_NE(out.find("2000 Hz"), std::string::npos) << out;
  EXPECT_NE(out.find("40000 Hz"), std::string::npos) << out;

  // --out PREFIX
  testing::internal::CaptureStdout();
  EXPECT_EQ(filter_command({(dir / "history.csv").string(), "--cutoff=10e3", "--out", (dir / "x").string()}), 0);
  testing::internal::GetCapturedStdout();
  EXPECT_TRUE(std::filesystem::exists(dir / "x_filtered.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "x_spectrum.csv"));
}

TEST(FilterCommand, BadArgumentsReturn2) {
  const auto dir = scratch_dir("filter_bad");
  std::ofstream(dir / "h.csv") << "time_s,force_N\n0,0\n1e-6,1\n2e-6,2\n3e-6,1\n4e-6,0\n";
  const std::string h = (dir / "h.csv").string();
  const std::vector<std::vector<std::string>> bad{
      {h},                                         // no cut-off
      {h, "--cutoff", "-1"},                       // negative
      {h, "--cutoff", "ten"},                      // not a number
      {h, "--cutoff", "1e3", "--column", "nope"},  // no such column
      {"/nonexistent.csv", "--cutoff", "1e3"},     // no such file
      {"--cutoff", "1e3"},                         // no history
      {h, h, "--cutoff", "1e3"},                   // two histories
      {h, "--cutoff", "1e3", "--window", "hann"},  // unknown option
  };
  for (const auto& args : bad) {
    testing::internal::CaptureStderr();
    EXPECT_EQ(filter_command(args), 2) << args.size();
    testing::internal::GetCapturedStderr();
  }
}

// The resampling step must suit the record and the cut-off (issue 17 items 7
// and 12: "--dt 1" returned 0 with a meaningless result, "--dt 1e-12" hung):
// exit 2, naming --dt, when it cannot resolve the cut-off (dt >= 1/(2 fc),
// Nyquist), gives fewer than 4 samples over the record, or needs more than
// 2^22 samples with the filter's padding (the estimate in the message, at
// once: nothing is allocated). A cut-off above the Nyquist frequency of the
// history's own median step is refused the same way.
TEST(FilterCommand, ResamplingStepMustSuitTheRecord) {
  const auto dir = scratch_dir("filter_dt");
  {
    std::ofstream h(dir / "h.csv");
    h << "time_s,force_N\n";
    for (int i = 0; i < 1000; ++i) h << i * 1e-6 << ',' << std::sin(2 * std::numbers::pi * 2e3 * i * 1e-6) << '\n';
  }
  const std::string h = (dir / "h.csv").string();
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> bad{
      {{h, "--cutoff", "10e3", "--dt", "1"}, "--dt 1: must be < 5e-05 s, half the period of the cut-off"},
      {{h, "--cutoff", "10e3", "--dt", "5e-5"}, "Nyquist"},
      {{h, "--cutoff", "100", "--dt", "4e-4"}, "gives 3 sample(s) at this step; the filter needs at least 4"},
      {{h, "--cutoff", "10e3", "--dt", "1e-12"}, "needs about 9.99e+08 samples"},
      {{h, "--cutoff", "10e3", "--dt", "1e-12"}, "more than the limit 2^22 = 4194304; use dt >= 4.76"},
      {{h, "--cutoff", "1e6"}, "the history's median step 1e-06 s: must be < 5e-07 s"},
  };
  for (const Case& c : bad) {
    SCOPED_TRACE(c.args.back());
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    EXPECT_EQ(filter_command(c.args), 2);
    testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find(c.expect), std::string::npos) << err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "h_filtered.csv"));
  // A step of 2.5 us (4x coarser than the record, well inside Nyquist at 10 kHz) is fine.
  testing::internal::CaptureStdout();
  EXPECT_EQ(filter_command({h, "--cutoff", "10e3", "--dt", "2.5e-6"}), 0);
  testing::internal::GetCapturedStdout();
  EXPECT_EQ(read_csv(dir / "h_filtered.csv").rows(), 400u);
}
