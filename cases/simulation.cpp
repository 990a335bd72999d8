#include "cases/simulation.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cases/body_geometry.h"
#include "cases/force_metrics.h"
#include "cases/run_guard.h"
#include "cases/run_output.h"
#include "cases/shell_stage.h"
#include "sph/generators.h"
#include "sph/kernel.h"
#include "sph/time_step.h"

namespace foisph::cases {

using sph::Vec3;

namespace {

Vec3 to_vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/// rho(t + dt) from drho/dt = -rho div v with the rate held over the step:
/// rho exp(dt drho / rho). Second order like rho + dt drho, but a strongly
/// expanding particle (a light gas next to a heavy liquid) stays positive.
inline double advance_density(double rho, double drho, double dt) { return rho * std::exp(dt * drho / rho); }

template <class T>
std::size_t index_of(const std::vector<T>& items, const std::string& name, const char* what) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return i;
  throw std::invalid_argument(std::string("no ") + what + " named '" + name + "'");
}

}  // namespace

Simulation::Simulation(const Scene& scene, const std::function<void(const std::string&)>& log) : scene_(scene) {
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
    const sph::BodyGeometry g = body_geometry(spec, scene_.materials[mi].density);
    generated.push_back(sph::generate_body(g));
    const sph::GeneratedBody& b = generated.back();
    BodyInfo info{spec.name, b.count(), spec.pitch, b.particle_mass, b.diameter, b.length, b.volume};
    info.cross_section =
        g.shape == sph::Shape::Box ? b.volume / b.length : std::numbers::pi * b.diameter * b.diameter / 4.0;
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
  if (!scene_.shells.empty()) {
    if (scene_.run.integrator != "velocity_verlet")
      throw std::invalid_argument(
          "a scene with [[shell]] parts needs run.integrator = \"velocity_verlet\" "
          "(shells step kick-drift-kick)");
    shells_ = std::make_unique<ShellStage>(scene_, log);
    history_.shell_force.resize(shells_->n_parts());
    history_.shell_torque.resize(shells_->n_parts());
  }
  for (const ContactSpec& c : scene_.contacts) {
    const std::size_t bi = index_of(scene_.bodies, c.slave, "body");
    if (shells_ && shells_->handles_contact(c)) continue;  // particle-shell: the shell stage's
    const std::size_t wi = index_of(walls_, c.master, "wall");
    contacts_.push_back({wi,
                         {static_cast<std::uint16_t>(bi), c.penalty_scale, c.offset_factor * scene_.bodies[bi].pitch,
                          c.friction, c.damping}});
  }
  for (const ProbeSpec& p : scene_.probes)
    probes_.emplace_back(ingestion::IngestionProbeParams{p.name, to_vec(p.point), to_vec(p.normal), p.splitter_radius,
                                                         p.outer_radius, p.voxel_size});
  wall_loads_.resize(walls_.size());
  history_.wall_force.resize(walls_.size());
  history_.wall_disc_pressure.resize(walls_.size());

  for (std::size_t i = 0; i < particles_.size(); ++i) {
    state_.initial_mass += particles_.m[i];
    state_.initial_momentum += particles_.m[i] * particles_.v[i];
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
  state_.first_dt = scene_.run.first_step_factor * sph::cfl_time_step(particles_, materials_, scene_.run.cfl);
  if (shells_) state_.first_dt = std::min(state_.first_dt, scene_.run.shell_dt_factor * shells_->stable_time_step());
  state_.dt = state_.first_dt;
  evaluate_rates();
  double kinetic = 0.0, internal = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    kinetic += 0.5 * particles_.m[i] * particles_.v[i].squaredNorm();
    internal += particles_.m[i] * particles_.e[i];
  }
  if (shells_) {
    const shells::ShellEnergies e = shells_->energies();
    kinetic += e.kinetic;
    internal += e.internal + e.hourglass + e.eroded();
  }
  state_.initial_energy = kinetic + internal;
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
  if (!contacts_.empty() || shells_) {
    auto t = timer_.time(Stage::Contact);
    std::fill(P.f_ext.begin(), P.f_ext.end(), Vec3::Zero());
    std::fill(wall_loads_.begin(), wall_loads_.end(), contact::WallLoad{});
    for (const ContactPair& c : contacts_)
      wall_loads_[c.wall] += contact::apply_wall_contact(P, walls_[c.wall], c.params, state_.dt);
  }
  if (shells_) {
    // Shell internal forces, then particle-shell contact on top of them.
    auto t = timer_.time(Stage::Shells);
    shells_->evaluate(P, state_.dt);
  }
  {
    auto t = timer_.time(Stage::SphRates);
    sph::compute_rates(P, neighbours_, materials_, rate_workspace_, rate_counters_);
  }
}

