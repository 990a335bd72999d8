// Noh implosion (Noh 1987, J. Comput. Phys. 72, §V) and the symmetric slab
// impact (docs/physics.md Eq. 32 with the momentum jump p = rho0 U_s u_p).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tools/verify/exact_noh.h"
#include "tools/verify/exact_slab.h"

using namespace foisph::verify;

// γ = 5/3, rho0 = 1, u0 = −1: shock speed 1/3; behind it rho = 4^j, at
// rest, e = 1/2, p = (γ − 1) rho e = 4^j / 3 (j = 1, 2, 3: 4, 16, 64).
TEST(ExactNoh, PostShockStates) {
  const double g = 5.0 / 3.0;
  const double rho[3] = {4.0, 16.0, 64.0};
  for (Symmetry s : {Symmetry::planar, Symmetry::cylindrical, Symmetry::spherical}) {
    const ExactNoh noh(g, 1.0, -1.0, s);
    const double expected = rho[dimension(s) - 1];
    EXPECT_NEAR(noh.shock_speed(), 1.0 / 3.0, 1e-15);
    const FlowState post = noh.at(0.1, 0.6);
    EXPECT_NEAR(post.rho, expected, 1e-12) << symmetry_name(s);
    EXPECT_EQ(post.u, 0.0);
    EXPECT_NEAR(post.e, 0.5, 1e-15);
    EXPECT_NEAR(post.p, expected / 3.0, 1e-12) << symmetry_name(s);
  }
}

// Spherical at t = 0.6: shock at r = t/3 = 0.2; ahead of it
// rho = (1 + t/r)^2, moving inwards at 1, cold.
TEST(ExactNoh, SphericalShockPositionAndPreShockCompression) {
  const ExactNoh noh(5.0 / 3.0, 1.0, -1.0, Symmetry::spherical);
  EXPECT_NEAR(noh.shock_radius(0.6), 0.2, 1e-15);
  EXPECT_NEAR(noh.at(0.1999, 0.6).rho, 64.0, 1e-12);
  const FlowState ahead = noh.at(0.4, 0.6);
  EXPECT_NEAR(ahead.rho, 6.25, 1e-12);  // (1 + 0.6/0.4)^2
  EXPECT_EQ(ahead.u, -1.0);
  EXPECT_EQ(ahead.p, 0.0);
  // Cylindrical: (1 + t/r)^1; planar: no compression ahead.
  EXPECT_NEAR(ExactNoh(5.0 / 3.0, 1.0, -1.0, Symmetry::cylindrical).at(0.4, 0.6).rho, 2.5, 1e-12);
  EXPECT_NEAR(ExactNoh(5.0 / 3.0, 1.0, -1.0, Symmetry::planar).at(0.4, 0.6).rho, 1.0, 1e-12);
  EXPECT_THROW(ExactNoh(5.0 / 3.0, 1.0, 1.0, Symmetry::spherical), std::invalid_argument);
}

// Water (rho0 = 1000, C = 1480, S = 1.92, docs/physics.md §3) at the two
// closing speeds: u_p = v/2; U_s = 1672 and 3400 m/s; p = 167.2 MPa and
// 3.4 GPa (hand values).
TEST(SlabImpact, WaterHugoniotPlateau) {
  const SlabMaterial water{1000.0, 1480.0, 1.92};
  const SlabImpact slow = symmetric_slab_impact(water, 200.0);
  EXPECT_DOUBLE_EQ(slow.particle_velocity, 100.0);
  EXPECT_NEAR(slow.shock_speed, 1672.0, 1e-9);
  EXPECT_NEAR(slow.pressure, 167.2e6, 1e-3);
  EXPECT_NEAR(slow.density, 1000.0 * 1672.0 / 1572.0, 1e-9);
  const SlabImpact fast = symmetric_slab_impact(water, 2000.0);
  EXPECT_NEAR(fast.shock_speed, 3400.0, 1e-9);
  EXPECT_NEAR(fast.pressure, 3.4e9, 1e-2);
  EXPECT_THROW(symmetric_slab_impact(water, 0.0), std::invalid_argument);
}

// The profile: shocks at x0 ± (U_s − u_p)(t − t_c), compressed and at rest
// between them, the slabs still at ±v/2 outside.
TEST(SlabImpact, ProfileAroundTheContact) {
  const SlabMaterial water{1000.0, 1480.0, 1.92};
  const double t = 2e-5 + 1e-6, tc = 1e-6;  // shocks 1572 * 2e-5 = 31.44 mm from x0
  const double x0 = 0.1;
  EXPECT_NEAR(slab_impact_at(water, 200.0, x0 + 0.031, t, x0, tc).p, 167.2e6, 1e-3);
  EXPECT_EQ(slab_impact_at(water, 200.0, x0 - 0.031, t, x0, tc).u, 0.0);
  const FlowState left = slab_impact_at(water, 200.0, x0 - 0.032, t, x0, tc);
  EXPECT_EQ(left.u, 100.0);
  EXPECT_EQ(left.p, 0.0);
  EXPECT_EQ(slab_impact_at(water, 200.0, x0 + 0.032, t, x0, tc).u, -100.0);
  EXPECT_EQ(slab_impact_at(water, 200.0, x0 + 0.001, 0.5 * tc, x0, tc).p, 0.0);  // before contact
}
