// `foisph fragments RUNDIR` on a synthetic run directory: exit code 0 and
// fragments.csv with exactly the expected rows (ids, parents, masses,
// particle counts); the .vdb of the last snapshot holds the fragment and
// spray mass (1e-6 relative, float voxels); fragments_summary.json carries
// the OpenVDB grid cross-check (exact counts); bad input returns 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <nlohmann/json.hpp>

#include "cases/run_summary.h"
#include "run_dir_writer.h"
#include "tools/fragments/commands.h"

namespace fs = std::filesystem;
using Eigen::Vector3d;
using foisph::fragments::fragments_command;
using foisph::test::SyntheticSnapshot;

namespace {

constexpr double pitch = 1.0e-3, rho = 1000.0;
const double m0 = rho * pitch * pitch * pitch;  // (m/rho)^(1/3) = pitch

void add_blob(SyntheticSnapshot& s, std::uint32_t first_id, const Vector3d& corner, int n, const Vector3d& v,
              std::uint32_t skip_id = UINT32_MAX) {
  std::uint32_t k = first_id;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l, ++k) {
        if (k == skip_id) continue;
        s.id.push_back(k);
        s.position.push_back(corner + pitch * Vector3d(i, j, l));
        s.velocity.push_back(v);
        s.mass.push_back(m0);
        s.density.push_back(rho);
        s.material.push_back(0);
      }
}

void add_particle(SyntheticSnapshot& s, std::uint32_t id, const Vector3d& x) {
  s.id.push_back(id);
  s.position.push_back(x);
  s.velocity.push_back(Vector3d::Zero());
  s.mass.push_back(m0);
  s.density.push_back(rho);
  s.material.push_back(1);
}

// Snapshot 0: two touching 4^3 halves (one fragment, id 0) and two spray
// particles. Snapshot 1: the halves apart (fragments 0 and 64), particle 5
// removed, the spray still spray.
fs::path make_run_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("foisph_fragcmd_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  SyntheticSnapshot s0, s1;
  s0.time = 0.0;
  s1.time = 2e-4;
  s1.step = 100;
  add_blob(s0, 0, Vector3d::Zero(), 4, Vector3d(-10, 0, 0));
  add_blob(s0, 64, Vector3d(4 * pitch, 0, 0), 4, Vector3d(10, 0, 0));
  add_particle(s0, 200, Vector3d(0, 0.05, 0));
  add_particle(s0, 201, Vector3d(0, -0.05, 0));
  add_blob(s1, 0, Vector3d(-2e-3, 0, 0), 4, Vector3d(-10, 0, 0), /*skip_id=*/5);
  add_blob(s1, 64, Vector3d(6e-3, 0, 0), 4, Vector3d(10, 0, 0));
  add_particle(s1, 200, Vector3d(0, 0.05, 0));
  add_particle(s1, 201, Vector3d(0, -0.05, 0));
  foisph::test::write_particles_h5((dir / "particles.h5").string(), {s0, s1});
  return dir;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(f, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST(FragmentsCommand, SyntheticRunDirectory) {
  const fs::path dir = make_run_dir("ok");
  // Link length from the pitch (m/rho)^(1/3) = 1 mm: 1.5 mm.
  ASSERT_EQ(fragments_command({dir.string(), "--min-particles", "5", "--voxel=2e-3", "--no-plot"}), 0);

  const auto rows = read_csv(dir / "fragments.csv");
  ASSERT_EQ(rows.size(), 4u);  // header + 1 + 2
  const auto& head = rows[0];
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  ASSERT_LT(col("n_particles"), head.size());
  ASSERT_LT(col("parent_ids"), head.size());
  struct Expected {
    std::string snapshot, id, parents;
    std::size_t n;
  };
  const std::vector<Expected> expected = {{"0", "0", "", 128}, {"1", "0", "0", 63}, {"1", "64", "0", 64}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto& r = rows[k + 1];
    ASSERT_EQ(r.size(), head.size()) << "row " << k + 1;
    EXPECT_EQ(r[col("snapshot")], expected[k].snapshot);
    EXPECT_EQ(r[col("fragment_id")], expected[k].id);
    EXPECT_EQ(r[col("parent_ids")], expected[k].parents);
    EXPECT_EQ(std::stoul(r[col("n_particles")]), expected[k].n);
    EXPECT_NEAR(std::stod(r[col("mass_kg")]), expected[k].n * m0, 1e-12 * expected[k].n * m0);
  }
  EXPECT_NEAR(std::stod(rows[3][col("velocity_x_m_s")]), 10.0, 1e-12);

  std::ifstream js(dir / "fragments_summary.json");
  const auto summary = nlohmann::json::parse(js);
  EXPECT_EQ(summary["n_fragments"], 2);
  EXPECT_NEAR(summary["link_length_m"].get<double>(), 1.5e-3, 1e-15);
  EXPECT_NEAR(summary["spray_mass_kg"].get<double>(), 2 * m0, 1e-15);
  EXPECT_NEAR(summary["removed_mass_kg"].get<double>(), m0, 1e-15);
  EXPECT_LT(summary["max_balance_rel_error"].get<double>(), 1e-12);

  // The OpenVDB cross-check: the last snapshot's blobs are 5 mm (> 3 voxels
  // of 1.5 mm) apart, so both methods find 2 fragments and 2 spray particles.
  const auto& grid = summary["grid_cross_check"];
  ASSERT_TRUE(grid.is_object());
  EXPECT_EQ(grid["snapshots_checked"], 2);
  EXPECT_EQ(grid["snapshots_outside_rule"], 0);
  EXPECT_TRUE(grid["last_checked"].get<bool>());
  EXPECT_EQ(grid["n_fragments_cell_list"], 2);
  EXPECT_EQ(grid["n_fragments_grid"], 2);
  EXPECT_EQ(grid["n_components_cell_list"], 4);
  EXPECT_EQ(grid["n_components_grid"], 4);
  EXPECT_TRUE(grid["partitions_identical"].get<bool>());
  EXPECT_TRUE(grid["partitions_within_rule"].get<bool>());
  EXPECT_NEAR(grid["voxel_m"].get<double>(), 1.5e-3, 1e-8);
  EXPECT_NEAR(grid["merge_bound_m"].get<double>(), std::sqrt(17.0) * 1.5e-3, 1e-8);
  EXPECT_TRUE(grid["rule"].is_string());

  EXPECT_TRUE(fs::exists(dir / "fragment_trajectories.vtk"));
  EXPECT_TRUE(fs::exists(dir / "fragments_snapshots.csv"));
  const fs::path vdb = dir / "fragments_000001.vdb";
  ASSERT_TRUE(fs::exists(vdb));
  EXPECT_FALSE(fs::exists(dir / "fragments_000000.vdb"));  // default: the last snapshot only
  openvdb::initialize();
  openvdb::io::File file(vdb.string());
  file.open();
  auto frag = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("fragment_mass_density"));
  auto spray = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("spray_mass_density"));
  file.close();
  ASSERT_TRUE(frag && spray);
  EXPECT_NEAR(frag->metaValue<double>("total_mass_kg"), 127 * m0, 1e-12 * 127 * m0);
  EXPECT_NEAR(spray->metaValue<double>("total_mass_kg"), 2 * m0, 1e-15);
  double sum = 0.0;
  for (auto it = frag->cbeginValueOn(); it; ++it) sum += *it;
  EXPECT_NEAR(sum * 8e-9, 127 * m0, 1e-6 * 127 * m0);  // density x voxel volume
  fs::remove_all(dir);
}

