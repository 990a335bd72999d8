// The Sedov-Taylor similarity solution against published constants and its
// own conservation laws.
//   γ = 1.4, spherical: alpha = 0.851072 (Kamm & Timmes 2007, LA-UR-07-2849,
//   the energy that puts the shock at R = 1 at t = 1 for rho0 = 1), i.e.
//   xi0 = alpha^(-1/5) = 1.0328 (Taylor 1950: S(1.4) = 1.033).
//   γ = 5/3, spherical: xi0 = 1.15167 (Ostriker & McKee 1988, Rev. Mod.
//   Phys. 60, 1), alpha = xi0^-5 = 0.4936.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tools/verify/exact_sedov.h"

using namespace foisph::verify;

TEST(ExactSedov, PublishedEnergyConstants) {
  const ExactSedov air(1.4, Symmetry::spherical);
  EXPECT_NEAR(air.alpha(), 0.851072, 1e-3 * 0.851072);
  EXPECT_NEAR(air.xi0(), 1.0328, 1e-3 * 1.0328);
  const ExactSedov monatomic(5.0 / 3.0, Symmetry::spherical);
  EXPECT_NEAR(monatomic.xi0(), 1.15167, 1e-3 * 1.15167);
  EXPECT_NEAR(monatomic.alpha(), 0.4936, 1e-3 * 0.4936);
  // R(t) = xi0 (E t^2 / rho0)^(1/5).
  EXPECT_NEAR(air.shock_radius(0.851072, 1.0, 1.0), 1.0, 1e-3);
  EXPECT_NEAR(air.shock_radius(1.0, 1.0, 0.2), air.xi0() * std::pow(0.04, 0.2), 1e-12);
}

// Just behind the shock the state is the strong-shock jump: rho/rho0 =
// (γ+1)/(γ−1) (6 for γ = 1.4), u = 2D/(γ+1), p = 2 rho0 D²/(γ+1), to 1e-3.
TEST(ExactSedov, PostShockJump) {
  for (double g : {1.4, 5.0 / 3.0}) {
    const ExactSedov sedov(g, Symmetry::spherical);
    const double t = 0.3;
    const double R = sedov.shock_radius(1.0, 1.0, t);
    const double D = 0.4 * R / t;
    const FlowState behind = sedov.at(R * (1.0 - 1e-6), t, 1.0, 1.0);
    EXPECT_NEAR(behind.rho, (g + 1.0) / (g - 1.0), 1e-3 * (g + 1.0) / (g - 1.0)) << "gamma " << g;
    EXPECT_NEAR(behind.u, 2.0 * D / (g + 1.0), 1e-3 * D) << "gamma " << g;
    EXPECT_NEAR(behind.p, 2.0 * D * D / (g + 1.0), 1e-3 * D * D) << "gamma " << g;
    const FlowState ahead = sedov.at(R * (1.0 + 1e-6), t, 1.0, 1.0);
    EXPECT_EQ(ahead.rho, 1.0);
    EXPECT_EQ(ahead.p, 0.0);
  }
}

// Mass: the profile holds the swept-up gas, j ∫ psi xi^(j−1) dxi = 1, for
// every symmetry; to 1e-3 (the integration gives ~1e-9).
TEST(ExactSedov, MassFractionEverySymmetry) {
  for (double g : {1.2, 1.4, 5.0 / 3.0})
    for (Symmetry s : {Symmetry::planar, Symmetry::cylindrical, Symmetry::spherical})
      EXPECT_NEAR(ExactSedov(g, s).mass_fraction(), 1.0, 1e-3) << "gamma " << g << ", " << symmetry_name(s);
}

// In physical units (γ = 1.4, rho0 = 1, E = 1, t = 0.5), integrated here by
// the midpoint rule over the sampled profile independently of the
// library's integrals: ∫_0^R rho 4π r² dr = rho0 4/3 π R³ and
// ∫_0^R (rho u²/2 + p/(γ−1)) 4π r² dr = E, both to 1e-3.
TEST(ExactSedov, SphericalProfileConservesMassAndEnergy) {
  const double g = 1.4, t = 0.5;
  const ExactSedov sedov(g, Symmetry::spherical);
  const double R = sedov.shock_radius(1.0, 1.0, t);
  const int n = 20000;
  double mass = 0.0, energy = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * R / n;
    const FlowState f = sedov.at(r, t, 1.0, 1.0);
    const double shell = 4.0 * std::numbers::pi * r * r * R / n;
    mass += f.rho * shell;
    energy += (0.5 * f.rho * f.u * f.u + f.p / (g - 1.0)) * shell;
  }
  EXPECT_NEAR(mass / (4.0 / 3.0 * std::numbers::pi * R * R * R), 1.0, 1e-3);
  EXPECT_NEAR(energy, 1.0, 1e-3);
}

// Energy in the other symmetries (E per unit length, per unit area of the
// plane), same check with sigma_j = 2π r and 2.
TEST(ExactSedov, CylindricalAndPlanarEnergy) {
  const double g = 1.4, t = 0.5;
  for (Symmetry s : {Symmetry::planar, Symmetry::cylindrical}) {
    const ExactSedov sedov(g, s);
    const double R = sedov.shock_radius(1.0, 1.0, t);
    const int n = 20000;
    double energy = 0.0;
    for (int k = 0; k < n; ++k) {
      const double r = (k + 0.5) * R / n;
      const FlowState f = sedov.at(r, t, 1.0, 1.0);
      const double measure = (s == Symmetry::planar ? 2.0 : 2.0 * std::numbers::pi * r) * R / n;
      energy += (0.5 * f.rho * f.u * f.u + f.p / (g - 1.0)) * measure;
    }
    EXPECT_NEAR(energy, 1.0, 1e-3) << symmetry_name(s);
  }
  EXPECT_THROW(ExactSedov(1.0, Symmetry::spherical), std::invalid_argument);
}
