// The shock suite at the finest pitch of docs/verification's study (label
// long, on demand: ctest -L long; Noh about 3, Sod about 5 minutes on 2 cores).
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

// Sod (1978) at the study's finest pitch, 0.0025 m (sod.toml's rule
// h = 2 pitch, the 15-pitch cross-section of run_study.sh, 90 000
// particles), read as at the scene's pitch (sod_figures): the issue's
// criteria, p* and u* within 3% of Toro's exact values on both sides of
// the contact, shock and contact within 2 h; besides, the undisturbed
// states within 1% and the right star state on the shock's
// Rankine-Hugoniot curve (Toro Eq. 4.21, 3%). Measured (particles in the
// windows): p* -2.0% left / +2.6% right, u* +0.3% / +0.3%; shock 0.5 h
// behind, contact 1.3 h ahead (where rho crosses in 0.01 m bins, 2 h wide
// at this pitch). L1(rho) against the pitch is docs/verification's table.
TEST(ShockSuiteLong, SodAtTheStudysFinestPitch) {
  const double pitch = 0.0025;
  const auto sim = run_scene("sod.toml", sod_overrides(pitch));
  ASSERT_TRUE(all_finite(sim->particles()));
  const SodFigures f = sod_figures(*sim, pitch);
  expect_sod_figures(f);
  EXPECT_NEAR(f.star_left.p, f.p_star, 0.03 * f.p_star);
  EXPECT_NEAR(f.star_right.p, f.p_star, 0.03 * f.p_star);
}

}  // namespace
