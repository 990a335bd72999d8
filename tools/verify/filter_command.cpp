// `foisph filter`: low-pass one column of a history and write its spectrum.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "tools/verify/args.h"
#include "tools/verify/commands.h"
#include "tools/verify/filter.h"
#include "tools/verify/history_csv.h"

namespace foisph::verify {
namespace {

constexpr const char* filter_usage =
    "usage: foisph filter HISTORY.csv --column force_N --cutoff HZ [--out PREFIX] [--dt S]\n"
    "  writes PREFIX_filtered.csv (time_s, raw, filtered; uniform step) and\n"
    "  PREFIX_spectrum.csv (frequency_Hz, amplitude) of the raw signal;\n"
    "  PREFIX defaults to the history path without .csv. --dt: resampling step\n"
    "  (default: median step of the history).\n";

void write_line(std::ofstream& out, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", a, b);
  out << buf;
}

}  // namespace

int filter_command(const std::vector<std::string>& args) {
  try {
    const cli::Args a = cli::parse_args(args, "filter", {{"column"}, {"cutoff"}, {"out"}, {"dt"}, {"help", false}});
    if (a.has("help")) {
      std::cout << filter_usage;
      return 0;
    }
    if (a.positional.size() != 1)
      throw cli::UsageError("need exactly one history file (got " + std::to_string(a.positional.size()) + ")");
    if (!a.has("cutoff")) throw cli::UsageError("--cutoff HZ is required (e.g. 10e3 for a bird, 25.6e3 for ice)");
    const double cutoff = cli::parse_number(*a.get("cutoff"), "--cutoff");
    if (!(cutoff > 0.0)) throw cli::UsageError("--cutoff: must be a positive frequency in Hz");
    const double dt = a.has("dt") ? cli::parse_number(*a.get("dt"), "--dt") : 0.0;
    if (a.has("dt") && !(dt > 0.0)) throw cli::UsageError("--dt: must be a positive time step in s");
    const std::string column = a.get("column").value_or("force_N");
    const std::filesystem::path history = a.positional.front();

    CsvTable t;
    try {
      t = read_csv(history);
    } catch (const std::runtime_error& e) {
      throw cli::UsageError(std::string("HISTORY: ") + e.what());
    }
    if (!t.has(column)) {
      std::string names;
      for (const auto& n : t.names()) names += (names.empty() ? "" : ", ") + n;
      throw cli::UsageError("--column: no column '" + column + "' in " + history.string() + " (columns: " + names +
                            ")");
    }
    const auto& time = t.has("time_s") ? t.column("time_s") : t.first();
    const auto& raw = t.column(column);

    UniformSeries filtered, resampled;
    Spectrum spectrum;
    try {
      filtered = low_pass_filter(time, raw, cutoff, {.dt = dt});
      resampled = resample_uniform(time, raw, dt);
      spectrum = amplitude_spectrum(time, raw, {.dt = dt});
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(history.string() + ": " + e.what());
    }

    std::filesystem::path prefix =
        a.has("out") ? std::filesystem::path(*a.get("out")) : history.parent_path() / history.stem();
    const std::filesystem::path out_filtered = prefix.string() + "_filtered.csv";
    const std::filesystem::path out_spectrum = prefix.string() + "_spectrum.csv";
    {
      std::ofstream out(out_filtered);
      if (!out) throw cli::UsageError("--out: cannot write " + out_filtered.string());
      out << "time_s," << column << "_raw," << column << "_filtered\n";
      char buf[128];
      for (std::size_t i = 0; i < filtered.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g\n", filtered.time(i), resampled.values[i],
                      filtered.values[i]);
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
  } catch (const cli::UsageError& e) {
    std::cerr << "foisph filter: " << e.what() << '\n' << filter_usage;
    return 2;
  }
}

}  // namespace foisph::verify
