// The elastic fast path of a laminate point (shells/elastic_point.h).
//
// 1. The section stiffness it uses is classical lamination theory's
//    (Jones, Mechanics of Composite Materials, 2nd ed., §4.2-4.3): for the
//    quasi-isotropic laminate [0/45/-45/90]s, A11 = A22, A16 = A26 = 0 and
//    A66 = (A11 - A12) / 2; B = 0 for any symmetric laminate; A11 of a
//    unidirectional laminate is Q11 t. Tolerance 1e-12 of A11 (round-off).
// 2. Its bound holds: from ply stresses anywhere inside the box, any
//    accumulated strain the bound admits (sum lambda_j |P_j| <= 1) leaves
//    every ply below every Chang-Chang index (docs/physics.md §5, Eq. 24-27),
//    and a strain four times as large fails some ply (the bound is not
//    vacuous).
// 3. A laminate strip pulled and bent past first-ply failure to erosion
//    gives the ply update's result with the fast path on: positions within
//    1e-9 of the largest displacement at every step before the first ply
//    fails and at the end, first failure at the same step, the same eroded
//    elements, ply stresses within 1e-9 of the largest, the strain energy
//    (the work of the resultants) within 1e-9 of its largest at every
//    step; and the fast path
//    carried most of the points before the failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "shell_test_util.h"
#include "shells/elastic_point.h"

using namespace foisph::shells;
using foisph::shells::testing::run_steps;

namespace {

PlyBatch batch_of(const std::vector<double>& angles_deg, double t_ply) {
  const PlyLaw law(c3_graphite_epoxy());
  PlyBatch B;
  B.usable = true;
  const double h = t_ply * static_cast<double>(angles_deg.size());
  for (std::size_t k = 0; k < angles_deg.size(); ++k) {
    const double th = angles_deg[k] * std::acos(-1.0) / 180.0;
    B.add(-0.5 * h + (static_cast<double>(k) + 0.5) * t_ply, t_ply, std::cos(th), std::sin(th), law);
  }
  return B;
}

}  // namespace

TEST(ElasticSection, StiffnessIsClassicalLaminationTheory) {
  const double t = 0.2e-3;
  const ElasticSection qi = make_elastic_section(batch_of({0, 45, -45, 90, 90, -45, 45, 0}, t));
  ASSERT_TRUE(qi.usable);
  const double A11 = qi.K[0][0], tol = 1e-12 * A11;
  EXPECT_NEAR(qi.K[1][1], A11, tol);
  EXPECT_NEAR(qi.K[0][2], 0.0, tol);
  EXPECT_NEAR(qi.K[1][2], 0.0, tol);
  EXPECT_NEAR(qi.K[2][2], 0.5 * (A11 - qi.K[0][1]), tol);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(qi.K[i][3 + j], 0.0, tol * t) << "B" << i << j;
      EXPECT_NEAR(qi.K[3 + i][j], 0.0, tol * t) << "B" << i << j;
    }
  const ElasticSection ud = make_elastic_section(batch_of({0, 0, 0, 0}, t));
  const PlyLaw law(c3_graphite_epoxy());
  EXPECT_NEAR(ud.K[0][0], law.intact.Q11 * 4 * t, 1e-12 * ud.K[0][0]);
}

TEST(ElasticSection, TheBoundKeepsEveryPlyIntact) {
  const std::vector<double> angles = {0, 45, -45, 90, 30, -60, 90, 0};
  const PlyBatch B = batch_of(angles, 0.5e-3);
  const ElasticSection S = make_elastic_section(B);
  ASSERT_TRUE(S.usable);
  const PlyLaw law(c3_graphite_epoxy());
  const int n = B.size();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int n_failed_at_4x = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // plies somewhere inside their boxes, all intact
    std::vector<PointState> pts(n);
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c) {
        const double lo = S.lo[k * 3 + c], hi = S.hi[k * 3 + c];
        pts[k].s[c] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * 0.95 * u(rng);
      }
    const double zero[3] = {}, zero2[2] = {};
    ElasticPoint p;
    elastic_restart(S, pts.data(), n, zero, zero, zero2, p);
    ASSERT_TRUE(p.live);
    // a strain the bound just admits, in a random direction
    double dir[8], b = 0.0;
    for (int j = 0; j < 8; ++j) dir[j] = u(rng) * (j < 3 ? 1e-3 : j < 6 ? 1.0 : 1e-3);
    for (int j = 0; j < 6; ++j) b += p.lambda[j] * std::abs(dir[j]);
    for (double scale : {1.0 / b, 4.0 / b}) {
      double P[8];
      for (int j = 0; j < 8; ++j) P[j] = scale * dir[j];
      bool any_failed = false;
      for (int k = 0; k < n; ++k) {
        double ds[5];
        intact_ply_increment(B, k, P, ds);
        const PlyStress s{pts[k].s[0] + ds[0], pts[k].s[1] + ds[1], pts[k].s[2] + ds[2], 0.0, 0.0};
        const std::uint8_t modes = chang_chang_modes(law, s);
        if (scale * b <= 1.0 + 1e-12) {
          ASSERT_EQ(modes, 0) << "trial " << trial << " ply " << k;
        }
        any_failed = any_failed || modes != 0;
      }
      if (scale * b > 1.0 + 1e-12 && any_failed) ++n_failed_at_4x;
    }
  }
  EXPECT_GT(n_failed_at_4x, 0);
}

