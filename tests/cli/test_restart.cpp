// Restart and Ctrl-C (issues "Hard cases stay stable", "Runs never lose
// data" item 9): a run interrupted by SIGINT exits 3 with status
// "interrupted" and readable outputs; a run continued with `foisph run
// --restart DIR` after SIGINT, after SIGKILL (from the last restart point)
// or from a shorter run's last snapshot with a later end time reproduces
// the uninterrupted run bit for bit (same thread count): every summary
// figure ==, every history.csv row byte for byte; so does a run of a
// periodic box restarted after its particles wrapped across the faces
// (and its last snapshot's positions, ==), and scenes with [[shell]]
// parts (shell-only C3 and C4, bird on aluminium and composite plates).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/restart_file.h"
#include "short_run.h"
#include "tests/ideal_gas_scene.h"
#include "tools/particles_h5.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace foisph::test;

/// Starts `foisph run ARGS` and returns its pid (stdout/stderr to /dev/null).
pid_t spawn(std::vector<std::string> args) {
  args.insert(args.begin(), {FOISPH_EXE, "run"});
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv(FOISPH_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int run(std::vector<std::string> args) { return wait_exit(spawn(std::move(args))); }

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("foisph_restart_" + std::to_string(getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

/// Starts the short run into `cut` (with `more` options), stops it with
/// `signal` once its first restart point exists and returns the exit code.
/// full_wall_s: the wall time of the same run uninterrupted, which sets how
/// long to let it go on.
int stop_after_first_restart_point(const fs::path& cut, int signal, double full_wall_s,
                                   const std::vector<std::string>& more = {}) {
  const pid_t pid = spawn(with({kScene}, with(kShort, with(more, {"--out", cut.string()}))));
  // Interrupt once the first restart point (0.1 ms of 0.6) exists.
  for (int i = 0; i < 60000 && !fs::exists(cut / "restart.h5"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  // Some steps past it, so the continued run recomputes rows the stopped
  // one wrote: a tenth of the whole run's wall time (a fixed delay outlasts
  // the run on a fast machine).
  std::this_thread::sleep_for(std::chrono::duration<double>(0.1 * full_wall_s));
  kill(pid, signal);
  return wait_exit(pid);
}

/// The times of a run's particle snapshots, in order.
std::vector<double> snapshot_times(const fs::path& dir) {
  const foisph::tools::ParticleFile file((dir / "particles.h5").string());
  std::vector<double> times;
  for (const std::string& name : file.snapshot_names()) times.push_back(file.read(name).time);
  return times;
}

}  // namespace

TEST(Restart, ContinuedRunMatchesUninterruptedRun) {
  TempDir tmp;
  const fs::path full = tmp.path / "full", part = tmp.path / "part";
  ASSERT_EQ(run(with({kScene}, with(kShort, {"--out", full.string()}))), 0);
  ASSERT_EQ(run(with({kScene}, with(kShort, {"--set", "run.end_time=0.00035", "--out", part.string()}))), 0);
  ASSERT_TRUE(fs::exists(part / "restart.h5"));
  ASSERT_EQ(run({"--restart", part.string(), "--set", "run.end_time=0.0006", "--threads", "2", "--quiet"}), 0);
  expect_same_run(full, part);
  // The shorter run's final snapshot (0.35 ms, off the schedule) is dropped.
  EXPECT_EQ(snapshot_times(full), snapshot_times(part));
}

// A fully periodic box of ideal gas (rho, p) = (1, 1) spinning about z at
// omega = 10 rad/s (2 m/s at the middle of the faces): particles leave through the
// x and y faces and come back through the opposite ones, and the shear
// across the faces (the image box turns the other way there) drives waves
// through the gas. The run continued from its restart point at 0.05 s is
// the uninterrupted run bit for bit.
const std::string kPeriodicScene = std::string(R"([run]
end_time = 0.1
periodic = ["x", "y", "z"]
domain_min = [0.0, 0.0, 0.0]
domain_max = [0.4, 0.4, 0.2]
[output]
snapshot_interval = 0.025
plots = false
)") + foisph::test::kIdealGasMaterial +
                                   R"([[body]]
name = "gas"
material = "gas"
shape = "box"
box_size = [0.4, 0.4, 0.2]
mass = 0.032
pitch = 0.025
position = [0.4, 0.2, 0.1]
direction = [1, 0, 0]
velocity_field = "rotation"
centre = [0.2, 0.2, 0.1]
axis = [0, 0, 1]
speed = 10.0
density = 1.0
pressure = 1.0
)";

TEST(Restart, ContinuedAcrossPeriodicFacesMatchesUninterruptedRun) {
  TempDir tmp;
  const fs::path scene = tmp.path / "periodic.toml", full = tmp.path / "full", part = tmp.path / "part";
  std::ofstream(scene) << kPeriodicScene;
  const std::vector<std::string> opts{"--threads", "2", "--quiet"};
  ASSERT_EQ(run(with({scene.string(), "--out", full.string()}, opts)), 0);
  ASSERT_EQ(run(with({scene.string(), "--set", "run.end_time=0.05", "--out", part.string()}, opts)), 0);
  ASSERT_TRUE(fs::exists(part / "restart.h5"));
  ASSERT_EQ(run(with({"--restart", part.string(), "--set", "run.end_time=0.1"}, opts)), 0);
  expect_same_run(full, part);
  // The last snapshot's positions are the same doubles in both runs, in
  // the box, and some particles have wrapped: they lie more than 0.3 m
  // from where they started (ids), further than the 2.8 m/s of the
  // fastest (the corners) carries them in 0.1 s.
  const foisph::tools::ParticleFile a((full / "particles.h5").string()), b((part / "particles.h5").string());
  const auto sa = a.read(a.snapshot_names().back()), sb = b.read(b.snapshot_names().back());
  ASSERT_EQ(sa.time, sb.time);
  ASSERT_EQ(sa.position.size(), sb.position.size());
  const auto s0 = a.read(a.snapshot_names().front());
  std::vector<Eigen::Vector3d> start(s0.position.size());
  for (std::size_t i = 0; i < s0.position.size(); ++i) start[s0.id[i]] = s0.position[i];
  std::size_t wrapped = 0;
  for (std::size_t i = 0; i < sa.position.size(); ++i) {
    ASSERT_EQ(sa.position[i], sb.position[i]) << "particle " << i;
    for (int k = 0; k < 2; ++k) {
      ASSERT_GE(sa.position[i][k], 0.0);
      ASSERT_LT(sa.position[i][k], 0.4);
    }
    wrapped += (sa.position[i] - start[sa.id[i]]).norm() > 0.3;
  }
  EXPECT_GT(wrapped, 0u) << "no particle crossed a periodic face";
}

TEST(Restart, SigintLeavesARestartableRun) {
  TempDir tmp;
  const fs::path full = tmp.path / "full", cut = tmp.path / "cut";
  ASSERT_EQ(run(with({kScene}, with(kShort, {"--out", full.string()}))), 0);
  const int code = stop_after_first_restart_point(cut, SIGINT, summary(full)["wall_s"].get<double>());
  if (code == 0) GTEST_SKIP() << "the run finished before the interrupt arrived";
  ASSERT_EQ(code, 3);
  const json s = summary(cut);
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_TRUE(fs::exists(cut / "history.csv"));
  // The stopped state is the restart: no step since the last snapshot
  // point is lost.
  const foisph::cases::RestartData stopped = foisph::cases::read_restart(cut / "restart.h5");
  EXPECT_EQ(stopped.state.steps, s["steps"].get<std::uint64_t>());
  EXPECT_EQ(stopped.state.time, s["sim_time_s"].get<double>());
  ASSERT_EQ(run({"--restart", cut.string(), "--threads", "2", "--quiet"}), 0);
  expect_same_run(full, cut);
  EXPECT_EQ(snapshot_times(full), snapshot_times(cut));
}

// output.restart_every = 3: restart.h5 at every third snapshot point and at
// the end. A run killed after its first restart point continues from a
// state three snapshot intervals in (or six, if the kill came later) and
// repeats, snapshots included, the run that wrote a restart at every
// snapshot, bit for bit: how often restarts are written changes nothing
// else.
TEST(Restart, EveryThirdSnapshotPointAndAtTheEnd) {
  TempDir tmp;
  const fs::path every = tmp.path / "every", third = tmp.path / "third", cut = tmp.path / "cut";
  const std::vector<std::string> every_third{"--set", "output.restart_every=3"};
  ASSERT_EQ(run(with({kScene}, with(kShort, {"--out", every.string()}))), 0);
  ASSERT_EQ(run(with({kScene}, with(kShort, with(every_third, {"--out", third.string()})))), 0);
  expect_same_run(every, third);
  const foisph::cases::RestartData end = foisph::cases::read_restart(third / "restart.h5");
  EXPECT_EQ(end.state.steps, summary(third)["steps"].get<std::uint64_t>());

  const int code = stop_after_first_restart_point(cut, SIGKILL, summary(every)["wall_s"].get<double>(), every_third);
  if (code == 0) GTEST_SKIP() << "the run finished before the kill arrived";
  ASSERT_EQ(code, 128 + SIGKILL);
  const foisph::cases::RestartData killed = foisph::cases::read_restart(cut / "restart.h5");
  // Snapshot 0 is the initial state; restarts come with snapshots 3, 6, ...
  EXPECT_EQ((killed.snapshots - 1) % 3, 0u) << killed.snapshots << " snapshots";
  EXPECT_GT(killed.snapshots, 1u);
  ASSERT_EQ(run({"--restart", cut.string(), "--threads", "2", "--quiet"}), 0);
  expect_same_run(every, cut);
  EXPECT_EQ(snapshot_times(every), snapshot_times(cut));
}

TEST(Restart, SigkillContinuesFromTheLastRestartPoint) {
  TempDir tmp;
  const fs::path full = tmp.path / "full", cut = tmp.path / "cut";
  ASSERT_EQ(run(with({kScene}, with(kShort, {"--out", full.string()}))), 0);
  const int code = stop_after_first_restart_point(cut, SIGKILL, summary(full)["wall_s"].get<double>());
  if (code == 0) GTEST_SKIP() << "the run finished before the kill arrived";
  ASSERT_EQ(code, 128 + SIGKILL);
  ASSERT_EQ(run({"--restart", cut.string(), "--threads", "2", "--quiet"}), 0);
  expect_same_run(full, cut);
}

// Scenes with [[shell]] parts: every part's node, element, ply (damage,
// failure flags, plastic strain), erosion and hub-rotation state, the
// contacts' and the monitors' are in restart.h5, so a continued run repeats
// the uninterrupted one bit for bit (summary, history.csv and the shells.h5
// snapshot index).
namespace {

const std::string kShellScenes = std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/";

/// Runs `scene` to `end_time` into `full`, to `cut_time` into `part`, continues `part` to `end_time` and compares.
void expect_shell_restart_matches(const std::string& scene, const std::vector<std::string>& settings,
                                  const std::string& cut_time, const std::string& end_time) {
  TempDir tmp;
  const fs::path full = tmp.path / "full", part = tmp.path / "part";
  const std::vector<std::string> common = with(settings, {"--threads", "2", "--quiet"});
  ASSERT_EQ(run(with({scene}, with(common, {"--set", "run.end_time=" + end_time, "--out", full.string()}))), 0);
  ASSERT_EQ(run(with({scene}, with(common, {"--set", "run.end_time=" + cut_time, "--out", part.string()}))), 0);
  ASSERT_TRUE(fs::exists(part / "restart.h5"));
  ASSERT_EQ(run({"--restart", part.string(), "--set", "run.end_time=" + end_time, "--threads", "2", "--quiet"}), 0);
  expect_same_run(full, part);
  EXPECT_EQ(lines_of(full / "shells.xdmf"), lines_of(part / "shells.xdmf")) << "shells.h5 snapshot index";
}

}  // namespace

TEST(Restart, ShellOnlyCouponMatchesUninterruptedRun) {
  // C3 past its first erosion (12.5 ms): the continued run starts from the
  // 13 ms restart point with failed plies and eroded elements, and erodes more.
  expect_shell_restart_matches(kShellScenes + "shells/c3_coupon.toml", {"--set", "output.snapshot_interval=0.001"},
                               "0.0131", "0.014");
}

TEST(Restart, PreloadedSpinningBladeMatchesUninterruptedRun) {
  // C4 from its centrifugal preload: hub rotation reference and stresses.
  expect_shell_restart_matches(kShellScenes + "shells/c4_blade.toml", {"--set", "output.snapshot_interval=0.0005"},
                               "0.0012", "0.003");
}

TEST(Restart, BirdOnAluminiumPlateMatchesUninterruptedRun) {
  // The bird through a plastic, eroding plate (12 mm pitch, 20 mm elements):
  // particle-shell contact sides and records carried over the restart.
  expect_shell_restart_matches(kShellScenes + "bird_plate_al.toml",
                               {"--set", "body.bird.pitch=0.012", "--set", "shell.plate.element_size=0.02", "--set",
                                "output.snapshot_interval=0.0001", "--set", "output.plots=false"},
                               "0.00035", "0.0006");
}

TEST(Restart, BirdOnCompositePlateMatchesUninterruptedRun) {
  // Chang-Chang ply damage of the coupled run (failed plies by mode, eroded
  // elements) carried over the restart.
  expect_shell_restart_matches(kShellScenes + "bird_plate_composite.toml",
                               {"--set", "body.bird.pitch=0.012", "--set", "shell.plate.element_size=0.02", "--set",
                                "output.snapshot_interval=0.0001", "--set", "output.plots=false"},
                               "0.00035", "0.0006");
}

// An ingestion probe's tracks and crossings are in restart.h5: a water slug
// half across the probe plane at the restart point (0.2 ms, 40 mm of its
// 80 mm length past the plane) is continued to 0.4 ms and gives the
// uninterrupted run's summary (with the probe's core, bypass and outside
// masses), history and probe history, ==, (the crossing-mass grid:
// IngestionProbe.RestoredStateContinuesBitForBit). Before restart files held them, a continued run counted only what
// crossed after the restart point.
TEST(Restart, RunWithAnIngestionProbeMatchesUninterruptedRun) {
  TempDir tmp;
  const fs::path scene = tmp.path / "probe.toml", full = tmp.path / "full", part = tmp.path / "part";
  std::ofstream(scene) << R"([run]
end_time = "0.2 ms"
[output]
snapshot_interval = "0.1 ms"
plots = false
[[material]]
name = "water"
density = "1000 kg/m^3"
[material.eos]
type = "gruneisen"
C = "1480 m/s"
[[body]]
name = "slug"
material = "water"
shape = "cylinder"
mass = "0.1 kg"
diameter = "40 mm"
pitch = "5 mm"
position = [0, 0, 0]
direction = [0, 0, -1]
speed = "200 m/s"
[[probe]]
name = "core_inlet"
point = [0, 0, -0.01]
normal = [0, 0, -1]
splitter_radius = "12 mm"
outer_radius = "50 mm"
voxel_size = "2 mm"
)";
  ASSERT_EQ(run({scene.string(), "--out", full.string(), "--set", "run.end_time=0.0004", "--threads", "2", "--quiet"}),
            0);
  ASSERT_EQ(run({scene.string(), "--out", part.string(), "--threads", "2", "--quiet"}), 0);
  ASSERT_TRUE(fs::exists(part / "restart.h5"));
  const json cut = summary(part)["ingestion_probes"]["core_inlet"];
  ASSERT_GT(cut["core_kg"].get<double>(), 0.0) << "the slug had started to cross at the restart point";
  ASSERT_EQ(run({"--restart", part.string(), "--set", "run.end_time=0.0004", "--threads", "2", "--quiet"}), 0);
  expect_same_run(full, part);
  const json a = summary(full)["ingestion_probes"]["core_inlet"], b = summary(part)["ingestion_probes"]["core_inlet"];
  EXPECT_GT(a["core_kg"].get<double>(), cut["core_kg"].get<double>()) << "more crossed after the restart point";
  for (const char* key : {"core_kg", "bypass_kg", "outside_kg"})
    EXPECT_EQ(a[key].get<double>(), b[key].get<double>()) << key;
  EXPECT_EQ(lines_of(full / "core_inlet_ingestion.csv"), lines_of(part / "core_inlet_ingestion.csv"));
}
