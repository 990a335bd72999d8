#include "tools/verify/l2.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tools/verify/resample.h"

namespace foisph::verify {
namespace {

std::size_t count_inside(std::span<const double> t, double lo, double hi) {
  return static_cast<std::size_t>(std::count_if(t.begin(), t.end(), [&](double x) { return x >= lo && x <= hi; }));
}

}  // namespace

double l2_norm(std::span<const double> t_coarse, std::span<const double> f_coarse, std::span<const double> t_fine,
               std::span<const double> f_fine, std::size_t n_samples) {
  check_history(t_coarse, f_coarse, 2, "l2_norm (coarse history)");
  check_history(t_fine, f_fine, 2, "l2_norm (fine history)");
  const double lo = std::max(t_coarse.front(), t_fine.front());
  const double hi = std::min(t_coarse.back(), t_fine.back());
  if (!(hi > lo)) throw std::invalid_argument("l2_norm: the two histories' time ranges do not overlap");
  if (n_samples == 0)
    n_samples = std::max({count_inside(t_coarse, lo, hi), count_inside(t_fine, lo, hi), std::size_t{2}});
  if (n_samples < 2) throw std::invalid_argument("l2_norm: need at least 2 samples on the common base");

  std::vector<double> x(n_samples);
  const double dt = (hi - lo) / static_cast<double>(n_samples - 1);
  for (std::size_t i = 0; i < n_samples; ++i) x[i] = lo + dt * static_cast<double>(i);
  x.back() = hi;  // no rounding past the overlap
  const std::vector<double> a = interpolate_linear(t_coarse, f_coarse, x);
  const std::vector<double> b = interpolate_linear(t_fine, f_fine, x);
  double sum = 0.0;
  for (std::size_t i = 0; i < n_samples; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(n_samples));
}

}  // namespace foisph::verify
