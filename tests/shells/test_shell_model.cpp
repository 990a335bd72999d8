// Shell model mechanics that need no reference solution: objectivity of the
// co-rotational formulation, erosion bookkeeping, time step (Eq. 55).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "shell_test_util.h"

using namespace foisph::shells;
using foisph::shells::testing::hub_radial_force;
using foisph::shells::testing::run_steps;
using foisph::shells::testing::start_preloaded;
using foisph::shells::testing::steel_library;

namespace {
ShellPartSpec strip(ElementFormulation f) {
  ShellPartSpec s;
  s.name = "strip";
  s.geometry = RectangularPlate{.length = 0.2, .width = 0.05, .element_size = 0.025};
  s.formulation.kind = f;
  s.section = IsotropicSection{.thickness_m = 0.004, .material = "steel-elastic", .n_points = 3};
  return s;
}
}  // namespace

// A rigid rotation of 90 deg about an in-plane axis (every node on the hub)
// must leave the stress at zero: strain-free to round-off (1 Pa against
// E = 200 GPa) for both formulations.
TEST(ShellModel, RigidRotationIsStressFree) {
  for (auto f : {ElementFormulation::reduced_bt, ElementFormulation::full_2x2}) {
    ShellPartSpec s = strip(f);
    s.rotation = RigidRotationBoundary{.nodes = NodeSelection{.set = "all", .box = {}, .ids = {}},
                                       .axis_point = {0.1, 0.0, 0.0},
                                       .axis = Eigen::Vector3d(1.0, 1.0, 0.0).normalized(),
                                       .omega = 100.0};
    ShellModel m = build_shell_model(s, steel_library());
    m.compute_forces(0.0);
    const double dt = 0.9 * m.stable_time_step();
    const int n = static_cast<int>(0.5 * std::numbers::pi / 100.0 / dt);
    run_steps(m, n, dt, nullptr, nullptr);
    double vm = 0.0;
    for (int e = 0; e < m.n_elements(); ++e) vm = std::max(vm, m.element_von_mises(e));
    EXPECT_LT(vm, 1.0);
    EXPECT_NEAR(m.element_normal(0).dot(Eigen::Vector3d(1, 1, 0).normalized()), 0.0, 1e-9);
    EXPECT_LT(std::abs(m.energies().internal), 1e-9);
  }
}

// Eq. 55: dt = L_e / c, L_e = area / longest edge, c = sqrt(E / (rho (1 - nu^2))).
TEST(ShellModel, StableTimeStepEq55) {
  ShellModel m = build_shell_model(strip(ElementFormulation::reduced_bt), steel_library());
  const double c = std::sqrt(200e9 / (7850.0 * (1.0 - 0.09)));
  EXPECT_NEAR(m.stable_time_step(), 0.025 / c, 1e-12);
}

