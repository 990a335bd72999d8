// `foisph filter`: low-pass one column of a history and write its spectrum.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "tools/command_line/command_line.h"
#include "tools/verify/commands.h"
#include "tools/verify/filter.h"
#include "tools/verify/history_csv.h"

namespace foisph::verify {
namespace {

// The sample limit as the messages state it: "2^22 = 4194304".
std::string sample_limit_text() {
  return "2^" + std::to_string(std::countr_zero(kMaxUniformSamples)) + " = " + std::to_string(kMaxUniformSamples);
}

std::string filter_usage() {
  return "usage: foisph filter HISTORY.csv --column force_N --cutoff HZ [--out PREFIX] [--dt S]\n"
         "  writes PREFIX_filtered.csv (time_s, raw, filtered; uniform step) and\n"
         "  PREFIX_spectrum.csv (frequency_Hz, amplitude) of the raw signal;\n"
         "  PREFIX defaults to the history path without .csv. --dt: resampling step\n"
         "  (default: median step of the history); it must resolve the cut-off\n"
         "  (dt < 1/(2 HZ)), give at least 4 samples over the history and at most\n"
         "  " +
         sample_limit_text() + " with the filter's padding.\n";
}

struct Options {
  std::filesystem::path history;
  std::string column = "force_N";
  std::optional<double> cutoff, dt;
  std::optional<std::string> out;
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The uniform step `dt` (given with --dt, or the history's median step) must
// make sense for this record and cut-off: resolve the cut-off (Nyquist),
// give the filter enough samples, and keep the transform within its limit.
void check_resampling(std::span<const double> time, double dt, bool dt_given, double cutoff) {
  const std::string step = dt_given ? "--dt " + number(dt) : "the history's median step " + number(dt) + " s";
  if (!(2.0 * cutoff * dt < 1.0))
    throw cli::UsageError(step + ": must be < " + number(0.5 / cutoff) + " s, half the period of the cut-off " +
                          number(cutoff) + " Hz (the resampled series must resolve it: Nyquist)" +
                          (dt_given ? "" : "; give a finer --dt or a lower --cutoff"));
  const double span = time.back() - time.front();
  const double samples = uniform_sample_count(span, dt);
  if (samples < 4.0)
    throw cli::UsageError(step + ": the history spans " + number(span) + " s, which gives " + number(samples) +
                          " sample(s) at this step; the filter needs at least 4 (dt <= " + number(span / 3.0) + " s)");
  const double transform = low_pass_transform_size(span, dt, cutoff);
  const double limit = static_cast<double>(kMaxUniformSamples);
  if (transform > limit) {
    // Record (span/dt) and pad (as long again, at least 8 cut-off periods): the smallest step within the limit.
    const double dt_min = (span + std::max(span, 8.0 / cutoff)) / limit;
    throw cli::UsageError(step + ": resampling the " + number(span) + " s history needs about " + number(transform) +
                          " samples with the filter's padding, more than the limit " + sample_limit_text() +
                          "; use dt >= " + number(dt_min) + " s");
  }
}

void write_line(std::ofstream& out, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", a, b);
  out << buf;
}

int run_filter(const Options& o) {
  if (o.history.empty()) throw cli::UsageError("need exactly one history file (got 0)");
  if (!o.cutoff) throw cli::UsageError("--cutoff HZ is required (e.g. 10e3 for a bird, 25.6e3 for ice)");
  const double cutoff = *o.cutoff;
  const double dt = o.dt.value_or(0.0);
  const std::string& column = o.column;
  const std::filesystem::path& history = o.history;

  CsvTable t;
  try {
    t = read_csv(history);
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(std::string("HISTORY: ") + e.what());
  }
  if (!t.has(column)) {
    std::string names;
    for (const auto& n : t.names()) names += (names.empty() ? "" : ", ") + n;
    throw cli::UsageError("--column: no column '" + column + "' in " + history.string() + " (columns: " + names + ")");
  }
  const auto& time = t.has("time_s") ? t.column("time_s") : t.first();
  const auto& raw = t.column(column);

  UniformSeries filtered, resampled;
  Spectrum spectrum;
  try {
    check_history(time, raw, 4, "low_pass_filter");
    check_resampling(time, o.dt ? dt : median_step(time), o.dt.has_value(), cutoff);
    filtered = low_pass_filter(time, raw, cutoff, {.dt = dt});
    resampled = resample_uniform(time, raw, dt);
    spectrum = amplitude_spectrum(time, raw, {.dt = dt});
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(history.string() + ": " + e.what());
  }

  const std::filesystem::path prefix = o.out ? std::filesystem::path(*o.out) : history.parent_path() / history.stem();
  const std::filesystem::path out_filtered = prefix.string() + "_filtered.csv";
  const std::filesystem::path out_spectrum = prefix.string() + "_spectrum.csv";
  {
    std::ofstream out(out_filtered);
    if (!out) throw cli::UsageError("--out: cannot write " + out_filtered.string());
    out << "time_s," << column << "_raw," << column << "_filtered\n";
    char buf[128];
    for (std::size_t i = 0; i < filtered.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g\n", filtered.time(i), resampled.values[i], filtered.values[i]);
      out << buf;
    }
  }
  {
    std::ofstream out(out_spectrum);
    if (!out) throw cli::UsageError("--out: cannot write " + out_spectrum.string());
    out << "frequency_Hz,amplitude\n";
    for (std::size_t k = 0; k < spectrum.frequency_hz.size(); ++k)
      write_line(out, spectrum.frequency_hz[k], spectrum.amplitude[k]);
  }

  const std::size_t i_raw = index_of_peak(raw), i_f = index_of_peak(filtered.values);
  std::printf("%s: %zu samples, resampled to %zu at dt = %.6g s; cut-off %.6g Hz\n", history.string().c_str(),
              raw.size(), filtered.size(), filtered.dt, cutoff);
  std::printf("peak %s raw      %.6g at t = %.6g s\n", column.c_str(), raw[i_raw], time[i_raw]);
  std::printf("peak %s filtered %.6g at t = %.6g s\n", column.c_str(), filtered.values[i_f], filtered.time(i_f));
  std::printf("dominant frequencies (raw signal):\n");
  for (const auto& p : dominant_frequencies(spectrum, 5))
    std::printf("  %12.6g Hz  amplitude %.6g\n", p.frequency_hz, p.amplitude);
  std::printf("wrote %s and %s\n", out_filtered.string().c_str(), out_spectrum.string().c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace

void add_filter_command(cli::CommandLine& line) {
  auto o = std::make_shared<Options>();
  CLI::App& app = line.add_command("filter", filter_usage(), [o] { return run_filter(*o); });
  app.add_option("HISTORY", o->history);
  app.add_option("--column", o->column);
  cli::positive_number(app.add_option("--cutoff", o->cutoff), "a frequency in Hz");
  app.add_option("--out", o->out);
  cli::positive_number(app.add_option("--dt", o->dt), "a time step in s");
}

int filter_command(const std::vector<std::string>& args) {
  cli::CommandLine line;
  add_filter_command(line);
  return line.run_command("filter", args);
}

}  // namespace foisph::verify
