// Impulse by Simpson's rule on uneven time steps (docs/physics.md §8).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tools/verify/simpson.h"

using namespace foisph::verify;

namespace {

// Uneven steps: each step drawn in [0.3, 1.7]·mean, then scaled onto [a, b].
std::vector<double> uneven_times(std::size_t n, double a, double b, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.3, 1.7);
  std::vector<double> t(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + step(rng);
  for (auto& x : t) x = a + (b - a) * x / t.back();
  return t;
}

}  // namespace

// Polynomials of degree 0..3 integrate exactly on uneven steps, for odd and
// even interval counts: reference ∫_a^b by the antiderivative; tolerance
// 1e-12 relative to ∫|f| (rounding only).
TEST(Simpson, CubicsExactOnUnevenSteps) {
  const double c[4] = {1.3, -2.0, 0.7, 1.9};
  const double a = -0.4, b = 1.7;
  for (std::size_t n : {4, 5, 6, 7, 10, 11, 50, 51}) {
    for (int degree = 0; degree <= 3; ++degree) {
      const std::vector<double> t = uneven_times(n, a, b, 17u + static_cast<unsigned>(n));
      std::vector<double> f(n);
      auto poly = [&](double x) {
        double y = 0.0;
        for (int k = degree; k >= 0; --k) y = y * x + c[k];
        return y;
      };
      auto antiderivative = [&](double x) {
        double y = 0.0;
        for (int k = 0; k <= degree; ++k) y += c[k] * std::pow(x, k + 1) / (k + 1);
        return y;
      };
      double scale = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        f[i] = poly(t[i]);
        scale = std::max(scale, std::abs(f[i]));
      }
      const double exact = antiderivative(b) - antiderivative(a);
      EXPECT_NEAR(integrate_simpson(t, f), exact, 1e-12 * scale * (b - a)) << "n = " << n << ", degree " << degree;
    }
  }
}

// Three points (two intervals) is the plain non-uniform Simpson rule: exact
// for quadratics on uneven steps, and for cubics on even steps. Tolerance 1e-12.
TEST(Simpson, ThreePoints) {
  const std::vector<double> t_uneven{0.0, 0.3, 1.0};
  std::vector<double> f;
  for (double x : t_uneven) f.push_back(2.0 - x + 3.0 * x * x);
  EXPECT_NEAR(integrate_simpson(t_uneven, f), 2.0 - 0.5 + 1.0, 1e-12);
  const std::vector<double> t_even{0.0, 0.5, 1.0};
  f.clear();
  for (double x : t_even) f.push_back(x * x * x);
  EXPECT_NEAR(integrate_simpson(t_even, f), 0.25, 1e-12);
}

// A smooth pulse converges at fourth order: bisecting every step of an
// uneven grid cuts the error by 16 (≥ 14 asserted). The first bisection is
// skipped: it changes which steps form the Simpson pairs (uneven pairs
// become halves of one step), so its ratio is not yet the asymptotic one.
// Reference ∫_0^π sin = 2.
TEST(Simpson, FourthOrderOnSmoothPulse) {
  auto bisect = [](const std::vector<double>& t) {
    std::vector<double> finer;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      finer.push_back(t[i]);
      finer.push_back(0.5 * (t[i] + t[i + 1]));
    }
    finer.push_back(t.back());
    return finer;
  };
  std::vector<double> t = bisect(uneven_times(12, 0.0, M_PI, 3));
  double previous = 0.0;
  for (int level = 0; level < 4; ++level) {
    std::vector<double> f;
    for (double x : t) f.push_back(std::sin(x));
    const double err = std::abs(integrate_simpson(t, f) - 2.0);
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 14.0) << "level " << level;
    }
    previous = err;
    t = bisect(t);
  }
}

TEST(Simpson, TwoPointsIsTrapezoid) {
  EXPECT_DOUBLE_EQ(integrate_simpson(std::vector<double>{1.0, 3.0}, std::vector<double>{2.0, 4.0}), 6.0);
}

TEST(Simpson, BadInputThrows) {
  EXPECT_THROW(integrate_simpson(std::vector<double>{0.0}, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(integrate_simpson(std::vector<double>{0.0, 1.0, 1.0}, std::vector<double>{1.0, 2.0, 3.0}),
               std::invalid_argument);
  EXPECT_THROW(integrate_simpson(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0}), std::invalid_argument);
}
