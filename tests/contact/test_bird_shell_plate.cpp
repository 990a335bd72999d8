// Bird on shell plates (issue 5, done-when list), run in-process to 1.6 ms
// (the C1 force is back to zero by ~1.1 ms, docs/cases.md C1): at the scenes'
// 8 mm pitch, and the aluminium plate also at the issue's 4 mm
// (--set body.bird.pitch=4e-3, about 2 minutes on 2 cores).
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>

#include "cases/scene_loader.h"
#include "cases/shell_stage.h"
#include "cases/simulation.h"

using namespace foisph;
using sph::Vec3;

namespace {

constexpr double kPitch = 8e-3;  // the scenes' pitch

struct PlateRun {
  nlohmann::json summary;
  Vec3 particle_momentum_change = Vec3::Zero();
  Vec3 shell_impulse = Vec3::Zero();  // on the plate
  double normal_impulse = 0.0;
  std::size_t far_side_at_end = 0;  // particles behind an intact element at the end
  double energy_error = 0.0;
};

// Particles on the far side of an intact element: the point projects inside
// an active quad (within the plate's thickness band plus a pitch) and lies
// below its mid-surface (the bird comes from +z).
std::size_t count_far_side(const sph::ParticleSet& P, const shells::ShellModel& m, double pitch) {
  std::size_t n = 0;
  const auto x = m.positions();
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (int e = 0; e < m.n_elements(); ++e) {
      if (!m.element_active(e)) continue;
      const auto q = m.connectivity()[e];
      const contact::QuadProjection pr = contact::project_on_quad(P.x[i], x[q[0]], x[q[1]], x[q[2]], x[q[3]]);
      if (std::abs(pr.s) > 1.0 || std::abs(pr.t) > 1.0) continue;
      const double d = (P.x[i] - pr.point).dot(pr.normal);
      if (d < 0.0 && d > -(m.thickness() + pitch)) {
        ++n;
        break;
      }
    }
  }
  return n;
}

PlateRun run_scene(const std::string& scene_file, std::vector<std::string> overrides) {
  omp_set_num_threads(2);
  overrides.push_back("run.end_time=\"1.6 ms\"");
  const cases::Scene scene = cases::load_scene(std::string(FOISPH_SOURCE_DIR) + "/" + scene_file, overrides);
  cases::Simulation sim(scene);
  sim.run();
  PlateRun r;
  r.summary = sim.summary();
  Vec3 p = sim.state().removed_momentum;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) p += sim.particles().m[i] * sim.particles().v[i];
  r.particle_momentum_change = p - sim.state().initial_momentum;
  if (const cases::ShellStage* s = sim.shells()) {
    r.shell_impulse = sim.shell_contact()->coupling().records()[0].impulse;
    r.normal_impulse = sim.shell_contact()->coupling().records()[0].normal_impulse;
    r.far_side_at_end = count_far_side(sim.particles(), s->part(0), scene.bodies.at(0).pitch);
  }
  r.energy_error = r.summary["energy_error"].get<double>();
  std::printf(
      "%s: %zu particles, %llu steps, %.1f s; impulse %.2f N s (shell normal %.2f), max penetration %.3g m, "
      "far side %zu (max in run %s), energy error %.4f, dp %.2f %.2f %.2f, shell impulse %.2f %.2f %.2f\n",
      scene_file.c_str(), sim.particles().size(), static_cast<unsigned long long>(sim.steps()),
      sim.state().wall_seconds, r.summary["impulse_Ns"].get<double>(), r.normal_impulse,
      r.summary["max_penetration_m"].get<double>(), r.far_side_at_end,
      r.summary.value("max_far_side_particles", nlohmann::json(0)).dump().c_str(), r.energy_error,
      r.particle_momentum_change.x(), r.particle_momentum_change.y(), r.particle_momentum_change.z(),
      r.shell_impulse.x(), r.shell_impulse.y(), r.shell_impulse.z());
  if (r.summary.contains("shells")) std::printf("  shells: %s\n", r.summary["shells"].dump().c_str());
  if (r.summary.contains("shell_energy_final_J"))
    std::printf("  energy: particles %s, shells %s\n", r.summary["energy_final_J"].dump().c_str(),
                r.summary["shell_energy_final_J"].dump().c_str());
  std::fflush(stdout);
  return r;
}

}  // namespace

