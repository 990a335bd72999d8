// A [[probe]] of type ingestion in a running scene (issue: fragments and
// ingestion accounting): a free-flying cylinder crosses the probe plane;
// the mass counted as core must equal the mass of the particles within the
// splitter radius of the axis, the bypass the rest inside the outer radius
// (exact: each particle is counted once, at its crossing point), and the
// totals go to the summary.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "cases/scene_loader.h"
#include "cases/simulation.h"

TEST(IngestionInRun, FreeFlightCrossingIsCountedOnce) {
  omp_set_num_threads(2);
  const char* scene_text = R"(
[run]
end_time = "0.6 ms"
[[material]]
name = "water"
density = "1000 kg/m^3"
[material.eos]
type = "gruneisen"
C = "1480 m/s"
[[body]]
name = "slug"
material = "water"
shape = "cylinder"
mass = "0.1 kg"
diameter = "40 mm"
pitch = "5 mm"
position = [0, 0, 0]
direction = [0, 0, -1]
speed = "200 m/s"
[[probe]]
name = "core_inlet"
point = [0, 0, -0.01]
normal = [0, 0, -1]
splitter_radius = "12 mm"
outer_radius = "50 mm"
voxel_size = "2 mm"
)";
  const foisph::cases::Scene scene = foisph::cases::load_scene_from_string(scene_text, "probe.toml");
  foisph::cases::Simulation sim(scene);
  double expected_core = 0.0, expected_bypass = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    const double r = sim.particles().x[i].head<2>().norm();
    (r < 12e-3 ? expected_core : expected_bypass) += sim.particles().m[i];
  }
  sim.run();
  const nlohmann::json s = sim.summary();
  // The slug (80 mm long, nose at z = 0) moves 120 mm in 0.6 ms: all of it crosses z = -0.01 m.
  EXPECT_NEAR(s["ingested_core_kg"].get<double>(), expected_core, 1e-12);
  EXPECT_NEAR(s["ingested_bypass_kg"].get<double>(), expected_bypass, 1e-12);
  EXPECT_NEAR(expected_core + expected_bypass, 0.1, 1e-12);
}
