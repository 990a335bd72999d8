// Plate verification: static cantilever by dynamic relaxation against beam
// theory, and the first natural frequency of a simply supported plate
// against Kirchhoff plate theory (docs/physics.md §6 element formulations).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "shell_test_util.h"

using namespace foisph::shells;
using foisph::shells::testing::run_steps;
using foisph::shells::testing::steel_library;

namespace {

constexpr double kE = 200e9, kNu = 0.3, kRho = 7850.0;

ShellPartSpec cantilever_spec(ElementFormulation f) {
  ShellPartSpec s;
  s.name = "cantilever";
  s.geometry = RectangularPlate{.length = 1.0, .width = 0.1, .element_size = 0.05};
  s.formulation.kind = f;
  s.formulation.hourglass = HourglassControl::stiffness;
  s.formulation.hourglass_coefficient = 0.05;
  s.section = IsotropicSection{.thickness_m = 0.01, .material = "steel-elastic", .n_points = 5};
  s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "x_min", .box = {}, .ids = {}}});
  return s;
}

double cantilever_tip_deflection(ElementFormulation f, RelaxationResult& res) {
  ShellModel m = build_shell_model(cantilever_spec(f), steel_library());
  const double P = 10.0;  // N, total tip load along -z... applied +z
  const auto& tip = m.node_set("x_max");
  // consistent nodal shares of a uniform line load along the tip edge
  std::vector<double> share(tip.size(), 1.0 / (tip.size() - 1));
  share.front() *= 0.5;
  share.back() *= 0.5;
  auto load = [&](ShellModel& s) {
    auto fr = s.forces();
    for (std::size_t k = 0; k < tip.size(); ++k) fr[tip[k]].z() += P * share[k];
  };
  RelaxationSettings rs;
  rs.tolerance = 1e-8;
  rs.max_steps = 400000;
  res = relax_to_static(m, load, rs);
  double w = 0.0;
  for (int n : tip) w += m.positions()[n].z() / tip.size();
  return w;
}

}  // namespace

// Beam theory: delta = P L^3 / (3 E I), I = b t^3 / 12 (narrow strip: free
// anticlastic curvature, shear deflection ~1e-4 of bending). Tolerance 3%.
TEST(CantileverPlate, TipDeflectionBothFormulations) {
  const double I = 0.1 * std::pow(0.01, 3) / 12.0;
  const double delta = 10.0 * 1.0 / (3.0 * kE * I);
  for (auto f : {ElementFormulation::reduced_bt, ElementFormulation::full_2x2}) {
    RelaxationResult res;
    const auto t0 = std::chrono::steady_clock::now();
    const double w = cantilever_tip_deflection(f, res);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const char* name = f == ElementFormulation::reduced_bt ? "reduced_bt" : "full_2x2";
    std::printf("cantilever %s: tip %.6e m, beam theory %.6e m, ratio %.4f, %d steps, KE ratio %.2e, %.2f s\n", name, w,
                delta, w / delta, res.steps, res.ke_ratio, secs);
    EXPECT_TRUE(res.converged) << name;
    EXPECT_NEAR(w / delta, 1.0, 0.03) << name;
  }
}