void Simulation::update_smoothing_lengths() {
  // dh/dt = (1/3) h div v with div v = -(1/rho) drho/dt integrates exactly
  // to h = h0 (rho0/rho)^(1/3); bounded to [h_min, h_max] x h0 (physics.md §2).
  // First the density floor m W(0, h_max h0): the kernel sum sum_j m_j W_ij
  // of a particle is never below its own term, and with h at its upper
  // bound that is this (rho0/43 at h0 = 1.2 pitch and h_max = 2). Where a
  // gas expands into vacuum the continuity density (Eq. 52) falls far below
  // it: the ratio f of kernel-sum to continuity density obeys
  // d ln f/dt = (f - 1) div v, so f grows while the gas expands, the volumes
  // m/rho overstate the divergence the next rates see by f, and the density
  // collapses (a 1 atm gas box in vacuum: 1e-20 kg/m^3 at its edges after
  // 44 us, then a guard trips). Liquids and solids never come near the floor.
  sph::ParticleSet& P = particles_;
  const double lo = scene_.run.h_min_ratio, hi = scene_.run.h_max_ratio;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    P.rho[i] = std::max(P.rho[i], P.m[i] * sph::Kernel3D::value(0.0, hi * P.h0[i]));
    const double ratio = std::cbrt(materials_[P.material[i]].rho0 / P.rho[i]);
    P.h[i] = P.h0[i] * std::clamp(ratio, lo, hi);
  }
}

void Simulation::step() {
  sph::ParticleSet& P = particles_;
  const std::size_t n = P.size();
  const double dt = state_.dt;
  const bool leapfrog = scene_.run.integrator == "leapfrog";
  double work_first_half = 0.0;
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
        P.rho[i] = advance_density(P.rho[i], P.drho[i], 0.5 * dt);
        P.e[i] += 0.5 * dt * P.de[i];
      }
    } else {
      // Velocity Verlet (kick-drift-kick); density and energy kicked like
      // velocity. v_old keeps v_{n+1/2}; the rates are evaluated with every
      // kicked quantity predicted to the end of the step (velocity too: a
      // rate taken with v_{n+1/2} lags half a step and the artificial
      // viscosity then heats more than the kinetic energy it removes).
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
        P.v_old[i] = P.v[i] + 0.5 * dt * a_total;
        P.x[i] += dt * P.v_old[i];
        P.v[i] = P.v_old[i] + 0.5 * dt * a_total;
        P.rho_old[i] = advance_density(P.rho[i], P.drho[i], 0.5 * dt);
        P.e_old[i] = P.e[i] + 0.5 * dt * P.de[i];
        P.rho[i] = advance_density(P.rho_old[i], P.drho[i] * P.rho_old[i] / P.rho[i], 0.5 * dt);
        P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
      }
      // First half of the contact work, trapezoid rule: f_n . v_{n+1/2} dt/2
      // (with the second half below, exact for the kinetic energy velocity
      // Verlet gives). Serial sum: thread-count independent.
      for (std::size_t i = 0; i < n; ++i) work_first_half += P.f_ext[i].dot(P.v_old[i]) * (0.5 * dt);
    }
    update_smoothing_lengths();
  }
  if (shells_) {
    auto t = timer_.time(Stage::Shells);
    shells_->kick(0.5 * dt);
    shells_->drift(dt);
  }

  evaluate_rates();  // may reorder particles (arrays move together)

  double work = work_first_half;
  {
    auto t = timer_.time(Stage::Integration);
    if (leapfrog) {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
        P.v[i] = P.v_old[i] + dt * a_total;
        P.rho[i] = advance_density(P.rho_old[i], P.drho[i] * P.rho_old[i] / P.rho[i], dt);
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
        P.rho[i] = advance_density(P.rho_old[i], P.drho[i] * P.rho_old[i] / P.rho[i], 0.5 * dt);
        P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
        work += P.f_ext[i].dot(v_half) * (0.5 * dt);  // second half: f_{n+1} . v_{n+1/2} dt/2
      }
    }
    update_smoothing_lengths();
  }
  if (shells_) {
    auto t = timer_.time(Stage::Shells);
    shells_->kick(0.5 * dt);
    shells_->end_step(dt, state_.time + dt);
  }
  state_.external_work += work;
  state_.time += dt;
  ++state_.steps;
  record_history();
  update_probes();
  remove_escaped_particles();
  check_state();
  state_.dt = next_time_step();
}

