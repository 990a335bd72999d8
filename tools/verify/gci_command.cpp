// `foisph gci`: the GCI of three values, or of every consecutive triple of a
// sweep's convergence.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <stdexcept>

#include "tools/verify/args.h"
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

int dimension(const cli::Args& a) {
  if (!a.has("dim")) return 3;
  const long d = cli::parse_count(*a.get("dim"), "--dim");
  if (d != 2 && d != 3) throw cli::UsageError("--dim: '" + *a.get("dim") + "' (allowed: 2, 3)");
  return static_cast<int>(d);
}

std::vector<double> three(const cli::Args& a, const std::string& name) {
  const auto v = cli::parse_numbers(*a.get(name), "--" + name);
  if (v.size() != 3) throw cli::UsageError("--" + name + ": need three comma-separated values (fine,medium,coarse)");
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

std::vector<GciRow> from_values(const cli::Args& a) {
  if (a.has("csv") || a.has("column")) throw cli::UsageError("--phi cannot be combined with --csv/--column");
  if (a.has("r") == a.has("n")) throw cli::UsageError("give exactly one of --r R21,R32 or --n N1,N2,N3");
  const auto phi = three(a, "phi");
  GciInput in{phi[0], phi[1], phi[2], 0.0, 0.0};
  if (a.has("r")) {
    if (a.has("dim")) throw cli::UsageError("--dim applies to --n only");
    const auto r = cli::parse_numbers(*a.get("r"), "--r");
    if (r.size() != 2) throw cli::UsageError("--r: need two ratios R21,R32");
    for (double x : r)
      if (!(x > 1.0)) throw cli::UsageError("--r: refinement ratios must be > 1 (1 = fine), got " + *a.get("r"));
    in.r21 = r[0];
    in.r32 = r[1];
  } else {
    const auto n = three(a, "n");
    const int d = dimension(a);
    try {
      in.r21 = refinement_ratio_from_counts(n[0], n[1], d);
      in.r32 = refinement_ratio_from_counts(n[1], n[2], d);
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(std::string("--n: ") + e.what() + " (order: N1 fine > N2 > N3 coarse)");
    }
  }
  return {evaluate("1 / 2 / 3", in)};
}

std::vector<GciRow> from_csv(const cli::Args& a) {
  if (a.has("r") || a.has("n")) throw cli::UsageError("--csv cannot be combined with --r/--n");
  const std::string path = *a.get("csv");
  CsvTable t;
  try {
    t = read_csv(std::filesystem::path(path));
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(std::string("--csv: ") + e.what());
  }
  const std::string column = a.get("column").value_or("peak_force_N");
  if (!t.has(column)) throw cli::UsageError("--column: no column '" + column + "' in " + path);
  const bool by_pitch = t.has("pitch_m") && !a.has("dim");
  if (!by_pitch && !t.has("particles"))
    throw cli::UsageError("--csv: " + path + " has neither pitch_m nor particles columns");
  const auto& phi = t.column(column);
  const auto& size = t.column(by_pitch ? "pitch_m" : "particles");
  const int d = dimension(a);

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

}  // namespace

int gci_command(const std::vector<std::string>& args) {
  try {
    const cli::Args a =
        cli::parse_args(args, "gci", {{"phi"}, {"r"}, {"n"}, {"dim"}, {"csv"}, {"column"}, {"help", false}});
    if (a.has("help")) {
      std::cout << gci_usage;
      return 0;
    }
    if (!a.positional.empty()) throw cli::UsageError("unexpected argument '" + a.positional.front() + "'");
    if (a.has("phi") == a.has("csv")) throw cli::UsageError("give exactly one of --phi F1,F2,F3 or --csv FILE");
    const std::vector<GciRow> rows = a.has("phi") ? from_values(a) : from_csv(a);
    print_gci_table(std::cout, rows);
    // A single triple that has no GCI is an input problem; a sweep may contain some.
    if (a.has("phi") && !rows.front().result) {
      std::cerr << "foisph gci: " << rows.front().error << '\n';
      return 2;
    }
    return 0;
  } catch (const cli::UsageError& e) {
    std::cerr << "foisph gci: " << e.what() << '\n' << gci_usage;
    return 2;
  }
}

}  // namespace foisph::verify
