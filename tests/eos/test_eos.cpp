// Equations of state against hand computations (docs/physics.md §3).
#include <gtest/gtest.h>

#include <cmath>

#include "eos/eos.h"

using namespace foisph::eos;

namespace {
MieGruneisen bird_eos() { return MieGruneisen{.rho0 = 900.0, .C = 1480.0, .S1 = 1.92, .gamma0 = 0.28}; }
}  // namespace

// docs/physics.md §3: for small mu the squared-denominator Grüneisen form
// reduces to p = rho0 C^2 mu (E = 0). Relative tolerance 1e-5 at mu = 1e-6
// (the next term is O(mu)).
TEST(MieGruneisen, SmallCompressionIsLinear) {
  const MieGruneisen eos = bird_eos();
  for (double mu : {1e-6, -1e-6, 1e-8}) {
    const double rho = 900.0 * (1.0 + mu);
    const EosResult r = eos.evaluate(rho, 0.0);
    EXPECT_NEAR(r.p / (900.0 * 1480.0 * 1480.0 * mu), 1.0, 1e-5) << "mu = " << mu;
    EXPECT_NEAR(std::sqrt(r.c2), 1480.0, 1e-2);
  }
}

// Hand computation of Eq. 36 (squared denominator) at mu = 0.2, e = 1000 J/kg:
// A = rho0 C^2 mu (1 + (1 - g0/2) mu - a/2 mu^2) = 900*1480^2*0.2*(1 + 0.86*0.2)
// D = 1 - 0.92*0.2 = 0.816; p = A/D^2 + g0 rho0 e.
TEST(MieGruneisen, CompressedBranchHandValue) {
  const MieGruneisen eos = bird_eos();
  const double A = 900.0 * 1480.0 * 1480.0 * 0.2 * (1.0 + 0.86 * 0.2);
  const double expected = A / (0.816 * 0.816) + 0.28 * 900.0 * 1000.0;
  EXPECT_NEAR(eos.evaluate(1080.0, 1000.0).p / expected, 1.0, 1e-12);
}

// Expanded branch (mu <= 0): p = rho0 C^2 mu + (g0 + a mu) rho0 e, ice constants (Table A-3).
TEST(MieGruneisen, ExpandedBranchIce) {
  const MieGruneisen ice{.rho0 = 900.0, .C = 3610.0, .gamma0 = -0.65, .a = 0.92};
  const double mu = -0.01, e = 500.0;
  const double expected = 900.0 * 3610.0 * 3610.0 * mu + (-0.65 + 0.92 * mu) * 900.0 * e;
  EXPECT_NEAR(ice.evaluate(900.0 * (1 + mu), e).p, expected, 1e-9 * std::abs(expected));
}

// The analytic sound speed equals the numerical isentropic derivative
// c^2 = dp/drho + p/rho^2 dp/de (central differences, relative 1e-6).
TEST(MieGruneisen, SoundSpeedMatchesNumericalDerivative) {
  const MieGruneisen eos{.rho0 = 900.0, .C = 1480.0, .S1 = 1.92, .S2 = 0.1, .S3 = 0.05, .gamma0 = 0.28, .a = 0.2};
  for (double rho : {850.0, 950.0, 1200.0}) {
    const double e = 2e4, drho = 1e-4 * rho, dE = 1e-2;
    const double dpdrho = (eos.evaluate(rho + drho, e).p - eos.evaluate(rho - drho, e).p) / (2 * drho);
    const double dpde = (eos.evaluate(rho, e + dE).p - eos.evaluate(rho, e - dE).p) / (2 * dE);
    const EosResult r = eos.evaluate(rho, e);
    EXPECT_NEAR(r.c2, dpdrho + r.p / (rho * rho) * dpde, 1e-6 * r.c2) << "rho = " << rho;
  }
}

// Rigid-wall Hugoniot check of the EOS itself: on the shocked state of a
// water-like bird (Us = C + S1 u, rho1 = rho0 Us/(Us-u), Eq. 19/32) the
// cold (E = 0) Grüneisen pressure is within 10% of rho0 Us u (the E term
// and the cubic correction account for the rest).
TEST(MieGruneisen, ShockStateNearHugoniot) {
  const MieGruneisen eos = bird_eos();
  const double u = 228.0, Us = 1480.0 + 1.92 * u;
  const double rho1 = 900.0 * Us / (Us - u);
  const double PH = 900.0 * Us * u;  // 393.5 MPa
  EXPECT_NEAR(eos.evaluate(rho1, 0.0).p / PH, 1.0, 0.10);
}