double Simulation::next_time_step() const {
  double dt_cfl = sph::cfl_time_step(particles_, materials_, scene_.run.cfl);
  // Penalty contact stops a particle within |v| dt / sqrt(SF) (the spring
  // k = SF m / dt^2 has period 2 pi dt / sqrt(SF)); keep that under half
  // the contact gap so fast impacts cannot pass through a wall.
  for (const ContactPair& c : contacts_) {
    const double limit = 0.5 * std::sqrt(c.params.penalty_scale) * c.params.gap;
    for (std::size_t i = 0; i < particles_.size(); ++i)
      if (particles_.body[i] == c.params.body) {
        const double speed = particles_.v[i].dot(walls_[c.wall].normal);
        if (speed < 0.0) dt_cfl = std::min(dt_cfl, limit / -speed);
      }
  }
  if (shells_) dt_cfl = std::min(dt_cfl, scene_.run.shell_dt_factor * shells_->stable_time_step());  // Eq. 56
  return std::min(dt_cfl, scene_.run.max_dt_growth * state_.dt);
}

void Simulation::record_history() {
  const sph::ParticleSet& P = particles_;
  double kinetic = 0.0, internal = 0.0, p_max = state_.max_particle_pressure;
  for (std::size_t i = 0; i < P.size(); ++i) {
    kinetic += 0.5 * P.m[i] * P.v[i].squaredNorm();
    internal += P.m[i] * P.e[i];
    p_max = std::max(p_max, P.p[i]);
  }
  state_.max_particle_pressure = p_max;
  state_.sound_speed_clamps = eos_counters_.sound_speed_clamps;
  state_.tension_clips = eos_counters_.tension_clips;
  // Minus the work of all contact forces: on particles (walls and shells)
  // and on shell nodes; what the penalty springs and dampers hold or took.
  double contact_energy = -state_.external_work;
  double total = kinetic + internal + state_.removed_energy;
  History& H = history_;
  if (shells_) {
    const shells::ShellEnergies e = shells_->energies();
    contact_energy -= shells_->contact_work();
    total += e.kinetic + e.internal + e.hourglass + e.eroded();
    H.shell_kinetic.push_back(e.kinetic);
    H.shell_internal.push_back(e.internal);
    H.hourglass.push_back(e.hourglass);
    H.eroded.push_back(e.eroded());
  }
  total += contact_energy;
  // Forces act at the step midpoint.
  H.time.push_back(state_.time - 0.5 * state_.dt);
  H.dt.push_back(state_.dt);
  double force = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const contact::WallLoad& load = wall_loads_[w];
    force += load.normal_force;
    H.wall_force[w].push_back(load.normal_force);
    const double r = walls_[w].pressure_disc_radius;
    H.wall_disc_pressure[w].push_back(r > 0.0 ? load.disc_force / (std::numbers::pi * r * r) : 0.0);
    state_.max_penetration = std::max(state_.max_penetration, load.max_penetration);
  }
  if (shells_)
    for (std::size_t k = 0; k < shells_->n_parts(); ++k) {
      const contact::ShellLoad& load = shells_->loads()[k];
      force += load.normal_force;
      H.shell_force[k].push_back(load.normal_force);
      if (shells_->spinning(k)) H.shell_torque[k].push_back(shells_->torque(k));
      state_.max_penetration = std::max(state_.max_penetration, load.max_penetration);
    }
  H.force.push_back(force);
  if (force > 0.0 && state_.first_contact_time < 0.0) state_.first_contact_time = state_.time - state_.dt;
  H.kinetic.push_back(kinetic);
  H.internal.push_back(internal);
  H.contact.push_back(contact_energy);
  H.total.push_back(total);
  if (state_.initial_energy > 0.0)
    state_.max_energy_error =
        std::max(state_.max_energy_error, std::abs(total - state_.initial_energy) / state_.initial_energy);
}

void Simulation::update_probes() {
  if (probes_.empty()) return;
  auto t = timer_.time(Stage::Output);
  for (ingestion::IngestionProbe& probe : probes_) probe.update(state_.time, particles_.id, particles_.x, particles_.m);
}

void Simulation::remove_escaped_particles() {
  // Particles that leave the scene's domain are removed; their mass,
  // momentum and energy are counted so the balances still close.
  sph::ParticleSet& P = particles_;
  const Vec3 lo = to_vec(scene_.run.domain_min), hi = to_vec(scene_.run.domain_max);
  std::vector<char> keep;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool inside = (P.x[i].array() >= lo.array()).all() && (P.x[i].array() <= hi.array()).all();
    if (inside) continue;
    if (keep.empty()) keep.assign(P.size(), 1);
    keep[i] = 0;
    state_.removed_mass += P.m[i];
    state_.removed_momentum += P.m[i] * P.v[i];
    state_.removed_energy += P.m[i] * (0.5 * P.v[i].squaredNorm() + P.e[i]);
    ++state_.removed_particles;
  }
  if (!keep.empty()) {
    P.compact(keep);
    if (P.size() == 0)
      throw RunAborted("every particle has left the domain at t = " + std::to_string(state_.time) + " s");
  }
}

