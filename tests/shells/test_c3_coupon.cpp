// Case C3 (docs/cases.md): [0/90]s graphite/epoxy coupon, 0.308 m x 0.0254 m,
// ply thickness 0.125 mm (chosen; laminate 0.5 mm), one end clamped, the
// other pulled quasi-statically by a half-cosine velocity ramp.
// References and tolerances:
//   modulus: classical lamination theory (computed here), 2%;
//   first-ply failure (90 deg plies, matrix tension): Yt / E2, 5%;
//   final strength: source shell result 765.8 MPa, 10%;
//   kinetic energy < 1% and hourglass energy < 10% of internal energy
//   (docs/physics.md §9, docs/cases.md C3), checked from 0.05% strain until the
//   first erosion.
// The uniform-strain strength is Xt x (0 deg share) = 750 MPa: after
// first-ply failure the 90 deg plies carry no axial load. The abrupt
// stress release of first-ply failure leaves undamped stress waves (about
// +-3% local strain), so the 0 deg plies fail a little earlier (~733 MPa).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shell_test_util.h"

using namespace foisph::shells;
using foisph::shells::testing::run_steps;

namespace {
constexpr double kL = 0.308, kB = 0.0254, kTp = 0.125e-3;

/// Laminate Ex of [0/90]s from CLT: A = sum Qbar t, Ex = (A11 A22 - A12^2) / (A22 h).
double clt_modulus(const OrthotropicPly& p) {
  const double d = 1.0 - p.nu12 * p.nu21();
  const double Q11 = p.E1 / d, Q22 = p.E2 / d, Q12 = p.nu12 * p.E2 / d;
  const double A11 = 2 * kTp * (Q11 + Q22), A22 = A11, A12 = 4 * kTp * Q12;
  return (A11 * A22 - A12 * A12) / (A22 * 4 * kTp);
}
}  // namespace

TEST(C3Coupon, ModulusFirstPlyAndFinalStrength) {
  const OrthotropicPly ply = c3_graphite_epoxy();
  ShellPartSpec s;
  s.name = "coupon";
  s.geometry = RectangularPlate{.length = kL, .width = kB, .element_size = kB / 4};
  s.formulation.kind = ElementFormulation::reduced_bt;
  s.formulation.hourglass = HourglassControl::stiffness;
  s.formulation.hourglass_coefficient = 0.05;
  const std::string mat = "graphite-epoxy-C3";
  s.section = LayupSection{{{0.0, kTp, mat}, {90.0, kTp, mat}, {90.0, kTp, mat}, {0.0, kTp, mat}}};
  s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "x_min", .box = {}, .ids = {}}});
  const double t_ramp = 0.5e-3, t_end = 16e-3, eps_end = 0.012;
  const double v_pull = eps_end * kL / (t_end - 0.5 * t_ramp);
  s.prescribed.push_back(PrescribedVelocityBoundary{.nodes = NodeSelection{.set = "x_max", .box = {}, .ids = {}},
                                                    .velocity = {v_pull, 0.0, 0.0},
                                                    .ramp_time = t_ramp});
  // The 90 deg plies end with matrix failure only, so the coupon separates
  // when the two 0 deg plies have failed: erosion at 2 failed plies.
  s.erosion.failed_layers = 2;
  ShellModel m = build_shell_model(s, builtin_materials());
  const auto& clamp = m.node_set("x_min");
  const auto& pulled = m.node_set("x_max");
  const double x_end0 = m.positions()[pulled[0]].x();
  const double area = kB * 4 * kTp;

  m.compute_forces(0.0);
  const double dt = 0.9 * m.stable_time_step();
  std::vector<double> eps_hist, sig_hist;
  double sig_max = 0.0, eps_fpf = -1.0, max_ke_ratio = 0.0, max_hg_ratio = 0.0, eps_at_max = 0.0;
  bool separated = false;
  run_steps(m, static_cast<int>(t_end / dt), dt, nullptr, [&](const ShellModel& mm) {
    if (separated) return;
    const double eps = (mm.positions()[pulled[0]].x() - x_end0) / kL;
    double F = 0.0;
    for (int n : clamp) F += mm.forces()[n].x();
    const double sig = F / area;
    eps_hist.push_back(eps);
    sig_hist.push_back(sig);
    if (sig > sig_max) {
      sig_max = sig;
      eps_at_max = eps;
    }
    if (eps_fpf < 0.0) {
      for (int e = 0; e < mm.n_elements() && eps_fpf < 0.0; ++e)
        if (mm.layer_failure(e, 1) & matrix_tension) eps_fpf = eps;
    }
    const ShellEnergies en = mm.energies();
    if (eps > 5e-4 && mm.erosion_log().empty()) {
      max_ke_ratio = std::max(max_ke_ratio, en.kinetic / en.internal);
      max_hg_ratio = std::max(max_hg_ratio, std::abs(en.hourglass) / en.internal);
    }
    if (sig_max > 0.0 && sig < 0.1 * sig_max && eps > 5e-3) separated = true;
  });

  // modulus: least squares through the origin-free line on 0.05% .. 0.3% strain
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < eps_hist.size(); ++i) {
    if (eps_hist[i] < 5e-4 || eps_hist[i] > 3e-3) continue;
    sx += eps_hist[i];
    sy += sig_hist[i];
    sxx += eps_hist[i] * eps_hist[i];
    sxy += eps_hist[i] * sig_hist[i];
    ++n;
  }
  const double E_fit = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double E_clt = clt_modulus(ply);
  const double eps_fpf_ref = ply.Yt / ply.E2;
  std::printf(
      "C3: E = %.2f GPa (CLT %.2f GPa, source shell 81.40), first-ply failure at %.4e (Yt/E2 %.4e), "
      "strength %.1f MPa at strain %.4e (source shell 765.8), max KE/IE %.2e, max HG/IE %.2e, "
      "%zu erosions, %zu samples\n",
      E_fit / 1e9, E_clt / 1e9, eps_fpf, eps_fpf_ref, sig_max / 1e6, eps_at_max, max_ke_ratio, max_hg_ratio,
      m.erosion_log().size(), eps_hist.size());
  if (!m.erosion_log().empty()) {
    const auto& ev = m.erosion_log().front();
    std::printf("first erosion: element %d at t = %.4e s: %s\n", ev.element, ev.time, ev.reason.c_str());
  }
  EXPECT_NEAR(E_fit / E_clt, 1.0, 0.02);
  ASSERT_GT(eps_fpf, 0.0);
  EXPECT_NEAR(eps_fpf / eps_fpf_ref, 1.0, 0.05);
  EXPECT_NEAR(sig_max / 765.8e6, 1.0, 0.10);
  EXPECT_LT(max_ke_ratio, 0.01);
  EXPECT_LT(max_hg_ratio, 0.10);
  EXPECT_TRUE(separated);
  ASSERT_FALSE(m.erosion_log().empty());
  // final failure is fibre tension of the 0 deg plies
  const auto& ev = m.erosion_log().front();
  bool ft0 = false;
  for (const auto& l : ev.layers)
    if ((l.layer == 0 || l.layer == 3) && (l.modes & fibre_tension)) ft0 = true;
  EXPECT_TRUE(ft0) << ev.reason;
  EXPECT_GT(m.eroded_mass(), 0.0);
}
