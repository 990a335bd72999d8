// `foisph converge`: run a scene at each pitch of a sweep (reusing finished
// runs), then tabulate accuracy against cost.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "tools/command_line/command_line.h"
#include "tools/verify/commands.h"
#include "tools/verify/convergence.h"
#include "tools/verify/convergence_report.h"
#include "tools/verify/filter.h"
#include "tools/verify/history_csv.h"
#include "tools/verify/run_process.h"
#include "tools/verify/simpson.h"
#include "tools/verify/summary_json.h"

namespace foisph::verify {
namespace {

namespace fs = std::filesystem;

constexpr const char* converge_usage =
    "usage: foisph converge SCENE --set-sweep body.<name>.pitch=V1,V2,... [--set key=value]...\n"
    "                       [--out DIR] [--threads N] [--cutoff HZ] [--column force_N] [--production V]\n"
    "  runs `foisph run SCENE --set body.<name>.pitch=V ... --out DIR/run_V` for each V\n"
    "  (skipping runs whose summary.json says \"status\": \"ok\", whatever --set they had:\n"
    "  use a new DIR after changing the other settings), then writes\n"
    "  DIR/convergence.csv, DIR/convergence.md and, with matplotlib, DIR/convergence.png.\n"
    "  --cutoff: filter each history at HZ before reading its peak (default: summary's peak).\n"
    "  --production: the sweep value to mark as the production pitch.\n"
    "  exit codes: 0 ok, 2 bad input, 3 a run failed.\n";

// The sweep value as a directory name: keep it readable, drop anything odd.
std::string run_name(const std::string& value) {
  std::string s = "run_";
  for (char c : value) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') ? c : '_';
  return s;
}

struct Sweep {
  std::string key;
  std::vector<std::string> labels;
  std::vector<double> values;
};

Sweep parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw cli::UsageError("--set-sweep: expected body.<name>.pitch=V1,V2,..., got '" + text + "'");
  Sweep s;
  s.key = text.substr(0, eq);
  const std::string suffix = ".pitch";
  if (s.key.size() <= suffix.size() || s.key.compare(s.key.size() - suffix.size(), suffix.size(), suffix) != 0)
    throw cli::UsageError("--set-sweep: key '" + s.key +
                          "' must be a particle pitch (body.<name>.pitch): refinement ratios come from it");
  for (const auto& item : cli::split_list(text.substr(eq + 1))) {
    const double v = cli::parse_number(item, "--set-sweep value");
    if (!(v > 0.0)) throw cli::UsageError("--set-sweep: pitch '" + item + "' must be positive (m)");
    for (double w : s.values)
      if (std::abs(w - v) <= 1e-12 * v) throw cli::UsageError("--set-sweep: pitch '" + item + "' given twice");
    s.labels.push_back(item);
    s.values.push_back(v);
  }
  if (s.values.size() < 2) throw cli::UsageError("--set-sweep: need at least two pitches (three for a GCI)");
  return s;
}

struct Options {
  fs::path scene, out;
  std::optional<std::string> sweep_text;
  Sweep sweep;
  std::vector<std::string> sets;
  std::optional<long> threads;
  std::optional<double> cutoff;
  std::string column = "force_N";
  std::optional<std::string> production_text;
  std::optional<std::size_t> production;  // index into sweep values
};

// The checks of the words CLI11 has bound: the scene exists, the sweep and
// the --set values are well formed, --production is a sweep value.
void complete_options(Options& o) {
  if (o.scene.empty()) throw cli::UsageError("need exactly one SCENE file (got 0)");
  if (!fs::is_regular_file(o.scene)) throw cli::UsageError("SCENE: no such file '" + o.scene.string() + "'");
  if (!o.sweep_text) throw cli::UsageError("--set-sweep body.<name>.pitch=V1,V2,... is required");
  o.sweep = parse_sweep(*o.sweep_text);
  for (const auto& s : o.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw cli::UsageError("--set: expected key=value, got '" + s + "'");
    if (s.substr(0, eq) == o.sweep.key) throw cli::UsageError("--set: '" + o.sweep.key + "' is the swept key");
  }
  if (o.out.empty()) o.out = "convergence_" + o.scene.stem().string();
  if (o.production_text) {
    const double v = cli::parse_number(*o.production_text, "--production");
    for (std::size_t i = 0; i < o.sweep.values.size(); ++i)
      if (std::abs(o.sweep.values[i] - v) <= 1e-9 * v) o.production = i;
    if (!o.production) {
      std::string allowed;
      for (const auto& l : o.sweep.labels) allowed += (allowed.empty() ? "" : ", ") + l;
      throw cli::UsageError("--production: '" + *o.production_text + "' is not a sweep value (allowed: " + allowed +
                            ")");
    }
  }
}

// Summary and history of one finished run → a sweep row. Throws UsageError
// when --column names no column of the history.
SweepRun load_run(const Options& o, std::size_t i, const fs::path& dir) {
  const RunSummary s = read_summary(dir / "summary.json");
  SweepRun r;
  r.label = o.sweep.labels[i];
  r.pitch = o.sweep.values[i];
  r.particles = s.particles;
  r.steps = s.steps;
  r.wall_s = s.wall_s;
  r.ns_per_particle_step = s.ns_per_particle_step;
  r.peak_force = s.peak_force_filtered_N.value_or(s.peak_force_N);
  r.impulse = s.impulse_Ns;

  const fs::path history = dir / "history.csv";
  if (!fs::is_regular_file(history)) {
    std::cerr << "foisph converge: " << history.string() << " missing; peak and impulse from summary.json\n";
    return r;
  }
  const CsvTable t = read_csv(history);
  if (!t.has(o.column)) {
    std::string names;
    for (const auto& n : t.names()) names += (names.empty() ? "" : ", ") + n;
    throw cli::UsageError("--column: no column '" + o.column + "' in " + history.string() + " (columns: " + names +
                          ")");
  }
  const auto& time = t.has("time_s") ? t.column("time_s") : t.first();
  const auto& force = t.column(o.column);
  if (time.size() < 4) return r;
  r.impulse = integrate_simpson(time, force);
  if (o.cutoff) {
    const UniformSeries f = low_pass_filter(time, force, *o.cutoff);
    r.peak_force = f.values[index_of_peak(f.values)];
    r.time = f.times();
    r.force = f.values;
  } else {
    r.time = time;
    r.force = force;
  }
  return r;
}

int run_converge(Options& o, const std::string& foisph_exe) {
  complete_options(o);
  if (foisph_exe.empty()) throw cli::UsageError("path of the foisph executable is empty");
  try {
    fs::create_directories(o.out);
  } catch (const fs::filesystem_error& e) {
    std::cerr << "foisph converge: --out: " << e.what() << '\n';
    return 2;
  }

  // Coarse first: the cheap runs give a first table soonest.
  std::vector<std::size_t> order(o.sweep.values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return o.sweep.values[a] > o.sweep.values[b]; });