TEST(FragmentsCommand, VdbForEverySnapshotAndExplicitLinkLength) {
  const fs::path dir = make_run_dir("all");
  // 1.5 mm given explicitly: the halves of snapshot 1 (facing layers 5 mm
  // apart) stay split.
  ASSERT_EQ(fragments_command({dir.string(), "--link-length", "1.5e-3", "--vdb", "all", "--no-plot"}), 0);
  EXPECT_TRUE(fs::exists(dir / "fragments_000000.vdb"));
  EXPECT_TRUE(fs::exists(dir / "fragments_000001.vdb"));
  EXPECT_EQ(read_csv(dir / "fragments.csv").size(), 4u);
  // A link length of 6 mm joins the halves of snapshot 1 again (5 mm apart).
  ASSERT_EQ(fragments_command({dir.string(), "--link-length", "6e-3", "--no-plot"}), 0);
  EXPECT_EQ(read_csv(dir / "fragments.csv").size(), 3u);
  fs::remove_all(dir);
}

// --probe on the snapshots: plane x = 5 mm, normal +x, splitter radius
// 10 mm. Half B (x 4..7 mm -> 6..9 mm) sends its layer at x = 4 mm (16
// particles) across the plane inside the splitter radius: core, to 1e-12;
// its layer at x = 5 mm starts on the plane (not behind it) and is not
// counted; half A moves away. Bad --probe values return 2.
TEST(FragmentsCommand, IngestionProbeFromSnapshots) {
  const fs::path dir = make_run_dir("probe");
  ASSERT_EQ(fragments_command({dir.string(), "--no-plot", "--probe", "5e-3,0,0,1,0,0,0.01,0.1"}), 0);
  std::ifstream js(dir / "fragments_summary.json");
  const auto summary = nlohmann::json::parse(js);
  EXPECT_NEAR(summary["ingested_core_kg"].get<double>(), 16 * m0, 1e-12 * 16 * m0);
  EXPECT_EQ(summary["ingested_bypass_kg"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir / "ingestion.csv"));
  EXPECT_TRUE(fs::exists(dir / "ingestion.vdb"));
  EXPECT_EQ(fragments_command({dir.string(), "--probe", "0,0,0,1,0,0,0.2,0.1"}), 2);  // outer < splitter
  EXPECT_EQ(fragments_command({dir.string(), "--probe", "0,0,0,0,0,0,0.1,0.2"}), 2);  // no normal
  EXPECT_EQ(fragments_command({dir.string(), "--probe", "0,0,0,1,0,0"}), 2);          // too few values
  fs::remove_all(dir);
}

