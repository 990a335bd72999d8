// The element loop's batches (shells/element_kinematics.h): four elements
// computed in the lanes of one vector give each element the forces, ply
// states and energies it gets computed alone. Both ways run the same
// operations in the same order on each element, so the runs must agree
// bit for bit (no tolerance). The strips are 17 x 3 = 51 elements (twelve
// batches and a remainder of three), pulled and bent until plies fail and
// elements erode, so the batches are regrouped as the live list shrinks:
// - a [0/45/-45/90]s laminate, one-point and fully integrated elements;
// - an Al-6061-T6 (Johnson-Cook) strip, one-point elements, with the
//   viscous and the stiffness hourglass control (whose resultants are
//   state carried per element).
#include <gtest/gtest.h>

#include <vector>

#include "shell_test_util.h"

using namespace foisph::shells;
using foisph::shells::testing::run_steps;

namespace {

struct StripRun {
  std::vector<std::vector<Eigen::Vector3d>> x;  // every step
  std::vector<double> internal, hourglass;      // every step
  std::vector<int> eroded;
};

ShellPartSpec strip(ElementFormulation f, const SectionSpec& section) {
  ShellPartSpec s;
  s.name = "strip";
  s.geometry = RectangularPlate{.length = 0.2125, .width = 0.0375, .element_size = 0.0125};
  s.formulation.kind = f;
  s.section = section;
  s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "x_min", .box = {}, .ids = {}}});
  s.prescribed.push_back(PrescribedVelocityBoundary{
      .nodes = NodeSelection{.set = "x_max", .box = {}, .ids = {}}, .velocity = {4.0, 0.0, 6.0}, .ramp_time = 2e-4});
  return s;
}

StripRun pull_and_bend(const ShellPartSpec& spec, bool batches, double duration) {
  ShellModel m = build_shell_model(spec, builtin_materials());
  m.set_element_batches(batches);
  m.set_elastic_fast_path(false);
  m.compute_forces(0.0);
  const double dt = 0.9 * m.stable_time_step();
  StripRun r;
  run_steps(m, static_cast<int>(duration / dt), dt, nullptr, [&](const ShellModel& mm) {
    r.x.emplace_back(mm.positions().begin(), mm.positions().end());
    r.internal.push_back(mm.energies().internal + mm.energies().eroded_internal);
    r.hourglass.push_back(mm.energies().hourglass);
  });
  for (const ErosionEvent& ev : m.erosion_log()) r.eroded.push_back(ev.element);
  return r;
}

void expect_identical_runs(const ShellPartSpec& spec, double duration) {
  const StripRun four = pull_and_bend(spec, true, duration), one = pull_and_bend(spec, false, duration);
  ASSERT_FALSE(one.eroded.empty()) << "the strip must erode, so the batches regroup";
  EXPECT_EQ(four.eroded, one.eroded);
  ASSERT_EQ(four.x.size(), one.x.size());
  for (std::size_t step = 0; step < one.x.size(); ++step) {
    for (std::size_t i = 0; i < one.x[step].size(); ++i)
      ASSERT_EQ(four.x[step][i], one.x[step][i]) << "step " << step << ", node " << i;
    ASSERT_EQ(four.internal[step], one.internal[step]) << "step " << step;
    ASSERT_EQ(four.hourglass[step], one.hourglass[step]) << "step " << step;
  }
  std::printf("%zu steps, %zu elements eroded\n", one.x.size(), one.eroded.size());
}

LayupSection quasi_isotropic() {
  LayupSection lay;
  for (double a : {0.0, 45.0, -45.0, 90.0, 90.0, -45.0, 45.0, 0.0})
    lay.plies.push_back({a, 0.25e-3, "graphite-epoxy-C3"});
  return lay;
}

/// The laminate strips erode an element once half its plies failed, so
/// elements erode within the run with either element.
ShellPartSpec laminate_strip(ElementFormulation f) {
  ShellPartSpec s = strip(f, quasi_isotropic());
  s.erosion.failed_layers = 4;
  return s;
}

}  // namespace

TEST(ElementBatches, LaminateOnePointAsOneAtATime) {
  expect_identical_runs(laminate_strip(ElementFormulation::reduced_bt), 1.5e-3);
}

TEST(ElementBatches, LaminateFullyIntegratedAsOneAtATime) {
  expect_identical_runs(laminate_strip(ElementFormulation::full_2x2), 1.5e-3);
}

TEST(ElementBatches, MetalViscousAndStiffnessHourglassAsOneAtATime) {
  for (HourglassControl hg : {HourglassControl::viscous, HourglassControl::stiffness}) {
    ShellPartSpec s = strip(ElementFormulation::reduced_bt,
                            IsotropicSection{.thickness_m = 1e-3, .material = "Al-6061-T6", .n_points = 5});
    s.formulation.hourglass = hg;
    s.erosion.strain_limit = 0.05;
    expect_identical_runs(s, 3e-3);
  }
}
