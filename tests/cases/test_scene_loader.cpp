// The scene loader on valid input: every scene under cases/scenes loads;
// a minimal scene round-trips its values (with units) to the Scene structs;
// --set overrides reach the values they name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <variant>

#include "cases/scene_loader.h"

namespace foisph::cases {
namespace {

namespace fs = std::filesystem;

const std::string kMinimal = R"(
[run]
end_time = "1.5 ms"
cfl = 0.25

[output]
snapshot_interval = "50 us"
filter_cutoff = "10 kHz"
fields = ["velocity", "pressure", "energy"]
history_every = 2

[[material]]
name = "bird"
density = "900 kg/m^3"
viscosity = "4e-3 Pa*s"
pressure_cutoff = "10 MPa"
  [material.eos]
  type = "gruneisen"
  C = "1480 m/s"
  S1 = 1.92
  gamma0 = 0.28

[[body]]
name = "bird"
material = "bird"
shape = "cylinder"
pitch = "8 mm"
mass = "2.5 kg"
position = [0, 0, 0.008]
direction = [0, 0, -2]
speed = "228 m/s"

[[wall]]
name = "plate"
normal = [0, 0, 3]
pressure_disc_radius = "30.25 mm"

[[contact]]
slave = "bird"
master = "plate"
)";

void expect_rel(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * std::abs(want)); }

TEST(SceneLoader, EveryShippedSceneLoads) {
  const fs::path dir = fs::path(FOISPH_SOURCE_DIR) / "cases" / "scenes";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    SCOPED_TRACE(e.path().string());
    Scene s;
    ASSERT_NO_THROW(s = load_scene(e.path().string()));
    EXPECT_EQ(s.run.name, e.path().stem().string());
    EXPECT_FALSE(s.bodies.empty());
    EXPECT_GT(s.run.end_time, 0.0);
  }
  EXPECT_GE(n, 10);
}

TEST(SceneLoader, DefaultSceneValues) {
  // docs/cases.md C1: 2.5 kg, 228 m/s, PC 50 MPa, pitch 8 mm, D/4 probe, 2 ms.
  const Scene s = load_scene(std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/bird_plate.toml");
  ASSERT_EQ(s.materials.size(), 1u);
  ASSERT_EQ(s.bodies.size(), 1u);
  ASSERT_EQ(s.walls.size(), 1u);
  ASSERT_EQ(s.contacts.size(), 1u);
  const auto& m = s.materials[0];
  expect_rel(m.density, 900.0);
  expect_rel(m.viscosity, 4e-3);
  expect_rel(m.pressure_cutoff, 50e6);
  const auto* g = std::get_if<eos::MieGruneisen>(&m.eos);
  ASSERT_NE(g, nullptr);
  expect_rel(g->rho0, 900.0);
  expect_rel(g->C, 1480.0);
  expect_rel(g->S1, 1.92);
  expect_rel(g->gamma0, 0.28);
  const auto& b = s.bodies[0];
  EXPECT_EQ(b.shape, "cylinder");
  expect_rel(b.pitch, 8e-3);
  expect_rel(b.mass, 2.5);
  EXPECT_EQ(b.diameter, 0.0);  // from mass, density and aspect ratio
  expect_rel(b.velocity[2], -228.0);
  expect_rel(s.walls[0].pressure_disc_radius, 0.03025);
  expect_rel(s.run.end_time, 2e-3);
  expect_rel(s.output.snapshot_interval, 1e-4);
  expect_rel(s.output.filter_cutoff, 1e4);
  expect_rel(s.output.peak_window, 1e-5);
  expect_rel(s.contacts[0].penalty.penalty_scale, 0.1);
}

TEST(SceneLoader, IceScenes) {
  // docs/cases.md C2, docs/physics.md §3: Grüneisen Table A-3 and tabulated Table A-2.
  const std::string dir = std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/";
  const Scene g = load_scene(dir + "ice_plate_gruneisen_213.toml");
  const auto* mg = std::get_if<eos::MieGruneisen>(&g.materials[0].eos);
  ASSERT_NE(mg, nullptr);
  expect_rel(mg->C, 3610.0);
  expect_rel(mg->gamma0, -0.65);
  expect_rel(mg->a, 0.92);
  EXPECT_EQ(g.materials[0].viscosity, 0.0);
  expect_rel(g.materials[0].pressure_cutoff, 4.93e6);
  expect_rel(g.bodies[0].mass, 9.0413e-3);
  expect_rel(g.bodies[0].diameter, 17.5e-3);
  expect_rel(g.bodies[0].length, 42.2e-3);
  expect_rel(g.bodies[0].velocity[2], -213.36);
  expect_rel(g.output.filter_cutoff, 25.6e3);
  const Scene t = load_scene(dir + "ice_plate_tabulated_091.toml");
  const auto* tab = std::get_if<eos::Tabulated>(&t.materials[0].eos);
  ASSERT_NE(tab, nullptr);
  ASSERT_EQ(tab->rows().size(), eos::Tabulated::ice().rows().size());
  expect_rel(t.bodies[0].velocity[2], -91.4);
}

TEST(SceneLoader, MinimalSceneRoundTrips) {
  const Scene s = load_scene_from_string(kMinimal, "tests/minimal.toml");
  EXPECT_EQ(s.path, "tests/minimal.toml");
  EXPECT_EQ(s.run.name, "minimal");
  expect_rel(s.run.end_time, 1.5e-3);
  expect_rel(s.run.cfl, 0.25);
  EXPECT_EQ(s.run.integrator, "leapfrog");  // default
  expect_rel(s.run.h_factor, 1.2);          // default
  expect_rel(s.output.snapshot_interval, 50e-6);
  expect_rel(s.output.filter_cutoff, 1e4);
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"velocity", "pressure", "energy"}));
  EXPECT_EQ(s.output.history_every, 2);
  const auto& m = s.materials.at(0);
  expect_rel(m.pressure_cutoff, 10e6);
  expect_rel(m.av.a, 1.0);  // defaults
  expect_rel(m.av.b, 2.0);
  const auto& g = std::get<eos::MieGruneisen>(m.eos);
  expect_rel(g.S1, 1.92);
  EXPECT_EQ(g.S2, 0.0);
  EXPECT_EQ(g.a, 0.0);
  const auto& b = s.bodies.at(0);
  expect_rel(b.direction[2], -1.0);  // normalised
  EXPECT_EQ(b.direction[0], 0.0);
  expect_rel(b.velocity[2], -228.0);
  expect_rel(b.position[2], 0.008);
  expect_rel(b.aspect_ratio, 2.0);
  expect_rel(s.walls.at(0).normal[2], 1.0);
  expect_rel(s.contacts.at(0).offset_factor, 0.5);
}

