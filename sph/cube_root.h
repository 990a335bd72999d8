#pragma once
#include <bit>
#include <cmath>
#include <cstdint>

namespace foisph::sph {

/// x^(1/3) for x in [2^-600, 2^600], within one unit in the last place of
/// the exact root (nearly always the nearest double), without a branch, so
/// that a loop over particles vectorises. glibc's cbrt measured here is up
/// to 3 units off and takes about three times as long (it splits and
/// rejoins the exponent through frexp and ldexp calls). A first guess from
/// the bits (the biased exponent divided by three: within 6%), two Halley
/// steps (each cubes the relative error: 2e-4, then below 1e-11) and one
/// Newton step on the residual x - y^3 taken exactly (y^2 split by fma), so
/// that only the last addition rounds. The range keeps every cube in the
/// steps finite and normal.
inline double cube_root_in_range(double x) {
  // On the upper 32 bits (sign, exponent, 20 bits of mantissa): a 32-bit
  // division by 3 vectorises, a 64-bit one does not.
  constexpr std::uint32_t kTwoThirdsBias = std::uint32_t{682} << 20;  // (2/3) 1023 in the exponent field
  const auto upper = static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(x) >> 32);
  double y = std::bit_cast<double>(static_cast<std::uint64_t>(upper / 3 + kTwoThirdsBias) << 32);
  for (int step = 0; step < 2; ++step) {
    const double y3 = y * y * y;
    y += y * ((x - y3) / (2.0 * y3 + x));  // Halley, as a correction (a product first would underflow)
  }
  const double y2 = y * y, y2_error = std::fma(y, y, -y2);  // y^2 = y2 + y2_error exactly
  const double residual = std::fma(-y2, y, x) - y2_error * y;
  return y + residual / (3.0 * y2);
}

/// x^(1/3) for any x: cube_root_in_range, and std::cbrt outside its range
/// (zero, subnormal, negative, infinite, NaN, huge).
inline double cube_root(double x) { return x >= 0x1p-600 && x <= 0x1p600 ? cube_root_in_range(x) : std::cbrt(x); }

}  // namespace foisph::sph
