// L2 norm between force histories (docs/physics.md §8, Eq. 58).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tools/verify/l2.h"
#include "tools/verify/resample.h"

using namespace foisph::verify;

// Two straight-line histories on different bases: F_c = 2 + t on
// t ∈ [0, 1] (step 0.1) and F_f = 2 + t + 0.5 on t ∈ [0.25, 1.5] (step
// 0.05). Linear interpolation is exact for lines, so on the overlap
// [0.25, 1] every difference is 0.5 and L2 = 0.5. Tolerance 1e-12.
TEST(L2Norm, ConstantOffsetOnDifferentBases) {
  std::vector<double> tc, fc, tf, ff;
  for (int i = 0; i <= 10; ++i) {
    tc.push_back(0.1 * i);
    fc.push_back(2.0 + tc.back());
  }
  for (int i = 5; i <= 30; ++i) {
    tf.push_back(0.05 * i);
    ff.push_back(2.5 + tf.back());
  }
  EXPECT_NEAR(l2_norm(tc, fc, tf, ff), 0.5, 1e-12);
  EXPECT_NEAR(l2_norm(tf, ff, tc, fc), 0.5, 1e-12);  // symmetric
}

// Difference growing linearly, d(t) = t on [0, 1]: on N uniform points
// Σ d²/N = (N−1)(2N−1)/(6(N−1)²) → L2 = sqrt((2N−1)/(6(N−1))).
// Coarse base 11 points, fine base 201 points (N = 201 by default).
// Tolerance 1e-12.
TEST(L2Norm, KnownGrowingDifference) {
  std::vector<double> tc, fc, tf, ff;
  for (int i = 0; i <= 10; ++i) {
    tc.push_back(0.1 * i);
    fc.push_back(3.0 * tc.back());
  }
  for (int i = 0; i <= 200; ++i) {
    tf.push_back(0.005 * i);
    ff.push_back(2.0 * tf.back());
  }
  const double n = 201;
  EXPECT_NEAR(l2_norm(tc, fc, tf, ff), std::sqrt((2 * n - 1) / (6 * (n - 1))), 1e-12);
  EXPECT_NEAR(l2_norm(tc, fc, tf, ff, 3), std::sqrt((0.0 + 0.25 + 1.0) / 3.0), 1e-12);
}

TEST(L2Norm, NoOverlapThrows) {
  EXPECT_THROW(l2_norm(std::vector<double>{0, 1}, std::vector<double>{0, 0}, std::vector<double>{2, 3},
                       std::vector<double>{0, 0}),
               std::invalid_argument);
}

// Linear resampling onto a uniform base keeps both ends and is exact for lines.
TEST(Resample, UniformKeepsEndsAndLines) {
  const std::vector<double> t{0.0, 0.3, 0.35, 1.0}, f{1.0, 1.6, 1.7, 3.0};
  const UniformSeries u = resample_uniform(t, f, 0.1);
  ASSERT_EQ(u.size(), 11u);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(u.values[i], 1.0 + 2.0 * u.time(i), 1e-12);
  EXPECT_DOUBLE_EQ(median_step(t), 0.3);
}
