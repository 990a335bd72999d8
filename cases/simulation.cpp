#include "cases/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cases/force_metrics.h"
#include "cases/run_guard.h"
#include "cases/run_output.h"
#include "sph/generators.h"
#include "sph/time_step.h"

namespace foisph::cases {

using sph::Vec3;

namespace {

Vec3 to_vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

sph::Shape parse_shape(const std::string& name) {
  if (name == "cylinder") return sph::Shape::Cylinder;
  if (name == "hemi_cylinder") return sph::Shape::HemiCylinder;
  if (name == "sphere") return sph::Shape::Sphere;
  if (name == "box") return sph::Shape::Box;
  throw std::invalid_argument("unknown body shape '" + name + "'");
}

template <class T>
std::size_t index_of(const std::vector<T>& items, const std::string& name, const char* what) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return i;
  throw std::invalid_argument(std::string("no ") + what + " named '" + name + "'");
}

}  // namespace

Simulation::Simulation(const Scene& scene) : scene_(scene) {
  // Materials: the engine's view of each [[material]].
  bool any_viscous = false, any_tabulated = false;
  for (const MaterialSpec& spec : scene_.materials) {
    sph::Material m{.name = spec.name,
                    .eos = spec.eos,
                    .rho0 = spec.density,
                    .viscosity = spec.viscosity,
                    .pressure_cutoff = spec.pressure_cutoff,
                    .av_a = spec.av.a,
                    .av_b = spec.av.b};
    m.c_floor = 1e-3 * std::max(sph::reference_sound_speed(m, spec.initial_energy), 1.0);
    any_viscous |= m.viscous();
    any_tabulated |= eos::has_history(m.eos);
    materials_.push_back(std::move(m));
  }

  // Bodies: fill each on its lattice.
  std::vector<sph::GeneratedBody> generated;
  std::size_t n_total = 0;
  for (const BodySpec& spec : scene_.bodies) {
    const std::size_t mi = index_of(scene_.materials, spec.material, "material");
    sph::BodyGeometry g{.shape = parse_shape(spec.shape),
                        .pitch = spec.pitch,
                        .mass = spec.mass,
                        .density = scene_.materials[mi].density,
                        .diameter = spec.diameter,
                        .length = spec.length,
                        .aspect_ratio = spec.aspect_ratio,
                        .box_size = to_vec(spec.box_size),
                        .nose = to_vec(spec.position),
                        .direction = to_vec(spec.direction)};
    generated.push_back(sph::generate_body(g));
    const sph::GeneratedBody& b = generated.back();
    BodyInfo info{spec.name, b.count(), spec.pitch, b.particle_mass, b.diameter, b.length, b.volume};
    info.cross_section = g.shape == sph::Shape::Box ? spec.box_size[0] * spec.box_size[1]
                                                    : std::numbers::pi * b.diameter * b.diameter / 4.0;
    bodies_.push_back(info);
    n_total += b.count();
  }
  if (n_total == 0) throw std::invalid_argument("scene has no particles");
  if (n_total > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("too many particles for 32-bit ids");

  particles_.resize(n_total, any_viscous, any_tabulated);
  std::size_t k = 0;
  double h0_max = 0.0;
  for (std::size_t bi = 0; bi < generated.size(); ++bi) {
    const BodySpec& spec = scene_.bodies[bi];
    const std::size_t mi = index_of(scene_.materials, spec.material, "material");
    const double h0 = scene_.run.h_factor * spec.pitch;
    h0_max = std::max(h0_max, h0);
    for (const Vec3& x : generated[bi].x) {
      particles_.x[k] = x;
      particles_.v[k] = to_vec(spec.velocity);
      particles_.m[k] = generated[bi].particle_mass;
      particles_.rho[k] = materials_[mi].rho0;
      particles_.h[k] = particles_.h0[k] = h0;
      particles_.e[k] = scene_.materials[mi].initial_energy;
      particles_.material[k] = static_cast<std::uint16_t>(mi);
      particles_.body[k] = static_cast<std::uint16_t>(bi);
      particles_.id[k] = static_cast<std::uint32_t>(k);
      particles_.f_ext[k] = Vec3::Zero();
      particles_.a[k] = Vec3::Zero();
      ++k;
    }
  }
  skin_ = scene_.run.neighbour_skin * h0_max;

  for (const WallSpec& w : scene_.walls)
    walls_.push_back({w.name, to_vec(w.point), to_vec(w.normal).normalized(), w.pressure_disc_radius});
  for (const ContactSpec& c : scene_.contacts) {
    const std::size_t bi = index_of(scene_.bodies, c.slave, "body");
    const std::size_t wi = index_of(walls_, c.master, "wall");
    contacts_.push_back({wi, {static_cast<std::uint16_t>(bi), c.penalty_scale,
                              c.offset_factor * scene_.bodies[bi].pitch, c.friction, c.damping}});
  }
  wall_loads_.resize(walls_.size());
  history_.wall_force.resize(walls_.size());
  history_.wall_disc_pressure.resize(walls_.size());

  for (std::size_t i = 0; i < particles_.size(); ++i) {
    initial_mass_ += particles_.m[i];
    initial_momentum_ += particles_.m[i] * particles_.v[i];
  }
  initialise_rates();
}

Simulation::~Simulation() = default;

void Simulation::initialise_rates() {
  {
    auto t = timer_.time(Stage::NeighbourSearch);
    neighbours_.build(particles_, skin_);
  }
  {
    auto t = timer_.time(Stage::Eos);
    sph::update_pressure(particles_, materials_, eos_counters_);
  }
  // A safe first step: a fraction of the CFL estimate on the initial state
  // (the source had to set it by hand, physics.md §2).
  first_dt_ = scene_.run.first_step_factor * sph::cfl_time_step(particles_, materials_, scene_.run.cfl);
  dt_ = first_dt_;
  evaluate_rates();
  double kinetic = 0.0, internal = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    kinetic += 0.5 * particles_.m[i] * particles_.v[i].squaredNorm();
    internal += particles_.m[i] * particles_.e[i];
  }
  initial_energy_ = kinetic + internal;
}

