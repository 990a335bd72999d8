// Micro-benchmarks of one explicit step: the C1 bird (docs/cases.md C1) at a
// given pitch (particle-steps per second) and the shell element loop of the
// bird on the composite plate (element-ply-points per second). The README's
// table of whole runs comes from bench/compare.sh.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>

#include <string>

#include "cases/scene_loader.h"
#include "cases/shell_stage.h"
#include "cases/simulation.h"

namespace {

/// One step of the C1 bird in the impact phase; arguments: pitch in tenths
/// of a millimetre, threads.
void BM_C1Step(benchmark::State& state) {
  const double pitch_mm = 0.1 * static_cast<double>(state.range(0));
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

/// Steps `sim` for the benchmark and records the shells stage's cost:
/// element-ply-points (elements x plies x in-plane points) per second of
/// that stage's wall time, its time per step, its share of the step and
/// the share of in-plane points on the elastic fast path after the last step.
void time_shell_stage(benchmark::State& state, foisph::cases::Simulation& sim) {
  double points = 0.0;
  for (const auto& part : sim.shells()->parts())
    for (int e = 0; e < part.n_elements(); ++e)
      points += static_cast<double>(part.n_layers(part.element_section(e)) * part.n_inplane_points());
  const double before = sim.stage_seconds("shells");
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) sim.step();
  const double step_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double shell_seconds = sim.stage_seconds("shells") - before;
  const double point_steps = points * static_cast<double>(state.iterations());
  state.counters["element_ply_points"] = points;
  state.counters["element_ply_points_per_s"] = point_steps / shell_seconds;
  state.counters["ns_per_element_ply_point"] = 1e9 * shell_seconds / point_steps;
  state.counters["shell_ms_per_step"] = 1e3 * shell_seconds / static_cast<double>(state.iterations());
  state.counters["shell_share_of_step"] = shell_seconds / step_seconds;
  double fast = 0.0, all = 0.0;
  for (const auto& part : sim.shells()->parts()) {
    fast += part.n_elastic_points();
    all += static_cast<double>(part.n_elements()) * part.n_inplane_points();
  }
  state.counters["elastic_point_share"] = fast / all;
}

/// The scene override that sets part `name`'s elastic fast path (second
/// benchmark argument: 1 on, as shipped; 0 every ply updated at every step).
std::string fast_path_key(const std::string& name, std::int64_t on) {
  return "shell." + name + ".elastic_fast_path=" + (on ? "true" : "false");
}

/// The shell element loop of the bird on the composite plate
/// (cases/scenes/bird_plate_composite.toml: 2,500 one-point elements of 16
/// plies) in the impact phase.
void BM_ShellStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto scene = foisph::cases::load_scene(FOISPH_SOURCE_DIR "/cases/scenes/bird_plate_composite.toml",
                                         {fast_path_key("plate", state.range(1))});
  foisph::cases::Simulation sim(scene);
  while (sim.time() < 0.1e-3) sim.step();
  time_shell_stage(state, sim);
}

/// The shell element loop of the fan (cases/scenes/fan_bird.toml): 18
/// blades of 480 fully integrated (2x2) elements and 36 IM7/8551-7 plies,
/// turning at 2166 rpm from their manufactured shape without a preload
/// (the centrifugal load builds up in the blades while the bird is still
/// on its way).
void BM_FanShellStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto scene = foisph::cases::load_scene(
      FOISPH_SOURCE_DIR "/cases/scenes/fan_bird.toml",
      {"shell.fan.preload=false", "shell.fan.twist_shape=\"manufactured\"", fast_path_key("fan", state.range(1))});
  foisph::cases::Simulation sim(scene);
  for (int i = 0; i < 20; ++i) sim.step();
  time_shell_stage(state, sim);
}

}  // namespace

// A fixed count of steps from 0.1 ms: every run, and every build compared,
// times the same stretch of the impact (with a minimum time instead, a
// faster build runs further into the impact, where a particle has more
// neighbours, and each repetition a different stretch).
constexpr benchmark::IterationCount kC1Steps = 100;
BENCHMARK(BM_C1Step)->Args({80, 1})->Args({80, 2})->Args({40, 1})->Args({40, 2})->Iterations(kC1Steps)->Unit(
    benchmark::kMillisecond);
// The cost of a step against the particle count (5.4k to 820k), one thread.
BENCHMARK(BM_C1Step)->Args({20, 1})->Args({15, 1})->Iterations(kC1Steps)->Unit(benchmark::kMillisecond);
// Shell benchmarks: (threads, elastic fast path).
BENCHMARK(BM_ShellStep)->Args({1, 1})->Args({2, 1})->Args({1, 0})->Args({2, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FanShellStep)->Args({1, 1})->Args({2, 1})->Args({1, 0})->Args({2, 0})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
