// [[shell]] tables in scene files and the shell stage of the time loop:
// declared keys, shell masters of contacts, the coupled integrator, the
// time step (docs/physics.md §2, Eq. 55-56) and the stage's allocation.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cases/run_guard.h"
#include "cases/run_output.h"
#include "cases/scene_loader.h"
#include "cases/shell_stage.h"
#include "cases/simulation.h"
#include "tools/verify/history_csv.h"

using namespace foisph;

namespace {

const std::string kBase = R"([run]
end_time = "20 us"
cfl = 0.3

[[material]]
name = "bird"
density = "900 kg/m^3"
  [material.eos]
  type = "gruneisen"
  C = "1480 m/s"
  S1 = 1.92

[[body]]
name = "bird"
material = "bird"
shape = "box"
pitch = "10 mm"
mass = "0.9 kg"
box_size = [0.1, 0.1, 0.1]
position = [0.0, 0.0, 0.02]
direction = [0.0, 0.0, -1.0]
speed = "100 m/s"
)";

const std::string kShell = R"(
[[shell]]
name = "plate"
origin = [-0.1, -0.1, 0.0]
length = "200 mm"
width = "200 mm"
element_size = "20 mm"
material = "Al-6061-T6"
thickness = "2 mm"
clamp = ["x_min", "x_max", "y_min", "y_max"]

[[contact]]
slave = "bird"
master = "plate"
)";

std::string message(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    cases::load_scene_from_string(text, "test.toml", overrides);
  } catch (const cases::SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ShellScene, LoadsAShellMasterAndDefaultsToVelocityVerlet) {
  const cases::Scene s = cases::load_scene_from_string(kBase + kShell, "test.toml");
  ASSERT_EQ(s.shells.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<shells::RectangularPlate>(s.shells[0].part.geometry));
  EXPECT_DOUBLE_EQ(std::get<shells::IsotropicSection>(s.shells[0].part.section).thickness_m, 2e-3);
  EXPECT_EQ(s.contacts.at(0).master, "plate");
  EXPECT_EQ(s.run.integrator, "velocity_verlet");
}

TEST(ShellScene, UnknownKeyNamesFileLineAndKey) {
  std::string text = kBase + kShell;
  text.replace(text.find("thickness = \"2 mm\""), 18, "thicknes = \"2 mm\"");
  const std::string m = message(text);
  EXPECT_NE(m.find("test.toml:"), std::string::npos) << m;
  EXPECT_NE(m.find("thicknes"), std::string::npos) << m;
  EXPECT_NE(m.find("[[shell]]"), std::string::npos) << m;
}

TEST(ShellScene, OutOfRangeAndMisplacedValuesAreRefused) {
  std::string text = kBase + kShell;
  text.replace(text.find("element_size = \"20 mm\""), 22, "element_size = \"-1 mm\"");
  EXPECT_NE(message(text).find("shell.plate.element_size"), std::string::npos) << message(text);
  // a metal with a lay-up, a plate with a blade key, a clamp set of the other generator
  std::string layup = kBase + kShell;
  layup.replace(layup.find("thickness = \"2 mm\""), 18, "layup = [0, 90]");
  EXPECT_NE(message(layup).find("is a metal"), std::string::npos) << message(layup);
  std::string blade_key = kBase + kShell;
  blade_key.replace(blade_key.find("thickness = \"2 mm\""), 18, "thickness = \"2 mm\"\nr_tip = 1.0");
  EXPECT_NE(message(blade_key).find("does not apply to generator"), std::string::npos) << message(blade_key);
  std::string root = kBase + kShell;
  root.replace(root.find("clamp = [\"x_min\""), 16, "clamp = [\"root\"");
  EXPECT_NE(message(root).find("does not exist on a plate"), std::string::npos) << message(root);
}

TEST(ShellScene, ExplicitLeapfrogWithShellsIsRefused) {
  std::string text = kBase + kShell;
  text.replace(text.find("cfl = 0.3"), 9, "cfl = 0.3\nintegrator = \"leapfrog\"");
  const std::string m = message(text);
  EXPECT_NE(m.find("velocity_verlet"), std::string::npos) << m;
  EXPECT_NE(m.find("test.toml:4"), std::string::npos) << m;
}

