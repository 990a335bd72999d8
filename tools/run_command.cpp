#include "tools/run_command.h"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cases/output_error.h"
#include "cases/restart_file.h"
#include "cases/run_directory.h"
#include "cases/run_estimate.h"
#include "cases/run_guard.h"
#include "cases/run_output.h"
#include "cases/scene_loader.h"
#include "cases/simulation.h"
#include "tools/command_line/command_line.h"
#ifdef FOISPH_HAVE_VERIFY
#include "tools/verify/filter.h"
#endif

namespace foisph::tools {

namespace {

struct RunOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string out;
  std::string restart;  ///< run directory to continue
  int threads = 0;
  bool quiet = false;
  bool force_new = false;   ///< clear a directory that holds another scene's restart
  double max_memory = 0.0;  ///< bytes a run may take; 0: the machine's available memory
};

constexpr const char* run_usage =
    "usage: foisph run SCENE [--set key=value]... [--out DIR] [--threads N] [--quiet] [--force-new]"
    " [--max-memory BYTES]\n"
    "       foisph run --restart RUNDIR [--set key=value]... [--threads N] [--quiet] [--max-memory BYTES]\n"
    "  runs a scene file; DIR (default runs/<run.name>) gets summary.json, history.csv,\n"
    "  particles.h5/.xdmf and force.png\n"
    "  --set key=value   overrides a scene key (foisph help scene lists them); repeatable\n"
    "  --out DIR         the run directory\n"
    "  --restart RUNDIR  continues the run in RUNDIR from its restart.h5 (its scene and\n"
    "                    overrides, then the --set given now, e.g. a later run.end_time)\n"
    "  --threads N       OpenMP threads, a whole number in [1, 1024] (default: OpenMP's)\n"
    "  --quiet           no progress lines and no summary table\n"
    "  --force-new       start afresh in a DIR whose restart.h5 belongs to another scene\n"
    "                    (removes that restart.h5 and summary.json)\n"
    "  --max-memory BYTES\n"
    "                    bytes the run may take, > 0, with an optional suffix K, M, G or T\n"
    "                    (powers of 1024, e.g. 8G; default: the machine's available memory);\n"
    "                    a scene estimated to need more is refused before it starts\n"
    "  exit codes: 0 ok, 2 bad input (also a busy or read-only DIR, or one holding another\n"
    "  run), 3 run aborted by a guard or interrupted (SIGINT, SIGTERM, SIGHUP), 4 output failed\n";

/// What the parser cannot check alone; throws std::invalid_argument.
void check_options(const RunOptions& o) {
  if (o.scene.empty() && o.restart.empty()) throw std::invalid_argument("no scene file given");
  if (!o.scene.empty() && !o.restart.empty())
    throw std::invalid_argument("give either a scene or --restart RUNDIR (the run knows its scene)");
}

/// Progress bar on stderr (step, simulated time, dt, ETA), shown once a
/// run has taken 2 s; redrawn in place on a terminal, every 10% otherwise.
class ProgressBar {
 public:
  ProgressBar(double end_time, bool quiet) : end_(end_time), start_(clock::now()), tty_(isatty(2)), quiet_(quiet) {}
  void update(const cases::Simulation& sim) {
    if (quiet_) return;
    const double elapsed = seconds_since(start_);
    if (elapsed < 2.0) return;
    const double fraction = std::min(1.0, sim.time() / end_);
    if (tty_) {
      if (seconds_since(last_) < 0.25) return;
    } else if (fraction < next_fraction_) {
      return;
    }
    last_ = clock::now();
    next_fraction_ = std::floor(fraction * 10.0 + 1.0) / 10.0;
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "%s[%.*s%*s] %5.1f%%  step %llu  t = %.4g s  dt = %.3g s  ETA %.0f s%s", tty_ ? "\r" : "",
                 filled, "##############################", width - filled, "", 100.0 * fraction,
                 static_cast<unsigned long long>(sim.steps()), sim.time(), sim.dt(), eta, tty_ ? "   " : "\n");
    shown_ = true;
  }
  void done() {
    if (shown_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  static double seconds_since(clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); }
  double end_;
  clock::time_point start_, last_{};
  bool tty_;
  bool quiet_;
  bool shown_ = false;
  double next_fraction_ = 0.0;
};

void print_summary(const nlohmann::json& s) {
  auto num = [&](const char* key) { return s.contains(key) ? s[key].get<double>() : 0.0; };
  std::printf("foisph run: %s  [%s]\n", s["name"].get<std::string>().c_str(), s["status"].get<std::string>().c_str());
  if (s.contains("reason")) std::printf("  reason            %s\n", s["reason"].get<std::string>().c_str());
  std::printf("  particles         %zu\n", s["particles"].get<std::size_t>());
  std::printf("  steps             %llu\n", s["steps"].get<unsigned long long>());
  std::printf("  simulated time    %.6g s\n", num("sim_time_s"));
  std::printf("  wall time         %.3f s  (%.1f ns per particle-step)\n", num("wall_s"), num("ns_per_particle_step"));
  std::printf("  peak memory       %.1f MB\n", 1e-6 * num("peak_rss_bytes"));
  std::printf("  mass, momentum    %.6g kg, %.6g N s\n", num("mass_kg"), num("momentum_Ns"));
  // Walls and shell parts together (per-part impulses: summary.json "shells").
  std::printf("  target impulse    %.6g N s  (%.2f%% of momentum)\n", num("impulse_Ns"),
              num("momentum_Ns") > 0 ? 100.0 * num("impulse_Ns") / num("momentum_Ns") : 0.0);
  std::printf("  peak force        %.4g N raw, %.4g N over %.3g us", num("peak_force_N"), num("peak_force_windowed_N"),
              1e6 * num("peak_force_window_s"));
  if (s.contains("peak_force_filtered_N"))
    std::printf(", %.4g N filtered at %.4g Hz", num("peak_force_filtered_N"), num("filter_cutoff_Hz"));
  std::printf("\n");
  if (!s.contains("shells") || num("max_wall_pressure_Pa") > 0.0)
    std::printf("  max wall pressure %.4g Pa (centre disc)\n", num("max_wall_pressure_Pa"));
  std::printf("  particle pressure %.4g Pa (largest)\n", num("max_particle_pressure_Pa"));
  std::printf("  energy error      %.3g (max over the run %.3g)\n", num("energy_error"), num("energy_error_max"));
  std::printf("  stage seconds    ");
  for (const auto& [stage, seconds] : s["stage_seconds"].items())
    if (seconds.get<double>() > 0.0) std::printf(" %s %.3f", stage.c_str(), seconds.get<double>());
  std::printf("\n");
}

// The signal that asked the run to stop (SIGINT, SIGTERM or SIGHUP), 0 while none has.
std::sig_atomic_t volatile g_interrupted = 0;
extern "C" void on_stop_signal(int signal) { g_interrupted = signal; }

// During set-up (particle generation, a blade's preload: minutes for a fan)
// nothing has been written that a stop could leave half done, so a stop
// signal ends the process at once, with exit code 3 (write and _exit are
// async-signal-safe).
extern "C" void on_stop_signal_during_setup(int) {
  constexpr char msg[] = "foisph run: interrupted during set-up; nothing was written\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
  ::_exit(3);
}

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

const char* signal_name(int signal) { return signal == SIGTERM ? "SIGTERM" : signal == SIGHUP ? "SIGHUP" : "SIGINT"; }

/// Refuses to start a new run in a directory whose restart file belongs to
/// another scene (it would be continued by a later --restart, and the new
/// run's outputs mixed with the old); --force-new removes that restart.
void check_fresh_directory(const std::filesystem::path& dir, const cases::SceneIdentity& scene, bool force_new) {
  const std::filesystem::path restart = dir / "restart.h5";
  if (!std::filesystem::exists(restart)) return;
  std::string other;
  try {
    const cases::SceneIdentity saved = cases::read_restart_scene(restart);
    if (saved.hash() == scene.hash()) return;  // the same scene again: the new run replaces it
    other = "another scene (first differing key: " + cases::first_changed_key(saved, scene) + ")";
  } catch (const std::runtime_error& e) {
    other = std::string("an unreadable restart (") + e.what() + ")";
  }
  if (!force_new)
    throw std::invalid_argument(restart.string() + " holds " + other +
                                "; give another --out, continue that run with --restart " + dir.string() +
                                ", or clear it with --force-new");
  std::error_code ec;
  for (const char* name : {"restart.h5", "summary.json"}) std::filesystem::remove(dir / name, ec);
}

/// Refuses a scene whose estimated arrays exceed `limit` bytes (0: the
/// machine's available memory), before any of them is allocated.
void check_memory(const cases::Scene& scene, double limit) {
  const cases::RunEstimate estimate = cases::estimate_run(scene);
  const bool from_machine = !(limit > 0.0);
  if (from_machine) limit = static_cast<double>(cases::available_memory_bytes());
  if (!(limit > 0.0) || estimate.bytes <= limit) return;
  char s[96];
  std::snprintf(s, sizeof s, "%.3g GB", limit / 1e9);
  throw std::invalid_argument(scene.path + ": the run would need " + cases::describe(estimate) + ", more than " + s +
                              (from_machine ? " available on this machine" : " (--max-memory)") +
                              "; use a larger pitch or element_size, or raise --max-memory");
}

/// On --restart only run.end_time and output.* may differ from the run
/// that wrote the restart; throws SceneError naming the first other key.
void check_restart_scene(const std::filesystem::path& restart, const cases::SceneIdentity& saved,
                         const cases::SceneIdentity& now) {
  const std::string key = cases::first_changed_key(saved, now);
  if (key.empty()) return;
  auto shown = [](const cases::SceneIdentity& id, const std::string& k) {
    const auto it = id.entries.find(k);
    return it == id.entries.end() ? std::string("(absent)") : cases::capped(it->second);
  };
  throw cases::SceneError(restart.string() + ": " + key + " = " + shown(now, key) + " differs from the run being " +
                          "continued (" + shown(saved, key) + "); on --restart only run.end_time and output.* may " +
                          "change (the scene file was edited, or --set changes the physics)");
}

}  // namespace

