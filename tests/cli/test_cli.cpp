// The `foisph run` command end to end (tools/run_command.cpp), run as a
// child process in a temporary folder.
//
// References and tolerances:
// - Bad input (issue 2, "Bad scenes ... give the documented error and exit
//   code 2, and write nothing half-done"): exit code exactly 2; stderr names
//   the file, the line and the key (cases/scene_error.h message format
//   "FILE:LINE: key ..."), or "command line" for a --set override; the
//   --out folder does not exist afterwards.
// - A short run: exit code 0; summary.json holds every key issue 2 lists;
//   mass and momentum equal the scene's 2.5 kg and 2.5 x 228 N s to 1e-12
//   relative; history.csv has a header and one row per step
//   (history_every = 1); particles.h5 is an HDF5 file, particles.xdmf
//   points into it.
// - Thread determinism (issue 2, style.md "Tests"): every figure of
//   summary.json except timings agrees between --threads 1 and
//   --threads 2 to 1e-10 relative (integers exactly), and every history.csv
//   entry to 1e-10 of its column's largest magnitude.
// - Output bound (issue 2: the default scene's run directory stays under
//   50 MB): estimated from a short run of the default scene at its own
//   pitch and fields, scaled to the full scene's snapshot count and steps
//   (the steps doubled for the smaller time steps under impact). For scale:
//   the estimate is 10.6 MB; a full 2 ms run of the default scene wrote
//   9.4 MB (21 snapshots of 5,400 particles, 1,274 history rows).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/run_summary.h"
#include "cases/scene_loader.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kBirdScene = std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/bird_plate.toml";

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

struct Result {
  int code = -1;
  std::string out, err;
};

/// A fresh temporary folder per test, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tmp_ = fs::temp_directory_path() / ("foisph_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
    // Idle OpenMP threads sleep instead of spinning: on a machine shared
    // with other tests a spinning 2-thread run is ten times slower. Results
    // do not depend on it.
    ::setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
    ASSERT_TRUE(fs::exists(FOISPH_EXE)) << FOISPH_EXE << " is not built";
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(tmp_);
  }

  Result foisph(const std::vector<std::string>& args) {
    std::string cmd = shell_quote(FOISPH_EXE);
    for (const auto& a : args) {
      cmd += ' ';
      cmd += shell_quote(a);
    }
    const fs::path out = tmp_ / "stdout.txt", err = tmp_ / "stderr.txt";
    cmd.append(" >").append(shell_quote(out.string())).append(" 2>").append(shell_quote(err.string()));
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  /// `foisph run SCENE --out DIR --threads N --quiet` with overrides; plots off
  /// (force.png depends on matplotlib being installed).
  Result run(const std::string& scene, const fs::path& out, std::vector<std::string> overrides, int threads = 1) {
    std::vector<std::string> args{
        "run", scene, "--out", out.string(), "--threads", std::to_string(threads), "--set", "output.plots=false"};
    for (auto& o : overrides) {
      args.push_back("--set");
      args.push_back(std::move(o));
    }
    return foisph(args);
  }

  fs::path tmp_;
};

// ---------------------------------------------------------------------------
// Bad scenes: bird_plate.toml with one line changed.

struct BadEdit {
  std::string name;                 ///< file stem
  std::string line;                 ///< replace the first line of bird_plate.toml starting with this
  std::vector<std::string> with;    ///< replacement lines (none: delete)
  int error_offset;                 ///< the replacement line the error names, or -1: see error_at
  std::vector<std::string> expect;  ///< fragments stderr must hold (besides file and line)
  std::string drop_until = {};      ///< also delete the lines after it, up to one starting with this
  std::string error_at = {};        ///< error_offset -1: the error names the first line starting with this
};