TEST(SceneLoader, OverridesReachTheirValues) {
  const Scene s = load_scene_from_string(
      kMinimal, "minimal.toml",
      {"run.end_time=1e-3", "body.bird.pitch=4e-3", "material.bird.eos.S1=2.0",
       "material.bird.pressure_cutoff=\"50 MPa\"", "output.snapshot_interval=0", "contact.bird-plate.penalty_scale=0.2",
       "wall.plate.point=[0, 0, -0.001]", "run.integrator=\"velocity_verlet\"",
       "material.bird.artificial_viscosity.b=1.5", "run.name=\"sweep_4mm\""});
  expect_rel(s.run.end_time, 1e-3);
  expect_rel(s.bodies[0].pitch, 4e-3);
  expect_rel(std::get<eos::MieGruneisen>(s.materials[0].eos).S1, 2.0);
  expect_rel(s.materials[0].pressure_cutoff, 50e6);
  EXPECT_EQ(s.output.snapshot_interval, 0.0);
  expect_rel(s.contacts[0].penalty.penalty_scale, 0.2);
  expect_rel(s.walls[0].point[2], -0.001);
  EXPECT_EQ(s.run.integrator, "velocity_verlet");
  expect_rel(s.materials[0].av.b, 1.5);
  EXPECT_EQ(s.run.name, "sweep_4mm");
  const Scene t = load_scene_from_string(kMinimal, "minimal.toml", {"run.end_time=\"1 ms\""});
  expect_rel(t.run.end_time, 1e-3);
}

