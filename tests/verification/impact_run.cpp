#include "impact_run.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "cases/force_metrics.h"
#include "cases/scene_loader.h"
#include "sph/eos_update.h"

namespace foisph::verification {

ImpactFigures run_impact(const std::string& scene_file, const std::vector<std::string>& overrides, int threads) {
  omp_set_num_threads(threads);
  const cases::Scene scene = cases::load_scene(std::string(FOISPH_SOURCE_DIR) + "/" + scene_file, overrides);
  cases::Simulation sim(scene);
  const auto& body = scene.bodies.at(0);
  const sph::Vec3 dir = sph::Vec3(body.direction[0], body.direction[1], body.direction[2]).normalized();
  const sph::Vec3 nose(body.position[0], body.position[1], body.position[2]);

  ImpactFigures fig;
  fig.rho0 = scene.materials.at(0).density;
  fig.area = sim.bodies().at(0).cross_section;
  fig.length = sim.bodies().at(0).length;
  const sph::Vec3 v0(body.velocity[0], body.velocity[1], body.velocity[2]);
  fig.speed = v0.norm();

  // The nose layer: particles within one pitch of the nose plane at t = 0.
  const sph::ParticleSet& P0 = sim.particles();
  std::vector<char> first_layer(P0.size(), 0);
  for (std::size_t i = 0; i < P0.size(); ++i)
    if ((nose - P0.x[i]).dot(dir) < body.pitch) first_layer[P0.id[i]] = 1;

  double first_contact = -1.0;
  const double early = 2.0 * body.pitch / fig.speed;
  const double release = 0.5 * sim.bodies().at(0).diameter / sph::reference_sound_speed(sim.materials().at(0), 0.0);
  while (sim.time() < scene.run.end_time * (1 - 1e-12)) {
    sim.step();
    const sph::ParticleSet& P = sim.particles();
    if (first_contact < 0 && sim.history().force.back() > 0) first_contact = sim.time() - sim.history().dt.back();
    for (std::size_t i = 0; i < P.size(); ++i) {
      fig.p_max = std::max(fig.p_max, P.p[i]);
      const bool hugoniot_phase = first_contact >= 0 && sim.time() - first_contact < release;
      if (hugoniot_phase && first_layer[P.id[i]] && P.p[i] > fig.first_layer_p_max) {
        fig.first_layer_p_max = P.p[i];
        fig.first_layer_p_max_time = sim.time() - first_contact;
      }
      if (first_contact >= 0 && sim.time() - first_contact < early) fig.p_max_early = std::max(fig.p_max_early, P.p[i]);
    }
  }
  const nlohmann::json s = sim.summary();
  const cases::History& H = sim.history();
  fig.time = H.time;
  fig.force = H.force;
  fig.dt = H.dt;
  fig.momentum = s["momentum_Ns"];
  fig.impulse = s["impulse_Ns"];
  fig.first_contact = first_contact;
  fig.peak_windowed = cases::peak_windowed_mean(H.force, H.dt, 10e-6);
  fig.energy_error = s["energy_error"];
  fig.t95 = cases::time_to_impulse_fraction(H.time, H.force, H.dt, 0.95, first_contact);

  const double T = fig.length / fig.speed;
  double span = 0, force = 0, disc = 0;
  const bool has_disc = !H.wall_disc_pressure.empty();
  for (std::size_t n = 0; n < H.time.size(); ++n) {
    const double t = H.time[n] - first_contact;
    if (t < 0.3 * T || t > 0.8 * T) continue;
    span += H.dt[n];
    force += H.force[n] * H.dt[n];
    if (has_disc) disc += H.wall_disc_pressure[0][n] * H.dt[n];
  }
  if (span > 0) {
    fig.mean_force_window = force / span;
    fig.mean_disc_pressure_window = disc / span;
  }
  return fig;
}

}  // namespace foisph::verification