TEST(ShellScene, UnknownMasterListsWallsAndShells) {
  std::string text = kBase + kShell;
  text.replace(text.find("master = \"plate\""), 16, "master = \"plat\"");
  const std::string m = message(text);
  EXPECT_NE(m.find("no [[wall]] or [[shell]]"), std::string::npos) << m;
  EXPECT_NE(m.find("plate"), std::string::npos) << m;
}

TEST(ShellScene, OverrideReachesShellKeys) {
  const cases::Scene s = cases::load_scene_from_string(kBase + kShell, "test.toml", {"shell.plate.thickness=\"3 mm\""});
  EXPECT_DOUBLE_EQ(std::get<shells::IsotropicSection>(s.shells.at(0).part.section).thickness_m, 3e-3);
}

// The coupled step: dt <= TSSFAC x the shells' stable step (Eq. 56); the
// shell stage allocates memory only when the scene has shells; the stage
// timer carries the shell stage.
TEST(ShellScene, TimeStepBytesAndStageTimer) {
  const cases::Scene with = cases::load_scene_from_string(kBase + kShell, "test.toml");
  cases::Simulation sim(with);
  ASSERT_NE(sim.shells(), nullptr);
  const double shell_dt = sim.shells()->stable_time_step();
  EXPECT_LE(sim.dt(), with.run.shell_dt_factor * shell_dt * (1 + 1e-12));
  for (int i = 0; i < 5; ++i) {
    sim.step();
    EXPECT_LE(sim.dt(), with.run.shell_dt_factor * sim.shells()->stable_time_step() * (1 + 1e-12));
  }
  EXPECT_GT(sim.shell_bytes(), 0u);
  EXPECT_GT(sim.stage_seconds("shells"), 0.0);
  EXPECT_EQ(sim.history().shell_force.size(), 1u);
  EXPECT_EQ(sim.summary()["shells"][0]["name"], "plate");

  std::string text = kBase;
  text += "\n[[wall]]\nname = \"floor\"\n[[contact]]\nslave = \"bird\"\nmaster = \"floor\"\n";
  cases::Simulation none(cases::load_scene_from_string(text, "test.toml"));
  EXPECT_EQ(none.shells(), nullptr);
  EXPECT_EQ(none.shell_bytes(), 0u);
}

// A run with shells writes shells.h5 + shells.xdmf at the snapshot interval
// (quads with von Mises, plastic strain, damage per mode) and per-part force
// and shell energy columns in history.csv.
TEST(ShellScene, OutputFiles) {
  const std::filesystem::path dir = std::filesystem::path(FOISPH_BINARY_DIR) / "test_shell_scene_output";
  std::filesystem::remove_all(dir);
  std::string text = kBase + kShell;
  text.replace(text.find("cfl = 0.3"), 9, "cfl = 0.3\n\n[output]\nsnapshot_interval = \"10 us\"\nplots = false\n");
  cases::Simulation sim(cases::load_scene_from_string(text, "test.toml"));
  {
    cases::RunOutput out(dir);
    sim.run(&out);
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "shells.h5"));
  std::ifstream x(dir / "shells.xdmf");
  std::stringstream xs;
  xs << x.rdbuf();
  EXPECT_NE(xs.str().find("Quadrilateral"), std::string::npos);
  EXPECT_NE(xs.str().find("damage_mc"), std::string::npos);
  EXPECT_NE(xs.str().find("snapshot_000002"), std::string::npos);  // t = 0, 10, 20 us
  std::ifstream h(dir / "history.csv");
  std::string line;
  std::getline(h, line);
  std::getline(h, line);
  EXPECT_NE(line.find("force_plate_N"), std::string::npos) << line;
  EXPECT_NE(line.find("hourglass_J"), std::string::npos) << line;
}