void Simulation::evaluate_rates() {
  sph::ParticleSet& P = particles_;
  {
    auto t = timer_.time(Stage::NeighbourSearch);
    if (neighbours_.needs_rebuild(P)) neighbours_.build(P, skin_);
  }
  {
    auto t = timer_.time(Stage::Eos);
    sph::update_pressure(P, materials_, eos_counters_);
  }
  if (!contacts_.empty()) {
    auto t = timer_.time(Stage::Contact);
    std::fill(P.f_ext.begin(), P.f_ext.end(), Vec3::Zero());
    std::fill(wall_loads_.begin(), wall_loads_.end(), contact::WallLoad{});
    for (const ContactPair& c : contacts_)
      wall_loads_[c.wall] += contact::apply_wall_contact(P, walls_[c.wall], c.params, dt_);
  }
  {
    auto t = timer_.time(Stage::SphRates);
    sph::compute_rates(P, neighbours_, materials_, rate_workspace_, rate_counters_);
  }
}

void Simulation::update_smoothing_lengths() {
  // dh/dt = (1/3) h div v with div v = -(1/rho) drho/dt integrates exactly
  // to h = h0 (rho0/rho)^(1/3); bounded to [h_min, h_max] x h0 (physics.md §2).
  sph::ParticleSet& P = particles_;
  const double lo = scene_.run.h_min_ratio, hi = scene_.run.h_max_ratio;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double ratio = std::cbrt(materials_[P.material[i]].rho0 / P.rho[i]);
    P.h[i] = P.h0[i] * std::clamp(ratio, lo, hi);
  }
}