std::size_t Simulation::shell_bytes() const { return shells_ ? shells_->bytes() : 0; }

void Simulation::restore(const sph::ParticleSet& particles, const RunState& state, const History& history,
                         const std::vector<Vec3>& neighbour_reference, double neighbour_h_max,
                         std::size_t neighbour_builds) {
  if (shells_) throw std::invalid_argument("restart of a scene with [[shell]] parts is not supported yet");
  particles_ = particles;
  state_ = state;
  history_ = history;
  eos_counters_.sound_speed_clamps = state.sound_speed_clamps;
  eos_counters_.tension_clips = state.tension_clips;
  neighbours_.restore(particles_, skin_, neighbour_reference, neighbour_h_max, neighbour_builds);
}

void Simulation::check_state() const {
  const sph::ParticleSet& P = particles_;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const char* field = nullptr;
    if (!P.x[i].allFinite())
      field = "position";
    else if (!P.v[i].allFinite())
      field = "velocity";
    else if (!std::isfinite(P.rho[i]) || P.rho[i] <= 0.0)
      field = "density";
    else if (!std::isfinite(P.e[i]))
      field = "energy";
    else if (!std::isfinite(P.p[i]))
      field = "pressure";
    if (field) {
      std::ostringstream msg;
      msg << "non-finite or invalid " << field << " at step " << state_.steps << ", t = " << state_.time
          << " s, particle id " << P.id[i] << " at (" << P.x[i].transpose() << ")";
      throw RunAborted(msg.str());
    }
  }
  if (shells_)
    for (std::size_t k = 0; k < shells_->n_parts(); ++k) {
      const shells::ShellModel& m = shells_->part(k);
      for (int n = 0; n < m.n_nodes(); ++n) {
        if (!m.node_active(n)) continue;
        const char* field = !m.positions()[n].allFinite()            ? "position"
                            : !m.velocities()[n].allFinite()         ? "velocity"
                            : !m.angular_velocities()[n].allFinite() ? "angular velocity"
                                                                     : nullptr;
        if (field) {
          std::ostringstream msg;
          msg << "non-finite " << field << " at step " << state_.steps << ", t = " << state_.time << " s, shell part '"
              << shells_->part_name(k) << "' node " << n << " at (" << m.positions()[n].transpose() << ")";
          throw RunAborted(msg.str());
        }
      }
    }
  // Smoothing lengths held at the lower bound mean compression beyond any
  // physical state (h = 0.2 h0 is rho/rho0 = 125): the run has collapsed.
  std::size_t at_lower_bound = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.h[i] <= scene_.run.h_min_ratio * P.h0[i] * (1.0 + 1e-12)) ++at_lower_bound;
  if (at_lower_bound > std::max<std::size_t>(1, P.size() / 100)) {
    std::ostringstream msg;
    msg << at_lower_bound << " of " << P.size() << " particles have their smoothing length at the lower bound "
        << scene_.run.h_min_ratio << " h0 at step " << state_.steps << ", t = " << state_.time << " s";
    throw RunAborted(msg.str());
  }
  if (state_.dt < scene_.run.min_dt_fraction * state_.first_dt) {
    std::ostringstream msg;
    msg << "time step collapsed to " << state_.dt << " s (< " << scene_.run.min_dt_fraction << " x first step "
        << state_.first_dt << " s) at step " << state_.steps << ", t = " << state_.time << " s";
    throw RunAborted(msg.str());
  }
}

