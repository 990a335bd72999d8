#pragma once
// How run time grows with resolution: wall ∝ N^k.
#include <span>

namespace foisph::verify {

struct CostLaw {
  double k = 0.0;          ///< exponent
  double prefactor = 0.0;  ///< c in wall = c·N^k, s
  double r_squared = 0.0;  ///< of the log-log fit
};

/// Least squares of ln(wall) = ln c + k ln N (GSL gsl_fit_linear). Needs at
/// least two distinct positive N and positive wall times.
CostLaw fit_cost_law(std::span<const double> particles, std::span<const double> wall_s);

}  // namespace foisph::verify