void Simulation::step() {
  sph::ParticleSet& P = particles_;
  const std::size_t n = P.size();
  const double dt = dt_;
  const bool leapfrog = scene_.run.integrator == "leapfrog";
  {
    auto t = timer_.time(Stage::Integration);
    if (leapfrog) {
      // Drift-kick-drift (symplectic position Verlet): predict the
      // midpoint state with the old rates.
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        P.v_old[i] = P.v[i];
        P.rho_old[i] = P.rho[i];
        P.e_old[i] = P.e[i];
        const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
        P.x[i] += 0.5 * dt * P.v[i];
        P.v[i] += 0.5 * dt * a_total;
        P.rho[i] += 0.5 * dt * P.drho[i];
        P.e[i] += 0.5 * dt * P.de[i];
      }
    } else {
      // Velocity Verlet (kick-drift-kick); density and energy kicked like
      // velocity, predicted to the end of the step for the evaluation.
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
        P.v[i] += 0.5 * dt * a_total;
        P.x[i] += dt * P.v[i];
        P.rho_old[i] = P.rho[i] + 0.5 * dt * P.drho[i];
        P.e_old[i] = P.e[i] + 0.5 * dt * P.de[i];
        P.rho[i] = P.rho_old[i] + 0.5 * dt * P.drho[i];
        P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
        P.v_old[i] = P.v[i];
      }
    }
    update_smoothing_lengths();
  }

  evaluate_rates();  // may reorder particles (arrays move together)

  double work = 0.0;
  {
    auto t = timer_.time(Stage::Integration);
    if (leapfrog) {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
        P.v[i] = P.v_old[i] + dt * a_total;
        P.rho[i] = P.rho_old[i] + dt * P.drho[i];
        P.e[i] = P.e_old[i] + dt * P.de[i];
        P.x[i] += 0.5 * dt * P.v[i];
      }
      // Work of the contact forces over the step, midpoint rule:
      // f_{n+1/2} . (x_{n+1} - x_n) = f . (v_n + v_{n+1})/2 dt. Serial sum: thread-count independent.
      for (std::size_t i = 0; i < n; ++i) work += P.f_ext[i].dot(0.5 * (P.v_old[i] + P.v[i])) * dt;
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
        const Vec3 v_half = P.v_old[i];
        P.v[i] = v_half + 0.5 * dt * a_total;
        P.rho[i] = P.rho_old[i] + 0.5 * dt * P.drho[i];
        P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
        work += P.f_ext[i].dot(v_half) * dt;
      }
    }
    update_smoothing_lengths();
  }
  external_work_ += work;
  time_ += dt;
  ++steps_;
  record_history();
  check_state();
  dt_ = next_time_step();
}

double Simulation::next_time_step() const {
  const double dt_cfl = sph::cfl_time_step(particles_, materials_, scene_.run.cfl);
  return std::min(dt_cfl, scene_.run.max_dt_growth * dt_);
}

void Simulation::record_history() {
  const sph::ParticleSet& P = particles_;
  double kinetic = 0.0, internal = 0.0, p_max = max_particle_pressure_;
  for (std::size_t i = 0; i < P.size(); ++i) {
    kinetic += 0.5 * P.m[i] * P.v[i].squaredNorm();
    internal += P.m[i] * P.e[i];
    p_max = std::max(p_max, P.p[i]);
  }
  max_particle_pressure_ = p_max;
  const double contact_energy = -external_work_;  // absorbed by the walls' springs
  const double total = kinetic + internal + contact_energy;
  History& H = history_;
  // Forces act at the step midpoint.
  H.time.push_back(time_ - 0.5 * dt_);
  H.dt.push_back(dt_);
  double force = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const contact::WallLoad& load = wall_loads_[w];
    force += load.normal_force;
    H.wall_force[w].push_back(load.normal_force);
    const double r = walls_[w].pressure_disc_radius;
    H.wall_disc_pressure[w].push_back(r > 0.0 ? load.disc_force / (std::numbers::pi * r * r) : 0.0);
    max_penetration_ = std::max(max_penetration_, load.max_penetration);
  }
  H.force.push_back(force);
  if (force > 0.0 && first_contact_time_ < 0.0) first_contact_time_ = time_ - dt_;
  H.kinetic.push_back(kinetic);
  H.internal.push_back(internal);
  H.contact.push_back(contact_energy);
  H.total.push_back(total);
  if (initial_energy_ > 0.0)
    max_energy_error_ = std::max(max_energy_error_, std::abs(total - initial_energy_) / initial_energy_);
}

void Simulation::check_state() const {
  const sph::ParticleSet& P = particles_;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const char* field = nullptr;
    if (!P.x[i].allFinite()) field = "position";
    else if (!P.v[i].allFinite()) field = "velocity";
    else if (!std::isfinite(P.rho[i]) || P.rho[i] <= 0.0) field = "density";
    else if (!std::isfinite(P.e[i])) field = "energy";
    else if (!std::isfinite(P.p[i])) field = "pressure";
    if (field) {
      std::ostringstream msg;
      msg << "non-finite or invalid " << field << " at step " << steps_ << ", t = " << time_
          << " s, particle id " << P.id[i] << " at (" << P.x[i].transpose() << ")";
      throw RunAborted(msg.str());
    }
  }
  if (dt_ < scene_.run.min_dt_fraction * first_dt_) {
    std::ostringstream msg;
    msg << "time step collapsed to " << dt_ << " s (< " << scene_.run.min_dt_fraction
        << " x first step " << first_dt_ << " s) at step " << steps_ << ", t = " << time_ << " s";
    throw RunAborted(msg.str());
  }
}