bool run_plot_script(const std::string& script, const std::string& args) {
  if (std::system(FOISPH_PYTHON " -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "foisph: python3 with matplotlib not found; no plot written\n");
    return false;
  }
  const std::string cmd = FOISPH_PYTHON " '" FOISPH_SOURCE_DIR "/tools/" + script + "' " + args + " >/dev/null";
  if (std::system(cmd.c_str()) == 0) return true;
  std::fprintf(stderr, "foisph: tools/%s failed; no plot written\n", script.c_str());
  return false;
}

int scene_help_command() {
  std::cout << cases::scene_reference();
  return 0;
}

int run_command(RunOptions options) {
  std::unique_ptr<cases::Simulation> sim;
  std::unique_ptr<cases::RunDirectoryLock> lock;
  std::unique_ptr<cases::RunOutput> output;
  std::vector<std::string> overrides;
  cases::SceneIdentity identity;
  for (int signal : kStopSignals) std::signal(signal, on_stop_signal_during_setup);
  cases::skip_hdf5_cleanup_at_exit();
  try {
    check_options(options);
    overrides = options.overrides;
    std::optional<cases::RestartData> restart;
    if (!options.restart.empty()) {
      // Locked before anything is read, so a live run cannot change the files under us.
      lock = std::make_unique<cases::RunDirectoryLock>(options.restart);
      restart = cases::read_restart(std::filesystem::path(options.restart) / "restart.h5");
      options.scene = restart->scene_path;
      // The saved overrides first, then any given now (e.g. a later end time).
      overrides.insert(overrides.begin(), restart->overrides.begin(), restart->overrides.end());
      options.out = options.restart;
    }
    const cases::Scene scene = cases::load_scene(options.scene, overrides);
    identity = cases::scene_identity(options.scene, overrides);
    if (restart) check_restart_scene(std::filesystem::path(options.restart) / "restart.h5", restart->scene, identity);
    if (options.out.empty()) options.out = "runs/" + scene.run.name;
    if (!lock) {
      lock = std::make_unique<cases::RunDirectoryLock>(options.out);
      check_fresh_directory(options.out, identity, options.force_new);
    }
    check_memory(scene, options.max_memory);
    // Checks the snapshots a restart continues before anything is written.
    output = std::make_unique<cases::RunOutput>(options.out, restart ? restart->snapshots : 0);
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const bool quiet = options.quiet;
    sim = std::make_unique<cases::Simulation>(scene, [quiet](const std::string& line) {
      if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
    });
    if (restart)
      sim->restore(restart->particles, restart->state, restart->history, restart->neighbour_reference,
                   restart->neighbour_h_max, restart->neighbour_builds, restart->stage_state);
    // From here on a stop is taken at the next step and closes the outputs cleanly.
    for (int signal : kStopSignals) std::signal(signal, on_stop_signal);
  } catch (const cases::SceneError& e) {
    std::fprintf(stderr, "foisph: %s\n", e.what());
    return 2;
  } catch (const cases::OutputFailed& e) {
    std::fprintf(stderr, "foisph run: output failed: %s\n", e.what());
    return 4;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "foisph run: %s\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {  // unreadable restart or snapshot file, busy or read-only directory
    std::fprintf(stderr, "foisph run: %s\n", e.what());
    return 2;
  }

  output->scene_path = std::filesystem::absolute(options.scene).string();
  output->scene_overrides = overrides;
  output->scene_identity = identity;
  const double cutoff = sim->scene().output.filter_cutoff;
  const std::filesystem::path run_dir = output->directory();
  output->summary_hook = [cutoff, run_dir](cases::RunSummary& summary, const cases::Simulation& s) {
    summary.threads = omp_get_max_threads();
#ifdef FOISPH_HAVE_VERIFY
    const cases::History& H = s.history();
    if (cutoff > 0.0 && H.time.size() > 8) {
      verify::UniformSeries filtered;
      try {
        filtered = verify::low_pass_filter(H.time, H.force, cutoff);
      } catch (const std::invalid_argument& e) {  // e.g. a record that would resample to too many samples
        summary.filter_skipped = e.what();
        return;
      }
      double peak = 0.0;
      for (double f : filtered.values) peak = std::max(peak, f);
      summary.peak_force_filtered_N = peak;
      summary.filter_cutoff_Hz = cutoff;
      // The filtered series beside the raw one, for force.png and users.
      if (std::FILE* out = std::fopen((run_dir / "force_filtered.csv").c_str(), "w")) {
        std::fprintf(out, "# zero-phase low-pass of force_N at %.6g Hz\ntime_s,force_filtered_N\n", cutoff);
        for (std::size_t i = 0; i < filtered.size(); ++i)
          std::fprintf(out, "%.17g,%.17g\n", filtered.time(i), filtered.values[i]);
        std::fclose(out);
      }
    }
#else
    (void)s;
    (void)cutoff;
#endif
  };
  ProgressBar progress(sim->scene().run.end_time, options.quiet);
  output->on_step = [&progress](const cases::Simulation& s) {
    progress.update(s);
    if (g_interrupted) throw cases::RunInterrupted(std::string("interrupted by ") + signal_name(g_interrupted));
  };
  int code = 0;
  try {
    sim->run(output.get());
  } catch (const cases::RunAborted& e) {
    std::fprintf(stderr, "\nfoisph run: aborted: %s\n", e.what());
    code = 3;
  } catch (const cases::OutputFailed& e) {
    // The files written before stay complete (temporary files and renames).
    progress.done();
    std::fprintf(stderr, "\nfoisph run: output failed: %s\n", e.what());
    return 4;
  }
  for (int signal : kStopSignals) std::signal(signal, SIG_DFL);
  progress.done();

  std::ifstream in(output->directory() / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  if (!options.quiet) print_summary(summary);
  if (sim->scene().output.plots && !sim->walls().empty())
    run_plot_script("plot_force.py", "'" + output->directory().string() + "'");
  // The energy budget's plot; a plot that fails leaves the run's result as it is.
  if (sim->scene().output.plots) run_plot_script("plot_budget.py", "'" + output->directory().string() + "'");
  std::printf("  output            %s\n", output->directory().c_str());
  return code;
}

void add_run_command(cli::CommandLine& line) {
  auto o = std::make_shared<RunOptions>();
  CLI::App& app = line.add_command("run", run_usage, [o] { return run_command(*o); });
  app.add_option("SCENE", o->scene);
  app.add_option("--set", o->overrides)->allow_extra_args(false);
  app.add_option("--out", o->out);
  app.add_option("--restart", o->restart);
  cli::whole_number(app.add_option("--threads", o->threads), 1, 1024);
  app.add_flag("--quiet", o->quiet);
  app.add_flag("--force-new", o->force_new);
  cli::byte_count(app.add_option("--max-memory", o->max_memory));
}

}  // namespace foisph::tools
