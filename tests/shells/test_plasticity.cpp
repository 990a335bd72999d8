// Plane-stress radial return under uniaxial stress (sigma_yy = 0 enforced
// by iterating the transverse strain) against the analytic flow curves:
// linear hardening (Eq. 23) and Johnson-Cook (Eq. 64) at the reference
// rate and room temperature; damage reaches 1 at the failure strain
// (Eq. 23 eps_f; Eq. 65 at triaxiality 1/3). Tolerances: 1e-6 relative on
// stress (return-map solver tolerance), one strain increment on failure.
#include <gtest/gtest.h>

#include <cmath>

#include "shells/point_laws.h"

using namespace foisph::shells;

namespace {
/// One uniaxial increment: find de_yy with sigma_yy = 0 (secant).
template <class M>
void uniaxial_step(const M& m, PointState& st, double dexx, double dt, double nu) {
  auto syy = [&](double deyy) {
    PointState t = st;
    const double de[5] = {dexx, deyy, 0, 0, 0};
    update_metal_point(m, t, de, dt);
    return t.s[1];
  };
  double a = -nu * dexx, b = -0.5 * dexx;
  double fa = syy(a), fb = syy(b);
  for (int i = 0; i < 60 && std::abs(fb) > 1e-6 && fb != fa; ++i) {
    const double c = b - fb * (b - a) / (fb - fa);
    a = b;
    fa = fb;
    b = c;
    fb = syy(b);
  }
  const double de[5] = {dexx, b, 0, 0, 0};
  update_metal_point(m, st, de, dt);
}
}  // namespace

TEST(LinearHardening, UniaxialFlowCurveAndFailure) {
  ElasticLinearHardening m{.E = 200e9, .nu = 0.3, .rho = 7850, .sigma0 = 250e6, .Etan = 2e9, .eps_fail = 0.2};
  PointState st;
  double eps = 0.0;
  const double d = 1e-4;
  bool failed = false;
  while (eps < 0.25 && !failed) {
    uniaxial_step(m, st, d, 1e-3, m.nu);
    eps += d;
    if (st.flags & point_failed) {
      failed = true;
      break;
    }
    EXPECT_NEAR(st.s[1], 0.0, 1.0);
    const double analytic = eps <= m.sigma0 / m.E ? m.E * eps : m.sigma0 + m.Etan * (eps - m.sigma0 / m.E);
    ASSERT_NEAR(st.s[0] / analytic, 1.0, 1e-6) << "eps = " << eps;
    EXPECT_NEAR(st.eps_p, std::max(0.0, eps - st.s[0] / m.E), 1e-9);
    EXPECT_NEAR(st.damage, st.eps_p / m.eps_fail, 1e-12);
  }
  ASSERT_TRUE(failed);
  EXPECT_NEAR(st.eps_p, m.eps_fail, d);
  EXPECT_EQ(st.s[0], 0.0);
}

TEST(JohnsonCook, UniaxialFlowCurveAndDamage) {
  const JohnsonCook jc = ti6al4v_johnson_cook();
  // Uniaxial tension: triaxiality 1/3, reference rate (dt makes the rate
  // 0.1 1/s, below eps_dot0 = 1, so the rate factor is exactly 1).
  const double ef = jc.D1 + jc.D2 * std::exp(jc.D3 / 3.0);
  PointState st;
  const double d = 1e-4, dt = 1e-3;
  bool failed = false;
  int plastic_steps = 0;
  for (int i = 0; i < 3000; ++i) {
    uniaxial_step(jc, st, d, dt, jc.nu);
    if (st.flags & point_failed) {
      failed = true;
      break;
    }
    if (st.eps_p > 0.0) {
      ++plastic_steps;
      const double flow = jc.A + jc.B * std::pow(st.eps_p, jc.n);
      ASSERT_NEAR(st.s[0] / flow, 1.0, 1e-6);
      EXPECT_NEAR(st.damage, st.eps_p / ef, 1e-6);
    }
  }
  EXPECT_GT(plastic_steps, 100);
  ASSERT_TRUE(failed);
  EXPECT_NEAR(st.eps_p, ef, 2 * d) << "eps_f (Eq. 65) = " << ef;
  EXPECT_GE(st.damage, 1.0);
}

// Eq. 64 rate and temperature factors at one point: an increment at
// 1000 x eps_dot0 raises the flow stress by 1 + C ln(1000).
TEST(JohnsonCook, RateFactor) {
  JohnsonCook jc = al6061_t6_johnson_cook();
  jc.B = 0.0;  // flat flow curve isolates the rate factor
  PointState st;
  const double dt = 1e-6, d = 1e-3;  // rate ~ 1000 1/s
  for (int i = 0; i < 40; ++i) uniaxial_step(jc, st, d, dt, jc.nu);
  // the equivalent rate of the last increment, as the law computes it
  const double vm = von_mises_plane(st.s[0], st.s[1], st.s[2]);
  EXPECT_GT(vm / jc.A, 1.0 + jc.C * std::log(900.0));
  EXPECT_LT(vm / jc.A, 1.0 + jc.C * std::log(1200.0));
}