// Ideal gas through the polynomial EOS (Eq. 34, C4 = C5 = gamma-1):
// p = (gamma-1) rho e and c^2 = gamma p / rho. Air, Table 8-1.
TEST(Polynomial, IdealGas) {
  const Polynomial air = Polynomial::ideal_gas(1.20, 1.4);
  const double e = 101325.0 / (0.4 * 1.20);
  const EosResult r = air.evaluate(1.20, e);
  EXPECT_NEAR(r.p, 101325.0, 1e-8);
  EXPECT_NEAR(r.c2, 1.4 * 101325.0 / 1.20, 1e-6);
  const EosResult r2 = air.evaluate(1.5, e);
  EXPECT_NEAR(r2.p, 0.4 * 1.5 * e, 1e-8);
}

// Polynomial with all coefficients: hand value at mu = 0.1, E = rho0 e.
TEST(Polynomial, HandValue) {
  const Polynomial eos{.rho0 = 1000.0, .C0 = 1e5, .C1 = 2e9, .C2 = 3e9, .C3 = 4e9, .C4 = 0.5, .C5 = 0.2, .C6 = 0.1};
  const double mu = 0.1, e = 100.0, E = 1000.0 * e;
  const double expected = 1e5 + 2e9 * mu + 3e9 * mu * mu + 4e9 * mu * mu * mu + (0.5 + 0.2 * mu + 0.1 * mu * mu) * E;
  EXPECT_NEAR(eos.evaluate(1100.0, e).p, expected, 1e-6 * expected);
}

// Tabulated ice (Table A-2): loading on the first segment is linear with
// K = 8.96 GPa, the plateau holds 68.95 MPa, and unloading from the
// plateau follows K(eps_min) (LS-DYNA *EOS_TABULATED_COMPACTION).
TEST(Tabulated, IceLoadingPlateauAndUnloading) {
  const Tabulated ice = Tabulated::ice(900.0);
  double eps_min = 0.0;
  // eps_v = -0.004 (loading, first segment): p = 8.96e9 * 0.004 (table is linear there)
  const double rho_a = 900.0 / std::exp(-0.004);
  const double pa = 68.95e6 * 0.004 / 0.007692;
  EXPECT_NEAR(ice.evaluate(rho_a, 0.0, eps_min).p, pa, 1e-6 * pa);
  EXPECT_NEAR(eps_min, -0.004, 1e-12);
  // eps_v = -0.02 (plateau): p = 68.95 MPa
  const double rho_b = 900.0 / std::exp(-0.02);
  EXPECT_NEAR(ice.evaluate(rho_b, 0.0, eps_min).p, 68.95e6, 1.0);
  // K at eps_min = -0.02 between 8.96 (at -0.007692) and 2.21 GPa (at -0.03125)
  const double K = 8.96e9 + (2.21e9 - 8.96e9) * (-0.02 + 0.007692) / (-0.03125 + 0.007692);
  EXPECT_NEAR(ice.evaluate(rho_b, 0.0, eps_min).c2, K / rho_b, 1e-6 * K / rho_b);
  // Unload to eps_v = -0.015: p = 68.95e6 - K * (0.005)
  const double rho_c = 900.0 / std::exp(-0.015);
  EXPECT_NEAR(ice.evaluate(rho_c, 0.0, eps_min).p, 68.95e6 - K * 0.005, 1e-3 * 68.95e6);
  EXPECT_NEAR(eps_min, -0.02, 1e-12);  // history unchanged by unloading
  // Far compression never exceeds the table's 68.95 MPa.
  EXPECT_LE(ice.evaluate(1500.0, 0.0, eps_min).p, 68.95e6 + 1.0);
}

TEST(Tabulated, RejectsBadTables) {
  EXPECT_THROW(Tabulated(900.0, {{0.0, 0.0, 1e9}}), std::invalid_argument);
  EXPECT_THROW(Tabulated(900.0, {{0.0, 0.0, 1e9}, {0.1, 1e6, 1e9}}), std::invalid_argument);
  EXPECT_THROW(Tabulated(900.0, {{0.0, 0.0, 1e9}, {-0.1, 1e6, 0.0}}), std::invalid_argument);
}
