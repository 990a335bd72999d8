#pragma once
// Grid convergence index for three resolutions (docs/physics.md §8,
// Eq. 59-61, Celik et al. 2008, J. Fluids Eng. 130:078001).
#include <stdexcept>

namespace foisph::verify {

/// Index 1 = fine, 2 = medium, 3 = coarse; r21 = h2/h1, r32 = h3/h2 (> 1).
struct GciInput {
  double phi1 = 0.0, phi2 = 0.0, phi3 = 0.0;
  double r21 = 0.0, r32 = 0.0;
};

struct GciOptions {
  double safety_factor = 1.25;  ///< Celik's F_s for three grids
  double tolerance = 1e-12;     ///< on successive p, relative to max(1, p)
  int max_iterations = 1000;
};

/// Fractions, not percent (e_a21 = 0.0348 means 3.48%).
struct GciResult {
  double p = 0.0;  ///< apparent order
  double q = 0.0;  ///< q(p) at the solution
  int s = 1;       ///< sign(ε32/ε21); −1: oscillatory convergence
  int iterations = 0;
  double phi_ext21 = 0.0, phi_ext32 = 0.0;  ///< Richardson-extrapolated values
  double e_a21 = 0.0, e_a32 = 0.0;          ///< approximate relative errors
  double e_ext21 = 0.0, e_ext32 = 0.0;      ///< extrapolated relative errors
  double gci21 = 0.0, gci32 = 0.0;          ///< fine- and medium-grid GCI
  double asymptotic_ratio = 0.0;            ///< GCI32 / (r21^p GCI21), ≈ 1 in the asymptotic range
};

/// Eq. 59-61 (Celik et al. 2008): p = |ln|ε32/ε21| + q(p)| / ln r21,
/// q(p) = ln((r21^p − s)/(r32^p − s)) by fixed-point iteration from q = 0
/// (q ≡ 0 when r21 = r32); φ_ext21 = (r21^p φ1 − φ2)/(r21^p − 1);
/// e_a21 = |(φ1 − φ2)/φ1|; GCI21 = F_s e_a21 / (r21^p − 1); likewise 32.
/// Throws std::invalid_argument (with the reason) for r ≤ 1, ε21 = 0,
/// ε32 = 0, φ1 or φ2 = 0, non-finite input, or an iteration that does not
/// converge.
GciResult grid_convergence_index(const GciInput& input, const GciOptions& options = {});

/// r = h_coarse / h_fine from particle pitches (or cell sizes).
double refinement_ratio_from_pitches(double h_coarse, double h_fine);

/// r = (N_fine / N_coarse)^(1/d) for particles filling a fixed volume;
/// d = 3 in 3-D, 2 for a 2-D grid (Celik's worked example).
double refinement_ratio_from_counts(double n_fine, double n_coarse, int dim = 3);

}  // namespace foisph::verify