/// Writes the edited scene; returns the 1-based line the error must name
/// (-1 when the line to edit was not found).
int write_edited_scene(const BadEdit& edit, const fs::path& path) {
  std::ifstream in(kBirdScene);
  std::vector<std::string> lines;
  bool done = false, dropping = false;
  int error_line = 0;
  for (std::string line; std::getline(in, line);) {
    const std::string code = line.substr(0, line.find('#'));
    if (dropping) {
      if (code.rfind(edit.drop_until, 0) != 0) continue;
      dropping = false;
    }
    if (!done && code.rfind(edit.line, 0) == 0) {
      for (std::size_t k = 0; k < edit.with.size(); ++k) {
        lines.push_back(edit.with[k]);
        if (static_cast<int>(k) == edit.error_offset) error_line = static_cast<int>(lines.size());
      }
      done = true;
      dropping = !edit.drop_until.empty();
      continue;
    }
    lines.push_back(line);
  }
  if (edit.error_offset < 0)
    for (std::size_t k = 0; k < lines.size() && error_line == 0; ++k)
      if (lines[k].rfind(edit.error_at, 0) == 0) error_line = static_cast<int>(k + 1);
  std::ofstream out(path);
  for (const auto& l : lines) out << l << "\n";
  return done ? error_line : -1;
}

TEST_F(Cli, BadScenesExitWithCode2AndWriteNothing) {
  const std::vector<BadEdit> edits{
      {"unknown_key",
       "shape = \"cylinder\"",
       {"shape = \"cylinder\"", "colour = \"red\""},
       1,
       {"unknown key 'colour'", "[[body]]"}},
      {"negative_density", "density = \"900 kg/m^3\"", {"density = \"-900 kg/m^3\""}, 0, {"density", "-900"}},
      {"pitch_zero", "pitch = \"8 mm\"", {"pitch = \"0 mm\""}, 0, {"body.bird.pitch", "[1e-06, 1] m"}},
      {"pitch_negative", "pitch = \"8 mm\"", {"pitch = \"-8 mm\""}, 0, {"body.bird.pitch", "[1e-06, 1] m"}},
      {"cfl_one", "cfl = 0.3", {"cfl = 1.0"}, 0, {"run.cfl", "(0, 1)"}},
      {"cfl_above_one", "cfl = 0.3", {"cfl = 1.5"}, 0, {"run.cfl", "(0, 1)"}},
      // Missing material, three ways: the body names one that does not
      // exist, the body names none, the scene defines none.
      {"unknown_material",
       "material = \"bird\"",
       {"material = \"pigeon\""},
       0,
       {"material", "'pigeon'", "no [[material]]"}},
      {"body_without_material", "material = \"bird\"", {}, -1, {"missing key 'material'", "[[body]]"}, "", "[[body]]"},
      {"no_material_table", "[[material]]", {}, -1, {"material", "no [[material]]"}, "[[body]]", "material = "},
  };
  for (const BadEdit& edit : edits) {
    SCOPED_TRACE(edit.name);
    const fs::path scene = tmp_ / (edit.name + ".toml");
    const int line = write_edited_scene(edit, scene);
    ASSERT_GT(line, 0) << "bird_plate.toml has no line starting with '" << edit.line << "' (or '" << edit.error_at
                       << "')";
    const fs::path out = tmp_ / ("out_" + edit.name);
    const Result r = run(scene.string(), out, {});
    EXPECT_EQ(r.code, 2) << r.err;
    const std::string where = scene.string() + ":" + std::to_string(line) + ":";
    EXPECT_NE(r.err.find(where), std::string::npos) << "stderr must name '" << where << "': " << r.err;
    for (const auto& e : edit.expect)
      EXPECT_NE(r.err.find(e), std::string::npos) << "missing '" << e << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "a refused scene must leave no output folder";
  }
  // Nothing else appeared either (no default runs/ folder, no partial files).
  for (const auto& entry : fs::directory_iterator(tmp_))
    EXPECT_EQ(entry.path().extension(), ".toml") << "left behind: " << entry.path();
}