  std::vector<std::string> failed;
  std::vector<std::size_t> done;
  for (std::size_t n = 0; n < order.size(); ++n) {
    const std::size_t i = order[n];
    const std::string& label = o.sweep.labels[i];
    const fs::path dir = o.out / run_name(label);
    std::printf("[%zu/%zu] %s=%s: ", n + 1, order.size(), o.sweep.key.c_str(), label.c_str());
    if (summary_is_ok(dir / "summary.json")) {
      std::printf("finished run found in %s, reused\n", dir.string().c_str());
      done.push_back(i);
      continue;
    }
    std::vector<std::string> argv{foisph_exe, "run", o.scene.string(), "--set", o.sweep.key + "=" + label};
    for (const auto& s : o.sets) {
      argv.push_back("--set");
      argv.push_back(s);
    }
    argv.push_back("--out");
    argv.push_back(dir.string());
    if (o.threads) {
      argv.push_back("--threads");
      argv.push_back(std::to_string(*o.threads));
    }
    const fs::path log = o.out / (run_name(label) + ".log");
    std::printf("running (log: %s)\n", log.string().c_str());
    std::fflush(stdout);
    const int rc = run_process(argv, log);
    if (rc != 0 || !summary_is_ok(dir / "summary.json")) {
      std::fprintf(stderr, "foisph converge: run %s=%s failed (exit %d, see %s)\n", o.sweep.key.c_str(), label.c_str(),
                   rc, log.string().c_str());
      failed.push_back(label);
      continue;
    }
    done.push_back(i);
  }

  ReportInfo info;
  info.scene = o.scene.string();
  info.sweep_key = o.sweep.key;
  info.column = o.column;
  info.cutoff_hz = o.cutoff;
  SweepTable table;
  try {
    std::vector<SweepRun> runs;
    for (std::size_t i : done) runs.push_back(load_run(o, i, o.out / run_name(o.sweep.labels[i])));
    table = analyse_sweep(std::move(runs));
  } catch (const cli::UsageError&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "foisph converge: reading the runs: " << e.what() << '\n';
    return 3;
  }
  if (o.production)
    for (std::size_t r = 0; r < table.runs.size(); ++r)
      if (table.runs[r].label == o.sweep.labels[*o.production]) info.production_row = r;

  if (!table.runs.empty()) {
    try {
      write_convergence_csv(table, info, o.out / "convergence.csv");
      const std::string md = convergence_markdown(table, info);
      std::ofstream(o.out / "convergence.md") << md;
      std::cout << '\n' << md;
    } catch (const std::exception& e) {
      std::cerr << "foisph converge: " << e.what() << '\n';
      return 3;
    }
    if (have_matplotlib()) {
      const int rc = run_plot_script(FOISPH_PLOT_CONVERGENCE_SCRIPT, o.out);
      if (rc == 0)
        std::printf("wrote %s\n", (o.out / "convergence.png").string().c_str());
      else
        std::fprintf(stderr, "foisph converge: plotting failed (see %s)\n", (o.out / "plot.log").string().c_str());
    } else {
      std::printf("python3 with matplotlib not found: no convergence.png\n");
    }
    std::printf("wrote %s and %s\n", (o.out / "convergence.csv").string().c_str(),
                (o.out / "convergence.md").string().c_str());
  }
  if (!failed.empty()) {
    std::string list;
    for (const auto& l : failed) list += (list.empty() ? "" : ", ") + l;
    std::fprintf(stderr, "foisph converge: %zu run(s) failed: %s\n", failed.size(), list.c_str());
    return 3;
  }
  return 0;
}

}  // namespace

void add_converge_command(cli::CommandLine& line, std::string foisph_exe) {
  auto o = std::make_shared<Options>();
  CLI::App& app =
      line.add_command("converge", converge_usage, [o, foisph_exe] { return run_converge(*o, foisph_exe); });
  app.add_option("SCENE", o->scene);
  app.add_option("--set-sweep", o->sweep_text);
  app.add_option("--set", o->sets)->allow_extra_args(false);
  app.add_option("--out", o->out);
  cli::whole_number(app.add_option("--threads", o->threads), 1, 1024);
  cli::positive_number(app.add_option("--cutoff", o->cutoff), "a frequency in Hz");
  app.add_option("--column", o->column);
  app.add_option("--production", o->production_text);
}

int converge_command(const std::vector<std::string>& args, const std::string& foisph_exe) {
  cli::CommandLine line;
  add_converge_command(line, foisph_exe);
  return line.run_command("converge", args);
}

}  // namespace foisph::verify