// A rotating blade part: the hub turns the root, and the part starts from
// the centrifugal preload (docs/physics.md §6): tangential velocity Omega r at the
// tip, relaxation steps reported.
TEST(ShellScene, RotatingBladeStartsPreloaded) {
  const std::string blade = R"(
[[shell]]
name = "blade1"
generator = "blade"
r_root = 0.42
r_tip = 0.62
chord_root = 0.1
chord_tip = 0.1
element_size = "50 mm"
axis = [0.0, 0.0, 1.0]
radial = [1.0, 0.0, 0.0]
omega = 226.8
material = "Ti-6Al-4V"
thickness = "5 mm"
)";
  std::string text = kBase + blade;
  text.replace(text.find("position = [0.0, 0.0, 0.02]"), 27, "position = [0.0, 0.0, 0.5]");
  const cases::Scene s = cases::load_scene_from_string(text, "test.toml");
  ASSERT_TRUE(s.shells.at(0).preload.enabled);
  cases::Simulation sim(s);
  const shells::ShellModel& m = sim.shells()->part(0);
  const int tip = m.nearest_node(Eigen::Vector3d(0.62, 0.0, 0.0));
  EXPECT_NEAR(m.velocities()[tip].norm(), 226.8 * m.positions()[tip].head<2>().norm(), 0.02 * 226.8 * 0.62);
  EXPECT_GT(sim.summary()["shells"][0]["preload_relaxation_steps"].get<int>(), 0);
  EXPECT_GT(m.energies().internal, 0.0);
}

namespace {
const std::string kBladeRow = R"(
[[shell]]
name = "fan"
generator = "blade"
count = 3
r_root = 0.42
r_tip = 0.62
chord_root = 0.1
chord_tip = 0.1
twist_root = 30.0
twist_tip = 20.0
element_size = "50 mm"
axis = [0.0, 0.0, 1.0]
radial = [1.0, 0.0, 0.0]
omega = 226.8
material = "Ti-6Al-4V"
thickness = "5 mm"

[[contact]]
slave = "bird"
master = "fan"
penalty_scale = 0.2
)";

std::string bird_far_from_blades(std::string text) {
  text.replace(text.find("position = [0.0, 0.0, 0.02]"), 27, "position = [0.0, 0.0, 0.5]");
  return text;
}
}  // namespace

TEST(ShellScene, BladeCountMakesOnePartAndOneContactPerBlade) {
  const cases::Scene s = cases::load_scene_from_string(bird_far_from_blades(kBase + kBladeRow), "test.toml");
  ASSERT_EQ(s.shells.size(), 3u);
  ASSERT_EQ(s.contacts.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const auto& b = s.shells[static_cast<std::size_t>(k)];
    EXPECT_EQ(b.part.name, "fan_" + std::to_string(k + 1));
    EXPECT_EQ(b.group, "fan");
    const double a = 2.0 * M_PI * k / 3.0;  // radial turned about +z
    const Eigen::Vector3d& radial = std::get<shells::FanBlade>(b.part.geometry).e_radial;
    EXPECT_NEAR(radial[0], std::cos(a), 1e-15);
    EXPECT_NEAR(radial[1], std::sin(a), 1e-15);
    EXPECT_NEAR(radial[2], 0.0, 1e-15);
    EXPECT_EQ(s.contacts[static_cast<std::size_t>(k)].master, b.part.name);
    EXPECT_EQ(s.contacts[static_cast<std::size_t>(k)].penalty.penalty_scale, 0.2);
  }
}

// With at least twice as many parts as threads the threads take whole parts
// (ShellStage::evaluate, kick, drift), each part's loops then on one
// thread; a part's arithmetic is the same whichever thread has it. A row of
// six blades (at 2 threads: parts shared out; at 1: one after another) that
// the bird strikes: the same contact force history and node positions, bit
// for bit.
TEST(ShellScene, BladeRowSharedOutByPartsMatchesOneThread) {
  std::string text = kBase + kBladeRow;
  text.replace(text.find("count = 3"), 9, "count = 6");
  text.replace(text.find("end_time = \"20 us\""), 18, "end_time = \"0.3 ms\"");
  text.replace(text.find("position = [0.0, 0.0, 0.02]"), 27, "position = [0.52, 0.0, 0.07]");
  struct Result {
    std::vector<std::vector<double>> shell_force;
    std::vector<std::vector<Eigen::Vector3d>> nodes;
  };
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    cases::Simulation sim(cases::load_scene_from_string(text, "test.toml"));
    sim.run();
    Result r{sim.history().shell_force, {}};
    for (std::size_t k = 0; k < sim.shells()->n_parts(); ++k) {
      const auto x = sim.shells()->part(k).positions();
      r.nodes.emplace_back(x.begin(), x.end());
    }
    return r;
  };
  const Result one = run(1), two = run(2);
  ASSERT_EQ(one.shell_force.size(), 6u);
  double peak = 0.0;
  for (const auto& series : one.shell_force) peak = std::max(peak, *std::max_element(series.begin(), series.end()));
  ASSERT_GT(peak, 0.0) << "the bird must reach a blade";
  EXPECT_EQ(one.shell_force, two.shell_force);
  for (std::size_t k = 0; k < one.nodes.size(); ++k) EXPECT_EQ(one.nodes[k], two.nodes[k]) << "part " << k;
}