TEST_F(Cli, BadCommandLineExitsWithCode2AndWritesNothing) {
  struct Case {
    std::vector<std::string> args;  ///< after "run"
    std::vector<std::string> expect;
  };
  const std::string out = (tmp_ / "out").string();
  const std::vector<Case> cases{
      {{kBirdScene, "--out", out, "--set", "body.pigeon.pitch=\"8 mm\""}, {"command line", "'pigeon'"}},
      {{kBirdScene, "--out", out, "--set", "run.nonsense=1"}, {"command line", "'nonsense'"}},
      {{kBirdScene, "--out", out, "--set", "run.cfl=1.0"}, {"command line", "run.cfl"}},
      {{kBirdScene, "--out", out, "--set", "body.bird.pitch=\"-8 mm\""}, {"command line", "body.bird.pitch"}},
      {{kBirdScene, "--out", out, "--threads", "0"}, {"--threads 0"}},
      {{kBirdScene, "--out", out, "--threads", "two"}, {"--threads two"}},
      {{kBirdScene, "--out", out, "--threads"}, {"--threads"}},
      {{kBirdScene, "--out", out, "--frobnicate"}, {"--frobnicate"}},
      {{(tmp_ / "no_such_scene.toml").string(), "--out", out}, {"no_such_scene.toml"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"run"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    std::string shown;
    for (const auto& a : c.args) shown += a + " ";
    SCOPED_TRACE(shown);
    const Result r = foisph(args);
    EXPECT_EQ(r.code, 2) << r.err;
    for (const auto& e : c.expect) EXPECT_NE(r.err.find(e), std::string::npos) << "missing '" << e << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "refused input must leave no output folder";
  }
  EXPECT_EQ(foisph({}).code, 2);              // no command
  EXPECT_EQ(foisph({"frobnicate"}).code, 2);  // unknown command
}

// ---------------------------------------------------------------------------
// A short run and its files.

const std::vector<std::string> kSummaryKeys{
    "scene",         "particles",      "steps",      "wall_s",        "ns_per_particle_step", "sim_time_s",
    "mass_kg",       "momentum_Ns",    "impulse_Ns", "peak_force_N",  "max_wall_pressure_Pa", "energy_error",
    "stage_seconds", "schema_version", "pitch_m",    "peak_rss_bytes"};
const std::vector<std::string> kStages{"neighbour_search", "eos",         "wall_contact", "sph_rates",
                                       "guards",           "integration", "output"};

json read_summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return json();
  return json::parse(in);
}

/// Data lines of history.csv (after comment lines and the header).
struct Csv {
  std::vector<std::string> comments;
  std::string header;
  std::vector<std::string> rows;
};
Csv read_csv(const fs::path& path) {
  Csv csv;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '#')
      csv.comments.push_back(line);
    else if (csv.header.empty())
      csv.header = line;
    else
      csv.rows.push_back(line);
  }
  return csv;
}
std::size_t n_columns(const std::string& line) { return 1 + std::count(line.begin(), line.end(), ','); }

TEST_F(Cli, ShortRunWritesSummaryHistoryAndSnapshots) {
  const fs::path out = tmp_ / "run";
  const Result r = run(kBirdScene, out, {"run.end_time=\"0.1 ms\"", "body.bird.pitch=\"16 mm\""});
  ASSERT_EQ(r.code, 0) << r.err;

  const json s = read_summary(out);
  ASSERT_TRUE(s.is_object()) << "no summary.json";
  for (const auto& key : kSummaryKeys) EXPECT_TRUE(s.contains(key)) << "summary.json lacks '" << key << "'";
  ASSERT_TRUE(s["stage_seconds"].is_object());
  for (const auto& stage : kStages) {
    ASSERT_TRUE(s["stage_seconds"].contains(stage)) << "stage_seconds lacks '" << stage << "'";
    EXPECT_GE(s["stage_seconds"][stage].get<double>(), 0.0) << stage;
  }
  EXPECT_EQ(s["scene"].get<std::string>(), kBirdScene);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_DOUBLE_EQ(s["pitch_m"].get<double>(), 16e-3);  // the --set pitch, for the tools that read the summary
  EXPECT_GT(s["particles"].get<std::size_t>(), 100u);
  EXPECT_GT(s["steps"].get<std::size_t>(), 5u);
  // The run ends within one step past end_time (no shortened last step).
  EXPECT_GE(s["sim_time_s"].get<double>(), 1e-4 * (1 - 1e-12));
  EXPECT_LT(s["sim_time_s"].get<double>(), 1e-4 + 1e-5);
  EXPECT_NEAR(s["mass_kg"].get<double>(), 2.5, 2.5e-12);
  EXPECT_NEAR(s["momentum_Ns"].get<double>(), 2.5 * 228.0, 570.0 * 1e-12);
  EXPECT_GT(s["wall_s"].get<double>(), 0.0);
  EXPECT_GT(s["ns_per_particle_step"].get<double>(), 0.0);
  // The 16 mm bird (first layer 16 mm above the plate, gap 8 mm) is in
  // contact after ~35 us: a force and an impulse, less than the momentum.
  EXPECT_GT(s["peak_force_N"].get<double>(), 0.0);
  EXPECT_GT(s["impulse_Ns"].get<double>(), 0.0);
  EXPECT_LT(s["impulse_Ns"].get<double>(), s["momentum_Ns"].get<double>());
  EXPECT_GE(s["max_wall_pressure_Pa"].get<double>(), 0.0);
  EXPECT_GE(s["energy_error"].get<double>(), 0.0);
  EXPECT_EQ(s["threads"], 1);

  const Csv csv = read_csv(out / "history.csv");
  ASSERT_FALSE(csv.header.empty()) << "history.csv has no header";
  for (const char* col : {"time_s", "dt_s", "force_N", "kinetic_J", "internal_J", "total_J"})
    EXPECT_NE(csv.header.find(col), std::string::npos) << "history.csv header lacks " << col << ": " << csv.header;
  EXPECT_EQ(csv.rows.size(), s["steps"].get<std::size_t>()) << "history_every = 1: one row per step";
  for (const auto& row : csv.rows) ASSERT_EQ(n_columns(row), n_columns(csv.header)) << row;

  ASSERT_TRUE(fs::exists(out / "particles.h5"));
  const std::string h5 = read_file(out / "particles.h5");
  ASSERT_GE(h5.size(), 8u);
  EXPECT_EQ(h5.substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8)) << "not an HDF5 file";
  ASSERT_TRUE(fs::exists(out / "particles.xdmf"));
  const std::string xdmf = read_file(out / "particles.xdmf");
  EXPECT_NE(xdmf.find("Xdmf"), std::string::npos);
  EXPECT_NE(xdmf.find("particles.h5"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "summary.json.tmp"));
  EXPECT_GE(s.value("snapshots", 0), 2) << "a snapshot at t = 0 and at the end";
}