void Simulation::run(RunOutput* output) {
  const auto start = std::chrono::steady_clock::now();
  const double earlier = state_.wall_seconds;  // a restarted run adds to the time already spent
  auto elapsed = [&] {
    return earlier + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (output) {
    auto t = timer_.time(Stage::Output);
    output->begin(*this);
  }
  const double end = scene_.run.end_time;
  try {
    while (state_.time < end * (1.0 - 1e-12)) {
      // No shortened last step: the penalty stiffness k = SF m / dt^2 would
      // jump with it. The run ends within one step past end_time.
      step();
      state_.wall_seconds = elapsed();
      if (output) {
        auto t = timer_.time(Stage::Output);
        output->after_step(*this);
      }
    }
  } catch (const RunAborted& e) {
    state_.wall_seconds = elapsed();
    if (output) output->finish(*this, e.state_is_good() ? "interrupted" : "aborted", e.what());
    throw;
  }
  state_.wall_seconds = elapsed();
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
  j["steps"] = state_.steps;
  j["wall_s"] = state_.wall_seconds;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  j["cpu_s"] = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
               1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  const double particle_steps = static_cast<double>(state_.steps) * static_cast<double>(particles_.size());
  j["ns_per_particle_step"] = particle_steps > 0 ? 1e9 * state_.wall_seconds / particle_steps : 0.0;
  j["sim_time_s"] = state_.time;
  j["mass_kg"] = state_.initial_mass;
  j["momentum_Ns"] = state_.initial_momentum.norm();
  j["impulse_Ns"] = impulse(H.force, H.dt);
  j["peak_force_N"] = H.force.empty() ? 0.0 : *std::max_element(H.force.begin(), H.force.end());
  j["peak_force_window_s"] = scene_.output.peak_window;
  j["peak_force_windowed_N"] = peak_windowed_mean(H.force, H.dt, scene_.output.peak_window);
  double p_wall = 0.0;
  for (const auto& series : H.wall_disc_pressure)
    for (double p : series) p_wall = std::max(p_wall, p);
  j["max_wall_pressure_Pa"] = p_wall;
  j["max_particle_pressure_Pa"] = state_.max_particle_pressure;
  j["max_penetration_m"] = state_.max_penetration;
  j["first_contact_s"] = state_.first_contact_time;
  if (state_.first_contact_time >= 0.0)
    j["impulse_95_after_contact_s"] = time_to_impulse_fraction(H.time, H.force, H.dt, 0.95, state_.first_contact_time);
  j["energy_initial_J"] = state_.initial_energy;
  j["energy_error"] = state_.initial_energy > 0.0 && !H.total.empty()
                          ? std::abs(H.total.back() - state_.initial_energy) / state_.initial_energy
                          : 0.0;
  j["energy_error_max"] = state_.max_energy_error;
  if (!H.total.empty()) {
    j["energy_final_J"] = {{"kinetic", H.kinetic.back()},
                           {"internal", H.internal.back()},
                           {"contact", H.contact.back()},
                           {"total", H.total.back()}};
  }
  j["removed_particles"] = state_.removed_particles;
  j["removed_mass_kg"] = state_.removed_mass;
  j["removed_energy_J"] = state_.removed_energy;
  j["removed_momentum_Ns"] = state_.removed_momentum.norm();
  j["sound_speed_clamps"] = eos_counters_.sound_speed_clamps;
  j["tension_clips"] = eos_counters_.tension_clips;
  j["neighbour_builds"] = neighbours_.n_builds();
  j["neighbour_pairs"] = neighbours_.n_pairs();
  j["rate_kernel"] = rate_counters_.viscous_passes > 0 ? "viscous" : "inviscid";
  j["shell_bytes"] = shell_bytes();
  if (shells_) {
    const shells::ShellEnergies e = shells_->energies();
    j["shells"] = shells_->summary();
    std::size_t far_side = 0, eroded = 0;
    double eroded_mass = 0.0;
    for (std::size_t k = 0; k < shells_->n_parts(); ++k) {
      far_side = std::max(far_side, shells_->records()[k].max_far_side);
      eroded_mass += shells_->part(k).eroded_mass();
      for (int el = 0; el < shells_->part(k).n_elements(); ++el) eroded += shells_->part(k).element_active(el) ? 0 : 1;
    }
    j["max_far_side_particles"] = far_side;
    j["eroded_elements"] = eroded;
    j["eroded_mass_kg"] = eroded_mass;
    j["shell_contact_work_J"] = shells_->contact_work();
    j["particle_contact_work_J"] = state_.external_work;
    j["shell_energy_final_J"] = {
        {"kinetic", e.kinetic}, {"internal", e.internal}, {"hourglass", e.hourglass}, {"eroded", e.eroded()}};
  }
  if (!probes_.empty()) {
    double core = 0.0, bypass = 0.0;
    nlohmann::json probes = nlohmann::json::object();
    for (std::size_t k = 0; k < probes_.size(); ++k) {
      core += probes_[k].core_mass();
      bypass += probes_[k].bypass_mass();
      probes[scene_.probes[k].name] = {{"core_kg", probes_[k].core_mass()},
                                       {"bypass_kg", probes_[k].bypass_mass()},
                                       {"outside_kg", probes_[k].outside_mass()}};
    }
    j["ingested_core_kg"] = core;
    j["ingested_bypass_kg"] = bypass;
    j["ingestion_probes"] = probes;
  }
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