namespace {

struct StripRun {
  std::vector<std::vector<Eigen::Vector3d>> x;  // per step
  int first_failure_step = -1;
  std::vector<int> eroded;
  std::vector<std::array<double, 5>> layer_stress;  // end, per element and ply
  double fast_share_before_failure = 0.0;
  std::vector<double> internal;  // strain energy per step
};

StripRun pull_and_bend(ElementFormulation f, bool fast) {
  ShellPartSpec s;
  s.name = "strip";
  s.geometry = RectangularPlate{.length = 0.2, .width = 0.05, .element_size = 0.0125};
  s.formulation.kind = f;
  LayupSection lay;
  for (double a : {0.0, 45.0, -45.0, 90.0, 90.0, -45.0, 45.0, 0.0})
    lay.plies.push_back({a, 0.25e-3, "graphite-epoxy-C3"});
  s.section = lay;
  s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "x_min", .box = {}, .ids = {}}});
  s.prescribed.push_back(PrescribedVelocityBoundary{
      .nodes = NodeSelection{.set = "x_max", .box = {}, .ids = {}}, .velocity = {2.0, 0.0, 3.0}, .ramp_time = 2e-4});
  ShellModel m = build_shell_model(s, builtin_materials());
  m.set_elastic_fast_path(fast);
  m.compute_forces(0.0);
  const double dt = 0.9 * m.stable_time_step();
  StripRun r;
  int step = 0;
  double fast_points = 0.0, all_points = 0.0;
  run_steps(m, static_cast<int>(1.5e-3 / dt), dt, nullptr, [&](const ShellModel& mm) {
    r.x.emplace_back(mm.positions().begin(), mm.positions().end());
    r.internal.push_back(mm.energies().internal + mm.energies().eroded_internal);
    if (r.first_failure_step < 0 && mm.first_failed_element() >= 0) r.first_failure_step = step;
    if (r.first_failure_step < 0) {
      fast_points += mm.n_elastic_points();
      all_points += mm.n_elements() * mm.n_inplane_points();
    }
    ++step;
  });
  for (const ErosionEvent& ev : m.erosion_log()) r.eroded.push_back(ev.element);
  for (int e = 0; e < m.n_elements(); ++e)
    for (int k = 0; k < m.n_layers(); ++k) r.layer_stress.push_back(m.layer_stress(e, k));
  r.fast_share_before_failure = all_points > 0.0 ? fast_points / all_points : 0.0;
  return r;
}

void expect_same_run(ElementFormulation f) {
  const StripRun on = pull_and_bend(f, true), off = pull_and_bend(f, false);
  ASSERT_GT(off.first_failure_step, 0) << "the strip must fail a ply";
  ASSERT_FALSE(off.eroded.empty()) << "the strip must erode";
  EXPECT_EQ(on.first_failure_step, off.first_failure_step);
  EXPECT_EQ(on.eroded, off.eroded);
  EXPECT_GT(on.fast_share_before_failure, 0.5);
  EXPECT_EQ(off.fast_share_before_failure, 0.0);
  ASSERT_EQ(on.x.size(), off.x.size());
  double scale = 0.0;
  for (std::size_t i = 0; i < off.x.back().size(); ++i) scale = std::max(scale, (off.x.back()[i] - off.x[0][i]).norm());
  auto worst = [&](std::size_t step) {
    double d = 0.0;
    for (std::size_t i = 0; i < on.x[step].size(); ++i) d = std::max(d, (on.x[step][i] - off.x[step][i]).norm());
    return d;
  };
  for (int step = 0; step < off.first_failure_step; ++step) ASSERT_LT(worst(step), 1e-9 * scale) << "step " << step;
  EXPECT_LT(worst(off.x.size() - 1), 1e-9 * scale);
  const double e_scale = *std::max_element(off.internal.begin(), off.internal.end());
  for (std::size_t step = 0; step < off.internal.size(); ++step)
    ASSERT_NEAR(on.internal[step], off.internal[step], 1e-9 * e_scale) << "step " << step;
  double smax = 0.0, dmax = 0.0;
  for (std::size_t i = 0; i < off.layer_stress.size(); ++i)
    for (int c = 0; c < 5; ++c) {
      smax = std::max(smax, std::abs(off.layer_stress[i][c]));
      dmax = std::max(dmax, std::abs(on.layer_stress[i][c] - off.layer_stress[i][c]));
    }
  EXPECT_LT(dmax, 1e-9 * smax);
  std::printf("first ply failure at step %d of %zu, %zu eroded, fast path %.0f%% of points before it\n",
              off.first_failure_step, off.x.size(), off.eroded.size(), 100 * on.fast_share_before_failure);
}

}  // namespace

TEST(ElasticFastPath, GivesThePlyUpdatesResultOneGaussPoint) { expect_same_run(ElementFormulation::reduced_bt); }
TEST(ElasticFastPath, GivesThePlyUpdatesResultFullyIntegrated) { expect_same_run(ElementFormulation::full_2x2); }
