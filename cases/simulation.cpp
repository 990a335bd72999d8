#include "cases/simulation.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cases/body_geometry.h"
#include "cases/force_metrics.h"
#include "cases/probe_stage.h"
#include "cases/run_guard.h"
#include "cases/run_output.h"
#include "cases/shell_stage.h"
#include "cases/sph_stages.h"
#include "cases/wall_stage.h"
#include "sph/generators.h"
#include "sph/kernel.h"

namespace foisph::cases {

using sph::Vec3;

namespace {

Vec3 to_vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

template <class T>
std::size_t index_of(const std::vector<T>& items, const std::string& name, const char* what) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return i;
  throw std::invalid_argument(std::string("no ") + what + " named '" + name + "'");
}

/// Whether the scene bounds its domain (the defaults are +-1e30 m).
bool domain_is_bounded(const RunSettings& run) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(run.domain_min[k]) < 1e30 || std::abs(run.domain_max[k]) < 1e30) return true;
  return false;
}

/// Whether every bounded axis of the domain is periodic (nothing to remove).
bool all_periodic(const RunSettings& run) {
  const std::array<bool, 3> periodic = run.periodic_axes();
  for (int k = 0; k < 3; ++k)
    if (!periodic[k] && (std::abs(run.domain_min[k]) < 1e30 || std::abs(run.domain_max[k]) < 1e30)) return false;
  return true;
}

/// A file body (shape = "file") as the generator describes its bodies:
/// positions, mean particle mass, length along its direction (plus one
/// pitch) and volume sum m / rho.
sph::GeneratedBody file_body(const BodySpec& spec) {
  const sph::FileParticles& file = *spec.particles;
  sph::GeneratedBody b;
  const Vec3 w = to_vec(spec.direction).normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, mass = 0.0;
  for (std::size_t j = 0; j < file.x.size(); ++j) {
    b.x.push_back(to_vec(file.x[j]));
    lo = std::min(lo, w.dot(b.x.back()));
    hi = std::max(hi, w.dot(b.x.back()));
    mass += file.m[j];
    b.volume += file.m[j] / (file.rho.empty() ? spec.initial_density : file.rho[j]);
  }
  b.particle_mass = mass / static_cast<double>(file.x.size());
  b.length = hi - lo + spec.pitch;
  return b;
}

}  // namespace

template <class F>
auto Simulation::timed(double& seconds, F&& f) {
  const auto start = std::chrono::steady_clock::now();
  struct AddOnExit {
    double& seconds;
    std::chrono::steady_clock::time_point start;
    ~AddOnExit() { seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  } add{seconds, start};
  return f();
}

template <class F>
void Simulation::for_each_stage(F&& f) {
  for (std::size_t k = 0; k < stages_.size(); ++k) timed(stage_seconds_[k], [&] { f(*stages_[k]); });
}

Simulation::Simulation(const Scene& scene, const std::function<void(const std::string&)>& log)
    : scene_(scene),
      integrator_(ParticleIntegrator::parse(scene.run.integrator), scene.run.h_min_ratio, scene.run.h_max_ratio) {
  build_particles();
  for (const BodySpec& b : scene_.bodies)
    if (b.shape == "file" && log) {
      std::string line =
          "body '" + b.name + "': " + std::to_string(b.particles->x.size()) + " particles from " + b.particles->source;
      for (std::size_t k = 0; k < b.particles->from_scene.size(); ++k)
        line += (k == 0 ? "; from the scene: " : ", ") + b.particles->from_scene[k];
      log(line);
    }
  build_stages(log);
  initialise();
}

Simulation::~Simulation() = default;

void Simulation::step() {
  const double dt = state_.dt;
  double work = 0.0;  // of the contact forces on the particles over the step
  // A shell-only scene skips the particle integrator: its threaded loops
  // over no particles would still cost a fork and join each.
  const bool particles = particles_.size() > 0;
  if (particles) timed(integration_seconds_, [&] { integrator_.open_step(particles_, materials_, dt, work); });
  for_each_stage([&](Stage& s) {
    s.kick(0.5 * dt);
    s.drift(dt);
  });
  evaluate();  // may reorder particles (arrays move together)
  if (particles) timed(integration_seconds_, [&] { integrator_.close_step(particles_, materials_, dt, work); });
  for_each_stage([&](Stage& s) { s.kick(0.5 * dt); });
  state_.external_work += work;
  state_.time += dt;
  ++state_.steps;
  for_each_stage([&](Stage& s) { s.end_step(particles_, state_); });
  record_history();
  for_each_stage([&](Stage& s) { s.check(particles_, state_); });
  state_.dt = next_time_step();
}

void Simulation::evaluate() {
  // Contact stages add their forces to f_ext.
  std::fill(particles_.f_ext.begin(), particles_.f_ext.end(), Vec3::Zero());
  for_each_stage([&](Stage& s) { s.evaluate(particles_, state_); });
}

double Simulation::stage_time_step() const {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& s : stages_) dt = std::min(dt, s->stable_dt(particles_, state_));
  return dt;
}

