// Cubic B-spline kernel (sph/kernel.h, docs/physics.md §2, Eq. 51).
//
// References and tolerances:
// - Normalisation: the analytic value is exactly 1 in 1, 2 and 3 dimensions.
//   (a) The radial integral of the piecewise polynomial, by Gauss-Legendre
//       quadrature on [0, h] and [h, 2h] (exact for the degree <= 5 pieces):
//       1 to 1e-14.
//   (b) A plain lattice sum  sum_k W(|x_k|, h) dx^d  to 1e-10.
//       1-D at dx = h/20: the lattice sum is the composite trapezoid rule
//       with the kernel's breakpoints (0, h, 2h) on nodes; for a C^2
//       piecewise cubic the Euler-Maclaurin corrections telescope, so the sum
//       is exact up to rounding.
//       2-D and 3-D: 1e-10 is NOT reachable at dx = h/20 (measured errors
//       9e-9 in 2-D, 1e-9 in 3-D): W(|x|) has only C^2 continuity across the
//       spheres r = h and r = 2h and an |x|^3 term at the origin, so the
//       lattice sum converges algebraically (about dx^4.5 in 2-D, dx^5 in
//       3-D, with oscillations) rather than spectrally. The test therefore
//       uses dx = h/100 in 2-D (error ~4e-12) and dx = h/64 in 3-D (~3e-12),
//       in addition to the quadrature check (a).
// - dW/dr against a central finite difference of W with step 1e-5 h:
//   truncation (step^2/6 W''') plus rounding (eps W / step) stay below
//   1e-8 of max |dW/dr|; tolerance 1e-8 of max |dW/dr|.
// - Gradient antisymmetry: grad_i W_ij = -grad_j W_ji for every pair with the
//   symmetric smoothing length h_ij = (h_i + h_j)/2 the rate loop uses, to
//   1e-10 of |grad W|; and on a full symmetric lattice neighbourhood the sum
//   of grad_i W_ij over j vanishes to 1e-10 of sum_j |grad_i W_ij|.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Core>

#include "sph/kernel.h"

namespace foisph::sph {
namespace {

/// Neumaier-compensated sum, so millions of lattice terms add without
/// rounding drift.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    if (std::abs(sum_) >= std::abs(x))
      c_ += (sum_ - t) + x;
    else
      c_ += (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + c_; }

