#pragma once
#include <numbers>

namespace foisph::sph {

/// Cubic B-spline kernel (docs/physics.md §2, source Eq. 51), q = r/h:
///   W = C/h^d { 1 - 1.5 q^2 + 0.75 q^3 (q < 1); 0.25 (2-q)^3 (q < 2); 0 }
/// with C = 2/3, 10/(7 pi), 1/pi in 1, 2, 3 dimensions. Support radius 2h.
template <int Dim>
struct CubicSpline {
  static_assert(Dim >= 1 && Dim <= 3);
  static constexpr double kSupport = 2.0;  ///< support radius in units of h
  static constexpr double kNorm = Dim == 1   ? 2.0 / 3.0
                                  : Dim == 2 ? 10.0 / (7.0 * std::numbers::pi)
                                             : 1.0 / std::numbers::pi;

  static constexpr double h_power(double h) {
    if constexpr (Dim == 1)
      return h;
    else if constexpr (Dim == 2)
      return h * h;
    else
      return h * h * h;
  }

  static double value(double r, double h) {
    const double q = r / h;
    const double s = kNorm / h_power(h);
    if (q < 1.0) return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return s * 0.25 * t * t * t;
    }
    return 0.0;
  }

  /// dW/dr. The gradient is grad_i W_ij = dW/dr(r_ij) * (x_i - x_j) / r_ij.
  static double derivative(double r, double h) {
    const double q = r / h;
    const double s = kNorm / (h_power(h) * h);
    if (q < 1.0) return s * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return s * (-0.75 * t * t);
    }
    return 0.0;
  }
};

using Kernel3D = CubicSpline<3>;

}  // namespace foisph::sph