double Simulation::next_time_step() const { return std::min(stage_time_step(), scene_.run.max_dt_growth * state_.dt); }

void Simulation::build_particles() {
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
    if (spec.shape == "file") {
      generated.push_back(file_body(spec));
    } else {
      const sph::BodyGeometry g = body_geometry(spec, scene_.materials[mi].density);  // sized at its initial density
      generated.push_back(sph::generate_body(g));
    }
    const sph::GeneratedBody& b = generated.back();
    BodyInfo info{spec.name, b.count(), spec.pitch, b.particle_mass, b.diameter, b.length, b.volume};
    info.cross_section = spec.shape == "box" || spec.shape == "file" ? b.volume / b.length
                                                                     : std::numbers::pi * b.diameter * b.diameter / 4.0;
    bodies_.push_back(info);
    n_total += b.count();
  }
  if (n_total == 0 && scene_.shells.empty()) throw std::invalid_argument("scene has no particles");
  if (n_total > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("too many particles for 32-bit ids");

  particles_.resize(n_total, any_viscous, any_tabulated);
  std::size_t k = 0;
  for (std::size_t bi = 0; bi < generated.size(); ++bi) {
    const BodySpec& spec = scene_.bodies[bi];
    const std::size_t mi = index_of(scene_.materials, spec.material, "material");
    const double rho0 = materials_[mi].rho0;
    const double rho = spec.initial_density > 0.0 ? spec.initial_density : rho0;
    const double e = spec.initial_energy >= 0.0 ? spec.initial_energy : scene_.materials[mi].initial_energy;
    // h = h0 (rho0/rho)^(1/3) (ParticleIntegrator): h0 is the smoothing
    // length at the material's rho0, so that a body starting at another
    // density has h = h_factor pitch on its own lattice.
    const double h = scene_.run.h_factor * spec.pitch;
    const double h0 = rho == rho0 ? h : h * std::cbrt(rho / rho0);
    const sph::FileParticles* file = spec.shape == "file" ? spec.particles.get() : nullptr;
    for (std::size_t j = 0; j < generated[bi].x.size(); ++j) {
      const Vec3& x = generated[bi].x[j];
      particles_.x[k] = x;
      particles_.v[k] = file && !file->v.empty() ? to_vec(file->v[j]) : initial_velocity(spec, x);
      particles_.m[k] = file ? file->m[j] : generated[bi].particle_mass;
      particles_.rho[k] = file && !file->rho.empty() ? file->rho[j] : rho;
      // A file particle's smoothing length is the body's smoothing_length,
      // with h0 = h (rho/rho0)^(1/3) as for a generated body, or else
      // follows its own volume m / rho (h_factor pitch on a lattice of that
      // spacing), h0 the same at rho0.
      if (file && spec.smoothing_length > 0.0) {
        particles_.h[k] = spec.smoothing_length;
        particles_.h0[k] = particles_.rho[k] == rho0 ? spec.smoothing_length
                                                     : spec.smoothing_length * std::cbrt(particles_.rho[k] / rho0);
      } else {
        particles_.h[k] = file ? scene_.run.h_factor * std::cbrt(particles_.m[k] / particles_.rho[k]) : h;
        particles_.h0[k] = file ? scene_.run.h_factor * std::cbrt(particles_.m[k] / rho0) : h0;
      }
      particles_.e[k] = file && !file->e.empty() ? file->e[j] : e;
      particles_.material[k] = static_cast<std::uint16_t>(mi);
      particles_.body[k] = static_cast<std::uint16_t>(bi);
      particles_.id[k] = static_cast<std::uint32_t>(k);
      particles_.f_ext[k] = Vec3::Zero();
      particles_.a[k] = Vec3::Zero();
      ++k;
    }
  }
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    state_.initial_mass += particles_.m[i];
    state_.initial_momentum += particles_.m[i] * particles_.v[i];
  }
}

