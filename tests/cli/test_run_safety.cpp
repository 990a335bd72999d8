// Runs never lose data (`foisph run` as a child process): checked writes,
// a locked run directory, restarts that refuse the wrong state, input and
// memory limits checked before work starts, bounded post-processing.
//
// References: the exit codes of tools/run_command.h (0 ok, 2 bad input,
// 3 aborted or interrupted, 4 output failed); the message formats of
// cases/scene_error.h ("FILE:LINE: key ..."). A restart that matches an
// uninterrupted run is compared by expect_same_run (short_run.h, bit for bit). "Untouched" files
// are compared byte for byte.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pwd.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "short_run.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace foisph::test;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

struct Result {
  int code = -1;
  std::string err;
};

/// A fresh temporary folder per test, removed afterwards.
class RunSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tmp_ = fs::temp_directory_path() / ("foisph_safety_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
    ASSERT_TRUE(fs::exists(FOISPH_EXE)) << FOISPH_EXE << " is not built";
  }
  void TearDown() override {
    chmod_all(tmp_, 0755);
    if (!HasFailure()) fs::remove_all(tmp_);
  }
  static void chmod_all(const fs::path& dir, mode_t mode) {
    std::error_code ec;
    for (auto& e : fs::recursive_directory_iterator(dir, ec))
      if (e.is_directory()) ::chmod(e.path().c_str(), mode);
  }

  /// Starts `foisph run ARGS`; `in_child` runs in the child before exec
  /// (limits, signals, user). stderr goes to a file read by finish().
  pid_t start(std::vector<std::string> args, const std::function<void()>& in_child = {}) {
    args.insert(args.begin(), {FOISPH_EXE, "run"});
    const std::string err = (tmp_ / "stderr.txt").string();
    const pid_t pid = fork();
    if (pid == 0) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen(err.c_str(), "w", stderr);
      setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
      if (in_child) in_child();
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(FOISPH_EXE, argv.data());
      _exit(127);
    }
    return pid;
  }
  Result finish(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = read_file(tmp_ / "stderr.txt");
    return r;
  }
  Result run(std::vector<std::string> args, const std::function<void()>& in_child = {}) {
    return finish(start(std::move(args), in_child));
  }
  Result run_short(const fs::path& out, const std::vector<std::string>& more = {}) {
    return run(with(with({kScene}, kShort), with(more, {"--out", out.string()})));
  }

  /// Every file of a run directory (but the lock file) with its bytes.
  static std::map<std::string, std::string> contents(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != ".lock") files[e.path().filename().string()] = read_file(e.path());
    return files;
  }
  fs::path tmp_;
};

// 1. A full disk (a file-size limit with SIGXFSZ ignored, so write() fails
// with EFBIG as on a full file system): exit 4 naming the file, and the
// restart file from before still continues to the uninterrupted result.
TEST_F(RunSafety, WriteFailureExitsFourAndKeepsTheLastRestart) {
  const fs::path full = tmp_ / "full", part = tmp_ / "part";
  ASSERT_EQ(run_short(full).code, 0);
  ASSERT_EQ(run_short(part, {"--set", "run.end_time=0.00035"}).code, 0);
  const std::uintmax_t limit = fs::file_size(part / "particles.h5") + 4096;  // too small for the next snapshot
  const Result failed =
      run({"--restart", part.string(), "--set", "run.end_time=0.0006", "--threads", "2", "--quiet"}, [limit] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit r{limit, limit};
        setrlimit(RLIMIT_FSIZE, &r);
      });
  ASSERT_EQ(failed.code, 4) << failed.err;
  EXPECT_NE(failed.err.find("output failed"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find(part.string()), std::string::npos) << failed.err;
  // Whichever restart file is there (the earlier one, or a complete later one) continues the run.
  ASSERT_EQ(run({"--restart", part.string(), "--set", "run.end_time=0.0006", "--threads", "2", "--quiet"}).code, 0);
  expect_same_run(full, part);
}