// Without --no-plot the command draws fragments.png when the interpreter it
// uses has matplotlib (skipped otherwise).
TEST(FragmentsCommand, PlotsWhenMatplotlibIsPresent) {
  const std::string probe = std::string("'") + FOISPH_FRAGMENTS_PYTHON + "' -c 'import matplotlib' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "no matplotlib for " << FOISPH_FRAGMENTS_PYTHON;
  const fs::path dir = make_run_dir("plot");
  ASSERT_EQ(fragments_command({dir.string()}), 0);
  EXPECT_TRUE(fs::exists(dir / "fragments.png"));
  EXPECT_GT(fs::file_size(dir / "fragments.png"), 1000u);
  fs::remove_all(dir);
}

// Bad input: exit code 2, the option is named in the message.
TEST(FragmentsCommand, BadInputReturnsTwo) {
  const fs::path missing = fs::temp_directory_path() / "foisph_no_such_run_dir";
  fs::remove_all(missing);
  EXPECT_EQ(fragments_command({missing.string()}), 2);
  EXPECT_EQ(fragments_command({}), 2);

  const fs::path empty = fs::temp_directory_path() / ("foisph_fragcmd_empty_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  EXPECT_EQ(fragments_command({empty.string()}), 2);  // no particles.h5
  { std::ofstream(empty / "particles.h5") << "not hdf5"; }
  EXPECT_EQ(fragments_command({empty.string()}), 2);
  fs::remove_all(empty);

  const fs::path dir = make_run_dir("bad");
  testing::internal::CaptureStderr();
  EXPECT_EQ(fragments_command({dir.string(), "--min-particles", "0"}), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("--min-particles"), std::string::npos) << err;
  EXPECT_NE(err.find(">= 1"), std::string::npos) << err;
  EXPECT_EQ(fragments_command({dir.string(), "--link-length", "-1"}), 2);
  EXPECT_EQ(fragments_command({dir.string(), "--link-length", "abc"}), 2);
  EXPECT_EQ(fragments_command({dir.string(), "--voxel"}), 2);
  EXPECT_EQ(fragments_command({dir.string(), "--frobnicate"}), 2);
  EXPECT_EQ(fragments_command({dir.string(), "--vdb", "sometimes"}), 2);
  EXPECT_EQ(fragments_command({dir.string(), "--vdb", "0,7"}), 2);  // snapshot 7 does not exist
  EXPECT_EQ(fragments_command({dir.string(), dir.string()}), 2);
  EXPECT_EQ(fragments_command({"--help"}), 0);
  fs::remove_all(dir);
}

// The pitch comes from the typed run summary (pitch_m) when the run wrote
// one: here 1.3 mm, which no estimate from the 1 mm snapshots would give.
TEST(FragmentsCommand, PitchComesFromTheRunSummary) {
  const fs::path dir = make_run_dir("pitch");
  foisph::cases::RunSummary summary;
  summary.status = "ok";
  summary.pitch_m = 1.3e-3;
  std::ofstream(dir / "summary.json") << foisph::cases::to_json(summary).dump(2);
  ASSERT_EQ(fragments_command({dir.string(), "--no-plot"}), 0);
  std::ifstream in(dir / "fragments_summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["pitch_source"], "summary.json pitch_m");
  EXPECT_DOUBLE_EQ(j["pitch_m"].get<double>(), 1.3e-3);
  fs::remove_all(dir);
}

// A voxel finer than OpenVDB's smallest (voxel^3 >= 3e-15 m^3, rounded up
// to 1.5e-5 m) exits 2 naming --voxel and the bound (issue 17 item 12: exit 1
// with OpenVDB's "Non-zero scale values required"), given or defaulted to
// the pitch.
TEST(FragmentsCommand, VoxelBelowOpenVdbsSmallestReturnsTwo) {
  const fs::path dir = make_run_dir("voxel");
  testing::internal::CaptureStderr();
  EXPECT_EQ(fragments_command({dir.string(), "--voxel", "1e-5", "--no-plot"}), 2);
  const std::string given = testing::internal::GetCapturedStderr();
  EXPECT_NE(given.find("--voxel 1e-5: must be a length in m, finite and >= 1.5e-05"), std::string::npos) << given;
  testing::internal::CaptureStderr();
  EXPECT_EQ(fragments_command({dir.string(), "--pitch", "1e-5", "--link-length", "1.5e-3", "--no-plot"}), 2);
  const std::string defaulted = testing::internal::GetCapturedStderr();
  EXPECT_NE(defaulted.find("give --voxel V with V >= 1.5e-05"), std::string::npos) << defaulted;
  EXPECT_FALSE(fs::exists(dir / "fragments.csv"));
  EXPECT_EQ(fragments_command({dir.string(), "--voxel", "1.5e-5", "--no-plot"}), 0);
  fs::remove_all(dir);
}