TEST(SceneLoader, OtherShapesAndEquationsOfState) {
  const std::string text = R"(
[run]
end_time = 1e-4
[[material]]
name = "air"
density = 1.2
  [material.eos]
  type = "ideal_gas"
  gamma = 1.4
[[material]]
name = "lin"
density = "1000 kg/m^3"
eos = { type = "polynomial", C1 = "2.2 GPa", C4 = 0.4 }
[[material]]
name = "foam"
density = 900
  [material.eos]
  type = "tabulated"
  rows = [[0.0, 0, "1 GPa"], [-0.1, "10 MPa", 2e9]]
[[body]]
name = "block"
material = "lin"
shape = "box"
box_size = [0.1, 0.05, 0.02]
pitch = "5 mm"
mass = 0.1
position = [0, 0, 0]
velocity = [1, 2, 3]
[[body]]
name = "hail"
material = "foam"
shape = "sphere"
diameter = "6.8 cm"
pitch = "4 mm"
mass = "147 g"
position = [1, 0, 0]
direction = [1, 1, 0]
speed = 10
[[body]]
name = "bird"
material = "foam"
shape = "hemi_cylinder"
diameter = 0.128
pitch = 0.01
mass = 2.5
speed = 92
)";
  const Scene s = load_scene_from_string(text, "shapes.toml");
  ASSERT_EQ(s.materials.size(), 3u);
  const auto& gas = std::get<eos::Polynomial>(s.materials[0].eos);
  expect_rel(gas.C4, 0.4);
  expect_rel(gas.C5, 0.4);
  const auto& lin = std::get<eos::Polynomial>(s.materials[1].eos);
  expect_rel(lin.C1, 2.2e9);
  const auto& foam = std::get<eos::Tabulated>(s.materials[2].eos);
  ASSERT_EQ(foam.rows().size(), 2u);
  expect_rel(foam.rows()[1].p, 10e6);
  expect_rel(foam.rows()[0].K, 1e9);
  EXPECT_EQ(s.bodies[0].box_size[1], 0.05);
  expect_rel(s.bodies[0].velocity[1], 2.0);
  expect_rel(s.bodies[1].diameter, 0.068);
  expect_rel(s.bodies[1].velocity[0], 10.0 / std::sqrt(2.0));
  expect_rel(s.bodies[1].velocity[1], 10.0 / std::sqrt(2.0));
  expect_rel(s.bodies[2].length, 0.256);  // length = aspect_ratio * diameter when only D is given
  EXPECT_TRUE(s.walls.empty());
}

TEST(SceneLoader, OverrideOfAWholeSubTable) {
  const Scene s = load_scene_from_string(kMinimal, "minimal.toml",
                                         {"material.bird.eos={type=\"ideal_gas\", gamma=1.4}",
                                          "output.fields=[\"energy\"]", "contact.bird-plate.friction=0.1"});
  const auto& gas = std::get<eos::Polynomial>(s.materials[0].eos);
  expect_rel(gas.C4, 0.4);
  EXPECT_EQ(s.output.fields, std::vector<std::string>{"energy"});
  expect_rel(s.contacts[0].penalty.friction, 0.1);
}

TEST(SceneLoader, OverrideErrorsNameTheCommandLine) {
  // Each override is refused with a message that names the file, the
  // command line (not a line number) and what went wrong.
  const std::vector<std::pair<std::string, std::string>> cases{
      {"run.cfl", "expected key.path=value"},
      {"=3", "expected key.path=value"},
      {"run=1", "must be run.<key>"},
      {"body.bird=1", "must be body.<name>.<key>"},
      {"run.ctl=0.2", "unknown key 'ctl' in [run] (allowed: name, end_time, cfl,"},
      {"body..pitch=1", "empty segment"},
      {"material.bird.eos.S9=1", "unknown key 'S9' in [material.eos]"},
      {"material.bird.foo.a=1", "'foo' is not a sub-table of [[material]]"},
      {"contact.plate-bird.friction=0.1", "no [[contact]] named 'plate-bird' (defined: bird-plate)"},
      {"wall.plate.normal=[0, 0]", "wall.plate.normal = [ 0, 0 ]: must be an array of 3 numbers"},
      {"body.bird.box_size=[1, 1, 1]", "key 'box_size' does not apply to shape \"cylinder\""},
      {"body.bird.pitch=\"8 kg\"", "unit 'kg' is a mass, expected a length"},
      {"run.end_time=1 ms", "is not a TOML value"},
      {"material.bird.eos.C=-1", "material.bird.eos.C = -1 m/s: must be > 0 m/s"},
      {"output.fields=[\"stress\"]", "'stress' is not allowed"},
      {"body.bird.direction=[0, 0, 0]", "must be a finite, non-zero vector"},
  };
  for (const auto& [set, fragment] : cases) {
    SCOPED_TRACE(set);
    try {
      load_scene_from_string(kMinimal, "minimal.toml", {set});
      ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("minimal.toml: command line (--set " + set + ")", 0), 0u) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }
}

TEST(SceneLoader, ReferenceListsEveryTable) {
  const std::string ref = scene_reference();
  for (const char* t : {"[run]", "[output]", "[[material]]", "[[body]]", "[[wall]]", "[[contact]]",
                        "[material.artificial_viscosity]", "type = \"gruneisen\"", "end_time", "pressure_cutoff"})
    EXPECT_NE(ref.find(t), std::string::npos) << t;
}

}  // namespace
}  // namespace foisph::cases
