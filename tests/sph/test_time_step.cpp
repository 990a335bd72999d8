// CFL time step (sph/time_step.h, docs/physics.md §2, Eq. 57).
//
// Reference: the formula evaluated by hand for each particle,
//   dt = C_cfl min_i h_i / (c_i + |v_i|), and for viscous materials also
//   0.125 rho_i h_i^2 / mu; exact to 1e-15 relative (same arithmetic).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sph/time_step.h"

namespace foisph::sph {
namespace {

TEST(TimeStep, CflMinimumOverParticles) {
  ParticleSet P;
  P.resize(3, false, false);
  P.h = {1e-3, 2e-3, 0.5e-3};
  P.c = {1480.0, 1480.0, 3000.0};
  P.v = {Vec3(0, 0, -228), Vec3(0, 0, -500), Vec3(3, 4, 0)};
  P.rho = {900.0, 900.0, 900.0};
  P.material = {0, 0, 0};
  Material m;
  m.viscosity = 0.0;
  const double dt = cfl_time_step(P, {m}, 0.3);
  const double expected =
      std::min({0.3 * 1e-3 / (1480.0 + 228.0), 0.3 * 2e-3 / (1480.0 + 500.0), 0.3 * 0.5e-3 / (3000.0 + 5.0)});
  EXPECT_NEAR(dt, expected, 1e-15 * expected);
}

// Force criterion (Monaghan 1992): dt <= 0.25 sqrt(h / |a|) with the
// contact force included; exact to 1e-15 relative.
TEST(TimeStep, ForceCriterion) {
  ParticleSet P;
  P.resize(1, false, false);
  P.h = {1e-3};
  P.c = {1480.0};
  P.m = {1e-3};
  P.a = {Vec3(0, 0, 1e9)};
  P.f_ext = {Vec3(0, 0, 1e6)};  // adds 1e9 m/s^2
  Material m;
  const double expected = 0.25 * std::sqrt(1e-3 / 2e9);
  ASSERT_LT(expected, 0.3 * 1e-3 / 1480.0);
  EXPECT_NEAR(cfl_time_step(P, {m}, 0.3), expected, 1e-15 * expected);
}

TEST(TimeStep, ViscousDiffusionLimit) {
  // A very viscous material: 0.125 rho h^2 / mu = 0.125 * 900 * 1e-6 / 10 = 1.125e-5 s
  // is below the CFL estimate 0.3 * 1e-3 / 1 = 3e-4 s.
  ParticleSet P;
  P.resize(1, true, false);
  P.h = {1e-3};
  P.c = {1.0};
  P.v = {Vec3::Zero()};
  P.rho = {900.0};
  P.material = {0};
  Material m;
  m.viscosity = 10.0;
  EXPECT_NEAR(cfl_time_step(P, {m}, 0.3), 1.125e-5, 1e-20);
  m.viscosity = 4e-3;  // the bird: the CFL estimate governs
  EXPECT_NEAR(cfl_time_step(P, {m}, 0.3), 3e-4, 1e-18);
}

TEST(TimeStep, NoParticlesIsInfinite) {
  ParticleSet P;
  EXPECT_EQ(cfl_time_step(P, {Material{}}, 0.3), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace foisph::sph