void Simulation::run(RunOutput* output) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  if (output) {
    auto t = timer_.time(Stage::Output);
    output->begin(*this);
  }
  const double end = scene_.run.end_time;
  try {
    while (time_ < end * (1.0 - 1e-12)) {
      dt_ = std::min(dt_, end - time_);
      step();
      wall_seconds_ = elapsed();
      if (output) {
        auto t = timer_.time(Stage::Output);
        output->after_step(*this);
      }
    }
  } catch (const RunAborted& e) {
    wall_seconds_ = elapsed();
    if (output) output->finish(*this, "aborted", e.what());
    throw;
  }
  wall_seconds_ = elapsed();
  if (output) {
    auto t = timer_.time(Stage::Output);
    output->finish(*this, "ok", "");
  }
}

nlohmann::json Simulation::summary() const {
  nlohmann::json j;
  const History& H = history_;
  j["scene"] = scene_.path;
  j["name"] = scene_.run.name;
  j["particles"] = particles_.size();
  j["steps"] = steps_;
  j["wall_s"] = wall_seconds_;
  const double particle_steps = static_cast<double>(steps_) * static_cast<double>(particles_.size());
  j["ns_per_particle_step"] = particle_steps > 0 ? 1e9 * wall_seconds_ / particle_steps : 0.0;
  j["sim_time_s"] = time_;
  j["mass_kg"] = initial_mass_;
  j["momentum_Ns"] = initial_momentum_.norm();
  j["impulse_Ns"] = impulse(H.force, H.dt);
  j["peak_force_N"] = H.force.empty() ? 0.0 : *std::max_element(H.force.begin(), H.force.end());
  j["peak_force_window_s"] = scene_.output.peak_window;
  j["peak_force_windowed_N"] = peak_windowed_mean(H.force, H.dt, scene_.output.peak_window);
  double p_wall = 0.0;
  for (const auto& series : H.wall_disc_pressure)
    for (double p : series) p_wall = std::max(p_wall, p);
  j["max_wall_pressure_Pa"] = p_wall;
  j["max_particle_pressure_Pa"] = max_particle_pressure_;
  j["max_penetration_m"] = max_penetration_;
  j["first_contact_s"] = first_contact_time_;
  if (first_contact_time_ >= 0.0)
    j["impulse_95_after_contact_s"] = time_to_impulse_fraction(H.time, H.force, H.dt, 0.95, first_contact_time_);
  j["energy_initial_J"] = initial_energy_;
  j["energy_error"] = initial_energy_ > 0.0 && !H.total.empty()
                          ? std::abs(H.total.back() - initial_energy_) / initial_energy_
                          : 0.0;
  j["energy_error_max"] = max_energy_error_;
  if (!H.total.empty()) {
    j["energy_final_J"] = {{"kinetic", H.kinetic.back()},
                           {"internal", H.internal.back()},
                           {"contact", H.contact.back()},
                           {"total", H.total.back()}};
  }
  j["removed_particles"] = removed_particles_;
  j["removed_mass_kg"] = removed_mass_;
  j["sound_speed_clamps"] = eos_counters_.sound_speed_clamps;
  j["tension_clips"] = eos_counters_.tension_clips;
  j["neighbour_builds"] = neighbours_.n_builds();
  j["neighbour_pairs"] = neighbours_.n_pairs();
  j["rate_kernel"] = rate_counters_.viscous_passes > 0 ? "viscous" : "inviscid";
  j["shell_bytes"] = shell_bytes();
  nlohmann::json stages;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    stages[std::string(kStageNames[s])] = timer_.seconds(static_cast<Stage>(s));
  j["stage_seconds"] = stages;
  nlohmann::json bodies = nlohmann::json::array();
  for (const BodyInfo& b : bodies_)
    bodies.push_back({{"name", b.name},
                      {"particles", b.count},
                      {"pitch_m", b.pitch},
                      {"particle_mass_kg", b.particle_mass},
                      {"diameter_m", b.diameter},
                      {"length_m", b.length},
                      {"volume_m3", b.volume},
                      {"cross_section_m2", b.cross_section}});
  j["bodies"] = bodies;
  return j;
}

}  // namespace foisph::cases