// Rigid-clamped shell plate (every node fixed) against the rigid wall of
// bird_plate.toml at the same pitch: impulse within 2% (issue 5).
TEST(BirdShellPlate, RigidClampedPlateImpulseMatchesRigidWall) {
  const PlateRun wall = run_scene("cases/scenes/bird_plate.toml", {});
  const PlateRun shell = run_scene("cases/scenes/bird_plate_shell_rigid.toml", {});
  const double I_wall = wall.summary["impulse_Ns"].get<double>();
  const double I_shell = shell.normal_impulse;
  EXPECT_NEAR(I_shell / I_wall, 1.0, 0.02) << "wall " << I_wall << " N s, shell " << I_shell << " N s";
  EXPECT_NEAR(shell.summary["impulse_Ns"].get<double>(), I_shell, 1e-9 * I_shell);
  EXPECT_EQ(shell.far_side_at_end, 0u);
  EXPECT_EQ(shell.summary["max_far_side_particles"].get<std::size_t>(), 0u);
  EXPECT_LT(shell.summary["max_penetration_m"].get<double>(), 0.1 * kPitch);
}

// Bird on the deformable 2 mm Al-6061-T6 plate (one run; ctest runs each
// TEST in its own process, so the checks share one test):
// - no leakage (issue 5): no particle ends behind an intact element, none is
//   past a mid-surface at any evaluation, the deepest penetration stays
//   below 0.1 pitch;
// - momentum (issue 5): the particles' momentum change (incl. removed
//   particles) is minus the recorded contact impulse on the plate within 1%
//   (the plate's own momentum change also carries the clamp reactions; the
//   free-plate balance of both sides is in test_particle_shell.cpp);
// - energy (issue 5, docs/physics.md §9): total (particles + shells incl.
//   hourglass and eroded + contact) within 3% of the initial energy, and the
//   hourglass energy below 10% of the plate's internal energy (docs/physics.md §6).
// At 228 m/s the 2 mm plate is perforated (Johnson-Cook damage erodes the
// centre), so only part of the bird's momentum reaches it.
void check_aluminium_plate(const PlateRun& r, double pitch) {
  EXPECT_EQ(r.far_side_at_end, 0u);
  EXPECT_EQ(r.summary["max_far_side_particles"].get<std::size_t>(), 0u);
  EXPECT_LT(r.summary["max_penetration_m"].get<double>(), 0.1 * pitch)
      << "max penetration " << r.summary["max_penetration_m"] << " m";
  EXPECT_GT(r.summary["shells"][0]["max_plastic_strain"].get<double>(), 0.0);  // the plate did deform

  const double I = r.shell_impulse.norm();
  ASSERT_GT(I, 10.0);
  EXPECT_LT((r.particle_momentum_change + r.shell_impulse).norm(), 0.01 * I)
      << "dp " << r.particle_momentum_change.transpose() << ", impulse " << r.shell_impulse.transpose();

  EXPECT_LT(r.energy_error, 0.03) << r.summary.dump();
  const auto& e = r.summary["shell_energy_final_J"];
  EXPECT_LT(e["hourglass"].get<double>(), 0.1 * e["internal"].get<double>());
}

TEST(BirdShellPlate, AluminiumPlate) {
  check_aluminium_plate(run_scene("cases/scenes/bird_plate_al.toml", {}), kPitch);
}

TEST(BirdShellPlate, AluminiumPlateAtTheIssuePitch4mm) {
  check_aluminium_plate(run_scene("cases/scenes/bird_plate_al.toml", {"body.bird.pitch=4e-3"}), 4e-3);
}
