// `foisph compare` on synthetic run directories whose particles carry an
// exact solution: the reported L1 error is then only the binning error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "tests/tools/scratch_dir.h"
#include "tests/tools_fragments/run_dir_writer.h"
#include "tools/verify/commands.h"
#include "tools/verify/exact_noh.h"
#include "tools/verify/exact_riemann.h"
#include "tools/verify/history_csv.h"

using namespace foisph::verify;

using foisph::test::scratch_dir;

namespace {

// n particles evenly spaced along x in (0, 1), each carrying the exact Sod
// state at t = 0.2 (density scaled by rho_factor), mass rho dx.
void write_sod_run(const std::filesystem::path& dir, int n, double rho_factor = 1.0) {
  const ExactRiemann sod({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  foisph::test::SyntheticSnapshot s0, s1;
  s1.time = 0.2;
  s1.step = 100;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) / n;
    const FlowState f = sod.at(x, 0.2, 0.5);
    s1.id.push_back(i);
    s1.position.emplace_back(x, 0.0, 0.0);
    s1.velocity.emplace_back(f.u, 0.0, 0.0);
    s1.mass.push_back(f.rho / n);
    s1.density.push_back(rho_factor * f.rho);
    s1.pressure.push_back(f.p);
    s1.material.push_back(0);
  }
  s0 = s1;  // an earlier snapshot that must not be the one compared
  s0.time = 0.0;
  for (auto& rho : s0.density) rho = 7.0;
  foisph::test::write_particles_h5((dir / "particles.h5").string(), {s0, s1});
}

struct L1 {
  double rho = 0, u = 0, p = 0;
  std::size_t bins = 0;
};

// Recomputed from compare.csv: mean over bins of |SPH − exact|.
L1 l1_of(const std::filesystem::path& csv) {
  const CsvTable t = read_csv(csv);
  L1 e;
  e.bins = t.column("rho_sph").size();
  for (std::size_t b = 0; b < e.bins; ++b) {
    e.rho += std::abs(t.column("rho_sph")[b] - t.column("rho_exact")[b]) / e.bins;
    e.u += std::abs(t.column("u_sph")[b] - t.column("u_exact")[b]) / e.bins;
    e.p += std::abs(t.column("p_sph")[b] - t.column("p_exact")[b]) / e.bins;
  }
  return e;
}

}  // namespace

// Sod (Toro test 1) at t = 0.2 with 100 bins on [0, 1]. A bin mean lies
// between the values on either side of a jump, so each discontinuity adds at
// most |jump|/100 to L1: rho: (0.42632 − 0.26557) + (0.26557 − 0.125) →
// 3.01e-3; u: 0.92745 → 9.27e-3; p: 0.30313 − 0.1 → 2.03e-3; plus 2e-4 for
// the curvature of the rarefaction fan inside a bin.
TEST(CompareCommand, ExactSodProfileHasOnlyTheBinningError) {
  const auto dir = scratch_dir("compare_sod");
  write_sod_run(dir, 4000);
  testing::internal::CaptureStdout();
  const int rc = compare_command({dir.string(), "--exact", "sod", "--range", "0,1", "--bins", "100", "--no-plot"});
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("snapshot_000001"), std::string::npos) << out;
  EXPECT_NE(out.find("p* = 0.30313"), std::string::npos) << out;
  const L1 e = l1_of(dir / "compare.csv");
  EXPECT_EQ(e.bins, 100u);
  EXPECT_LE(e.rho, 3.01e-3 + 2e-4);
  EXPECT_LE(e.u, 9.27e-3 + 2e-4);
  EXPECT_LE(e.p, 2.03e-3 + 2e-4);
  EXPECT_TRUE(std::filesystem::exists(dir / "compare_exact.csv"));
  // The printed L1 is the one in the table.
  char line[128];
  std::snprintf(line, sizeof line, "rho %.6g, u %.6g, p %.6g", e.rho, e.u, e.p);
  EXPECT_NE(out.find(line), std::string::npos) << out << "\nexpected: " << line;
}

// The same run with density 2% high everywhere: L1(rho) ≥ 0.02 × (mass-
// weighted mean rho over the bins, ≥ 0.4) − the binning bound 3.2e-3.
TEST(CompareCommand, DensityErrorIsSeen) {
  const auto dir = scratch_dir("compare_sod_biased");
  write_sod_run(dir, 4000, 1.02);
  testing::internal::CaptureStdout();
  const int rc = compare_command({dir.string(), "--exact", "sod", "--range", "0,1", "--no-plot"});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  EXPECT_GE(l1_of(dir / "compare.csv").rho, 0.02 * 0.4 - 3.2e-3);
}