TEST(ShellScene, BladeCountIsRefusedOnPlatesAndRadialMustBeNormalToAxis) {
  std::string plate = kBase + kShell;
  plate.replace(plate.find("material = \"Al-6061-T6\""), 0, "count = 2\n");
  EXPECT_NE(message(plate).find("'count' does not apply to generator \"plate\""), std::string::npos) << message(plate);
  std::string tilted = bird_far_from_blades(kBase + kBladeRow);
  tilted.replace(tilted.find("radial = [1.0, 0.0, 0.0]"), 24, "radial = [1.0, 0.0, 0.1]");
  EXPECT_NE(message(tilted).find("must be perpendicular to axis"), std::string::npos) << message(tilted);
  std::string clash = bird_far_from_blades(kBase + kBladeRow) + R"(
[[shell]]
name = "fan_2"
generator = "blade"
r_root = 0.42
r_tip = 0.62
chord_root = 0.1
chord_tip = 0.1
element_size = "50 mm"
material = "Ti-6Al-4V"
thickness = "5 mm"
)";
  EXPECT_NE(message(clash).find("part names must be unique"), std::string::npos) << message(clash);
}

TEST(ShellScene, LeadingEdgeStripKeysAndTheirChecks) {
  std::string text = bird_far_from_blades(kBase + kBladeRow);
  const std::string strip = "leading_edge_width = \"20 mm\"\nleading_edge_thickness = \"2 mm\"\n";
  text.replace(text.find("thickness = \"5 mm\""), 0, strip);
  const cases::Scene s = cases::load_scene_from_string(text, "test.toml");
  const shells::ShellPartSpec& p = s.shells[0].part;
  ASSERT_TRUE(p.leading_edge.has_value());
  EXPECT_DOUBLE_EQ(p.leading_edge->width, 0.02);
  const auto& sheath = std::get<shells::IsotropicSection>(p.leading_edge->section);
  EXPECT_DOUBLE_EQ(sheath.thickness_m, 0.002);
  EXPECT_EQ(sheath.material, "Ti-6Al-4V");

  std::string wide = text;
  wide.replace(wide.find("\"20 mm\""), 7, "\"0.1 m\"");
  EXPECT_NE(message(wide).find("test.toml:"), std::string::npos);
  EXPECT_NE(message(wide).find("leading_edge_width"), std::string::npos) << message(wide);
  EXPECT_NE(message(wide).find("must be below the blade's chord (0.1 m)"), std::string::npos) << message(wide);
  std::string no_thickness = text;
  no_thickness.replace(no_thickness.find("leading_edge_thickness = \"2 mm\"\n"), 31, "");
  EXPECT_NE(message(no_thickness).find("leading_edge_thickness"), std::string::npos) << message(no_thickness);
  std::string no_width = text;
  no_width.replace(no_width.find("leading_edge_width = \"20 mm\"\n"), 28, "");
  EXPECT_NE(message(no_width).find("needs leading_edge_width > 0"), std::string::npos) << message(no_width);
}

