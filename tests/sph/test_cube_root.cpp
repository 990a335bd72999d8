// sph/cube_root.h against the exact cube root: a double y is within one
// unit in the last place of x^(1/3) exactly when the root lies strictly
// between y's neighbours, i.e. prev(y)^3 < x < next(y)^3; the cubes are
// taken in long double (64-bit mantissa), 2^-11 of the gap they are
// compared across.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>

#include "sph/cube_root.h"

namespace {

using foisph::sph::cube_root;

long double cube(double y) {
  const long double l = y;
  return l * l * l;
}

/// Whether y is within one ulp of x^(1/3), and whether it is the nearest
/// double to it (|y^3 - x| no larger than either neighbour's).
struct Accuracy {
  bool within_one_ulp, nearest;
};
Accuracy accuracy(double x, double y) {
  const double below = std::nextafter(y, 0.0), above = std::nextafter(y, std::numeric_limits<double>::infinity());
  const long double X = x;
  const long double e = std::fabs(cube(y) - X);
  return {cube(below) < X && X < cube(above), e <= std::fabs(cube(below) - X) && e <= std::fabs(cube(above) - X)};
}

TEST(CubeRoot, WithinOneUlpOverTheFastRange) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0), exponent(-600.0, 600.0), physical(1e-3, 1e3);
  int nearest = 0;
  const int n = 400000;
  for (int k = 0; k < n; ++k) {
    // Half the arguments over the whole fast range, half where rho0 / rho lies.
    const double x = k % 2 ? std::ldexp(mantissa(random), static_cast<int>(exponent(random))) : physical(random);
    const Accuracy a = accuracy(x, cube_root(x));
    ASSERT_TRUE(a.within_one_ulp) << "x = " << x;
    nearest += a.nearest;
  }
  // Nearly always the nearest double: the residual step rounds only in its
  // last addition (not a guarantee; 22 of 4 million arguments of this
  // distribution are one ulp off; with the residual's y^2 error left out,
  // 8% are).
  EXPECT_GE(nearest, n - n / 1000);
}

TEST(CubeRoot, ExactCubesAndPowersOfEight) {
  for (double r = 1.0; r <= 1000.0; r += 1.0) EXPECT_EQ(cube_root(r * r * r), r);
  for (int e = -198; e <= 198; ++e) EXPECT_EQ(cube_root(std::ldexp(1.0, 3 * e)), std::ldexp(1.0, e));
}

TEST(CubeRoot, OutsideTheFastRangeAsStdCbrt) {
  const double special[] = {0.0,
                            -0.0,
                            DBL_MIN,
                            std::nextafter(0.0, 1.0),
                            0x1p-601,
                            0x1p601,
                            DBL_MAX,
                            -8.0,
                            std::numeric_limits<double>::infinity()};
  for (const double x : special) EXPECT_EQ(cube_root(x), std::cbrt(x)) << "x = " << x;
  EXPECT_TRUE(std::isnan(cube_root(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
