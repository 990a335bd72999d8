#include "tools/verify/convergence_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace foisph::verify {
namespace {

std::string format(const char* fmt, double v) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string g17(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string mm(double pitch_m) { return format("%.4g", pitch_m * 1e3); }

}  // namespace

void print_gci_table(std::ostream& out, const std::vector<GciRow>& rows) {
  char line[512];
  std::snprintf(line, sizeof line, "%-18s %8s %8s %8s %3s %14s %9s %9s %9s %9s %9s %9s\n", "triple", "r21", "r32", "p",
                "s", "phi_ext21", "e_a21 %", "e_a32 %", "e_ext21 %", "GCI21 %", "GCI32 %", "ratio");
  out << line;
  for (const auto& r : rows) {
    if (!r.result) {
      std::snprintf(line, sizeof line, "%-18s %8.4f %8.4f  n/a: ", r.label.c_str(), r.r21, r.r32);
      out << line << r.error << '\n';
      continue;
    }
    const GciResult& g = *r.result;
    std::snprintf(line, sizeof line, "%-18s %8.4f %8.4f %8.4f %3d %14.6g %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f\n",
                  r.label.c_str(), r.r21, r.r32, g.p, g.s, g.phi_ext21, 100 * g.e_a21, 100 * g.e_a32, 100 * g.e_ext21,
                  100 * g.gci21, 100 * g.gci32, g.asymptotic_ratio);
    out << line;
  }
  bool oscillatory = false;
  for (const auto& r : rows) oscillatory |= r.result && r.result->s < 0;
  if (oscillatory) out << "s = -1: oscillatory convergence (eps32/eps21 < 0)\n";
  out << "GCI (Celik et al. 2008, Eq. 59-61), safety factor 1.25; 1 = fine, 3 = coarse;"
         " ratio = GCI32/(r21^p GCI21), ~1 in the asymptotic range\n";
}

void write_convergence_csv(const SweepTable& table, const ReportInfo& info, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "pitch_m,particles,steps,wall_s,ns_per_particle_step,peak_force_N,impulse_Ns,l2_to_finer_N,"
         "p,gci21_pct,gci32_pct,asymptotic_ratio,production\n";
  const double nan = std::nan("");
  for (std::size_t i = 0; i < table.runs.size(); ++i) {
    const SweepRun& r = table.runs[i];
    const TripleGci* t = table.triple_ending_at(i);
    const GciResult* g = t && t->result ? &*t->result : nullptr;
    out << g17(r.pitch) << ',' << g17(r.particles) << ',' << g17(r.steps) << ',' << g17(r.wall_s) << ','
        << g17(r.ns_per_particle_step) << ',' << g17(r.peak_force) << ',' << g17(r.impulse) << ','
        << g17(table.l2_to_finer[i]) << ',' << g17(g ? g->p : nan) << ',' << g17(g ? 100 * g->gci21 : nan) << ','
        << g17(g ? 100 * g->gci32 : nan) << ',' << g17(g ? g->asymptotic_ratio : nan) << ','
        << (info.production_row == i ? 1 : 0) << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + path.string());
}

std::string convergence_markdown(const SweepTable& table, const ReportInfo& info) {
  std::ostringstream md;
  md << "# Convergence and cost: `" << info.scene << "`\n\n";
  md << "Sweep of `" << info.sweep_key << "`; force history column `" << info.column << "`; peak force ";
  if (info.cutoff_hz)
    md << "after a zero-phase FFT low-pass at " << format("%.4g", *info.cutoff_hz / 1e3) << " kHz";
  else
    md << "from each run's summary.json (filtered value where recorded)";
  md << "; impulse by Simpson's rule over the raw history; L2 (Eq. 58) to the next finer run"
     << (info.cutoff_hz ? " on the filtered histories" : " on the raw histories")
     << "; p and GCI (Celik et al. 2008) of the peak force for the triple ending at that row.\n\n";

  md << "| pitch mm | particles | steps | wall s | ns / particle-step | peak force N | impulse N·s | L2 to finer N "
        "| p | GCI21 % | GCI32 % |\n";
  md << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < table.runs.size(); ++i) {
    const SweepRun& r = table.runs[i];
    const TripleGci* t = table.triple_ending_at(i);
    const GciResult* g = t && t->result ? &*t->result : nullptr;
    md << "| " << mm(r.pitch) << (info.production_row == i ? " (production)" : "") << " | "
       << format("%.0f", r.particles) << " | " << format("%.0f", r.steps) << " | " << format("%.4g", r.wall_s) << " | "
       << format("%.4g", r.ns_per_particle_step) << " | " << format("%.6g", r.peak_force) << " | "
       << format("%.6g", r.impulse) << " | " << format("%.4g", table.l2_to_finer[i]) << " | "
       << (g ? format("%.3f", g->p) : "–") << " | " << (g ? format("%.3f", 100 * g->gci21) : "–") << " | "
       << (g ? format("%.3f", 100 * g->gci32) : "–") << " |\n";
  }

  if (!table.triples.empty()) {
    md << "\nGCI per triple (1 = fine, 3 = coarse; s = −1 is oscillatory convergence; "
          "ratio = GCI32 / (r21^p GCI21), ≈ 1 in the asymptotic range):\n\n";
    md << "| pitches mm (3 / 2 / 1) | r32 | r21 | p | s | φ_ext21 N | e_a21 % | e_a32 % | e_ext21 % | GCI21 % "
          "| GCI32 % | ratio |\n";
    md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& t : table.triples) {
      md << "| " << mm(table.runs[t.coarse].pitch) << " / " << mm(table.runs[t.medium].pitch) << " / "
         << mm(table.runs[t.fine].pitch) << " | " << format("%.4f", t.r32) << " | " << format("%.4f", t.r21) << " | ";
      if (!t.result) {
        md << "n/a: " << t.error << " | | | | | | | | |\n";
        continue;
      }
      const GciResult& g = *t.result;
      md << format("%.3f", g.p) << " | " << g.s << " | " << format("%.6g", g.phi_ext21) << " | "
         << format("%.3f", 100 * g.e_a21) << " | " << format("%.3f", 100 * g.e_a32) << " | "
         << format("%.3f", 100 * g.e_ext21) << " | " << format("%.3f", 100 * g.gci21) << " | "
         << format("%.3f", 100 * g.gci32) << " | " << format("%.3f", g.asymptotic_ratio) << " |\n";
    }
  }

  md << "\nCost law: ";
  if (table.cost)
    md << "wall time ∝ N^k with **k = " << format("%.3f", table.cost->k) << "** (least squares in log-log over "
       << table.runs.size() << " runs, R² = " << format("%.4f", table.cost->r_squared)
       << "; wall = " << format("%.4g", table.cost->prefactor) << " s · N^k).\n";
  else
    md << "not fitted (" << table.cost_error << ").\n";
  if (!info.production_row) md << "\nNo production pitch marked (`--production VALUE`).\n";
  return md.str();
}

}  // namespace foisph::verify