TEST(ShellScene, BladeRowSharesOnePreloadTurnedToEachBlade) {
  // docs/physics.md §6: every blade starts from the steady centrifugal state. The
  // row relaxes blade 1 only and turns that state about the axis; the state
  // of blade 2 must match an independent relaxation of a blade placed at
  // its angle. Tolerance: 1e-9 m, 5e-5 of the ~2e-5 m centrifugal stretch
  // of this 0.2 m Ti blade (sigma ~ rho Omega^2 (r_tip^2 - r_root^2) / 2 = 24 MPa,
  // Eq. 5): the two relaxations differ only by round-off.
  const cases::Scene row = cases::load_scene_from_string(bird_far_from_blades(kBase + kBladeRow), "test.toml");
  cases::ShellStage stage(row);
  std::string single = bird_far_from_blades(kBase + kBladeRow);
  single.replace(single.find("count = 3"), 9, "count = 1");
  single.replace(single.find("radial = [1.0, 0.0, 0.0]"), 24,
                 "radial = [" + std::to_string(std::cos(2.0 * M_PI / 3.0)) + ", " +
                     std::to_string(std::sin(2.0 * M_PI / 3.0)) + ", 0.0]");
  cases::Scene alone = cases::load_scene_from_string(single, "test.toml");
  const Eigen::Vector3d& radial = std::get<shells::FanBlade>(row.shells[1].part.geometry).e_radial;
  std::get<shells::FanBlade>(alone.shells[0].part.geometry).e_radial = radial;  // exactly the same angle
  cases::ShellStage reference(alone);
  const shells::ShellModel& a = stage.part(1);
  const shells::ShellModel& b = reference.part(0);
  ASSERT_EQ(a.n_nodes(), b.n_nodes());
  double diff = 0.0;
  for (int i = 0; i < a.n_nodes(); ++i) diff = std::max(diff, (a.positions()[i] - b.positions()[i]).norm());
  const int tip =
      b.nearest_node(0.62 * radial[0] * Eigen::Vector3d::UnitX() + 0.62 * radial[1] * Eigen::Vector3d::UnitY());
  EXPECT_LT(diff, 1e-9) << "largest node position difference, m";
  EXPECT_NEAR(a.velocities()[tip].norm(), b.velocities()[tip].norm(), 1e-9 * b.velocities()[tip].norm());
  EXPECT_NEAR(a.energies().internal, b.energies().internal, 1e-6 * b.energies().internal);
  EXPECT_GT(a.energies().internal, 0.0);
  EXPECT_EQ(stage.summary()[1]["preload_relaxation_steps"], reference.summary()[0]["preload_relaxation_steps"]);
}

