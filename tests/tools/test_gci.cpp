// GCI arithmetic (docs/physics.md §8, Eq. 59-61, Celik et al. 2008) against the
// published figures and synthetic sequences of known order.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "tools/verify/gci.h"

using namespace foisph::verify;

namespace {

// |x − published| ≤ half a unit in the last significant figure of a value
// published with `digits` significant figures: what "agrees to N
// significant figures" means, with no tolerance beyond the rounding.
::testing::AssertionResult agrees(double x, double published, int digits) {
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(published))) - (digits - 1));
  if (std::abs(x - published) <= 0.5 * unit) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << x << " does not round to " << published << " (" << digits
                                       << " significant figures)";
}

}  // namespace

// docs/physics.md §8, bird: F = 572502, 552574, 784335 N at pitches 2/4/8 mm,
// N = 339809, 42381, 5261. The published p ≈ 3.53, GCI21 ≈ 0.41%,
// GCI32 ≈ 4.93% follow from the ratios of the particle counts,
// r = (N_fine/N_coarse)^(1/3) = 2.0015, 2.0046. Tolerance: the published
// digits (3 s.f.; GCI21 is published with 2). e_a21 = 3.48%, e_a32 = 41.9%
// are the spec's corrected values (the source printed them 10× too small).
TEST(Gci, BirdPublishedFromParticleCounts) {
  const double r21 = refinement_ratio_from_counts(339809, 42381);
  const double r32 = refinement_ratio_from_counts(42381, 5261);
  const GciResult g = grid_convergence_index({572502, 552574, 784335, r21, r32});
  EXPECT_EQ(g.s, -1);  // ε21 < 0 < ε32: oscillatory convergence
  EXPECT_TRUE(agrees(g.p, 3.53, 3));
  EXPECT_TRUE(agrees(100 * g.gci21, 0.41, 2));
  EXPECT_TRUE(agrees(100 * g.gci32, 4.93, 3));
  EXPECT_TRUE(agrees(100 * g.e_a21, 3.48, 3));
  EXPECT_TRUE(agrees(100 * g.e_a32, 41.9, 3));
}

// Same bird values with the nominal pitch ratios r = 2, 2 (q ≡ 0, no
// iteration): p = ln(231761/19928)/ln 2 = 3.540 by hand, which is 0.3% above
// the published 3.53 (that came from the counts, test above); the GCIs still
// agree with the published digits. Tolerances: published digits; p to the
// hand value's 4 s.f.
TEST(Gci, BirdNominalRatios) {
  const GciResult g = grid_convergence_index({572502, 552574, 784335, 2.0, 2.0});
  EXPECT_EQ(g.s, -1);
  EXPECT_EQ(g.iterations, 0);
  EXPECT_TRUE(agrees(g.p, 3.540, 4));
  EXPECT_NEAR(g.p, std::log(231761.0 / 19928.0) / std::log(2.0), 1e-12);
  EXPECT_TRUE(agrees(100 * g.gci21, 0.41, 2));
  EXPECT_TRUE(agrees(100 * g.gci32, 4.93, 3));
  EXPECT_TRUE(agrees(100 * g.e_a21, 3.48, 3));
  EXPECT_TRUE(agrees(100 * g.e_a32, 41.9, 3));
}

// docs/physics.md §8, ice: F = 11191, 12295, 14410 N, r21 = 2.480, r32 = 1.600 as
// published → p = 2.048, e_a21 = 9.862%, GCI21 = 2.274%, e_a32 = 17.20%,
// GCI32 = 13.29%. Tolerance: 3 significant figures, as the issue asks (by
// hand e_a21 = 1104/11191 = 9.865%, so the 4th published digit is not ours).
TEST(Gci, IcePublished) {
  const GciResult g = grid_convergence_index({11191, 12295, 14410, 2.480, 1.600});
  EXPECT_EQ(g.s, 1);
  EXPECT_TRUE(agrees(g.p, 2.048, 3));
  EXPECT_TRUE(agrees(100 * g.e_a21, 9.862, 3));
  EXPECT_TRUE(agrees(100 * g.gci21, 2.274, 3));
  EXPECT_TRUE(agrees(100 * g.e_a32, 17.20, 3));
  EXPECT_TRUE(agrees(100 * g.gci32, 13.29, 3));
}

// The published ice ratios belong to the other pairs of counts:
// (157304/10320)^(1/3) = 2.479 ≈ "r21" and (644228/157304)^(1/3) = 1.600 ≈
// "r32", although 644228/157304 is the fine/medium pair. Recorded here so the
// swap is not mistaken for an error in the ratio helper. Tolerance: the
// published 3 s.f.
TEST(Gci, IceRatiosFromCountsAreSwappedInTheSource) {
  EXPECT_TRUE(agrees(refinement_ratio_from_counts(157304, 10320), 2.480, 3));
  EXPECT_TRUE(agrees(refinement_ratio_from_counts(644228, 157304), 1.600, 3));
}

