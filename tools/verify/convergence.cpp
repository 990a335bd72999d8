#include "tools/verify/convergence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tools/verify/l2.h"

namespace foisph::verify {

const TripleGci* SweepTable::triple_ending_at(std::size_t i) const {
  for (const auto& t : triples)
    if (t.fine == i) return &t;
  return nullptr;
}

SweepTable analyse_sweep(std::vector<SweepRun> runs) {
  for (const auto& r : runs)
    if (!(r.pitch > 0.0)) throw std::invalid_argument("analyse_sweep: run '" + r.label + "' has a non-positive pitch");
  std::sort(runs.begin(), runs.end(), [](const SweepRun& a, const SweepRun& b) { return a.pitch > b.pitch; });
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (runs[i].pitch == runs[i - 1].pitch)
      throw std::invalid_argument("analyse_sweep: runs '" + runs[i - 1].label + "' and '" + runs[i].label +
                                  "' have the same pitch");

  SweepTable table;
  table.runs = std::move(runs);
  const auto& rs = table.runs;
  const std::size_t n = rs.size();

  table.l2_to_finer.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i + 1 < n; ++i) {
    try {
      table.l2_to_finer[i] = l2_norm(rs[i].time, rs[i].force, rs[i + 1].time, rs[i + 1].force);
    } catch (const std::invalid_argument&) {
      // Missing or non-overlapping history: the row shows no L2.
    }
  }

  for (std::size_t i = 0; i + 2 < n; ++i) {
    TripleGci t;
    t.coarse = i;
    t.medium = i + 1;
    t.fine = i + 2;
    t.r32 = rs[i].pitch / rs[i + 1].pitch;
    t.r21 = rs[i + 1].pitch / rs[i + 2].pitch;
    try {
      t.result = grid_convergence_index({rs[i + 2].peak_force, rs[i + 1].peak_force, rs[i].peak_force, t.r21, t.r32});
    } catch (const std::invalid_argument& e) {
      t.error = e.what();
    }
    table.triples.push_back(std::move(t));
  }

  std::vector<double> particles, wall;
  for (const auto& r : rs)
    if (r.particles > 0.0 && r.wall_s > 0.0) {
      particles.push_back(r.particles);
      wall.push_back(r.wall_s);
    }
  try {
    table.cost = fit_cost_law(particles, wall);
  } catch (const std::invalid_argument& e) {
    table.cost_error = e.what();
  }
  return table;
}

}  // namespace foisph::verify
