// A blade with a metal leading-edge strip (docs/cases.md C5, "titanium
// leading-edge option"): one part, two sections.
// References and tolerances:
//   strip membership: the elements whose centre is within the width of the
//   leading edge, along the chord (exact);
//   mass: sum over sections of rho t A, the strip area being the first
//   chordwise column, span x mean chord / n_columns for a linear taper
//   (round-off, 1e-12 relative);
//   stable step: Eq. 55 with each section's own wave speed, the minimum
//   over elements (round-off);
//   a strip of the blade's own section changes nothing (bit-identical);
//   preloaded root force of an Al blade with a Ti strip of another
//   thickness: the centrifugal force of its mass, the Eq. 7 form
//   sigma_root A_root = sum m_i Omega^2 r_i, within 2% at every step (as C4).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "shell_test_util.h"

using namespace foisph::shells;
using foisph::shells::testing::hub_radial_force;
using foisph::shells::testing::run_steps;
using foisph::shells::testing::start_preloaded;

namespace {
constexpr double kOmega = 226.8, kRoot = 0.42, kTip = 1.42;

ShellPartSpec blade(double chord_root, double chord_tip, double t, bool strip, double strip_t, bool twisted = true) {
  ShellPartSpec s;
  s.name = "blade";
  s.geometry = FanBlade{.r_root = kRoot,
                        .r_tip = kTip,
                        .chord_root = chord_root,
                        .chord_tip = chord_tip,
                        .twist_root_deg = twisted ? 30.0 : 0.0,
                        .twist_tip_deg = twisted ? 15.0 : 0.0,
                        .element_size = 0.025};
  s.formulation.kind = ElementFormulation::full_2x2;
  s.section = IsotropicSection{.thickness_m = t, .material = "Al-6061-T6", .n_points = 3};
  if (strip)
    s.leading_edge = LeadingEdgeStrip{
        .width = 0.02, .section = IsotropicSection{.thickness_m = strip_t, .material = "Ti-6Al-4V", .n_points = 3}};
  s.rotation = RigidRotationBoundary{.nodes = NodeSelection{.set = "root", .box = {}, .ids = {}},
                                     .axis_point = Eigen::Vector3d::Zero(),
                                     .axis = Eigen::Vector3d::UnitZ(),
                                     .omega = kOmega};
  return s;
}

double rho(const char* name) { return density(builtin_materials().find(name)->second); }
}  // namespace

TEST(LeadingEdgeStrip, ElementsWithinTheWidthTakeTheStripSection) {
  // chord 0.2 -> 0.3 m in 12 columns: column centres at chord/24 (8.3-12.5 mm)
  // and 3 chord/24 (25-37.5 mm), so a 20 mm strip is the first column.
  // untwisted, so every element is a flat trapezoid
  const ShellModel m = build_shell_model(blade(0.2, 0.3, 0.01, true, 0.004, false), builtin_materials());
  ASSERT_EQ(m.n_sections(), 2);
  const auto& le = m.node_set("leading_edge");
  int n_strip = 0;
  for (int e = 0; e < m.n_elements(); ++e) {
    bool on_edge = false;
    for (int n : m.connectivity()[e]) on_edge = on_edge || std::find(le.begin(), le.end(), n) != le.end();
    EXPECT_EQ(m.element_section(e), on_edge ? 1 : 0) << "element " << e;
    n_strip += m.element_section(e);
  }
  EXPECT_EQ(n_strip, 40);  // one column of the 40 spanwise rows
  EXPECT_DOUBLE_EQ(m.element_thickness(0), 0.004);
  EXPECT_DOUBLE_EQ(m.thickness(0), 0.01);
  EXPECT_EQ(m.n_layers(), 3);

  const double span = kTip - kRoot, area = span * 0.25;  // mean chord 0.25 m
  const double strip_area = area / 12.0;
  const double expected = rho("Al-6061-T6") * 0.01 * (area - strip_area) + rho("Ti-6Al-4V") * 0.004 * strip_area;
  EXPECT_NEAR(m.total_mass(), expected, 1e-12 * expected);
}

TEST(LeadingEdgeStrip, StableStepIsTheSmallestOverBothSections) {
  const ShellModel m = build_shell_model(blade(0.2, 0.3, 0.01, true, 0.004), builtin_materials());
  const auto lib = builtin_materials();
  auto wave_speed = [](const auto& mat) { return std::sqrt(mat.E / (mat.rho * (1.0 - mat.nu * mat.nu))); };  // Eq. 55
  const double c_al = wave_speed(std::get<JohnsonCook>(lib.find("Al-6061-T6")->second));
  const double c_ti = wave_speed(std::get<JohnsonCook>(lib.find("Ti-6Al-4V")->second));
  ASSERT_NE(c_al, c_ti);
  double dt = 1e30;
  for (int e = 0; e < m.n_elements(); ++e)
    dt = std::min(dt, m.element_length(e) / (m.element_section(e) == 1 ? c_ti : c_al));
  EXPECT_DOUBLE_EQ(m.stable_time_step(), dt);
}

TEST(LeadingEdgeStrip, AStripOfTheBladesOwnSectionChangesNothing) {
  ShellPartSpec one = blade(0.2, 0.2, 0.01, false, 0.0);
  ShellPartSpec two = one;
  two.leading_edge = LeadingEdgeStrip{.width = 0.02, .section = one.section};
  ShellModel a = build_shell_model(one, builtin_materials()), b = build_shell_model(two, builtin_materials());
  ASSERT_EQ(b.n_sections(), 2);
  // spin up from rest without preload: the root drives a transient in every element
  const double dt = 0.9 * a.stable_time_step();
  a.compute_forces(0.0);
  b.compute_forces(0.0);
  run_steps(a, 300, dt, nullptr, nullptr);
  run_steps(b, 300, dt, nullptr, nullptr);
  for (int i = 0; i < a.n_nodes(); ++i) {
    ASSERT_EQ(a.positions()[i], b.positions()[i]) << "node " << i;
    ASSERT_EQ(a.velocities()[i], b.velocities()[i]) << "node " << i;
  }
  EXPECT_EQ(a.energies().internal, b.energies().internal);
}

TEST(LeadingEdgeStrip, PreloadedRootCarriesTheCentrifugalForceOfBothSections) {
  ShellModel m = build_shell_model(blade(0.2, 0.2, 0.01, true, 0.004), builtin_materials());
  double F_expected = 0.0;  // sum m_i Omega^2 r_i over the free nodes (the hub nodes carry their own)
  const auto& root = m.node_set("root");
  for (int i = 0; i < m.n_nodes(); ++i)
    if (std::find(root.begin(), root.end(), i) == root.end())
      F_expected += m.masses()[i] * kOmega * kOmega * m.positions()[i].head<2>().norm();
  ASSERT_TRUE(start_preloaded(m, 1e-6).converged);
  const double dt = 0.9 * m.stable_time_step();
  double worst = 0.0;
  run_steps(m, static_cast<int>(1e-3 / dt), dt, nullptr,
            [&](const ShellModel& mm) { worst = std::max(worst, std::abs(hub_radial_force(mm) / F_expected - 1.0)); });
  EXPECT_LT(worst, 0.02) << "expected " << F_expected << " N";
}