// A tripped guard (issue 7): the default bird with h bounded below at
// 0.999 h0 has most of its particles at that bound as soon as the impact
// compresses it by 0.3%. The run stops with exit code 3 and a message
// naming the guard, step and time; summary.json is complete with status
// "aborted" and the reason; history.csv and the snapshots written before
// the stop stay readable (an HDF5 file whose XDMF index lists them).
TEST_F(Cli, TrippedGuardExitsWithCode3AndKeepsTheOutput) {
  const fs::path out = tmp_ / "run";
  const Result r = run(kBirdScene, out,
                       {"run.end_time=\"0.3 ms\"", "body.bird.pitch=\"16 mm\"", "run.h_min_ratio=0.999",
                        "output.snapshot_interval=\"0.02 ms\""});
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("smoothing length at the lower bound"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at step"), std::string::npos) << r.err;
  const json s = read_summary(out);
  ASSERT_TRUE(s.is_object()) << "no summary.json";
  EXPECT_EQ(s["status"], "aborted");
  EXPECT_NE(s.value("reason", std::string()).find("lower bound"), std::string::npos) << s.dump();
  for (const auto& key : kSummaryKeys) EXPECT_TRUE(s.contains(key)) << "summary.json lacks '" << key << "'";
  EXPECT_GT(s["first_contact_s"].get<double>(), 0.0) << "the guard trips at the impact, not before";
  EXPECT_LT(s["sim_time_s"].get<double>(), 3e-4);
  const Csv csv = read_csv(out / "history.csv");
  EXPECT_EQ(csv.rows.size(), s["steps"].get<std::size_t>());
  const std::string h5 = read_file(out / "particles.h5");
  ASSERT_GE(h5.size(), 8u);
  EXPECT_EQ(h5.substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8)) << "not an HDF5 file";
  EXPECT_GE(s.value("snapshots", 0), 1);
  EXPECT_NE(read_file(out / "particles.xdmf").find("snapshot_000000"), std::string::npos);
}