void Simulation::build_stages(const std::function<void(const std::string&)>& log) {
  // The order of the stages is the order of every call in the step: the
  // neighbour list before the EOS and the rates, the shells' forces before
  // the contacts that add to them, the domain before the guards.
  double h0_max = 0.0;
  for (const BodySpec& b : scene_.bodies) h0_max = std::max(h0_max, scene_.run.h_factor * b.pitch);
  auto add = [this](auto stage) {
    auto* raw = stage.get();
    stages_.push_back(std::move(stage));
    return raw;
  };
  std::unique_ptr<ShellStage> shells;
  if (!scene_.shells.empty()) {
    if (!integrator_.steps_stages())
      throw std::invalid_argument(
          "a scene with [[shell]] parts needs run.integrator = \"velocity_verlet\" "
          "(shells step kick-drift-kick)");
    shells = std::make_unique<ShellStage>(scene_, log);
  }
  std::vector<contact::RigidWall> walls;
  for (const WallSpec& w : scene_.walls)
    walls.push_back({w.name, to_vec(w.point),
                     w.shape == "box" && w.treatment == "particles" ? Vec3::Zero() : to_vec(w.normal).normalized(),
                     w.pressure_disc_radius});
  // Boundary-particle walls on the lattice of the first body (a [[contact]]
  // never names one), layers for its initial smoothing length, each wall
  // particle with the rest density of the fluid it starts beside.
  const sph::PeriodicBox periodic_box =
      scene_.run.periodic.empty()
          ? sph::PeriodicBox{}
          : sph::PeriodicBox(to_vec(scene_.run.domain_min), to_vec(scene_.run.domain_max), scene_.run.periodic_axes());
  sph::WallParticles wall_particles;
  std::vector<std::size_t> wall_particle_index;
  for (std::size_t wi = 0; wi < scene_.walls.size(); ++wi) {
    const WallSpec& w = scene_.walls[wi];
    if (w.treatment != "particles") continue;
    const BodySpec& body = scene_.bodies.front();
    const double pitch = body.pitch, h = scene_.run.h_factor * pitch;
    // A plane's rectangle is centred on point, the centre of its pressure
    // disc as for a penalty plane.
    const Vec3 n = to_vec(w.normal).normalized(), u = to_vec(w.u).normalized(), v = n.cross(u);
    const Vec3 corner = to_vec(w.point) - 0.5 * w.extent[0] * u - 0.5 * w.extent[1] * v;
    const sph::GeneratedWall layers = w.shape == "box"
                                          ? sph::generate_wall_box(to_vec(w.lo), to_vec(w.hi), pitch, h)
                                          : sph::generate_wall_plane(corner, n, u, w.extent[0], w.extent[1], pitch, h);
    const double rho0 = scene_.materials[index_of(scene_.materials, body.material, "material")].density;
    const std::size_t index = wall_particles.add_wall(
        {.name = w.name, .slip = w.slip == "free_slip" ? sph::WallSlip::FreeSlip : sph::WallSlip::NoSlip}, layers, rho0,
        h);
    wall_particles.take_rest_density_from_fluid(index, particles_, sph::Kernel3D::kSupport * h, periodic_box);
    wall_particle_index.push_back(wi);
  }
  std::vector<WallStage::Pair> wall_contacts;
  for (const ContactSpec& c : scene_.contacts) {
    const std::size_t bi = index_of(scene_.bodies, c.slave, "body");
    if (shells && shells->find(c.master) >= 0) continue;  // particle-shell: the shell contact stage's
    const std::size_t wi = index_of(walls, c.master, "wall");
    wall_contacts.push_back(
        {wi, {static_cast<std::uint16_t>(bi), c.penalty, c.offset_factor * scene_.bodies[bi].pitch}});
  }

  // A shell-only scene (no [[body]]) has no particle stages.
  const bool particles = particles_.size() > 0;
  if (particles) neighbours_ = add(std::make_unique<NeighbourSearchStage>(scene_.run.neighbour_skin * h0_max));
  if (particles && !scene_.run.periodic.empty()) {
    neighbours_->list().set_periodic_box(periodic_box);
    integrator_.set_periodic_box(periodic_box);
  }
  if (particles) eos_ = add(std::make_unique<EosStage>(materials_));
  // Velocity Verlet evaluates at the end of the step, leapfrog at its midpoint.
  const bool evaluates_at_step_end = integrator_.scheme() == ParticleIntegrator::Scheme::velocity_verlet;
  if (!walls.empty())
    walls_ = add(std::make_unique<WallStage>(std::move(walls), std::move(wall_contacts), evaluates_at_step_end));
  if (!wall_particles.empty()) {
    neighbours_->list().set_walls(wall_particles.x, wall_particles.h_max());
    walls_->set_particle_walls(std::move(wall_particles), std::move(wall_particle_index), neighbours_->list(),
                               materials_);
  }
  if (shells) {
    shells_ = add(std::move(shells));
    shell_contact_ = add(std::make_unique<ShellContactStage>(scene_, *shells_));
  }
  if (particles)
    rates_ = add(std::make_unique<SphRatesStage>(materials_, neighbours_->list(), scene_.run.cfl,
                                                 scene_.run.first_step_factor, evaluates_at_step_end));
  if (rates_ && walls_ && walls_->particles()) rates_->set_walls(walls_->particles());
  if (!scene_.probes.empty()) {
    std::vector<ingestion::IngestionProbe> probes;
    std::vector<std::string> names;
    for (const ProbeSpec& p : scene_.probes) {
      probes.emplace_back(ingestion::IngestionProbeParams{p.name, to_vec(p.point), to_vec(p.normal), p.splitter_radius,
                                                          p.outer_radius, p.voxel_size});
      names.push_back(p.name);
    }
    probes_ = add(std::make_unique<ProbeStage>(std::move(probes), std::move(names)));
  }
  if (domain_is_bounded(scene_.run) && !all_periodic(scene_.run))
    add(std::make_unique<DomainStage>(scene_.run.domain_min, scene_.run.domain_max, scene_.run.periodic_axes()));
  add(std::make_unique<GuardStage>(scene_.run.h_min_ratio, scene_.run.min_dt_fraction));
  stage_seconds_.assign(stages_.size(), 0.0);
}