// A strip pulled to plastic failure (linear hardening, eps_f = 0.05):
// elements erode, each erosion is logged with time, id and reason, the
// eroded mass is the sum of the eroded elements' masses, and the internal
// energy moves to the eroded account without loss (no jump of internal +
// eroded internal at the erosion steps; 1% allows the step's own work).
TEST(ShellModel, ErosionBookkeeping) {
  MaterialLibrary lib = steel_library();
  lib["steel-plastic"] =
      ElasticLinearHardening{.E = 200e9, .nu = 0.3, .rho = 7850.0, .sigma0 = 300e6, .Etan = 1e9, .eps_fail = 0.05};
  ShellPartSpec s = strip(ElementFormulation::reduced_bt);
  s.section = IsotropicSection{.thickness_m = 0.004, .material = "steel-plastic", .n_points = 3};
  s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "x_min", .box = {}, .ids = {}}});
  s.prescribed.push_back(PrescribedVelocityBoundary{
      .nodes = NodeSelection{.set = "x_max", .box = {}, .ids = {}}, .velocity = {5.0, 0.0, 0.0}, .ramp_time = 2e-4});
  ShellModel m = build_shell_model(s, lib);
  const double m0 = m.total_mass();
  m.compute_forces(0.0);
  const double dt = 0.9 * m.stable_time_step();
  // erosion moves an element's internal energy to the eroded account: at
  // the steps with an erosion, internal + eroded internal does not jump
  double prev = 0.0, worst_jump = 0.0;
  std::size_t n_log = 0;
  run_steps(m, static_cast<int>(4e-3 / dt), dt, nullptr, [&](const ShellModel& mm) {
    const ShellEnergies en = mm.energies();
    const double acc = en.internal + en.eroded_internal;
    if (mm.erosion_log().size() > n_log) worst_jump = std::max(worst_jump, std::abs(acc - prev) / prev);
    n_log = mm.erosion_log().size();
    prev = acc;
  });
  ASSERT_FALSE(m.erosion_log().empty());
  const ErosionEvent& ev = m.erosion_log().front();
  EXPECT_GT(ev.time, 0.0);
  EXPECT_NE(ev.reason.find("3/3 points failed"), std::string::npos) << ev.reason;
  double eroded = 0.0;
  for (const auto& e : m.erosion_log()) {
    EXPECT_FALSE(m.element_active(e.element));
    eroded += 7850.0 * 0.004 * 0.025 * 0.025;
  }
  EXPECT_NEAR(m.eroded_mass(), eroded, 1e-9 * eroded);
  EXPECT_NEAR(m.total_mass() + m.eroded_mass(), m0, 1e-9 * m0);
  EXPECT_LT(worst_jump, 1e-2);
  EXPECT_GT(m.energies().eroded_internal, 0.0);
  EXPECT_GE(m.element_plastic_strain(ev.element), 0.05);
}

// Erosion at a surface strain limit (scene parameter) before any point fails.
TEST(ShellModel, StrainLimitErosion) {
  MaterialLibrary lib = steel_library();
  ShellPartSpec s = strip(ElementFormulation::reduced_bt);
  s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "x_min", .box = {}, .ids = {}}});
  s.prescribed.push_back(PrescribedVelocityBoundary{
      .nodes = NodeSelection{.set = "x_max", .box = {}, .ids = {}}, .velocity = {2.0, 0.0, 0.0}, .ramp_time = 1e-4});
  s.erosion.strain_limit = 2e-3;
  ShellModel m = build_shell_model(s, lib);
  m.compute_forces(0.0);
  const double dt = 0.9 * m.stable_time_step();
  run_steps(m, static_cast<int>(1e-3 / dt), dt, nullptr, nullptr);
  ASSERT_FALSE(m.erosion_log().empty());
  EXPECT_NE(m.erosion_log().front().reason.find("strain"), std::string::npos);
}

// Time-step erosion (scene parameter erosion_time_step_ratio): element 0
// of the strip crushed by moving its third node 80% of the way to its first
// (L_e = area / longest edge, Eq. 55, falls to ~0.3 of its initial value)
// erodes at the next force evaluation with a "stable step" reason, and the
// part's stable step is then set by the elements left (all above half their
// initial value); with the ratio at 0 (off) nothing erodes (elastic steel,
// no point fails).
TEST(ShellModel, TimeStepRatioErosion) {
  for (double ratio : {0.5, 0.0}) {
    ShellPartSpec s = strip(ElementFormulation::reduced_bt);
    s.erosion.time_step_ratio = ratio;
    ShellModel m = build_shell_model(s, steel_library());
    m.compute_forces(0.0);
    const double l0 = m.element_length(0);
    const auto c = m.connectivity()[0];
    auto x = m.positions();
    x[c[2]] = x[c[0]] + 0.2 * (x[c[2]] - x[c[0]]);
    ASSERT_LT(m.element_length(0), 0.5 * l0);
    m.compute_forces(1e-9);
    if (ratio > 0.0) {
      ASSERT_FALSE(m.erosion_log().empty());
      EXPECT_FALSE(m.element_active(0));
      EXPECT_NE(m.erosion_log().front().reason.find("stable step"), std::string::npos)
          << m.erosion_log().front().reason;
      for (int e = 0; e < m.n_elements(); ++e) {
        if (m.element_active(e)) {
          EXPECT_GE(m.element_length(e), 0.5 * l0) << "element " << e;
        }
      }
    } else {
      EXPECT_TRUE(m.erosion_log().empty());
      EXPECT_TRUE(m.element_active(0));
    }
  }
}