/// Every figure of two summaries agrees to 1e-10 relative (integers
/// exactly), except timings and the thread count.
void expect_same_figures(const json& a, const json& b) {
  auto same = [](const json& x, const json& y, double rel) {
    if (x.is_number_integer() && y.is_number_integer()) return x == y;
    if (!x.is_number() || !y.is_number()) return x == y;
    const double u = x.get<double>(), v = y.get<double>();
    return std::abs(u - v) <= rel * std::max(std::abs(u), std::abs(v));
  };
  for (const char* key : {"impulse_Ns", "peak_force_N", "energy_error", "steps", "max_wall_pressure_Pa", "particles"}) {
    ASSERT_TRUE(a.contains(key)) << key;
    EXPECT_TRUE(same(a[key], b[key], 1e-10)) << key << ": " << a[key] << " vs " << b[key];
  }
  const std::set<std::string> timing(foisph::cases::cost_keys().begin(), foisph::cases::cost_keys().end());
  std::size_t n_compared = 0;
  for (const auto& [key, value] : a.items()) {
    if (timing.count(key)) continue;
    ASSERT_TRUE(b.contains(key)) << key;
    if (value.is_number()) {
      EXPECT_TRUE(same(value, b[key], 1e-10)) << key << ": " << value << " vs " << b[key];
      ++n_compared;
    } else if (value.is_object()) {
      for (const auto& [sub, v] : value.items())
        EXPECT_TRUE(same(v, b[key][sub], 1e-10)) << key << "." << sub << ": " << v << " vs " << b[key][sub];
    }
  }
  EXPECT_GT(n_compared, 15u);
}