void Simulation::initialise() {
  for (std::size_t k = 0; k < stages_.size(); ++k)
    if (stages_[k].get() == neighbours_)
      timed(stage_seconds_[k], [&] { neighbours_->build(particles_); });
    else if (stages_[k].get() == eos_)
      timed(stage_seconds_[k], [&] { eos_->update(particles_); });
  // A fixed contact stiffness takes its k from the first stable step: the
  // stages' limit at the initial state as for any later step (without the
  // first step's fraction of the CFL limit, and before the fixed springs
  // add their own limit).
  RunState later = state_;
  later.steps = 1;
  double dt_ref = std::numeric_limits<double>::infinity();
  for (const auto& s : stages_) dt_ref = std::min(dt_ref, s->stable_dt(particles_, later));
  if (std::isfinite(dt_ref)) {
    state_.contact_reference_dt = dt_ref;
    for (const auto& s : stages_) s->set_reference_dt(dt_ref);
  }
  state_.first_dt = stage_time_step();  // before the first step: a fraction of the CFL limit (SphRatesStage)
  state_.dt = state_.first_dt;
  evaluate();
  double kinetic = 0.0, internal = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    kinetic += 0.5 * particles_.m[i] * particles_.v[i].squaredNorm();
    internal += particles_.m[i] * particles_.e[i];
  }
  for (const auto& s : stages_) {
    const StageEnergy e = s->energy();
    kinetic += e.kinetic;
    internal += e.internal;
  }
  state_.initial_energy = kinetic + internal;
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
  // Minus the work of all contact forces: on particles (walls and shells)
  // and on shell nodes. It is not a line of the budget: the budget books
  // what the springs hold, what the dampers and friction took and what the
  // time-step springs gained from their k changing; the rest of the
  // contact's work (the integration of a stiff spring) shows in the energy
  // error.
  double contact_energy = -state_.external_work;
  double spring = 0.0, time_step_spring = 0.0;
  const double damper = state_.contact_damper_energy, friction = state_.contact_friction_energy;
  double total = kinetic + internal + state_.removed_energy + damper + friction;
  double force = 0.0;  // normal force on every target part
  History& H = history_;
  for_each_stage([&](Stage& s) {
    const StageEnergy e = s.energy();
    contact_energy -= e.contact_work;
    spring += e.spring;
    time_step_spring += e.time_step_spring;
    total += e.kinetic + e.internal;
    s.record(H, state_, force);
  });
  // A time-step spring's k = SF m / dt^2 follows each step's dt: held at
  // its penetration d while dt changes from dt_old to dt, it gains
  // (k - k_old) d^2 / 2, the energy it stored at the last step's end times
  // (dt_old / dt)^2 - 1 (docs/contact/README.md "Energy budget").
  if (!H.dt.empty() && H.dt.back() > 0.0 && state_.dt > 0.0) {
    const double ratio = H.dt.back() / state_.dt;
    state_.contact_stiffening_energy += state_.time_step_spring_energy * (ratio * ratio - 1.0);
  }
  state_.time_step_spring_energy = time_step_spring;
  total += spring - state_.contact_stiffening_energy;
  // Forces act at the step midpoint.
  H.time.push_back(state_.time - 0.5 * state_.dt);
  H.dt.push_back(state_.dt);
  H.force.push_back(force);
  if (force > 0.0 && state_.first_contact_time < 0.0) state_.first_contact_time = state_.time - state_.dt;
  H.kinetic.push_back(kinetic);
  H.internal.push_back(internal);
  H.contact.push_back(contact_energy);
  H.total.push_back(total);
  H.spring.push_back(spring);
  H.damper.push_back(damper);
  H.friction.push_back(friction);
  H.viscous_heat.push_back(state_.viscous_heat);
  H.removed.push_back(state_.removed_energy);
  H.stiffening.push_back(state_.contact_stiffening_energy);
  if (state_.initial_energy > 0.0)
    state_.max_energy_error =
        std::max(state_.max_energy_error, std::abs(total - state_.initial_energy) / state_.initial_energy);
}

