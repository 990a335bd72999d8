#pragma once
// The arithmetic of a resolution sweep: one row per run, L2 to the next
// finer run, GCI for each consecutive triple, cost law (no I/O here).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tools/verify/cost_law.h"
#include "tools/verify/gci.h"

namespace foisph::verify {

/// One finished run of the sweep, as read from its summary and history.
struct SweepRun {
  std::string label;   ///< the sweep value as given, e.g. "8e-3"
  double pitch = 0.0;  ///< m
  double particles = 0.0;
  double steps = 0.0;
  double wall_s = 0.0;
  double ns_per_particle_step = 0.0;
  double peak_force = 0.0;          ///< N (filtered)
  double impulse = 0.0;             ///< N·s, Simpson over the history
  std::vector<double> time, force;  ///< history the L2 norm compares
};

/// GCI of runs coarse, medium, fine (indices into SweepTable::runs).
struct TripleGci {
  std::size_t coarse = 0, medium = 0, fine = 0;
  double r21 = 0.0, r32 = 0.0;
  std::optional<GciResult> result;  ///< empty when the GCI is undefined
  std::string error;                ///< why it is undefined
};

struct SweepTable {
  std::vector<SweepRun> runs;       ///< coarse → fine (decreasing pitch)
  std::vector<double> l2_to_finer;  ///< Eq. 58 to the next finer run; NaN for the finest
  std::vector<TripleGci> triples;   ///< one per consecutive triple, coarsest first
  std::optional<CostLaw> cost;      ///< empty with < 2 usable runs
  std::string cost_error;

  /// The triple whose fine run is row i, if any.
  const TripleGci* triple_ending_at(std::size_t i) const;
};

/// Sorts runs coarse → fine and computes the L2 norms (histories with < 2
/// samples give NaN), the GCI of the peak force for each triple (ratios from
/// pitches) and the cost law. Throws std::invalid_argument on two runs with
/// the same pitch or a non-positive pitch.
SweepTable analyse_sweep(std::vector<SweepRun> runs);

}  // namespace foisph::verify