// Noh (γ = 5/3, spherical, t = 0.6) on a cubic lattice of pitch 0.01 in the
// ball r < 0.5 about (0.1, 0.2, 0.3), radial binning (25 bins of 0.02) about
// the centroid: the shock (r = 0.2, jump 64 − (1 + 3)² = 48) falls inside one
// bin, which bounds L1(rho) by 48/25 = 1.92 (plus the (1 + t/r)² slope ahead
// of the shock, < 0.1); velocities are radial, u = −1 outside, 0 inside.
TEST(CompareCommand, RadialBinningAboutTheCentroid) {
  const auto dir = scratch_dir("compare_noh");
  const ExactNoh noh(5.0 / 3.0, 1.0, -1.0, Symmetry::spherical);
  const Eigen::Vector3d c(0.1, 0.2, 0.3);
  foisph::test::SyntheticSnapshot s;
  s.time = 0.6;
  const double h = 0.01;
  for (int i = -50; i <= 50; ++i)
    for (int j = -50; j <= 50; ++j)
      for (int k = -50; k <= 50; ++k) {
        const Eigen::Vector3d d((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
        const double r = d.norm();
        if (r >= 0.5) continue;
        const FlowState f = noh.at(r, 0.6);
        s.id.push_back(static_cast<std::uint32_t>(s.id.size()));
        s.position.push_back(c + d);
        s.velocity.push_back(f.u * d / r);
        s.mass.push_back(f.rho * h * h * h);
        s.density.push_back(f.rho);
        s.pressure.push_back(f.p);
        s.material.push_back(0);
      }
  foisph::test::write_particles_h5((dir / "particles.h5").string(), {s});
  testing::internal::CaptureStdout();
  const int rc = compare_command({dir.string(), "--exact", "noh", "--range", "0,0.5", "--bins", "25", "--no-plot"});
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("shock at r = 0.2"), std::string::npos) << out;
  const L1 e = l1_of(dir / "compare.csv");
  EXPECT_EQ(e.bins, 25u);
  EXPECT_LE(e.rho, 48.0 / 25.0 + 0.1);
  EXPECT_LE(e.u, 1.0 / 25.0 + 1e-9);  // one bin straddles the shock
}

TEST(CompareCommand, BadInputReturns2) {
  const auto dir = scratch_dir("compare_bad");
  write_sod_run(dir, 100);
  const auto empty = scratch_dir("compare_empty");
  const std::vector<std::vector<std::string>> bad{
      {},                                                    // no RUNDIR
      {dir.string()},                                        // no --exact
      {dir.string(), "--exact", "blast"},                    // unknown solution
      {dir.string(), "--exact", "sod", "--u0", "-1"},        // option of another solution
      {dir.string(), "--exact", "sod", "--left", "1,0"},     // two numbers
      {dir.string(), "--exact", "sod", "--left", "1,0,-1"},  // p < 0
      {dir.string(), "--exact", "noh", "--symmetry", "conical"},
      {dir.string(), "--exact", "sod", "--range", "1,0"},
      {dir.string(), "--exact", "sod", "--snapshot", "5"},                             // no such group
      {dir.string(), "--exact", "sod", "--left", "1,-10,0.4", "--right", "1,10,0.4"},  // vacuum
      {empty.string(), "--exact", "sod"},                                              // no particles.h5
  };
  for (const auto& args : bad) {
    testing::internal::CaptureStderr();
    const int rc = compare_command(args);
    const std::string err = testing::internal::GetCapturedStderr();
    std::string joined;
    for (const auto& a : args) joined += a + ' ';
    EXPECT_EQ(rc, 2) << joined;
    EXPECT_FALSE(err.empty()) << joined;
  }
}

// The option ranges the parser checks, each refused with a message naming
// the option, the value and what is allowed.
TEST(CompareCommand, OptionRangesNameTheOption) {
  const auto dir = scratch_dir("compare_ranges");
  write_sod_run(dir, 100);
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> bad{
      {{dir.string(), "--exact", "sod", "--bins", "0"}, "--bins 0: must be a whole number in [1, 1000000]"},
      {{dir.string(), "--exact", "sod", "--bins", "2.5"}, "--bins 2.5: must be a whole number in [1, 1000000]"},
      {{dir.string(), "--exact", "sod", "--snapshot", "-1"}, "--snapshot -1: must be a whole number >= 0"},
      {{dir.string(), "--exact", "noh", "--rho0", "0"}, "--rho0 0: must be a density, finite and > 0"},
      {{dir.string(), "--exact", "sod", "--gamma", "1"}, "--gamma: must be > 1, got '1'"},
      {{dir.string(), "--exact", "slab", "--speed", "-200"}, "--speed -200: must be a speed, finite and > 0"},
  };
  for (const Case& c : bad) {
    SCOPED_TRACE(c.expect);
    testing::internal::CaptureStderr();
    EXPECT_EQ(compare_command(c.args), 2);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find(c.expect), std::string::npos) << err;
  }
}