// preload_file: the first run relaxes and writes the state, a second run
// of the same [[shell]] table reads it instead (the same state, bit for
// bit, no relaxation steps); a changed table relaxes again and rewrites it;
// a file that is not HDF5 stops with a message naming it.
TEST(ShellScene, PreloadFileIsWrittenReadAndRefreshedWhenTheTableChanges) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "foisph_preload_file_test";
  std::filesystem::remove_all(dir);
  const std::string file = (dir / "fan_preload.h5").string();
  std::string text = bird_far_from_blades(kBase + kBladeRow);
  text.replace(text.find("omega = 226.8"), 0, "preload_file = \"" + file + "\"\n");
  const cases::Scene scene = cases::load_scene_from_string(text, "test.toml");
  EXPECT_EQ(scene.shells[0].preload.file, file);
  cases::ShellStage first(scene);
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_FALSE(first.summary()[0]["preload_from_file"].get<bool>());
  EXPECT_GT(first.summary()[0]["preload_relaxation_steps"].get<int>(), 0);

  cases::ShellStage second(scene);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(second.summary()[k]["preload_from_file"].get<bool>());
    EXPECT_EQ(second.summary()[k]["preload_relaxation_steps"].get<int>(), 0);
    const shells::ShellModel &a = first.part(k), &b = second.part(k);
    for (int i = 0; i < a.n_nodes(); ++i) {
      ASSERT_EQ(a.positions()[i], b.positions()[i]) << "part " << k << " node " << i;
      ASSERT_EQ(a.velocities()[i], b.velocities()[i]) << "part " << k << " node " << i;
    }
    EXPECT_EQ(a.energies().internal, b.energies().internal);
  }

  const cases::Scene changed = cases::load_scene_from_string(text, "test.toml", {"shell.fan.twist_tip=25.0"});
  cases::ShellStage third(changed);
  EXPECT_FALSE(third.summary()[0]["preload_from_file"].get<bool>());
  cases::ShellStage fourth(changed);
  EXPECT_TRUE(fourth.summary()[0]["preload_from_file"].get<bool>());

  { std::ofstream(file) << "not hdf5"; }
  try {
    cases::ShellStage broken(scene);
    ADD_FAILURE() << "a broken preload file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// twist_shape = "running" (shells/running_twist.h): the twist keys are the
// turning blade's; each blade of the row is built to the manufactured twist
// found for the first and turns at the requested twist (every spanwise row
// within the search's 1 deg), while the same row built to the keys
// untwists (summary running_twist_error_deg). The preload file keeps the
// manufactured twist: a second stage reads it and builds the same blades
// (bit-identical nodes). The key needs a turning, preloaded blade.
TEST(ShellScene, RunningTwistBladeRowTurnsAtTheRequestedTwist) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "foisph_running_twist_test";
  std::filesystem::remove_all(dir);
  const std::string file = (dir / "fan_preload.h5").string();
  std::string text = bird_far_from_blades(kBase + kBladeRow);
  text.replace(text.find("omega = 226.8"), 0, "preload_file = \"" + file + "\"\n");
  // 600 rad/s: this short blade untwists by a few degrees (at 226.8 rad/s, 0.46)
  const cases::Scene as_built =
      cases::load_scene_from_string(text, "test.toml", {"shell.fan.preload_file=\"\"", "shell.fan.omega=600.0"});
  const double untwist = cases::ShellStage(as_built).summary()[0]["running_twist_error_deg"].get<double>();
  const double tolerance = shells::RunningTwistSettings{}.tolerance_deg;
  EXPECT_GT(untwist, 2.0 * tolerance);

  const cases::Scene scene =
      cases::load_scene_from_string(text, "test.toml", {"shell.fan.twist_shape=\"running\"", "shell.fan.omega=600.0"});
  EXPECT_EQ(scene.shells[0].twist_shape, shells::TwistShape::running);
  cases::ShellStage first(scene);
  cases::ShellStage second(scene);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LE(first.summary()[k]["running_twist_error_deg"].get<double>(), tolerance)
        << "blade " << k << ", untwist " << untwist;
    EXPECT_TRUE(second.summary()[k]["preload_from_file"].get<bool>());
    const shells::ShellModel &a = first.part(k), &b = second.part(k);
    for (int i = 0; i < a.n_nodes(); ++i)
      ASSERT_EQ(a.positions()[i], b.positions()[i]) << "part " << k << " node " << i;
  }
  std::filesystem::remove_all(dir);

  const std::string still = message(text, {"shell.fan.twist_shape=\"running\"", "shell.fan.omega=0.0"});
  EXPECT_NE(still.find("test.toml:"), std::string::npos) << still;
  EXPECT_NE(still.find("twist_shape"), std::string::npos) << still;
  EXPECT_NE(still.find("needs a turning, preloaded blade"), std::string::npos) << still;
}

// The run guards watch shell nodes too (issue 7): a non-finite node velocity
// stops the next step with a message naming the step, the part, the first
// bad node (by then the NaN has reached the node's neighbours through their
// elements' forces) and the field.
TEST(ShellScene, NonFiniteNodeStateTripsTheGuard) {
  cases::Simulation sim(cases::load_scene_from_string(kBase + kShell, "test.toml"));
  sim.step();
  shells::ShellModel& m = sim.shells()->part(0);
  const int centre = m.nearest_node(Eigen::Vector3d::Zero());
  m.velocities()[centre].x() = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.step();
    FAIL() << "no guard tripped";
  } catch (const cases::RunAborted& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("shell part 'plate' node "), std::string::npos) << what;
    EXPECT_TRUE(what.find("non-finite velocity") != std::string::npos ||
                what.find("non-finite position") != std::string::npos)
        << what;
    EXPECT_NE(what.find("at step 2"), std::string::npos) << what;
  }
}