// The C5 fan blade's geometry (twist 44 -> 15.7 deg, warped elements) in
// steel, every node on a hub turning at 226.8 rad/s, run for 2 ms (26 deg).
static ShellModel spin_twisted_blade(const FormulationSpec& formulation) {
  ShellPartSpec s;
  s.name = "twisted";
  s.geometry = FanBlade{.r_root = 0.42,
                        .r_tip = 1.42,
                        .chord_root = 0.2,
                        .chord_tip = 0.3,
                        .twist_root_deg = 44.0,
                        .twist_tip_deg = 15.7,
                        .element_size = 0.05};
  s.formulation = formulation;
  s.section = IsotropicSection{.thickness_m = 0.01, .material = "steel-elastic", .n_points = 3};
  s.rotation = RigidRotationBoundary{.nodes = NodeSelection{.set = "all", .box = {}, .ids = {}},
                                     .axis_point = Eigen::Vector3d::Zero(),
                                     .axis = Eigen::Vector3d::UnitZ(),
                                     .omega = 226.8};
  ShellModel m = build_shell_model(s, steel_library());
  m.set_rigid_rotation_velocity(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 226.8);
  m.compute_forces(0.0);
  const double dt = 0.9 * m.stable_time_step();
  run_steps(m, static_cast<int>(2e-3 / dt), dt, nullptr, nullptr);
  return m;
}

// A twisted (warped-element) blade turning rigidly - every node on the hub,
// so no strain - loads no hourglass springs: the hourglass projection
// removes rigid motion of a flat element only, and the element's spin is
// taken out first so that the warp of a twisted element does not read as
// an hourglass rate. Over 2 ms (26 deg of turn at 226.8 rad/s) the
// hourglass energy stays below 1e-9 of the kinetic energy, for both forms
// (without the spin correction: 253 J stiffness, 2.3 J viscous, against
// ~0.3 MJ kinetic).
TEST(ShellModel, TwistedBladeInRigidRotationHasNoHourglassEnergy) {
  for (auto form : {HourglassControl::stiffness, HourglassControl::viscous}) {
    const ShellModel m = spin_twisted_blade(FormulationSpec{.hourglass = form});
    EXPECT_LT(std::abs(m.energies().hourglass), 1e-9 * m.energies().kinetic)
        << (form == HourglassControl::stiffness ? "stiffness" : "viscous") << ": " << m.energies().hourglass << " J";
  }
}

// Both formulations stay stress-free on the twisted blade of the test
// above in rigid rotation (2 ms, 26 deg of turn): largest von Mises under
// 1 kPa against E = 200 GPa, internal energy under 1e-9 of the kinetic.
// (Before the fully integrated element's strain rates had the rigid turn
// taken out, its Gauss points read the warp as membrane strain: the C5
// fan's idle blades rose from 0.25 to 1.33 GPa in 9 ms.)
TEST(ShellModel, TwistedBladeInRigidRotationIsStressFree) {
  for (auto f : {ElementFormulation::reduced_bt, ElementFormulation::full_2x2}) {
    const ShellModel m = spin_twisted_blade(FormulationSpec{.kind = f});
    double vm = 0.0;
    for (int e = 0; e < m.n_elements(); ++e) vm = std::max(vm, m.element_von_mises(e));
    const char* name = f == ElementFormulation::full_2x2 ? "full_2x2" : "reduced_bt";
    EXPECT_LT(vm, 1e3) << name;
    EXPECT_LT(std::abs(m.energies().internal), 1e-9 * m.energies().kinetic) << name << ": " << m.energies().internal;
  }
}

