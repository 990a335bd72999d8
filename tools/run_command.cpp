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

#include "cases/restart_file.h"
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
};

constexpr const char* run_usage =
    "usage: foisph run SCENE [--set key=value]... [--out DIR] [--threads N] [--quiet]\n"
    "       foisph run --restart RUNDIR [--set key=value]... [--threads N] [--quiet]\n"
    "  runs a scene file; DIR (default runs/<run.name>) gets summary.json, history.csv,\n"
    "  particles.h5/.xdmf and force.png\n"
    "  --set key=value   overrides a scene key (foisph help scene lists them); repeatable\n"
    "  --out DIR         the run directory\n"
    "  --restart RUNDIR  continues the run in RUNDIR from its restart.h5 (its scene and\n"
    "                    overrides, then the --set given now, e.g. a later run.end_time)\n"
    "  --threads N       OpenMP threads, a whole number in [1, 1024] (default: OpenMP's)\n"
    "  --quiet           no progress lines and no summary table\n"
    "  exit codes: 0 ok, 2 bad input, 3 run aborted by a guard or interrupted\n";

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

std::sig_atomic_t volatile g_interrupted = 0;
extern "C" void on_sigint(int) { g_interrupted = 1; }

}  // namespace

bool run_plot_script(const std::string& script, const std::string& args) {
  if (std::system(FOISPH_PYTHON " -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "foisph: python3 with matplotlib not found; no plot written\n");
    return false;
  }
  const std::string cmd = FOISPH_PYTHON " '" FOISPH_SOURCE_DIR "/tools/" + script + "' " + args + " >/dev/null";
  return std::system(cmd.c_str()) == 0;
}

int scene_help_command() {
  std::cout << cases::scene_reference();
  return 0;
}

int run_command(RunOptions options) {
  std::unique_ptr<cases::Simulation> sim;
  std::size_t resume_snapshots = 0;
  std::vector<std::string> overrides;
  try {
    check_options(options);
    overrides = options.overrides;
    std::optional<cases::RestartData> restart;
    if (!options.restart.empty()) {
      restart = cases::read_restart(std::filesystem::path(options.restart) / "restart.h5");
      options.scene = restart->scene_path;
      // The saved overrides first, then any given now (e.g. a later end time).
      overrides.insert(overrides.begin(), restart->overrides.begin(), restart->overrides.end());
      options.out = options.restart;
    }
    const cases::Scene scene = cases::load_scene(options.scene, overrides);
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const bool quiet = options.quiet;
    sim = std::make_unique<cases::Simulation>(scene, [quiet](const std::string& line) {
      if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
    });
    if (restart) {
      sim->restore(restart->particles, restart->state, restart->history, restart->neighbour_reference,
                   restart->neighbour_h_max, restart->neighbour_builds);
      resume_snapshots = restart->snapshots;
    }
  } catch (const cases::SceneError& e) {
    std::fprintf(stderr, "foisph: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "foisph run: %s\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {  // unreadable restart file
    std::fprintf(stderr, "foisph run: %s\n", e.what());
    return 2;
  }
  if (options.out.empty()) options.out = "runs/" + sim->scene().run.name;

  std::unique_ptr<cases::RunOutput> output;
  try {
    output = std::make_unique<cases::RunOutput>(options.out, resume_snapshots);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "foisph run: %s\n", e.what());
    return 2;
  }
  output->scene_path = std::filesystem::absolute(options.scene).string();
  output->scene_overrides = overrides;
  const double cutoff = sim->scene().output.filter_cutoff;
  const std::filesystem::path run_dir = output->directory();
  output->summary_hook = [cutoff, run_dir](nlohmann::json& summary, const cases::Simulation& s) {
    summary["threads"] = omp_get_max_threads();
#ifdef FOISPH_HAVE_VERIFY
    const cases::History& H = s.history();
    if (cutoff > 0.0 && H.time.size() > 8) {
      const auto filtered = verify::low_pass_filter(H.time, H.force, cutoff);
      double peak = 0.0;
      for (double f : filtered.values) peak = std::max(peak, f);
      summary["peak_force_filtered_N"] = peak;
      summary["filter_cutoff_Hz"] = cutoff;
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
    if (g_interrupted) throw cases::RunInterrupted("interrupted by SIGINT");
  };
  std::signal(SIGINT, on_sigint);
  int code = 0;
  try {
    sim->run(output.get());
  } catch (const cases::RunAborted& e) {
    std::fprintf(stderr, "\nfoisph run: aborted: %s\n", e.what());
    code = 3;
  }
  std::signal(SIGINT, SIG_DFL);
  progress.done();

  std::ifstream in(output->directory() / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  if (!options.quiet) print_summary(summary);
  if (sim->scene().output.plots && !sim->walls().empty())
    run_plot_script("plot_force.py", "'" + output->directory().string() + "'");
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
}

}  // namespace foisph::tools