// 2. A second run into a locked directory exits 2 at once naming the holder.
TEST_F(RunSafety, LockedRunDirectoryIsRefusedNamingThePid) {
  const fs::path dir = tmp_ / "run";
  fs::create_directories(dir);
  const int fd = ::open((dir / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);  // held as a running foisph holds it
  const std::string pid = std::to_string(getpid()) + "\n";
  ASSERT_EQ(::write(fd, pid.data(), pid.size()), static_cast<ssize_t>(pid.size()));
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run_short(dir);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ::close(fd);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("PID " + std::to_string(getpid())), std::string::npos) << r.err;
  EXPECT_LT(seconds, 5.0);
  EXPECT_FALSE(fs::exists(dir / "history.csv"));
  // Released: the same command now runs.
  EXPECT_EQ(run_short(dir, {"--set", "run.end_time=0.0001"}).code, 0);
}

// 3. A run directory made read-only: exit 2 naming it, nothing changed.
TEST_F(RunSafety, ReadOnlyRunDirectoryIsRefusedUntouched) {
  const fs::path dir = tmp_ / "run";
  ASSERT_EQ(run_short(dir, {"--set", "run.end_time=0.0002"}).code, 0);
  const auto before = contents(dir);
  ::chmod(tmp_.c_str(), 0755);
  ::chmod(dir.c_str(), 0555);
  // Permissions do not bind root: run as an unprivileged user then.
  const passwd* nobody = getuid() == 0 ? getpwnam("nobody") : nullptr;
  if (getuid() == 0 && !nobody) GTEST_SKIP() << "running as root without a 'nobody' user";
  const Result r = run(with(with({kScene}, kShort), {"--out", dir.string()}), [nobody] {
    if (nobody && (setgid(nobody->pw_gid) != 0 || setuid(nobody->pw_uid) != 0)) _exit(126);
  });
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(dir.string()), std::string::npos) << r.err;
  EXPECT_EQ(contents(dir), before);
}