// A spinning blade sweeping into a body at rest. The chord lies along the
// axis (no twist), so the face the body meets faces the rotation and,
// frictionless, the contact pushes the blade back along its own tangential
// direction. Checks (docs/physics.md §7; impulse, docs/physics.md §1, Eq. 62):
// - angular momentum: the contact torque about the hub axis integrated over
//   the run is minus the particles' angular momentum change about that axis
//   within 1% (the node forces sit at the projection points, so their
//   moments balance the particles' for normal forces);
// - the history's torque column integrates to the summary's angular impulse;
// - the impulse in the blade's turning frame is tangential: |tangential|
//   equals the normal impulse within 5% and the radial and axial parts stay
//   below 10% of it, while the inertial impulse vector has turned away from
//   the blade's starting tangential direction by the angle the blade swept
//   during the contact (more than 5 degrees here).
TEST(ShellScene, SpinningBladeRecordsTorqueAndTheImpulseInItsOwnFrame) {
  // kBase's material; its body becomes a 6 cm cube at rest in the blade's
  // path (15 degrees ahead at r = 0.52 m).
  std::string text = kBase;
  const auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("end_time = \"20 us\"", "end_time = \"3 ms\"");
  replace("cfl = 0.3", "cfl = 0.3\n\n[output]\nsnapshot_interval = \"0 s\"\nplots = false");
  replace("mass = \"0.9 kg\"", "mass = \"0.194 kg\"");
  replace("box_size = [0.1, 0.1, 0.1]", "box_size = [0.06, 0.06, 0.06]");
  replace("position = [0.0, 0.0, 0.02]", "position = [0.50228, 0.13459, 0.03]");
  replace("direction = [0.0, 0.0, -1.0]", "direction = [0.0, 0.0, 1.0]");
  replace("speed = \"100 m/s\"", "speed = \"0 m/s\"");
  text += R"(
[[shell]]
name = "blade"
generator = "blade"
r_root = 0.42
r_tip = 0.62
chord_root = 0.1
chord_tip = 0.1
twist_root = 0.0
twist_tip = 0.0
element_size = "25 mm"
axis = [0.0, 0.0, 1.0]
radial = [1.0, 0.0, 0.0]
omega = 226.8
preload = false
material = "Ti-6Al-4V"
thickness = "5 mm"

[[contact]]
slave = "bird"
master = "blade"
penalty_scale = 0.2
)";
  cases::Simulation sim(cases::load_scene_from_string(text, "test.toml"));
  const std::filesystem::path dir = std::filesystem::path(FOISPH_BINARY_DIR) / "test_spinning_blade_output";
  std::filesystem::remove_all(dir);
  {
    cases::RunOutput out(dir);
    sim.run(&out);
  }

  const sph::ParticleSet& P = sim.particles();
  double L = 0.0;  // about +z through the origin; the body starts at rest
  for (std::size_t i = 0; i < P.size(); ++i) L += P.m[i] * P.x[i].cross(P.v[i]).z();
  const contact::ShellPartRecord& R = sim.shell_contact()->coupling().records()[0];
  const nlohmann::json part = sim.summary()["shells"][0];
  std::printf("dL %.4g N m s, angular impulse %.4g N m s, normal impulse %.4g N s, turning frame %s, inertial %s\n", L,
              R.angular_impulse, R.normal_impulse, part["spinning_frame_impulse_Ns"].dump().c_str(),
              part["impulse_vector_Ns"].dump().c_str());
  ASSERT_EQ(sim.state().removed_particles, 0u);
  ASSERT_GT(L, 1.0);  // the blade did throw the body round
  EXPECT_NEAR(-R.angular_impulse / L, 1.0, 0.01) << "torque impulse " << R.angular_impulse << ", dL " << L;

  EXPECT_DOUBLE_EQ(part["angular_impulse_Nms"].get<double>(), R.angular_impulse);
  const verify::CsvTable history = verify::read_csv(dir / "history.csv");
  const std::vector<double>& dt = history.column("dt_s");
  const std::vector<double>& torque = history.column("torque_blade_N_m");
  double torque_impulse = 0.0;
  for (std::size_t n = 0; n < dt.size(); ++n) torque_impulse += torque[n] * dt[n];
  EXPECT_NEAR(torque_impulse, R.angular_impulse, 1e-9 * std::abs(R.angular_impulse));

  const Eigen::Vector3d& I = R.spinning_frame_impulse;  // radial, tangential, axial
  EXPECT_LT(I.y(), 0.0);                                // the body holds the blade back
  EXPECT_NEAR(-I.y() / R.normal_impulse, 1.0, 0.05) << I.transpose() << ", normal " << R.normal_impulse;
  EXPECT_LT(std::abs(I.x()), 0.1 * R.normal_impulse);
  EXPECT_LT(std::abs(I.z()), 0.1 * R.normal_impulse);
  const double turned = std::acos(std::abs(R.impulse.normalized().dot(Eigen::Vector3d::UnitY())));
  EXPECT_GT(turned, 5.0 * M_PI / 180.0) << "inertial impulse " << R.impulse.transpose();
}