const std::vector<contact::RigidWall>& Simulation::walls() const {
  static const std::vector<contact::RigidWall> none;
  return walls_ ? walls_->walls() : none;
}

const std::vector<ingestion::IngestionProbe>& Simulation::probes() const {
  static const std::vector<ingestion::IngestionProbe> none;
  return probes_ ? probes_->probes() : none;
}

const sph::RateCounters& Simulation::rate_counters() const {
  static const sph::RateCounters none;
  return rates_ ? rates_->counters() : none;
}

const sph::NeighbourList& Simulation::neighbour_list() const {
  static const sph::NeighbourList none;
  return neighbours_ ? neighbours_->list() : none;
}

double Simulation::stage_seconds(const std::string& name) const {
  if (name == "integration") return integration_seconds_;
  if (name == "output") return output_seconds_;
  for (std::size_t k = 0; k < stages_.size(); ++k)
    if (stages_[k]->name() == name) return stage_seconds_[k];
  return 0.0;
}

std::size_t Simulation::shell_bytes() const {
  std::size_t b = 0;
  if (shells_) b += shells_->bytes();
  if (shell_contact_) b += shell_contact_->bytes();
  return b;
}

void Simulation::restore(const sph::ParticleSet& particles, const RunState& state, const History& history,
                         const std::vector<Vec3>& neighbour_reference, double neighbour_h_max,
                         std::size_t neighbour_builds, const shells::NamedArrays& stage_state) {
  if (particles.size() != 0 && !neighbours_)
    throw std::invalid_argument("the saved run has particles, this scene has no [[body]]");
  // Stage state first: a state that does not fit throws before anything else changed.
  if (shells_) {
    shells_->restore_state(stage_state);
    shell_contact_->restore_state(stage_state);
  }
  if (probes_) probes_->restore_state(stage_state);
  particles_ = particles;
  state_ = state;
  history_ = history;
  if (eos_) eos_->restore_counters(state);
  for_each_stage([&](Stage& s) { s.restore(state_); });
  if (neighbours_)
    neighbours_->list().restore(particles_, neighbours_->skin(), neighbour_reference, neighbour_h_max,
                                neighbour_builds);
}