std::vector<std::vector<double>> parse_rows(const Csv& csv) {
  std::vector<std::vector<double>> rows;
  for (const auto& line : csv.rows) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

/// history.csv of the two runs: same rows, every entry within 1e-10 of its
/// column's largest magnitude.
void expect_same_history(const fs::path& a_dir, const fs::path& b_dir) {
  const Csv a = read_csv(a_dir / "history.csv"), b = read_csv(b_dir / "history.csv");
  ASSERT_EQ(a.header, b.header);
  const auto ra = parse_rows(a), rb = parse_rows(b);
  ASSERT_EQ(ra.size(), rb.size());
  ASSERT_FALSE(ra.empty());
  const std::size_t n_cols = ra[0].size();
  std::vector<double> scale(n_cols, 0.0);
  for (const auto* rows : {&ra, &rb})
    for (const auto& row : *rows)
      for (std::size_t c = 0; c < n_cols && c < row.size(); ++c) scale[c] = std::max(scale[c], std::abs(row[c]));
  for (std::size_t k = 0; k < ra.size(); ++k) {
    ASSERT_EQ(ra[k].size(), rb[k].size()) << "row " << k;
    for (std::size_t c = 0; c < ra[k].size(); ++c)
      ASSERT_LE(std::abs(ra[k][c] - rb[k][c]), 1e-10 * scale[c]) << "row " << k << ", column " << c;
  }
}

TEST_F(Cli, SameFiguresAtOneAndTwoThreads) {
  // The default scene at its own 8 mm pitch (viscous kernel), through first
  // contact (~17 us) to 0.1 ms.
  const std::vector<std::string> overrides{"run.end_time=\"0.1 ms\""};
  const Result r1 = run(kBirdScene, tmp_ / "t1", overrides, 1);
  ASSERT_EQ(r1.code, 0) << r1.err;
  const Result r2 = run(kBirdScene, tmp_ / "t2", overrides, 2);
  ASSERT_EQ(r2.code, 0) << r2.err;
  const json a = read_summary(tmp_ / "t1"), b = read_summary(tmp_ / "t2");
  EXPECT_EQ(a["threads"], 1);
  EXPECT_EQ(b["threads"], 2);
  ASSERT_GT(a["peak_force_N"].get<double>(), 0.0) << "the short run must reach the plate";
  expect_same_figures(a, b);
  expect_same_history(tmp_ / "t1", tmp_ / "t2");
  // Bit for bit, too: each particle's pair sums run in one thread in a
  // fixed order (sph/rates.cpp), and no sum over particles is split by thread.
  EXPECT_EQ(read_file(tmp_ / "t1" / "history.csv"), read_file(tmp_ / "t2" / "history.csv"));
  json a_figures = a, b_figures = b;
  for (const std::string& cost : foisph::cases::cost_keys()) {
    a_figures.erase(cost);
    b_figures.erase(cost);
  }
  EXPECT_EQ(a_figures, b_figures);
}

TEST_F(Cli, SameFiguresAtOneAndTwoThreadsInviscidTabulatedIce) {
  // C2 tabulated ice (inviscid kernel, per-particle EOS history) at 2 mm to 50 us.
  const std::string scene = std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/ice_plate_tabulated_213.toml";
  const std::vector<std::string> overrides{"run.end_time=\"50 us\"", "body.ice.pitch=\"2 mm\""};
  const Result r1 = run(scene, tmp_ / "t1", overrides, 1);
  ASSERT_EQ(r1.code, 0) << r1.err;
  const Result r2 = run(scene, tmp_ / "t2", overrides, 2);
  ASSERT_EQ(r2.code, 0) << r2.err;
  const json a = read_summary(tmp_ / "t1"), b = read_summary(tmp_ / "t2");
  EXPECT_EQ(a["rate_kernel"], "inviscid");
  EXPECT_EQ(b["threads"], 2);
  ASSERT_GT(a["peak_force_N"].get<double>(), 0.0) << "the short run must reach the plate";
  expect_same_figures(a, b);
  expect_same_history(tmp_ / "t1", tmp_ / "t2");
}

TEST_F(Cli, DefaultSceneOutputStaysUnder50MB) {
  // Bytes per snapshot and per history row from a short run of the default
  // scene (its own pitch and fields), times what the full scene writes.
  const fs::path out = tmp_ / "run";
  const Result r = run(kBirdScene, out, {"run.end_time=\"0.1 ms\""});
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = read_summary(out);
  const double snapshots_short = s.at("snapshots").get<double>();
  ASSERT_GE(snapshots_short, 2.0);
  const double h5_per_snapshot = static_cast<double>(fs::file_size(out / "particles.h5")) / snapshots_short;
  const double xdmf_per_snapshot = static_cast<double>(fs::file_size(out / "particles.xdmf")) / snapshots_short;
  const Csv csv = read_csv(out / "history.csv");
  ASSERT_FALSE(csv.rows.empty());
  const double history_bytes = static_cast<double>(fs::file_size(out / "history.csv"));
  const double bytes_per_row = history_bytes / static_cast<double>(csv.rows.size());

  const foisph::cases::Scene full = foisph::cases::load_scene(kBirdScene);
  const double end = full.run.end_time, interval = full.output.snapshot_interval;
  ASSERT_GT(interval, 0.0);
  // One at t = 0, one per interval, and a final one when the end time is
  // not a whole number of intervals.
  const double n_intervals = std::floor(end / interval * (1.0 + 1e-9));
  const double snapshots_full = n_intervals + 1.0 + (std::abs(n_intervals * interval - end) > 1e-9 * end ? 1.0 : 0.0);
  // Steps: the short run's rate, doubled for the smaller steps under impact.
  const double steps_full = 2.0 * s.at("steps").get<double>() * end / s.at("sim_time_s").get<double>();
  const double rows_full = steps_full / std::max(1, full.output.history_every);
  const double summary_bytes = static_cast<double>(fs::file_size(out / "summary.json"));
  const double plot_allowance = 1e6;  // force.png, when matplotlib is present
  const double total = h5_per_snapshot * snapshots_full + xdmf_per_snapshot * snapshots_full +
                       bytes_per_row * rows_full + summary_bytes + plot_allowance;
  std::printf("default scene output estimate: %.0f snapshots x %.0f B + %.0f history rows x %.0f B -> %.2f MB\n",
              snapshots_full, h5_per_snapshot + xdmf_per_snapshot, rows_full, bytes_per_row, total / 1e6);
  EXPECT_EQ(snapshots_full, 21.0);  // 2 ms at 0.1 ms
  EXPECT_LT(total, 50e6);
}

// ---------------------------------------------------------------------------
// Options and help.

// --threads takes a whole number in [1, 1024] only (issue 17 item 12:
// "--threads 1.5" was accepted): exit 2, the message names the option, the
// value and the range; nothing is written.
TEST_F(Cli, ThreadsMustBeAWholeNumberInRange) {
  const std::string out = (tmp_ / "out").string();
  for (const std::string value : {"1.5", "0", "-1", "abc", "1025", "2x"}) {
    SCOPED_TRACE(value);
    const Result r = foisph({"run", kBirdScene, "--out", out, "--threads", value});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--threads " + value + ": must be a whole number in [1, 1024]"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

// --max-memory takes a byte count > 0 with an optional K, M, G or T suffix
// (powers of 1024): anything else exits 2 naming the option, the value and
// what is allowed, before the scene is read. A well-formed limit reaches the
// memory estimate (RunSafety covers the refusal of a run over it). Both run
// options are in the run's usage.
TEST_F(Cli, MaxMemoryTakesBytesWithAnOptionalSuffix) {
  const std::string out = (tmp_ / "out").string();
  for (const std::string value : {"0", "-1G", "8GB", "lots", "1e400", "G"}) {
    SCOPED_TRACE(value);
    const Result r = foisph({"run", kBirdScene, "--out", out, "--max-memory", value});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--max-memory " + value +
                         ": must be a positive number of bytes, with an optional suffix K, M, G or T"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const Result small = foisph({"run", kBirdScene, "--out", out, "--max-memory", "2K"});
  EXPECT_EQ(small.code, 2) << small.err;
  EXPECT_NE(small.err.find("more than 2.05e-06 GB (--max-memory)"), std::string::npos) << small.err;

  const Result help = foisph({"help", "run"});
  EXPECT_NE(help.out.find("--force-new"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--max-memory BYTES"), std::string::npos) << help.out;
}

// `foisph help`: the command list on stdout (exit 0); `help scene` the scene
// keys; `help COMMAND` and `COMMAND --help` that command's usage; an unknown
// topic exits 2 naming the allowed ones (issue 17 item 12: "help foo" exited 0).
TEST_F(Cli, HelpTopics) {
  const Result all = foisph({"help"});
  EXPECT_EQ(all.code, 0);
  EXPECT_NE(all.out.find("usage: foisph <command>"), std::string::npos) << all.out;
  EXPECT_EQ(foisph({"--help"}).out, all.out);

  const Result scene = foisph({"help", "scene"});
  EXPECT_EQ(scene.code, 0);
  EXPECT_NE(scene.out.find("[[body]]"), std::string::npos) << scene.out.substr(0, 2000);
  EXPECT_NE(scene.out.find("pitch"), std::string::npos) << scene.out.substr(0, 2000);

  for (const std::string command : {"run", "gci", "filter", "converge", "compare", "fragments"}) {
    SCOPED_TRACE(command);
    const Result help = foisph({"help", command});
    EXPECT_EQ(help.code, 0) << help.err;
    EXPECT_EQ(help.out.rfind("usage: foisph " + command, 0), 0u) << help.out;
    EXPECT_EQ(foisph({command, "--help"}).out, help.out);
  }

  const Result bad = foisph({"help", "foo"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_TRUE(bad.out.empty()) << bad.out;
  EXPECT_NE(bad.err.find(
                "unknown topic 'foo' (allowed: scene, run, converge, gci, filter, compare, fragments, import, export)"),
            std::string::npos)
      << bad.err;
}

// --quiet prints no progress lines (issue 17 item 12). The progress bar
// appears once a run has taken 2 s: the same run without --quiet must show
// it, or the check says nothing. So a first short run measures the
// machine, and the run is made long enough to take about 4 s.
TEST_F(Cli, QuietPrintsNoProgress) {
  const Result probe = run(kBirdScene, tmp_ / "probe", {"run.end_time=\"0.1 ms\""});
  ASSERT_EQ(probe.code, 0) << probe.err;
  const double wall_per_ms = read_summary(tmp_ / "probe")["wall_s"].get<double>() / 0.1;
  const double end_ms = std::clamp(4.0 / std::max(wall_per_ms, 1e-9), 0.3, 20.0);
  const std::vector<std::string> overrides{"run.end_time=" + std::to_string(end_ms * 1e-3)};
  const Result loud = run(kBirdScene, tmp_ / "loud", overrides);
  ASSERT_EQ(loud.code, 0) << loud.err;
  ASSERT_NE(loud.err.find("ETA"), std::string::npos) << "no progress shown in " << end_ms << " ms of simulated time";

  std::vector<std::string> args{"run", kBirdScene, "--out", (tmp_ / "quiet").string(), "--threads",
                                "1",   "--quiet",  "--set", "output.plots=false"};
  for (const auto& o : overrides) args.insert(args.end(), {"--set", o});
  const Result quiet = foisph(args);
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  EXPECT_EQ(quiet.out.find("ETA"), std::string::npos) << quiet.out;
  EXPECT_EQ(read_summary(tmp_ / "quiet")["steps"], read_summary(tmp_ / "loud")["steps"]);
}

}  // namespace