// 4. Restart validation.
TEST_F(RunSafety, RestartWithAnEditedSceneIsRefusedNamingTheKey) {
  const fs::path scene = tmp_ / "bird.toml", dir = tmp_ / "run";
  fs::copy_file(kScene, scene);
  ASSERT_EQ(run(with(with({scene.string()}, kShort), {"--set", "run.end_time=0.0002", "--out", dir.string()})).code, 0);
  const auto before = contents(dir);
  // A physics --set on restart.
  Result r = run({"--restart", dir.string(), "--set", "body.bird.pitch=0.01", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("body.bird.pitch"), std::string::npos) << r.err;
  // The scene file edited (the plate moved).
  std::string text = read_file(scene);
  const std::string from = "point = [0.0, 0.0, 0.0]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "point = [0.0, 0.0, -0.001]");
  write_file(scene, text);
  r = run({"--restart", dir.string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("wall.plate.point"), std::string::npos) << r.err;
  EXPECT_EQ(contents(dir), before);
  // run.end_time and output.* may change.
  write_file(scene, read_file(kScene));
  EXPECT_EQ(run({"--restart", dir.string(), "--set", "run.end_time=0.0003", "--set", "output.history_every=2",
                 "--threads", "2", "--quiet"})
                .code,
            0);
}

TEST_F(RunSafety, StaleRestartFromAnotherSceneIsRefused) {
  const fs::path dir = tmp_ / "run";
  ASSERT_EQ(run_short(dir, {"--set", "run.end_time=0.0002"}).code, 0);
  const auto before = contents(dir);
  const std::vector<std::string> other = {"--set", "body.bird.speed=150", "--set", "run.end_time=0.0002"};
  const Result r = run_short(dir, other);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--force-new"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("body.bird.speed"), std::string::npos) << r.err;
  EXPECT_EQ(contents(dir), before);
  EXPECT_EQ(run_short(dir, with(other, {"--force-new"})).code, 0);
  EXPECT_EQ(summary(dir)["status"], "ok");
}

TEST_F(RunSafety, TruncatedOrMissingSnapshotOrRestartIsRefusedUntouched) {
  const fs::path dir = tmp_ / "run";
  ASSERT_EQ(run_short(dir, {"--set", "run.end_time=0.00035"}).code, 0);
  const fs::path snapshots = dir / "particles.h5", restart = dir / "restart.h5";
  const std::string whole_snapshots = read_file(snapshots), whole_restart = read_file(restart);
  auto expect_refused = [&](const char* what) {
    const auto before = contents(dir);
    const Result r = run({"--restart", dir.string(), "--set", "run.end_time=0.0006", "--quiet"});
    EXPECT_EQ(r.code, 2) << what << ": " << r.err;
    EXPECT_NE(r.err.find(dir.string()), std::string::npos) << r.err;
    EXPECT_EQ(contents(dir), before) << what;
  };
  write_file(snapshots, whole_snapshots.substr(0, whole_snapshots.size() / 2));
  expect_refused("truncated particles.h5");
  fs::remove(snapshots);
  expect_refused("missing particles.h5");
  write_file(snapshots, whole_snapshots);
  write_file(restart, whole_restart.substr(0, whole_restart.size() / 2));
  expect_refused("truncated restart.h5");
  // One flipped byte in an array: the checksum catches it.
  std::string damaged = whole_restart;
  damaged[damaged.size() / 2] ^= 0x5a;
  write_file(restart, damaged);
  expect_refused("damaged restart.h5");
}

// 5. SIGTERM and SIGHUP stop a run as SIGINT does.
TEST_F(RunSafety, SigtermAndSighupInterruptRestartably) {
  for (const int signal : {SIGTERM, SIGHUP}) {
    const fs::path dir = tmp_ / ("cut_" + std::to_string(signal));
    const pid_t pid = start(with(with({kScene}, kShort), {"--set", "run.end_time=0.004", "--out", dir.string()}));
    for (int i = 0; i < 6000 && !fs::exists(dir / "restart.h5"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(pid, signal);
    const Result r = finish(pid);
    ASSERT_EQ(r.code, 3) << "signal " << signal << ": " << r.err;
    const json s = summary(dir);
    EXPECT_EQ(s["status"], "interrupted");
    EXPECT_NE(s["reason"].get<std::string>().find(signal == SIGTERM ? "SIGTERM" : "SIGHUP"), std::string::npos);
    EXPECT_EQ(run({"--restart", dir.string(), "--set", "run.end_time=0.0006", "--threads", "2", "--quiet"}).code, 0);
  }
}

// 12. A stop signal during set-up is honoured at once: the fan scene's
// blade preload takes minutes; SIGINT after 1 s ends the run within 2 s
// with exit 3, and no summary claims anything.
TEST_F(RunSafety, SigintDuringSetUpStopsAtOnce) {
  const fs::path dir = tmp_ / "setup";
  const std::string fan = std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/fan_bird.toml";
  const pid_t pid = start({fan, "--out", dir.string(), "--threads", "1", "--quiet"});
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, SIGINT);
  const Result r = finish(pid);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_LT(seconds, 2.0);
  EXPECT_NE(r.err.find("interrupted during set-up"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
}

// 6. Names and input limits.
TEST_F(RunSafety, RunNamesThatLeaveRunsAreRefused) {
  for (const std::string name : {".", "..", "a/b"}) {
    const Result r = run({kScene, "--set", "run.name=\"" + name + "\"", "--quiet"});
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find("run.name"), std::string::npos) << r.err;
  }
  // A 1 MB name in the file: refused by length, the message stays short.
  std::string text = read_file(kScene);
  text.replace(text.find("[run]"), 5, "[run]\nname = \"" + std::string(1 << 20, 'x') + "\"");
  write_file(tmp_ / "long.toml", text);
  const Result r = run({(tmp_ / "long.toml").string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("long.toml:"), std::string::npos) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("at most 128"), std::string::npos) << r.err.substr(0, 500);
  EXPECT_LT(r.err.size(), 1000u);
}

TEST_F(RunSafety, HugeValuesAreCutInMessages) {
  // A 5-million-element array where a vector of 3 is expected.
  std::string text = read_file(kScene);
  std::string big = "[0.0";
  for (int i = 0; i < 5000000; ++i) big += ",0";
  big += "]";
  const std::string from = "position = [0.0, 0.0, 0.008]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "position = " + big);
  write_file(tmp_ / "big.toml", text);
  const Result r = run({(tmp_ / "big.toml").string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("body.bird.position"), std::string::npos) << r.err.substr(0, 500);
  EXPECT_LT(r.err.size(), 1000u);
}

TEST_F(RunSafety, OversizedOrDeeplyNestedScenesAreRefusedBeforeParsing) {
  // 40,000 levels of dotted header (80 KB): the parser would overflow its stack.
  std::string deep = "[run]\nend_time = 1e-3\n[a";
  for (int i = 0; i < 40000; ++i) deep += ".a";
  deep += "]\n";
  write_file(tmp_ / "deep.toml", deep);
  Result r = run({(tmp_ / "deep.toml").string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("deep.toml:3"), std::string::npos) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("at most 64"), std::string::npos) << r.err.substr(0, 500);
  // Deep inline tables.
  std::string inline_deep = "[run]\nend_time = 1e-3\nx = ";
  for (int i = 0; i < 1000; ++i) inline_deep += "{a=";
  inline_deep += "1" + std::string(1000, '}') + "\n";
  write_file(tmp_ / "inline.toml", inline_deep);
  r = run({(tmp_ / "inline.toml").string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("at most 64"), std::string::npos) << r.err.substr(0, 500);
  // Over 16 MiB.
  write_file(tmp_ / "large.toml", read_file(kScene) + "#" + std::string(17 << 20, 'x') + "\n");
  r = run({(tmp_ / "large.toml").string(), "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("16 MiB"), std::string::npos) << r.err.substr(0, 500);
}

// 7. The size is estimated before allocation.
TEST_F(RunSafety, MicrometrePitchIsRefusedAtOnceWithTheEstimate) {
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run({kScene, "--set", "body.bird.pitch=1e-6", "--out", (tmp_ / "run").string(), "--quiet"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("particles"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 1.0);
  // A limit given on the command line: the 12 mm bird (about 1,600 particles) needs more than 1 MB.
  const Result small = run(with(with({kScene}, kShort), {"--max-memory", "1M", "--out", (tmp_ / "run").string()}));
  EXPECT_EQ(small.code, 2) << small.err;
  EXPECT_NE(small.err.find("--max-memory"), std::string::npos) << small.err;
  EXPECT_FALSE(fs::exists(tmp_ / "run" / "history.csv"));
}

// 8. A body that crosses the wall anywhere, not only at the nose.
TEST_F(RunSafety, BodyWhoseTailCrossesTheWallIsRefused) {
  // The nose stays 8 mm above the plate; tilted 45 degrees, the 0.16 m long bird's tail reaches below it.
  const Result r = run({kScene, "--set", "body.bird.direction=[1, 0, -1]", "--quiet"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("body 'bird' crosses wall 'plate'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bird_plate.toml:"), std::string::npos) << r.err;
}

// 9. A guarded abort is summarised at once: at 3e8 m/s the smoothing-length
// guard trips within some 150 steps and the force history resamples to far
// more samples than the filter accepts.
TEST_F(RunSafety, GuardedAbortWritesItsSummaryQuickly) {
  const fs::path dir = tmp_ / "run";
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run({kScene, "--set", "body.bird.pitch=0.012", "--set", "body.bird.speed=3e8", "--set",
                        "output.plots=false", "--threads", "1", "--quiet", "--out", dir.string()});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_LT(seconds, 10.0);
  const json s = summary(dir);
  EXPECT_EQ(s["status"], "aborted");
  EXPECT_TRUE(s.contains("filter_skipped"));
}

}  // namespace