// Fan-blade generator: twisted, tapered strip. The chord at the root lies
// along the axis (zero twist), the tip chord is turned by the tip twist,
// ply 90 deg is radial; a [(90_3/0)_4/90/0]s 36-ply composite blade (C3 ply
// data) preloads at Omega = 226.8 rad/s, its radial (90 deg) plies carry
// tension, and a spinning run from the preload keeps the steady state
// (root stress from the hub force within 2% over 1 ms).
TEST(FanBlade, TwistedTaperedCompositeBladePreloads) {
  FanBlade g{.r_root = 0.42,
             .r_tip = 1.42,
             .chord_root = 0.30,
             .chord_tip = 0.15,
             .twist_root_deg = 0.0,
             .twist_tip_deg = 30.0,
             .element_size = 0.05};
  ShellPartSpec s;
  s.name = "composite-blade";
  s.geometry = g;
  s.formulation.hourglass_coefficient = 0.05;
  std::vector<PlySpec> half;
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 3; ++k) half.push_back({90.0, 0.2e-3, "graphite-epoxy-C3"});
    half.push_back({0.0, 0.2e-3, "graphite-epoxy-C3"});
  }
  half.push_back({90.0, 0.2e-3, "graphite-epoxy-C3"});
  half.push_back({0.0, 0.2e-3, "graphite-epoxy-C3"});
  LayupSection lay;
  lay.plies = half;
  lay.plies.insert(lay.plies.end(), half.rbegin(), half.rend());
  ASSERT_EQ(lay.plies.size(), 36u);
  s.section = lay;
  s.rotation = RigidRotationBoundary{.nodes = NodeSelection{.set = "root", .box = {}, .ids = {}},
                                     .axis_point = Eigen::Vector3d::Zero(),
                                     .axis = Eigen::Vector3d::UnitZ(),
                                     .omega = 226.8};
  ShellModel m = build_shell_model(s, builtin_materials());
  // geometry
  const auto& root = m.node_set("root");
  const auto& tip = m.node_set("tip");
  const Eigen::Vector3d root_chord = m.positions()[root.back()] - m.positions()[root.front()];
  const Eigen::Vector3d tip_chord = m.positions()[tip.back()] - m.positions()[tip.front()];
  EXPECT_NEAR(root_chord.norm(), 0.30, 1e-12);
  EXPECT_NEAR(tip_chord.norm(), 0.15, 1e-12);
  EXPECT_NEAR(root_chord.normalized().dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-12);
  EXPECT_NEAR(tip_chord.normalized().dot(Eigen::Vector3d::UnitZ()), std::cos(30.0 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(std::abs(m.element_normal(0).dot(Eigen::Vector3d::UnitY())), 1.0, 1e-2);
  double area = 0.0;
  for (int e = 0; e < m.n_elements(); ++e) area += m.element_area(e);
  EXPECT_NEAR(area / (0.5 * (0.30 + 0.15) * 1.0), 1.0, 0.01);  // twist adds < 1% for this pitch

  const RelaxationResult relax = start_preloaded(m, 1e-4);  // bending-torsion modes of the twisted blade relax slowly
  ASSERT_TRUE(relax.converged);
  // the hub carries the centrifugal force of the blade mass beyond the root row
  const double F0 = hub_radial_force(m);
  EXPECT_GT(F0, 0.0);
  const double dt = 0.9 * m.stable_time_step();
  double worst = 0.0;
  run_steps(m, static_cast<int>(1e-3 / dt), dt, nullptr,
            [&](const ShellModel& mm) { worst = std::max(worst, std::abs(hub_radial_force(mm) / F0 - 1.0)); });
  EXPECT_LT(worst, 0.02);
  // radial plies in tension at mid span
  const int e_mid = m.n_elements() / 2;
  EXPECT_GT(m.layer_stress(e_mid, 0)[0], 1e6);
  const ShellFields f = element_fields(m, true);
  EXPECT_EQ(f.layer_modes.size(), static_cast<std::size_t>(m.n_elements()) * 36);
  for (double d : f.damage[2]) EXPECT_EQ(d, 0.0);
  std::printf("composite blade: %d elements x 36 plies, preload %d steps, root force %.1f kN, worst drift %.2e\n",
              m.n_elements(), relax.steps, F0 / 1e3, worst);
}
