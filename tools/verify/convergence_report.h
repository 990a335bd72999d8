#pragma once
// Text output of the verification arithmetic: GCI tables, convergence.csv
// and convergence.md.
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tools/verify/convergence.h"
#include "tools/verify/gci.h"

namespace foisph::verify {

/// One GCI evaluation to print: a label for the triple, its ratios, the
/// result or why there is none.
struct GciRow {
  std::string label;
  double r21 = 0.0, r32 = 0.0;
  std::optional<GciResult> result;
  std::string error;
};

/// Fixed-width table: r21, r32, p, s, φ_ext21, e_a21/32, e_ext21, GCI21/32 (%), ratio.
void print_gci_table(std::ostream& out, const std::vector<GciRow>& rows);

struct ReportInfo {
  std::string scene;
  std::string sweep_key;  ///< e.g. body.bird.pitch
  std::string column;     ///< history column, e.g. force_N
  std::optional<double> cutoff_hz;
  std::optional<std::size_t> production_row;  ///< index into SweepTable::runs
};

/// One row per run (coarse → fine): pitch_m, particles, steps, wall_s,
/// ns_per_particle_step, peak_force_N, impulse_Ns, l2_to_finer_N, then the
/// GCI of the triple ending at that run (p, gci21_pct, gci32_pct,
/// asymptotic_ratio; nan where none) and production (0/1). %.17g.
void write_convergence_csv(const SweepTable& table, const ReportInfo& info, const std::filesystem::path& path);

/// Markdown: the run table, the GCI per triple, the cost law.
std::string convergence_markdown(const SweepTable& table, const ReportInfo& info);

}  // namespace foisph::verify