// Kirchhoff plate, simply supported square a x a (Leissa 1969, NASA SP-160,
// Eq. 4.18): f11 = (pi / a^2) sqrt(D / (rho t)), D = E t^3 / (12 (1 - nu^2)).
// Free vibration from v_z = V0 sin(pi x/a) sin(pi y/a); the period comes from
// the zero crossings of the centre displacement. Tolerance 3%, both
// formulations. Energy health (docs/physics.md §9): kinetic + internal +
// hourglass work stays within 1% of the initial kinetic energy (no external
// work), hourglass work < 10% of peak internal energy.
TEST(SimplySupportedPlate, FirstNaturalFrequency) {
  const double a = 1.0, t = 0.01;
  for (auto form : {ElementFormulation::reduced_bt, ElementFormulation::full_2x2}) {
    const char* name = form == ElementFormulation::reduced_bt ? "reduced_bt" : "full_2x2";
    ShellPartSpec s;
    s.name = "ss-plate";
    s.geometry = RectangularPlate{.length = a, .width = a, .element_size = 0.05};
    s.formulation.kind = form;
    s.formulation.hourglass = HourglassControl::viscous;
    s.formulation.hourglass_coefficient = 0.05;
    s.section = IsotropicSection{.thickness_m = t, .material = "steel-elastic", .n_points = 5};
    for (const char* edge : {"x_min", "x_max", "y_min", "y_max"})
      s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = edge, .box = {}, .ids = {}},
                                      .dofs = {true, true, true, false, false, false}});
    ShellModel m = build_shell_model(s, steel_library());
    const double D = kE * t * t * t / (12.0 * (1.0 - kNu * kNu));
    const double f_exact = std::numbers::pi / (a * a) * std::sqrt(D / (kRho * t));
    // Mode shape velocity, with the matching rotation rates (no transverse
    // shear: theta_x = dw/dy, theta_y = -dw/dx) so no spurious shear mode starts.
    const double k = std::numbers::pi / a, V0 = 1e-3;
    for (int i = 0; i < m.n_nodes(); ++i) {
      const auto& x = m.positions()[i];
      m.velocities()[i].z() = V0 * std::sin(k * x.x()) * std::sin(k * x.y());
      m.angular_velocities()[i].x() = V0 * k * std::sin(k * x.x()) * std::cos(k * x.y());
      m.angular_velocities()[i].y() = -V0 * k * std::cos(k * x.x()) * std::sin(k * x.y());
    }
    const int centre = m.nearest_node({0.5 * a, 0.5 * a, 0.0});
    m.compute_forces(0.0);
    const double e0 = m.energies().kinetic;
    const double dt = 0.9 * m.stable_time_step();
    const int n = static_cast<int>(3.2 / f_exact / dt);
    std::vector<double> crossings;
    double w_prev = 0.0, worst_balance = 0.0, ie_peak = 0.0, hg = 0.0;
    run_steps(m, n, dt, nullptr, [&](const ShellModel& mm) {
      const double w = mm.positions()[centre].z();
      if (mm.time() > 0.1 / f_exact && (w_prev > 0.0) != (w > 0.0))
        crossings.push_back(mm.time() - dt * w / (w - w_prev));
      w_prev = w;
      const ShellEnergies en = mm.energies();
      worst_balance = std::max(worst_balance, std::abs(en.kinetic + en.internal + en.hourglass - e0) / e0);
      ie_peak = std::max(ie_peak, en.internal);
      hg = en.hourglass;
    });
    ASSERT_GE(crossings.size(), 4u);
    const double half_period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    const double f = 0.5 / half_period;
    std::printf(
        "SS plate %s: f = %.4f Hz, Kirchhoff %.4f Hz, ratio %.4f (%zu crossings); energy balance %.2e, "
        "hourglass/peak internal %.2e\n",
        name, f, f_exact, f / f_exact, crossings.size(), worst_balance, hg / ie_peak);
    EXPECT_NEAR(f / f_exact, 1.0, 0.03) << name;
    EXPECT_LT(worst_balance, 0.01) << name;
    EXPECT_LT(std::abs(hg) / ie_peak, 0.10) << name;
  }
}

