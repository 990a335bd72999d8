#include "tools/verify/simpson.h"

#include <stdexcept>
#include <string>

namespace foisph::verify {
namespace {

// Third divided difference f[x0,x1,x2,x3]: the cubic coefficient of the
// interpolant through the four points.
double third_divided_difference(const double* x, const double* f) {
  const double d01 = (f[1] - f[0]) / (x[1] - x[0]);
  const double d12 = (f[2] - f[1]) / (x[2] - x[1]);
  const double d23 = (f[3] - f[2]) / (x[3] - x[2]);
  const double d012 = (d12 - d01) / (x[2] - x[0]);
  const double d123 = (d23 - d12) / (x[3] - x[1]);
  return (d123 - d012) / (x[3] - x[0]);
}

// ∫_{x0}^{x2} of the quadratic through (x0,x1,x2), h0 = x1-x0, h1 = x2-x1.
double simpson_pair(double h0, double h1, double f0, double f1, double f2) {
  const double H = h0 + h1;
  return H / 6.0 * ((2.0 - h1 / h0) * f0 + H * H / (h0 * h1) * f1 + (2.0 - h0 / h1) * f2);
}

// ∫_{x1}^{x2} of the quadratic through (x0,x1,x2): the last-interval rule.
double simpson_last_interval(double h0, double h1, double f0, double f1, double f2) {
  return f2 * (2.0 * h1 * h1 + 3.0 * h0 * h1) / (6.0 * (h0 + h1)) + f1 * (h1 * h1 + 3.0 * h0 * h1) / (6.0 * h0) -
         f0 * h1 * h1 * h1 / (6.0 * h0 * (h0 + h1));
}

}  // namespace

double integrate_simpson(std::span<const double> t, std::span<const double> f) {
  const std::size_t n = t.size();
  if (n != f.size())
    throw std::invalid_argument("integrate_simpson: time and value arrays differ in length (" + std::to_string(n) +
                                " vs " + std::to_string(f.size()) + ")");
  if (n < 2) throw std::invalid_argument("integrate_simpson: need at least 2 samples");
  for (std::size_t i = 1; i < n; ++i)
    if (!(t[i] > t[i - 1]))
      throw std::invalid_argument("integrate_simpson: time must be strictly increasing (sample " + std::to_string(i) +
                                  ")");
  if (n == 2) return 0.5 * (t[1] - t[0]) * (f[0] + f[1]);

  double sum = 0.0;
  const std::size_t n_intervals = n - 1;
  for (std::size_t i = 0; i + 2 < n; i += 2) {
    const double h0 = t[i + 1] - t[i], h1 = t[i + 2] - t[i + 1];
    sum += simpson_pair(h0, h1, f[i], f[i + 1], f[i + 2]);
    if (n >= 4) {
      // Error of the quadratic rule on a cubic is a3 ∫(x-x0)(x-x1)(x-x2)dx
      // = a3 H³(h0-h1)/12; a3 from a fourth neighbouring point.
      const std::size_t first = (i + 3 < n) ? i : i - 1;
      const double a3 = third_divided_difference(&t[first], &f[first]);
      const double H = h0 + h1;
      sum += a3 * H * H * H * (h0 - h1) / 12.0;
    }
  }
  if (n_intervals % 2 == 1) {
    const std::size_t i = n - 3;  // quadratic through i, i+1, i+2 over [i+1, i+2]
    const double h0 = t[i + 1] - t[i], h1 = t[i + 2] - t[i + 1];
    sum += simpson_last_interval(h0, h1, f[i], f[i + 1], f[i + 2]);
    // Cubic error term: a3 ∫_{x1}^{x2}(x-x0)(x-x1)(x-x2)dx = -a3 h1³(2h0+h1)/12.
    const double a3 = third_divided_difference(&t[n - 4], &f[n - 4]);
    sum -= a3 * h1 * h1 * h1 * (2.0 * h0 + h1) / 12.0;
  }
  return sum;
}

}  // namespace foisph::verify
