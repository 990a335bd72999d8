#include "tools/verify/cost_law.h"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace foisph::verify {

CostLaw fit_cost_law(std::span<const double> particles, std::span<const double> wall_s) {
  if (particles.size() != wall_s.size())
    throw std::invalid_argument("fit_cost_law: particle counts and wall times differ in length");
  if (particles.size() < 2) throw std::invalid_argument("fit_cost_law: need at least two runs");
  std::vector<double> x(particles.size()), y(particles.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(particles[i] > 0.0) || !(wall_s[i] > 0.0))
      throw std::invalid_argument("fit_cost_law: particle counts and wall times must be positive");
    x[i] = std::log(particles[i]);
    y[i] = std::log(wall_s[i]);
  }
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  if (gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq) != 0 ||
      !std::isfinite(c1))
    throw std::invalid_argument("fit_cost_law: the fit failed (are all particle counts equal?)");
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double total = 0.0;
  for (double v : y) total += (v - mean) * (v - mean);
  return {c1, std::exp(c0), total > 0.0 ? 1.0 - sumsq / total : 1.0};
}

}  // namespace foisph::verify
