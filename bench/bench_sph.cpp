// Micro-benchmark of one explicit step of the C1 bird (docs/cases.md C1) at a
// given pitch: particle-steps per second and bytes per particle. The full
// cost table of the README comes from bench/c1_cost.sh (whole runs).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "cases/scene_loader.h"
#include "cases/simulation.h"

namespace {

void BM_C1Step(benchmark::State& state) {
  const double pitch_mm = static_cast<double>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto scene = foisph::cases::load_scene(FOISPH_SOURCE_DIR "/cases/scenes/bird_plate.toml",
                                         {"body.bird.pitch=" + std::to_string(pitch_mm * 1e-3)});
  foisph::cases::Simulation sim(scene);
  // Start in the impact phase, where the pair loops carry contact and tension.
  while (sim.time() < 0.1e-3) sim.step();
  for (auto _ : state) sim.step();
  const double n = static_cast<double>(sim.particles().size());
  state.counters["particles"] = n;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["neighbour_pairs_per_particle"] = static_cast<double>(sim.summary()["neighbour_pairs"]) / n;
}

}  // namespace

BENCHMARK(BM_C1Step)->Args({8, 1})->Args({8, 2})->Args({4, 1})->Args({4, 2})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
