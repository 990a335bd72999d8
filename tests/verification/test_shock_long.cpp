// The shock suite at the finest pitch of docs/verification's study (label
// long, on demand: ctest -L long; about 3 minutes on 2 cores).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shock_figures.h"

namespace {

using namespace foisph::shock_tests;

// Noh (1987), spherical, gamma 5/3, rho0 1, u0 = -1 m/s, t = 0.6 s, at pitch
// 0.03 m (noh.toml otherwise: the default artificial viscosity, 155 080
// particles): the criteria, post-shock density within 15% of 64
// outside the wall-heating zone (mass-weighted over 0.5-0.85 R) and the
// shock radius (where u_r passes -0.5 m/s) within 10% of t/3; no NaN.
// Measured: +12.2% and +5.0%. The density passes 64 between 0.04 m (-11%)
// and 0.03 m: docs/verification/README.md says what that leaves open.
TEST(ShockSuiteLong, NohImplosionAtTheStudysFinestPitch) {
  const auto sim = run_scene("noh.toml", {"body.sphere.pitch=0.03"});
  ASSERT_TRUE(all_finite(sim->particles()));
  const NohFigures f = noh_figures(*sim);
  EXPECT_LT(std::abs(f.u_behind), 0.05);
  EXPECT_NEAR(f.post_shock_rho, 64.0, 0.15 * 64.0);
  EXPECT_NEAR(f.shock_radius, f.exact_radius, 0.10 * f.exact_radius);
  RecordProperty("shock_radius_error", std::to_string(f.shock_radius / f.exact_radius - 1.0));
  RecordProperty("post_shock_density", std::to_string(f.post_shock_rho));
}

}  // namespace