shells::NamedArrays Simulation::stage_state() const {
  shells::NamedArrays state;
  if (shells_) {
    shells_->save_state(state);
    shell_contact_->save_state(state);
  }
  if (probes_) probes_->save_state(state);
  return state;
}

void Simulation::run(RunOutput* output) {
  const auto start = std::chrono::steady_clock::now();
  const double earlier = state_.wall_seconds;  // a restarted run adds to the time already spent
  auto elapsed = [&] {
    return earlier + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (output) timed(output_seconds_, [&] { output->begin(*this); });
  const double end = scene_.run.end_time;
  try {
    while (state_.time < end * (1.0 - 1e-12)) {
      // No shortened last step: the penalty stiffness k = SF m / dt^2 would
      // jump with it. The run ends within one step past end_time.
      step();
      state_.wall_seconds = elapsed();
      if (output) timed(output_seconds_, [&] { output->after_step(*this); });
    }
  } catch (const RunAborted& e) {
    state_.wall_seconds = elapsed();
    if (output) output->finish(*this, e.state_is_good() ? "interrupted" : "aborted", e.what());
    throw;
  }
  state_.wall_seconds = elapsed();
  if (output) timed(output_seconds_, [&] { output->finish(*this, "ok", ""); });
}

RunSummary Simulation::run_summary() const {
  RunSummary s;
  const History& H = history_;
  s.scene = scene_.path;
  s.name = scene_.run.name;
  s.particles = particles_.size();
  s.steps = state_.steps;
  s.wall_s = state_.wall_seconds;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  s.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  s.peak_rss_bytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // ru_maxrss is in KiB on Linux
  const double particle_steps = static_cast<double>(state_.steps) * static_cast<double>(particles_.size());
  s.ns_per_particle_step = particle_steps > 0 ? 1e9 * state_.wall_seconds / particle_steps : 0.0;
  for (std::size_t k = 0; k < stages_.size(); ++k) s.stage_seconds[stages_[k]->name()] = stage_seconds_[k];
  s.stage_seconds["integration"] = integration_seconds_;
  s.stage_seconds["output"] = output_seconds_;
  s.sim_time_s = state_.time;
  s.mass_kg = state_.initial_mass;
  s.momentum_Ns = state_.initial_momentum.norm();
  s.impulse_Ns = impulse(H.force, H.dt);
  s.peak_force_N = H.force.empty() ? 0.0 : *std::max_element(H.force.begin(), H.force.end());
  s.peak_force_window_s = scene_.output.peak_window;
  s.peak_force_windowed_N = peak_windowed_mean(H.force, H.dt, scene_.output.peak_window);
  for (const auto& series : H.wall_disc_pressure)
    for (double p : series) s.max_wall_pressure_Pa = std::max(s.max_wall_pressure_Pa, p);
  s.max_particle_pressure_Pa = state_.max_particle_pressure;
  s.max_penetration_m = state_.max_penetration;
  s.first_contact_s = state_.first_contact_time;
  if (state_.first_contact_time >= 0.0)
    s.impulse_95_after_contact_s = time_to_impulse_fraction(H.time, H.force, H.dt, 0.95, state_.first_contact_time);
  s.energy_initial_J = state_.initial_energy;
  s.energy_error = state_.initial_energy > 0.0 && !H.total.empty()
                       ? std::abs(H.total.back() - state_.initial_energy) / state_.initial_energy
                       : 0.0;
  s.energy_error_max = state_.max_energy_error;
  for (const BodyInfo& b : bodies_) {
    s.bodies.push_back({b.name, b.count, b.pitch, b.particle_mass, b.diameter, b.length, b.volume, b.cross_section});
    s.pitch_m = s.pitch_m > 0.0 ? std::min(s.pitch_m, b.pitch) : b.pitch;
  }
  nlohmann::json& j = s.figures;
  if (!H.total.empty()) {
    // The budget (docs/contact/README.md "Energy budget"): total = kinetic +
    // internal + spring + damper + friction + removed (+ shells) - what the
    // time-step springs gained; the contact's unbooked work is its work
    // minus what spring, damper and friction account for, plus that gain
    // (zero up to the integration error).
    j["energy_final_J"] = {{"kinetic", H.kinetic.back()},
                           {"internal", H.internal.back()},
                           {"viscous_heat", H.viscous_heat.back()},
                           {"contact_spring", H.spring.back()},
                           {"contact_damper", H.damper.back()},
                           {"contact_friction", H.friction.back()},
                           {"removed", H.removed.back()},
                           {"contact_stiffening", H.stiffening.back()},
                           {"contact", H.contact.back()},
                           {"contact_unbooked", H.contact.back() - H.spring.back() - H.damper.back() -
                                                    H.friction.back() + H.stiffening.back()},
                           {"total", H.total.back()}};
    j["contact_spring_min_J"] = *std::min_element(H.spring.begin(), H.spring.end());
    j["contact_spring_max_J"] = *std::max_element(H.spring.begin(), H.spring.end());
  }
  if (std::any_of(scene_.contacts.begin(), scene_.contacts.end(),
                  [](const ContactSpec& c) { return c.penalty.stiffness == contact::Stiffness::fixed; }))
    j["contact_reference_dt_s"] = state_.contact_reference_dt;
  j["removed_particles"] = state_.removed_particles;
  j["removed_mass_kg"] = state_.removed_mass;
  j["removed_energy_J"] = state_.removed_energy;
  j["removed_momentum_Ns"] = state_.removed_momentum.norm();
  j["shell_bytes"] = shell_bytes();
  for (const auto& stage : stages_) stage->summarise(j, state_);
  return s;
}

nlohmann::json Simulation::summary() const { return to_json(run_summary()); }

}  // namespace foisph::cases