// Celik et al. 2008, Table 1, first column (2-D, N = 18000, 8000, 4500,
// φ = 6.063, 5.972, 5.863): r21 = 1.5, r32 = 1.3333, p = 1.534,
// φ_ext21 = 6.1685, e_a21 = 1.501%, e_ext21 = 1.710%, GCI21 = 2.175%,
// GCI32 = 4.113%, ratio 1.015. Tolerance: the published digits (4-5 s.f.).
TEST(Gci, CelikWorkedExample) {
  const double r21 = refinement_ratio_from_counts(18000, 8000, 2);
  const double r32 = refinement_ratio_from_counts(8000, 4500, 2);
  EXPECT_NEAR(r21, 1.5, 1e-12);
  EXPECT_TRUE(agrees(r32, 1.3333, 5));
  const GciResult g = grid_convergence_index({6.063, 5.972, 5.863, r21, r32});
  EXPECT_GT(g.iterations, 1);  // r21 ≠ r32: q(p) iterated
  EXPECT_TRUE(agrees(g.p, 1.534, 4));
  EXPECT_TRUE(agrees(g.phi_ext21, 6.1685, 5));
  EXPECT_TRUE(agrees(100 * g.e_a21, 1.501, 4));
  EXPECT_TRUE(agrees(100 * g.e_ext21, 1.710, 4));
  EXPECT_TRUE(agrees(100 * g.gci21, 2.175, 4));
  EXPECT_TRUE(agrees(100 * g.gci32, 4.113, 4));
  EXPECT_TRUE(agrees(g.asymptotic_ratio, 1.015, 4));
}

// φ_h = φ_exact + C h^p with p = 2 is the error model GCI assumes, so p and
// φ_ext are exact (to the fixed-point tolerance and rounding: 1e-9),
// for equal and unequal refinement ratios.
TEST(Gci, MonotoneSyntheticKnownOrder) {
  auto phi = [](double h) { return 10.0 + 3.0 * h * h; };
  for (auto [h1, h2, h3] : {std::array{0.25, 0.5, 1.0}, std::array{0.04, 0.07, 0.1}, std::array{2e-3, 3e-3, 5.5e-3}}) {
    const GciResult g = grid_convergence_index(
        {phi(h1), phi(h2), phi(h3), refinement_ratio_from_pitches(h2, h1), refinement_ratio_from_pitches(h3, h2)});
    EXPECT_EQ(g.s, 1);
    EXPECT_NEAR(g.p, 2.0, 1e-9) << h1;
    EXPECT_NEAR(g.phi_ext21, 10.0, 1e-9) << h1;
    EXPECT_NEAR(g.phi_ext32, 10.0, 1e-9) << h1;
    EXPECT_NEAR(g.asymptotic_ratio, 1.0, 0.5);  // both pairs on the same curve
  }
}

// Oscillatory sequence φ1 = φe + C h1^p, φ2 = φe − C h2^p, φ3 = φe + C h3^p
// (p = 2): s = −1, and with q(p) = ln((r21^p + 1)/(r32^p + 1)) the fixed
// point is exactly p. Richardson extrapolation of an alternating error is not
// φe but φe + 2C h2^p/(r21^p − 1) (substitute into Eq. 61). Tolerance 1e-9.
TEST(Gci, OscillatorySyntheticKnownOrder) {
  const double pe = 5.0, C = 0.8;
  for (auto [h1, h2, h3] : {std::array{0.25, 0.5, 1.0}, std::array{0.05, 0.08, 0.1}}) {
    const double r21 = h2 / h1, r32 = h3 / h2;
    const GciResult g = grid_convergence_index({pe + C * h1 * h1, pe - C * h2 * h2, pe + C * h3 * h3, r21, r32});
    EXPECT_EQ(g.s, -1);
    EXPECT_NEAR(g.p, 2.0, 1e-9) << h1;
    EXPECT_NEAR(g.phi_ext21, pe + 2.0 * C * h2 * h2 / (r21 * r21 - 1.0), 1e-9) << h1;
  }
}

// Degenerate inputs throw std::invalid_argument with a reason.
TEST(Gci, DegenerateInputThrows) {
  EXPECT_THROW(grid_convergence_index({1.0, 1.0, 2.0, 2.0, 2.0}), std::invalid_argument);  // ε21 = 0
  EXPECT_THROW(grid_convergence_index({1.0, 2.0, 2.0, 2.0, 2.0}), std::invalid_argument);  // ε32 = 0
  EXPECT_THROW(grid_convergence_index({1.0, 1.1, 1.3, 1.0, 2.0}), std::invalid_argument);  // r21 = 1
  EXPECT_THROW(grid_convergence_index({1.0, 1.1, 1.3, 2.0, 0.5}), std::invalid_argument);  // r32 < 1
  EXPECT_THROW(grid_convergence_index({1.0, 1.1, NAN, 2.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(refinement_ratio_from_pitches(4e-3, 8e-3), std::invalid_argument);  // coarse finer than fine
  EXPECT_THROW(refinement_ratio_from_counts(100, 1000), std::invalid_argument);
  EXPECT_THROW(refinement_ratio_from_counts(1000, 100, 4), std::invalid_argument);
  try {
    grid_convergence_index({1.0, 1.0, 2.0, 2.0, 2.0});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("eps21"), std::string::npos) << e.what();
  }
}

// A fixed-point iteration that runs away (r21 = 1.1, r32 = 3: p grows until
// r^p overflows) and one cut short both throw rather than return a p.
TEST(Gci, NonConvergentIterationThrows) {
  EXPECT_THROW(grid_convergence_index({1.0, 1.1, 1.3, 1.1, 3.0}), std::invalid_argument);
  GciOptions few;
  few.max_iterations = 3;  // the ice case needs ~30
  EXPECT_THROW(grid_convergence_index({11191, 12295, 14410, 2.480, 1.600}, few), std::invalid_argument);
}

TEST(Gci, RatioHelpers) {
  EXPECT_DOUBLE_EQ(refinement_ratio_from_pitches(8e-3, 4e-3), 2.0);
  EXPECT_NEAR(refinement_ratio_from_counts(8000, 1000), 2.0, 1e-14);
  EXPECT_NEAR(refinement_ratio_from_counts(4000, 1000, 2), 2.0, 1e-14);
}
