// Stability suite (issue 7: "hard cases stay numerically stable"). Each case
// runs a scene of cases/scenes/stability/ (or a shipped scene made coarse
// with --set overrides) in process, on 2 threads, and checks what "stable"
// means for it, stated above each test. Common to all: the run reaches its
// end time without a tripped guard (RunAborted fails the test with the
// guard's message) and every particle's state is finite at the end.
//
// Conservation figures. Leapfrog kicks velocities with the contact forces
// evaluated at the step midpoint, and the wall-force history holds the same
// forces with the same dt, so with a frictionless wall the impulse sum F dt
// equals the momentum the particles gained along the wall normal to
// round-off ("balance"); the pairwise SPH forces are antisymmetric
// (h_ij = (h_i + h_j)/2), so without walls the total momentum is constant
// to round-off. The physical figure "impulse / m v" is checked separately,
// with the tolerance the case allows once the projectile has spread.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/run_guard.h"
#include "cases/scene_loader.h"
#include "cases/simulation.h"

namespace foisph::cases {
namespace {

using sph::Vec3;

/// Pins the thread count (style.md "Tests"): 2 threads, the suite's budget.
class TwoThreads : public ::testing::Environment {
 public:
  void SetUp() override { omp_set_num_threads(2); }
};
[[maybe_unused]] ::testing::Environment* const kTwoThreads = ::testing::AddGlobalTestEnvironment(new TwoThreads);

std::string stability_scene(const std::string& name) {
  return std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/stability/" + name;
}
std::string shipped_scene(const std::string& name) { return std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/" + name; }

/// Every particle's position, velocity, density (> 0), energy, pressure,
/// sound speed and smoothing length finite; names the first that is not.
::testing::AssertionResult state_is_finite(const sph::ParticleSet& P) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    const char* field = nullptr;
    if (!P.x[i].allFinite())
      field = "position";
    else if (!P.v[i].allFinite())
      field = "velocity";
    else if (!(std::isfinite(P.rho[i]) && P.rho[i] > 0.0))
      field = "density";
    else if (!std::isfinite(P.e[i]))
      field = "energy";
    else if (!std::isfinite(P.p[i]))
      field = "pressure";
    else if (!(std::isfinite(P.c[i]) && P.c[i] > 0.0))
      field = "sound speed";
    else if (!(std::isfinite(P.h[i]) && P.h[i] > 0.0))
      field = "smoothing length";
    if (field) return ::testing::AssertionFailure() << "particle id " << P.id[i] << ": non-finite or invalid " << field;
  }
  return ::testing::AssertionSuccess();
}

struct Momentum {
  Vec3 total = Vec3::Zero();  ///< N s, sum m v
  double scale = 0.0;         ///< N s, sum m |v|: the scale for a relative error
};

Momentum momentum(const sph::ParticleSet& P) {
  Momentum out;
  for (std::size_t i = 0; i < P.size(); ++i) {
    out.total += P.m[i] * P.v[i];
    out.scale += P.m[i] * P.v[i].norm();
  }
  return out;
}

/// Runs to the end time; a tripped guard is a failure carrying its message.
::testing::AssertionResult run_to_end(Simulation& sim) {
  try {
    sim.run();
  } catch (const RunAborted& e) {
    return ::testing::AssertionFailure() << "run aborted at step " << sim.steps() << ", t = " << sim.time()
                                         << " s: " << e.what();
  }
  return ::testing::AssertionSuccess();
}

/// Steps to the end time, calling check() after every step.
template <class Check>
::testing::AssertionResult step_to_end(Simulation& sim, Check check) {
  const double end = sim.scene().run.end_time;
  try {
    while (sim.time() < end * (1.0 - 1e-12)) {
      sim.step();
      check();
    }
  } catch (const RunAborted& e) {
    return ::testing::AssertionFailure() << "run aborted at step " << sim.steps() << ", t = " << sim.time()
                                         << " s: " << e.what();
  }
  return ::testing::AssertionSuccess();
}

/// The figures a case is judged on, printed for the record.
void report(const std::string& name, const Simulation& sim) {
  const nlohmann::json s = sim.summary();
  std::ostringstream out;
  out << "[stability] " << name << ": " << sim.particles().size() << " particles, " << sim.steps() << " steps, "
      << s.value("wall_s", 0.0) << " s wall; impulse " << s.value("impulse_Ns", 0.0) << " N s, momentum "
      << s.value("momentum_Ns", 0.0) << " N s; max p " << s.value("max_particle_pressure_Pa", 0.0)
      << " Pa; energy error " << s.value("energy_error", 0.0) << " (max " << s.value("energy_error_max", 0.0)
      << "); sound-speed clamps " << s.value("sound_speed_clamps", std::uint64_t{0}) << ", tension clips "
      << s.value("tension_clips", std::uint64_t{0}) << "; removed " << s.value("removed_particles", std::uint64_t{0})
      << "\n";
  std::cout << out.str();
}

/// Wall normal of a one-wall scene.
Vec3 wall_normal(const Simulation& sim) { return sim.walls().at(0).normal; }

// ------------------------------------------------------------ water on a wall

/// Water-like projectile at speed v on a rigid wall.
/// Stable: completes; no NaN; max particle pressure finite and below
/// 20 x the rigid-wall Hugoniot P_H = rho0 (C + S1 v) v (docs/physics.md §1,
/// Eq. 19 with the bracket 1; 3.40 GPa at 1000 m/s, 21.7 GPa at 3000 m/s),
/// and above 0.2 P_H (the impact did load the fluid); impulse balance
/// (impulse = momentum gained along the normal) to 1e-9 of m v; energy
/// error (total incl. the work absorbed by the wall) below 5% throughout.
/// Impulse against m v at the end, when the splash runs parallel to the
/// wall: at least 0.97 m v (the normal momentum has been taken out) and at
/// most 1.05 m v. The excess is the rebound of the penalty contact layer;
/// it falls with the pitch (at 1000 m/s: 4.1% at 2 mm, 3.1% at 1.5 mm,
/// 1.3% at 1 mm) and with the contact damping (9.5% undamped, 1.6% at
/// critical), so 3% is out of reach at the coarse pitch a 2-minute case
/// allows.
void water_on_wall(const std::string& file, double speed, const std::vector<std::string>& overrides = {}) {
  Simulation sim(load_scene(stability_scene(file), overrides));
  const auto& gruneisen = std::get<eos::MieGruneisen>(sim.scene().materials.at(0).eos);
  const double rho0 = sim.scene().materials.at(0).density;
  const double p_hugoniot = rho0 * (gruneisen.C + gruneisen.S1 * speed) * speed;
  const Vec3 n = wall_normal(sim);
  const Momentum before = momentum(sim.particles());
  const double mv = before.total.norm();
  ASSERT_NEAR(mv, sim.scene().bodies.at(0).mass * speed, 1e-9 * mv);

  ASSERT_TRUE(run_to_end(sim));
  report(file, sim);
  EXPECT_TRUE(state_is_finite(sim.particles()));
  const nlohmann::json s = sim.summary();

  const double p_max = s["max_particle_pressure_Pa"];
  EXPECT_TRUE(std::isfinite(p_max));
  EXPECT_LT(p_max, 20.0 * p_hugoniot) << "P_H = " << p_hugoniot << " Pa";
  EXPECT_GT(p_max, 0.2 * p_hugoniot) << "P_H = " << p_hugoniot << " Pa";

  const double I = s["impulse_Ns"];
  const Momentum after = momentum(sim.particles());
  EXPECT_NEAR(I, n.dot(after.total - before.total), 1e-9 * mv) << "impulse balance";
  EXPECT_GE(I / mv, 0.97) << "impulse " << I << " N s, m v " << mv << " N s";
  EXPECT_LE(I / mv, 1.05) << "impulse " << I << " N s, m v " << mv << " N s";

  EXPECT_LT(s["energy_error_max"].get<double>(), 0.05);
  EXPECT_EQ(s["removed_particles"].get<std::uint64_t>(), 0u);
}

TEST(Stability, WaterProjectileAt1000MetresPerSecondOnRigidWall) { water_on_wall("water_wall_1000.toml", 1000.0); }

// At the default Courant factor 0.3 this case fails (measured: max particle
// pressure 2.08e12 Pa = 96 P_H, impulse 1.32 m v, energy error up to 5.0%):
// one time step at 3000 m/s moves a particle v dt = 0.47 mm, and the
// penalty spring k = SF m / dt^2 stops it only after v dt / sqrt(SF) =
// 1.5 mm, more than the 1 mm contact gap, so the first layers pass the
// wall plane (max penetration 1.23 mm) and are compressed past the
// Grueneisen fit's singular compression (denominator at its floor); the
// time step then drops 7x within two steps (1.6e-7 s to 2.1e-8 s between
// 1 and 3 us), the springs' force rises 50x at the same penetration and
// throws the projectile back.
TEST(Stability, WaterProjectileAt3000MetresPerSecondOnRigidWall) { water_on_wall("water_wall_3000.toml", 3000.0); }

TEST(Stability, WaterProjectileAt3000MetresPerSecondOnRigidWallAtCfl0_1) {
  // The same at a third of the default Courant factor: the first steps of
  // the impact then resolve the stiffening of the compressed fluid.
  water_on_wall("water_wall_3000.toml", 3000.0, {"run.cfl=0.1"});
}

// ------------------------------------------------------------ pressure cutoff

/// The C1 bird (bird_plate.toml) at a coarse 16 mm pitch with the
/// pressure cutoff at 0 and at 500 MPa, to 2 ms.
/// Stable: completes; no NaN; energy error below 5% throughout; impulse
/// within 2% of m v; impulse balance to 1e-9; with cutoff 0 no particle
/// pressure below 0, with 500 MPa none below -500 MPa.
void bird_with_cutoff(const std::string& cutoff, double cutoff_Pa) {
  Simulation sim(load_scene(shipped_scene("bird_plate.toml"),
                            {"body.bird.pitch=\"16 mm\"", "material.bird.pressure_cutoff=\"" + cutoff + "\""}));
  ASSERT_DOUBLE_EQ(sim.materials().at(0).pressure_cutoff, cutoff_Pa);
  const Vec3 n = wall_normal(sim);
  const Momentum before = momentum(sim.particles());
  const double mv = before.total.norm();
  double p_min = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(step_to_end(sim, [&] {
    for (double p : sim.particles().p) p_min = std::min(p_min, p);
  }));
  report("bird_plate.toml, cutoff " + cutoff, sim);
  EXPECT_TRUE(state_is_finite(sim.particles()));
  const nlohmann::json s = sim.summary();
  EXPECT_LT(s["energy_error_max"].get<double>(), 0.05);
  const double I = s["impulse_Ns"];
  EXPECT_NEAR(I, n.dot(momentum(sim.particles()).total - before.total), 1e-9 * mv) << "impulse balance";
  EXPECT_NEAR(I / mv, 1.0, 0.02) << "impulse " << I << " N s, m v " << mv << " N s";
  EXPECT_GE(p_min, -cutoff_Pa);
}

TEST(Stability, BirdWithPressureCutoffZero) { bird_with_cutoff("0 MPa", 0.0); }

TEST(Stability, BirdWithPressureCutoff500MPa) { bird_with_cutoff("500 MPa", 500e6); }

// ------------------------------------------------------------ tension

/// A water column pulled apart (tension.toml): two touching boxes at
/// +-20 m/s, no wall. Stable: completes; no NaN; after every step no
/// particle pressure below -cutoff (10 MPa), and the cutoff engaged (the
/// acoustic tension 29.6 MPa exceeds it: tension_clips > 0); total
/// momentum zero to 1e-10 of sum m |v| after every step (no external
/// force); energy error below 5% throughout.
TEST(Stability, FluidColumnPulledApartHoldsTheTensionLimit) {
  Simulation sim(load_scene(stability_scene("tension.toml")));
  const double cutoff = sim.materials().at(0).pressure_cutoff;
  ASSERT_EQ(cutoff, 10e6);
  const Momentum before = momentum(sim.particles());
  ASSERT_LT(before.total.norm(), 1e-15 * before.scale);
  double p_min = std::numeric_limits<double>::infinity(), drift = 0.0;
  ASSERT_TRUE(step_to_end(sim, [&] {
    for (double p : sim.particles().p) p_min = std::min(p_min, p);
    drift = std::max(drift, (momentum(sim.particles()).total - before.total).norm() / before.scale);
  }));
  report("tension.toml", sim);
  EXPECT_TRUE(state_is_finite(sim.particles()));
  const nlohmann::json s = sim.summary();
  EXPECT_GE(p_min, -cutoff);
  EXPECT_GT(s["tension_clips"].get<std::uint64_t>(), 0u) << "the cutoff never engaged: no tension tested";
  EXPECT_LT(drift, 1e-10) << "largest relative momentum drift";
  EXPECT_LT(s["energy_error_max"].get<double>(), 0.05);
}

// ------------------------------------------------------------ mixed pitch

/// Two halves of one material at pitches 1 mm and 2 mm, touching, flying
/// together at 200 m/s onto a wall (mixed_pitch.toml). Stable: completes;
/// no NaN; impulse balance to 1e-9; impulse within 3% of the total m v.
TEST(Stability, ProjectileWithMixedPitchesOnRigidWall) {
  Simulation sim(load_scene(stability_scene("mixed_pitch.toml")));
  ASSERT_EQ(sim.bodies().size(), 2u);
  ASSERT_DOUBLE_EQ(sim.bodies()[1].pitch, 2.0 * sim.bodies()[0].pitch);
  const Vec3 n = wall_normal(sim);
  const Momentum before = momentum(sim.particles());
  const double mv = before.total.norm();
  ASSERT_TRUE(run_to_end(sim));
  report("mixed_pitch.toml", sim);
  EXPECT_TRUE(state_is_finite(sim.particles()));
  const nlohmann::json s = sim.summary();
  const double I = s["impulse_Ns"];
  EXPECT_NEAR(I, n.dot(momentum(sim.particles()).total - before.total), 1e-9 * mv) << "impulse balance";
  EXPECT_NEAR(I / mv, 1.0, 0.03) << "impulse " << I << " N s, m v " << mv << " N s";
}

// ------------------------------------------------------------ single particle

/// The smallest body on a wall. Stable: completes; no NaN; every particle
/// ends on the particles' side of the wall moving away from it or at rest
/// (it bounced or stopped: v.n >= -1e-3 v0); the wall's impulse equals the
/// momentum the particles lost along the normal to 1%.
void smallest_body_on_wall(Scene scene, std::size_t expected_particles) {
  Simulation sim(scene);
  ASSERT_EQ(sim.particles().size(), expected_particles);
  const Vec3 n = wall_normal(sim);
  const Momentum before = momentum(sim.particles());
  const double mv = before.total.norm();
  const double v0 = mv / sim.scene().bodies.at(0).mass;
  ASSERT_TRUE(run_to_end(sim));
  report(std::to_string(expected_particles) + "-particle body", sim);
  const sph::ParticleSet& P = sim.particles();
  EXPECT_TRUE(state_is_finite(P));
  const Vec3 wall_point = sim.walls().at(0).point;
  for (std::size_t i = 0; i < P.size(); ++i) {
    EXPECT_GT(n.dot(P.x[i] - wall_point), 0.0) << "particle " << P.id[i] << " went through the wall";
    EXPECT_GE(n.dot(P.v[i]), -1e-3 * v0) << "particle " << P.id[i] << " still moves into the wall";
  }
  const double I = sim.summary()["impulse_Ns"];
  const double delivered = n.dot(momentum(P).total - before.total);
  EXPECT_GT(I, 0.0);
  EXPECT_NEAR(I, delivered, 0.01 * std::abs(delivered)) << "impulse vs momentum lost along the normal";
}

TEST(Stability, SmallestSceneBodyOnRigidWall) {
  // 10 mm box at a 5 mm pitch: 2 x 2 x 2 particles, the least a scene file allows.
  smallest_body_on_wall(load_scene(stability_scene("single_particle.toml")), 8);
}

TEST(Stability, SingleParticleOnRigidWall) {
  // The pitch set to the box size in process (the loader refuses a pitch
  // over half the smallest edge): the box generator then places one
  // particle, at the box centre.
  Scene scene = load_scene(stability_scene("single_particle.toml"));
  scene.bodies.at(0).pitch = scene.bodies.at(0).box_size[0];
  smallest_body_on_wall(scene, 1);
}

// ------------------------------------------------------------ density ratio

/// Water (1000 kg/m^3) at 100 m/s into ideal gas (1 kg/m^3) at rest,
/// touching, no wall (density_ratio.toml). Stable: completes; no NaN;
/// total momentum conserved to 1e-10 of sum m |v| after every step;
/// energy error below 5% throughout.
void density_ratio(const std::vector<std::string>& overrides) {
  Simulation sim(load_scene(stability_scene("density_ratio.toml"), overrides));
  ASSERT_NEAR(sim.materials().at(0).rho0 / sim.materials().at(1).rho0, 1000.0, 1e-9);
  const Momentum before = momentum(sim.particles());
  double drift = 0.0;
  ASSERT_TRUE(step_to_end(
      sim, [&] { drift = std::max(drift, (momentum(sim.particles()).total - before.total).norm() / before.scale); }));
  report("density_ratio.toml", sim);
  EXPECT_TRUE(state_is_finite(sim.particles()));
  EXPECT_LT(drift, 1e-10) << "largest relative momentum drift";
  EXPECT_LT(sim.summary()["energy_error_max"].get<double>(), 0.05);
}

// Water-gas pairs take the multiphase interface form (sph/rates.cpp): the
// pair pushes with the acoustic interface pressure (Z_g p_w + Z_w p_g)/
// (Z_w + Z_g), Z = rho c, on the volumes m/rho of both particles,
// m_j 2 p*/(rho_i rho_j) grad W, which vanishes at uniform pressure across
// the 1000:1 mass jump (Eq. 53's m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W does
// not: gas beside the water reached km/s, energy error 248%), and the pair's
// volume change goes to the compliant gas, not to the water (with Eq. 52's
// even split the water compresses against the gas as against a wall: energy
// error 31%). The gas box at 1 atm also expands into vacuum at its free
// faces; the density floor m W(0, h_max h0) keeps its edge particles from
// collapsing (cases/simulation.cpp). Measured: energy error 1.0e-5, max
// particle pressure 0.18 MPa, 221 steps.
TEST(Stability, DensityRatio1000To1InContact) { density_ratio({}); }

TEST(Stability, DensityRatio1000To1InContactGasAtZeroPressure) {
  // The same with the gas at zero energy (p = 0 at the start): no pressure
  // acts across the interface until the water compresses the gas.
  density_ratio({"material.gas.initial_energy=0"});
}

// ------------------------------------------------------------ low sound speed

/// Near-zero sound speed: the run must not lean on c. Stable: the
/// sound-speed floor engages (sound_speed_clamps > 0) and holds (every
/// c >= the material's floor after every step); every dt finite and
/// positive; no NaN; completes; energy error below 5% throughout.
struct LowSoundSpeedResult {
  nlohmann::json summary;
  Momentum momentum;  ///< at the end
};

LowSoundSpeedResult low_sound_speed(const std::string& scene, const std::vector<std::string>& overrides) {
  Simulation sim(load_scene(scene, overrides));
  const double floor = sim.materials().at(0).c_floor;
  EXPECT_GT(floor, 0.0);
  double c_min = std::numeric_limits<double>::infinity();
  bool dt_ok = true;
  EXPECT_TRUE(step_to_end(sim, [&] {
    for (double c : sim.particles().c) c_min = std::min(c_min, c);
    dt_ok = dt_ok && std::isfinite(sim.dt()) && sim.dt() > 0.0;
  }));
  report(scene.substr(scene.rfind('/') + 1), sim);
  EXPECT_TRUE(state_is_finite(sim.particles()));
  const nlohmann::json s = sim.summary();
  EXPECT_GT(s["sound_speed_clamps"].get<std::uint64_t>(), 0u);
  EXPECT_GE(c_min, floor * (1.0 - 1e-12));
  EXPECT_TRUE(dt_ok);
  for (double dt : sim.history().dt) {
    EXPECT_TRUE(std::isfinite(dt) && dt > 0.0) << dt;
    if (!(std::isfinite(dt) && dt > 0.0)) break;
  }
  EXPECT_LT(s["energy_error_max"].get<double>(), 0.05);
  return {s, momentum(sim.particles())};
}

// With c ~ 0 the step is set by the flow speed (the CFL term h/|v| and the
// contact's stopping distance |v| dt/sqrt(SF) under half the gap), not by
// the sound speed; the wall then compresses and heats the gas, its sound
// speed rises and the step falls with it. Checks, besides the common
// low-sound-speed ones, that no bounce leaves faster than the gas came.
// Measured: energy error at most 0.28%, impulse 1.25 m v, max particle
// pressure 186 Pa, 186 steps.
TEST(Stability, IdealGasAtNearZeroEnergyOnRigidWall) {
  // low_sound_speed.toml: e = 1e-6 J/kg, c = 7.5e-4 m/s under the 1e-3 m/s
  // floor, at 10 m/s onto a wall. Also: the wall's impulse is at most
  // 2 m v (no bounce leaves faster than it came).
  const nlohmann::json s = low_sound_speed(stability_scene("low_sound_speed.toml"), {}).summary;
  EXPECT_LE(s["impulse_Ns"].get<double>(), 2.0 * s["momentum_Ns"].get<double>());
}

TEST(Stability, PolynomialWithTinyStiffnessPulledApart) {
  // tension.toml with p = C1 mu, C1 = 1e-4 Pa on 1000 kg/m^3:
  // c = sqrt(C1 / rho0) = 3.2e-4 m/s, under the 1e-3 m/s floor; the halves
  // fly apart at +-20 m/s for 10 ms, so dt is set by the flow speed. Also:
  // total momentum zero to 1e-10 of sum m |v| (no external force).
  const LowSoundSpeedResult r = low_sound_speed(
      stability_scene("tension.toml"), {"material.water.eos={type=\"polynomial\", C1=1e-4}", "run.end_time=\"10 ms\""});
  EXPECT_LT(r.momentum.total.norm(), 1e-10 * r.momentum.scale);
}

}  // namespace
}  // namespace foisph::cases
