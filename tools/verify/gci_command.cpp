// `foisph gci`: the GCI of three values, or of every consecutive triple of a
// sweep's convergence.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "tools/command_line/command_line.h"
#include "tools/verify/commands.h"
#include "tools/verify/convergence_report.h"
#include "tools/verify/gci.h"
#include "tools/verify/history_csv.h"

namespace foisph::verify {
namespace {

constexpr const char* gci_usage =
    "usage: foisph gci --phi F1,F2,F3 (--r R21,R32 | --n N1,N2,N3 [--dim 3])\n"
    "       foisph gci --csv convergence.csv [--column peak_force_N] [--dim 3]\n"
    "  1 = fine, 3 = coarse. --r: refinement ratios h2/h1, h3/h2 (> 1);\n"
    "  --n: particle counts, r = (N_fine/N_coarse)^(1/dim), dim 2 or 3.\n"
    "  --csv: ratios from the pitch_m column (or from particles with --dim).\n";

struct Options {
  std::optional<std::string> phi, r, n, csv, column;
  std::optional<int> dim;  ///< 2 or 3; absent: 3
};

std::vector<double> three(const std::string& list, const std::string& name) {
  const auto v = cli::parse_numbers(list, name);
  if (v.size() != 3) throw cli::UsageError(name + ": need three comma-separated values (fine,medium,coarse)");
  return v;
}

GciRow evaluate(const std::string& label, const GciInput& in) {
  GciRow row{label, in.r21, in.r32, std::nullopt, {}};
  try {
    row.result = grid_convergence_index(in);
  } catch (const std::invalid_argument& e) {
    row.error = e.what();
  }
  return row;
}

std::vector<GciRow> from_values(const Options& o) {
  if (o.csv || o.column) throw cli::UsageError("--phi cannot be combined with --csv/--column");
  if (o.r.has_value() == o.n.has_value()) throw cli::UsageError("give exactly one of --r R21,R32 or --n N1,N2,N3");
  const auto phi = three(*o.phi, "--phi");
  GciInput in{phi[0], phi[1], phi[2], 0.0, 0.0};
  if (o.r) {
    if (o.dim) throw cli::UsageError("--dim applies to --n only");
    const auto r = cli::parse_numbers(*o.r, "--r");
    if (r.size() != 2) throw cli::UsageError("--r: need two ratios R21,R32");
    for (double x : r)
      if (!(x > 1.0)) throw cli::UsageError("--r: refinement ratios must be > 1 (1 = fine), got " + *o.r);
    in.r21 = r[0];
    in.r32 = r[1];
  } else {
    const auto n = three(*o.n, "--n");
    const int d = o.dim.value_or(3);
    try {
      in.r21 = refinement_ratio_from_counts(n[0], n[1], d);
      in.r32 = refinement_ratio_from_counts(n[1], n[2], d);
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(std::string("--n: ") + e.what() + " (order: N1 fine > N2 > N3 coarse)");
    }
  }
  return {evaluate("1 / 2 / 3", in)};
}

std::vector<GciRow> from_csv(const Options& o) {
  if (o.r || o.n) throw cli::UsageError("--csv cannot be combined with --r/--n");
  const std::string path = *o.csv;
  CsvTable t;
  try {
    t = read_csv(std::filesystem::path(path));
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(std::string("--csv: ") + e.what());
  }
  const std::string column = o.column.value_or("peak_force_N");
  if (!t.has(column)) throw cli::UsageError("--column: no column '" + column + "' in " + path);
  const bool by_pitch = t.has("pitch_m") && !o.dim;
  if (!by_pitch && !t.has("particles"))
    throw cli::UsageError("--csv: " + path + " has neither pitch_m nor particles columns");
  const std::string size_column = by_pitch ? "pitch_m" : "particles";
  const auto& phi = t.column(column);
  const auto& size = t.column(size_column);
  // As for --phi: every value the GCI uses must be a number.
  for (const std::string& name : {column, size_column})
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (!std::isfinite(t.column(name)[i]))
        throw cli::UsageError("--csv: " + path + " data row " + std::to_string(i + 1) + ": " + name + " is " +
                              std::to_string(t.column(name)[i]) + ", not a finite number");
  const int d = o.dim.value_or(3);

  // Coarse → fine: decreasing pitch or increasing particle count.
  std::vector<std::size_t> order(t.rows());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return by_pitch ? size[i] > size[j] : size[i] < size[j]; });
  if (order.size() < 3) throw cli::UsageError("--csv: " + path + " needs at least three rows");
  std::vector<GciRow> rows;
  for (std::size_t k = 0; k + 2 < order.size(); ++k) {
    const std::size_t c = order[k], m = order[k + 1], f = order[k + 2];
    char label[96];
    if (by_pitch)
      std::snprintf(label, sizeof label, "%.4g/%.4g/%.4g mm", size[c] * 1e3, size[m] * 1e3, size[f] * 1e3);
    else
      std::snprintf(label, sizeof label, "N %.0f/%.0f/%.0f", size[c], size[m], size[f]);
    GciInput in{phi[f], phi[m], phi[c], 0.0, 0.0};
    try {
      in.r21 = by_pitch ? refinement_ratio_from_pitches(size[m], size[f])
                        : refinement_ratio_from_counts(size[f], size[m], d);
      in.r32 = by_pitch ? refinement_ratio_from_pitches(size[c], size[m])
                        : refinement_ratio_from_counts(size[m], size[c], d);
    } catch (const std::invalid_argument& e) {
      rows.push_back({label, 0.0, 0.0, std::nullopt, e.what()});
      continue;
    }
    rows.push_back(evaluate(label, in));
  }
  return rows;
}

int run_gci(const Options& o) {
  if (o.phi.has_value() == o.csv.has_value()) throw cli::UsageError("give exactly one of --phi F1,F2,F3 or --csv FILE");
  const std::vector<GciRow> rows = o.phi ? from_values(o) : from_csv(o);
  print_gci_table(std::cout, rows);
  // A single triple that has no GCI is an input problem; a sweep may contain some.
  if (o.phi && !rows.front().result) {
    std::cerr << "foisph gci: " << rows.front().error << '\n';
    return 2;
  }
  return 0;
}

}  // namespace

void add_gci_command(cli::CommandLine& line) {
  auto o = std::make_shared<Options>();
  CLI::App& app = line.add_command("gci", gci_usage, [o] { return run_gci(*o); });
  app.add_option("--phi", o->phi);
  app.add_option("--r", o->r);
  app.add_option("--n", o->n);
  cli::whole_number(app.add_option("--dim", o->dim), 2, 3);
  app.add_option("--csv", o->csv);
  app.add_option("--column", o->column);
}

int gci_command(const std::vector<std::string>& args) {
  cli::CommandLine line;
  add_gci_command(line);
  return line.run_command("gci", args);
}

}  // namespace foisph::verify