// Large deflection (co-rotational kinematics): cantilever under a dead tip
// load with P L^2 / (E I) = 1. Inextensible elastica (Mattiasson 1981,
// Int. J. Numer. Meth. Eng. 17, Table 1): tip deflection w/L = 0.30172,
// tip shortening u/L = 0.05643. nu = 0 so strip and beam bending agree.
// Tolerance 3% on w, 5% on u (a difference of two lengths).
TEST(CantileverPlate, LargeDeflectionElastica) {
  MaterialLibrary lib = steel_library();
  lib["steel-nu0"] = ElasticLinearHardening{.E = kE, .nu = 0.0, .rho = kRho};
  for (auto f : {ElementFormulation::reduced_bt, ElementFormulation::full_2x2}) {
    ShellPartSpec s = cantilever_spec(f);
    s.section = IsotropicSection{.thickness_m = 0.01, .material = "steel-nu0", .n_points = 5};
    ShellModel m = build_shell_model(s, lib);
    const double I = 0.1 * std::pow(0.01, 3) / 12.0, P = kE * I;  // L = 1
    const auto& tip = m.node_set("x_max");
    std::vector<double> share(tip.size(), 1.0 / (tip.size() - 1));
    share.front() *= 0.5;
    share.back() *= 0.5;
    auto load = [&](ShellModel& sm) {
      auto fr = sm.forces();
      for (std::size_t k = 0; k < tip.size(); ++k) fr[tip[k]].z() += P * share[k];
    };
    RelaxationSettings rs;
    rs.tolerance = 1e-8;
    const RelaxationResult res = relax_to_static(m, load, rs);
    double w = 0.0, u = 0.0;
    for (int n : tip) {
      w += m.positions()[n].z() / tip.size();
      u += (1.0 - m.positions()[n].x()) / tip.size();
    }
    const char* name = f == ElementFormulation::reduced_bt ? "reduced_bt" : "full_2x2";
    std::printf("elastica %s: w/L %.5f (0.30172), u/L %.5f (0.05643), %d steps\n", name, w, u, res.steps);
    EXPECT_TRUE(res.converged) << name;
    EXPECT_NEAR(w / 0.30172, 1.0, 0.03) << name;
    EXPECT_NEAR(u / 0.05643, 1.0, 0.05) << name;
  }
}

// Energy health under an impact-like load (docs/physics.md §9): a clamped
// Al-6061-T6 plate (Johnson-Cook) given a smooth 100 m/s velocity bump.
// With no external work, kinetic + internal + hourglass (+ eroded) stays
// within 3% of the initial kinetic energy; hourglass work < 10% of internal
// energy for the reduced element (viscous, default coefficient); the
// reduced and full elements agree on the internal energy within 10%.
TEST(PlateImpact, EnergyHealthBothFormulations) {
  double ie[2] = {0.0, 0.0};
  for (auto f : {ElementFormulation::reduced_bt, ElementFormulation::full_2x2}) {
    ShellPartSpec s;
    s.name = "al-plate";
    s.geometry = RectangularPlate{.length = 0.2, .width = 0.2, .element_size = 0.005};
    s.formulation.kind = f;
    s.section = IsotropicSection{.thickness_m = 0.002, .material = "Al-6061-T6", .n_points = 5};
    for (const char* e : {"x_min", "x_max", "y_min", "y_max"})
      s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = e, .box = {}, .ids = {}}});
    ShellModel m = build_shell_model(s, builtin_materials());
    for (int i = 0; i < m.n_nodes(); ++i) {
      const auto& x = m.positions()[i];
      const double r = std::hypot(x.x() - 0.1, x.y() - 0.1);
      if (r < 0.03) m.velocities()[i].z() = 100.0 * std::pow(std::cos(0.5 * std::numbers::pi * r / 0.03), 2);
    }
    m.compute_forces(0.0);
    const double e0 = m.energies().kinetic;
    double dt = 0.9 * m.stable_time_step();
    int n = 0;
    while (m.time() < 1e-3) {
      run_steps(m, 1, dt, nullptr, nullptr);
      if (++n % 16 == 0) dt = 0.9 * m.stable_time_step();
    }
    const ShellEnergies en = m.energies();
    const double sum = en.kinetic + en.internal + en.hourglass + en.eroded();
    double ep = 0.0;
    for (int e = 0; e < m.n_elements(); ++e) ep = std::max(ep, m.element_plastic_strain(e));
    const int k = f == ElementFormulation::reduced_bt ? 0 : 1;
    ie[k] = en.internal;
    std::printf(
        "plate impact %s: KE0 %.3f J, KE %.3f IE %.3f HG %.3f eroded %.3f J, balance %.4f, HG/IE %.3f, "
        "max eps_p %.3f\n",
        k ? "full_2x2" : "reduced_bt", e0, en.kinetic, en.internal, en.hourglass, en.eroded(), sum / e0,
        en.hourglass / en.internal, ep);
    EXPECT_NEAR(sum / e0, 1.0, 0.03);
    EXPECT_LT(en.hourglass / en.internal, 0.10);
    EXPECT_GT(ep, 0.01);
  }
  EXPECT_NEAR(ie[0] / ie[1], 1.0, 0.10);
}