 private:
  double sum_ = 0.0, c_ = 0.0;
};

/// 5-point Gauss-Legendre rule on [a, b] (exact for degree <= 9).
template <class F>
double gauss_legendre(F&& f, double a, double b) {
  static constexpr std::array<double, 5> x{0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                           0.9061798459386640};
  static constexpr std::array<double, 5> w{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                           0.2369268850561891, 0.2369268850561891};
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double s = 0.0;
  for (int k = 0; k < 5; ++k) s += w[k] * f(mid + half * x[k]);
  return half * s;
}

/// Integral of W over all space in Dim dimensions from the radial profile:
/// 2 int W dr (1-D), 2 pi int W r dr (2-D), 4 pi int W r^2 dr (3-D).
template <int Dim>
double radial_integral(double h) {
  auto integrand = [h](double r) {
    const double w = CubicSpline<Dim>::value(r, h);
    if constexpr (Dim == 1)
      return 2.0 * w;
    else if constexpr (Dim == 2)
      return 2.0 * std::numbers::pi * r * w;
    else
      return 4.0 * std::numbers::pi * r * r * w;
  };
  return gauss_legendre(integrand, 0.0, h) + gauss_legendre(integrand, h, 2.0 * h);
}

TEST(Kernel, RadialIntegralIsOne) {
  for (double h : {1.0, 0.0096, 3.7e-4}) {
    EXPECT_NEAR(radial_integral<1>(h), 1.0, 1e-14) << "h = " << h;
    EXPECT_NEAR(radial_integral<2>(h), 1.0, 1e-14) << "h = " << h;
    EXPECT_NEAR(radial_integral<3>(h), 1.0, 1e-14) << "h = " << h;
  }
}

TEST(Kernel, LatticeSumIsOne1D) {
  const double h = 0.0096;  // the default bird's h0 = 1.2 x 8 mm
  const int n = 20;         // dx = h/20
  const double dx = h / n;
  CompensatedSum s;
  for (int i = -2 * n; i <= 2 * n; ++i) s.add(CubicSpline<1>::value(std::abs(i * dx), h) * dx);
  EXPECT_NEAR(s.value(), 1.0, 1e-10);
}

TEST(Kernel, LatticeSumIsOne2D) {
  const double h = 0.0096;
  const int n = 100;  // dx = h/100 (h/20 gives 9e-9, see the header)
  const double dx = h / n;
  CompensatedSum s;
  for (int i = -2 * n; i <= 2 * n; ++i)
    for (int j = -2 * n; j <= 2 * n; ++j)
      s.add(CubicSpline<2>::value(dx * std::sqrt(double(i) * i + double(j) * j), h) * dx * dx);
  EXPECT_NEAR(s.value(), 1.0, 1e-10);
}

TEST(Kernel, LatticeSumIsOne3D) {
  const double h = 0.0096;
  const int n = 64;  // dx = h/64 (h/20 gives 1e-9, see the header)
  const double dx = h / n, dv = dx * dx * dx;
  CompensatedSum s;
  for (int i = -2 * n; i <= 2 * n; ++i)
    for (int j = -2 * n; j <= 2 * n; ++j) {
      const double r2_ij = double(i) * i + double(j) * j;
      if (r2_ij > 4.0 * n * n) continue;  // the whole column lies outside the support
      for (int k = -2 * n; k <= 2 * n; ++k) s.add(CubicSpline<3>::value(dx * std::sqrt(r2_ij + double(k) * k), h) * dv);
    }
  EXPECT_NEAR(s.value(), 1.0, 1e-10);
}

TEST(Kernel, ValueMatchesTheFormula) {
  // Spot values of W against Eq. 51 written out by hand (1e-14 relative).
  const double h = 0.5;
  const double pi = std::numbers::pi;
  EXPECT_NEAR(CubicSpline<3>::value(0.0, h), 1.0 / (pi * 0.125), 1e-14 * 8.0 / pi);
  // q = 0.5: 1 - 1.5/4 + 0.75/8 = 0.71875
  EXPECT_NEAR(CubicSpline<2>::value(0.25, h), 10.0 / (7.0 * pi * 0.25) * 0.71875, 1e-13);
  // q = 1.5: 0.25 * 0.5^3 = 0.03125
  EXPECT_NEAR(CubicSpline<1>::value(0.75, h), 2.0 / 3.0 / 0.5 * 0.03125, 1e-15);
  EXPECT_EQ(CubicSpline<3>::value(2.0 * h, h), 0.0);
  EXPECT_EQ(CubicSpline<3>::value(3.0 * h, h), 0.0);
  EXPECT_EQ(CubicSpline<3>::derivative(2.0 * h, h), 0.0);
  EXPECT_EQ(CubicSpline<3>::derivative(0.0, h), 0.0);
}

template <int Dim>
void check_derivative(double h) {
  using K = CubicSpline<Dim>;
  // max |dW/dr| is at q = 2/3 (inner branch: -3q + 2.25 q^2 has its minimum there).
  const double max_abs = std::abs(K::derivative(2.0 / 3.0 * h, h));
  const double step = 1e-5 * h;
  for (int k = 1; k < 400; ++k) {
    const double r = k * (2.0 * h / 400.0) + 0.37 * step;  // also brackets q = 1 closely
    const double fd = (K::value(r + step, h) - K::value(r - step, h)) / (2.0 * step);
    EXPECT_NEAR(K::derivative(r, h), fd, 1e-8 * max_abs) << "Dim " << Dim << " q = " << r / h;
  }
  // Continuity of dW/dr at the breakpoint q = 1 (the spline is C^2).
  const double below = K::derivative(h * (1.0 - 1e-12), h), above = K::derivative(h * (1.0 + 1e-12), h);
  EXPECT_NEAR(below, above, 1e-10 * max_abs);
}

TEST(Kernel, DerivativeMatchesFiniteDifference) {
  for (double h : {1.0, 0.0096, 1.2e-3}) {
    check_derivative<1>(h);
    check_derivative<2>(h);
    check_derivative<3>(h);
  }
}

Eigen::Vector3d gradient(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj, double h) {
  const Eigen::Vector3d d = xi - xj;
  const double r = d.norm();
  if (r == 0.0) return Eigen::Vector3d::Zero();
  return Kernel3D::derivative(r, h) / r * d;
}

TEST(Kernel, GradientIsAntisymmetricForEveryPair) {
  // Perturbed lattice, each particle with its own h; the pair uses
  // h_ij = (h_i + h_j)/2 as the rate loop does.
  const double pitch = 1e-3;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2), hscale(0.8, 1.3);
  std::vector<Eigen::Vector3d> x;
  std::vector<double> h;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) {
        x.emplace_back(pitch * (i + jitter(rng)), pitch * (j + jitter(rng)), pitch * (k + jitter(rng)));
        h.push_back(1.2 * pitch * hscale(rng));
      }
  std::size_t n_checked = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (i == j) continue;
      const Eigen::Vector3d gij = gradient(x[i], x[j], 0.5 * (h[i] + h[j]));
      const Eigen::Vector3d gji = gradient(x[j], x[i], 0.5 * (h[j] + h[i]));
      if (gij.norm() == 0.0) continue;
      ++n_checked;
      ASSERT_LE((gij + gji).norm(), 1e-10 * gij.norm()) << i << ", " << j;
      // The gradient points from j to i with a negative radial derivative:
      // grad_i W_ij . (x_i - x_j) < 0 inside the support.
      ASSERT_LT(gij.dot(x[i] - x[j]), 0.0);
    }
  EXPECT_GT(n_checked, 1000u);
}

TEST(Kernel, GradientSumsToZeroOnASymmetricLattice) {
  // Particle at the centre of a full cubic lattice (radius > 2h): every
  // neighbour has its mirror image, so sum_j grad_i W_ij = 0.
  for (double ratio : {1.0, 1.2, 1.5, 1.99}) {
    const double pitch = 4e-3, h = ratio * pitch;
    const Eigen::Vector3d xi(0.1, -0.05, 0.3);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double sum_abs = 0.0;
    const int m = 5;  // 5 pitches > 2 h for every ratio above
    for (int a = -m; a <= m; ++a)
      for (int b = -m; b <= m; ++b)
        for (int c = -m; c <= m; ++c) {
          if (a == 0 && b == 0 && c == 0) continue;
          const Eigen::Vector3d xj = xi + pitch * Eigen::Vector3d(a, b, c);
          const Eigen::Vector3d g = gradient(xi, xj, h);
          sum += g;
          sum_abs += g.norm();
        }
    ASSERT_GT(sum_abs, 0.0);
    EXPECT_LE(sum.norm(), 1e-10 * sum_abs) << "h/pitch = " << ratio;
  }
}

}  // namespace
}  // namespace foisph::sph
