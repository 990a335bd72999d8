// The exact Riemann solver against Toro, Riemann Solvers and Numerical
// Methods for Fluid Dynamics (3rd ed.), Table 4.2 (data) and Table 4.3
// (star states), γ = 1.4.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tools/verify/exact_riemann.h"

using namespace foisph::verify;

namespace {

struct ToroTest {
  GasState left, right;
  double p_star, u_star, rho_star_left, rho_star_right;
};

// Toro Table 4.2 / 4.3.
const ToroTest toro[5] = {
    {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557},
    {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.0, 0.02185, 0.02185},
    {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924},
    {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633, 5.99242, 0.57511},
    {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 8.68975, 14.2823, 31.0426},
};

// Relative 1e-4, or half a unit of the last printed digit where Toro gives
// fewer than five significant figures (test 2: 0.00189, 0.02185).
void expect_published(double value, double published, double last_digit, const char* what, int test) {
  const double tolerance = std::max(1e-4 * std::abs(published), 0.5 * last_digit);
  EXPECT_NEAR(value, published, tolerance) << what << ", Toro test " << test;
}

}  // namespace

TEST(ExactRiemann, ToroTable43StarStates) {
  for (int k = 0; k < 5; ++k) {
    const ToroTest& t = toro[k];
    const ExactRiemann r(t.left, t.right, 1.4);
    const bool test2 = k == 1;
    expect_published(r.p_star(), t.p_star, test2 ? 1e-5 : 0.0, "p*", k + 1);
    if (test2)
      EXPECT_NEAR(r.u_star(), 0.0, 1e-12) << "u*, Toro test 2 (symmetric)";
    else
      expect_published(r.u_star(), t.u_star, 0.0, "u*", k + 1);
    expect_published(r.rho_star_left(), t.rho_star_left, test2 ? 1e-5 : 0.0, "rho*L", k + 1);
    expect_published(r.rho_star_right(), t.rho_star_right, test2 ? 1e-5 : 0.0, "rho*R", k + 1);
    EXPECT_LE(r.iterations(), 10) << "Newton iterations, Toro test " << k + 1;
  }
}

// Sod at t = 0.2 (Toro test 1, x0 = 0.5): the four constant states at points
// between the waves (rarefaction tail 0.486, contact 0.685, shock 0.850).
TEST(ExactRiemann, SodProfilePlateaus) {
  const ExactRiemann r({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  auto at = [&](double x) { return r.at(x, 0.2, 0.5); };
  EXPECT_DOUBLE_EQ(at(0.2).rho, 1.0);
  EXPECT_NEAR(at(0.6).rho, 0.42632, 1e-4 * 0.42632);
  EXPECT_NEAR(at(0.75).rho, 0.26557, 1e-4 * 0.26557);
  EXPECT_DOUBLE_EQ(at(0.9).rho, 0.125);
  EXPECT_NEAR(at(0.6).p, 0.30313, 1e-4 * 0.30313);
  EXPECT_NEAR(at(0.75).u, 0.92745, 1e-4 * 0.92745);
  // e = p / ((γ − 1) rho): 2.5 in the left state, 2 in the right one.
  EXPECT_DOUBLE_EQ(at(0.2).e, 2.5);
  EXPECT_DOUBLE_EQ(at(0.9).e, 2.0);
}

// Inside the left fan the flow is isentropic (p/rho^γ = pL/rhoL^γ) and
// carries the Riemann invariant u + 2c/(γ − 1) = 2 cL/(γ − 1) (Toro §4.4.2);
// the fan joins the left and star states continuously.
TEST(ExactRiemann, SodRarefactionFanInvariants) {
  const double g = 1.4;
  const ExactRiemann r({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, g);
  const double cL = std::sqrt(g);
  const double head = -cL;
  const double c_star = std::sqrt(g * r.p_star() / r.rho_star_left());
  const double tail = r.u_star() - c_star;
  for (int k = 1; k < 10; ++k) {
    const double s = head + (tail - head) * k / 10.0;
    const FlowState f = r.sample(s);
    EXPECT_NEAR(f.p / std::pow(f.rho, g), 1.0, 1e-12) << "s = " << s;
    EXPECT_NEAR(f.u + 2.0 * std::sqrt(g * f.p / f.rho) / (g - 1.0), 2.0 * cL / (g - 1.0), 1e-12) << "s = " << s;
  }
  EXPECT_NEAR(r.sample(head + 1e-12).rho, 1.0, 1e-9);
  EXPECT_NEAR(r.sample(tail - 1e-12).rho, r.rho_star_left(), 1e-9);
}

// Toro Eq. 4.40: 2(cL + cR)/(γ − 1) ≤ uR − uL creates vacuum, refused.
TEST(ExactRiemann, VacuumIsRefused) {
  try {
    ExactRiemann({1.0, -10.0, 0.4}, {1.0, 10.0, 0.4}, 1.4);
    FAIL() << "vacuum accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vacuum"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ExactRiemann({-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, 1.4), std::invalid_argument);
  EXPECT_THROW(ExactRiemann({1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, 1.0), std::invalid_argument);
}
