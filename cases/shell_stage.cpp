#include "cases/shell_stage.h"

#include "cases/hdf5_io.h"
#include "cases/preload_file.h"
#include "cases/run_guard.h"
#include "shells/mesh.h"
#include "shells/scene_parts.h"

#include <omp.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace foisph::cases {

namespace {

template <class T>
std::size_t capacity_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

using h5::write_attribute;
using h5::write_dataset;

constexpr const char* kCellFields[] = {"von_mises", "plastic_strain", "damage_ft",
                                       "damage_fc", "damage_mt",      "damage_mc"};

}  // namespace

ShellStage::ShellStage(const Scene& scene, const Log& log) : Stage("shells"), dt_factor_(scene.run.shell_dt_factor) {
  const shells::PreloadStore store{
      [](const std::string& file, const std::string& fingerprint) { return read_preload(file, fingerprint); },
      [](const std::string& file, const std::string& fingerprint, const shells::PreloadState& state) {
        write_preload(file, fingerprint, state);
      }};
  for (shells::BuiltScenePart& built : shells::build_scene_parts(scene.shells, store, log)) {
    parts_.push_back(std::move(built.model));
    preload_steps_.push_back(built.preload_steps);
    preload_from_file_.push_back(built.preload_from_file);
    running_twist_error_.push_back(built.running_twist_error_deg);
  }
  for (const shells::ScenePart& s : scene.shells) {
    names_.push_back(s.part.name);
    const std::optional<shells::RotorFrame> rotor = shells::rotor_frame(s.part);
    hubs_.push_back(rotor ? contact::Hub{rotor->hub_centre, rotor->axis, rotor->radial, rotor->omega} : contact::Hub{});
  }
  // Clamped nodes (the scene's clamp sets) are infinitely heavy for the
  // contact's reduced mass. ShellModel keeps its fixed-dof mask private, so
  // the mask is rebuilt here from the same node sets.
  fixed_.resize(parts_.size());
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    fixed_[k].assign(static_cast<std::size_t>(parts_[k].n_nodes()), 0);
    for (const shells::FixedBoundary& clamp : scene.shells[k].part.fixed)
      for (int n : parts_[k].node_set(clamp.nodes.set)) fixed_[k][static_cast<std::size_t>(n)] = 1;
    if (scene.shells[k].part.rotation)  // the hub drives the root nodes
      for (int n : parts_[k].node_set("root")) fixed_[k][static_cast<std::size_t>(n)] = 1;
  }
  monitors_ = ShellMonitors(scene.shells, parts_);
}

int ShellStage::find(const std::string& name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return static_cast<int>(k);
  return -1;
}

bool ShellStage::parts_in_parallel() const {
  return parts_.size() >= 2 * static_cast<std::size_t>(omp_get_max_threads());
}

// With enough parts to share out (a fan's 18 blades) the threads take whole
// parts, and each part's own loops run on the thread that has it (nested
// regions get one thread): one parallel region a step instead of one per
// part and loop, and the parts' serial loops (sums, erosion, node updates)
// run side by side. A part's arithmetic is the same either way.
void ShellStage::kick(double dt) {
#pragma omp parallel for schedule(dynamic, 1) if (parts_in_parallel())
  for (std::size_t k = 0; k < parts_.size(); ++k) parts_[k].kick(dt);
}

void ShellStage::drift(double dt) {
#pragma omp parallel for schedule(dynamic, 1) if (parts_in_parallel())
  for (std::size_t k = 0; k < parts_.size(); ++k) parts_[k].drift(dt);
}

void ShellStage::evaluate(sph::ParticleSet&, const RunState& state) {
  // The first evaluation (before any step) has no strain increment.
  const double dt = forces_initialised_ ? state.dt : 0.0;
#pragma omp parallel for schedule(dynamic, 1) if (parts_in_parallel())
  for (std::size_t k = 0; k < parts_.size(); ++k) parts_[k].compute_forces(dt);
  forces_initialised_ = true;
}

void ShellStage::end_step(sph::ParticleSet&, RunState& state) { monitors_.end_step(parts_, state.steps, state.time); }

void ShellStage::check(sph::ParticleSet&, RunState& state) {
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const shells::ShellModel& m = parts_[k];
    for (int n = 0; n < m.n_nodes(); ++n) {
      if (!m.node_active(n)) continue;
      const char* field = !m.positions()[n].allFinite()            ? "position"
                          : !m.velocities()[n].allFinite()         ? "velocity"
                          : !m.angular_velocities()[n].allFinite() ? "angular velocity"
                                                                   : nullptr;
      if (field) {
        std::ostringstream msg;
        msg << "non-finite " << field << " at step " << state.steps << ", t = " << state.time << " s, shell part '"
            << names_[k] << "' node " << n << " at (" << m.positions()[n].transpose() << ")";
        throw RunAborted(msg.str());
      }
    }
  }
}

StageEnergy ShellStage::energy() const {
  const shells::ShellEnergies e = energies();
  return {e.kinetic, e.internal + e.hourglass + e.eroded(), 0.0};
}

void ShellStage::record(History& H, RunState&, double&) const {
  const shells::ShellEnergies e = energies();
  H.shell_kinetic.push_back(e.kinetic);
  H.shell_internal.push_back(e.internal);
  H.hourglass.push_back(e.hourglass);
  H.eroded.push_back(e.eroded());
  monitors_.values(parts_, monitor_values_);
  H.shell_monitors.resize(monitor_values_.size());
  for (std::size_t c = 0; c < monitor_values_.size(); ++c) H.shell_monitors[c].push_back(monitor_values_[c]);
}

void ShellStage::save_state(shells::NamedArrays& out) const {
  for (std::size_t k = 0; k < parts_.size(); ++k) shells::save_state(parts_[k], "part" + std::to_string(k) + ".", out);
  out.emplace_back("monitors", monitors_.state());
}

void ShellStage::restore_state(const shells::NamedArrays& saved) {
  for (std::size_t k = 0; k < parts_.size(); ++k)
    shells::restore_state(parts_[k], "part" + std::to_string(k) + ".", saved);
  monitors_.restore(shells::find_array(saved, "monitors"));
  forces_initialised_ = true;
}

double ShellStage::stable_time_step() const {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& p : parts_) dt = std::min(dt, p.stable_time_step());
  return dt;
}

shells::ShellEnergies ShellStage::energies() const {
  shells::ShellEnergies sum;
  for (const auto& p : parts_) {
    const shells::ShellEnergies e = p.energies();
    sum.internal += e.internal;
    sum.kinetic += e.kinetic;
    sum.hourglass += e.hourglass;
    sum.eroded_internal += e.eroded_internal;
    sum.eroded_kinetic += e.eroded_kinetic;
  }
  return sum;
}

sph::Vec3 ShellStage::momentum() const {
  sph::Vec3 s = sph::Vec3::Zero();
  for (const auto& p : parts_) {
    const auto m = p.masses();
    const auto v = p.velocities();
    for (int a = 0; a < p.n_nodes(); ++a)
      if (p.node_active(a)) s += m[a] * v[a];
  }
  return s;
}

std::size_t ShellStage::bytes() const {
  // Node and element arrays of the parts, plus the contact scratch.
  std::size_t b = 0;
  for (const auto& p : parts_) {
    const std::size_t nodes = static_cast<std::size_t>(p.n_nodes()), elems = static_cast<std::size_t>(p.n_elements());
    b += nodes * (6 * sizeof(Eigen::Vector3d) + 2 * sizeof(double) + 3 + sizeof(int));
    b += elems * (sizeof(std::array<int, 4>) + 2 + 8 * sizeof(Eigen::Vector3d) + 11 * sizeof(double) +
                  sizeof(std::array<double, 5>) + sizeof(std::array<double, 6>));
    b += p.point_states().size() * sizeof(shells::PointState) + p.elastic_state_bytes();
  }
  for (const auto& f : fixed_) b += capacity_bytes(f);
  return b;
}

std::vector<XdmfGrid> ShellStage::snapshot_grids() const {
  std::vector<XdmfGrid> grids;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    XdmfGrid g{names_[k],
               names_[k],
               static_cast<std::size_t>(parts_[k].n_nodes()),
               static_cast<std::size_t>(parts_[k].n_elements()),
               {}};
    for (const char* field : {"active", "section"}) g.attributes.push_back({field, 1, "Int", 4, true});
    for (const char* field : kCellFields) g.attributes.push_back({field, 1, "Float", 8, true});
    grids.push_back(std::move(g));
  }
  return grids;
}

void ShellStage::resume_snapshots(const std::filesystem::path& directory, std::size_t count) const {
  const std::filesystem::path path = directory / "shells.h5";
  std::vector<SnapshotEntry> kept;
  for (const auto& [group, time] : SnapshotSeries::read_times(path, count))
    kept.push_back({group, time, snapshot_grids()});
  snapshots_ = std::make_unique<SnapshotSeries>(path, directory / "shells.xdmf", "shells", std::move(kept));
}

void ShellStage::write_snapshot(const std::filesystem::path& directory, double time, std::uint64_t step) const {
  if (!snapshots_)
    snapshots_ = std::make_unique<SnapshotSeries>(directory / "shells.h5", directory / "shells.xdmf", "shells");
  snapshots_->append(time, step, [this](std::int64_t group) {
    for (std::size_t k = 0; k < parts_.size(); ++k) {
      const shells::ShellModel& m = parts_[k];
      const h5::Handle pg(h5::create_group(group, names_[k]), H5Gclose);
      const auto x = m.positions();
      const hsize_t nn = static_cast<hsize_t>(m.n_nodes()), ne = static_cast<hsize_t>(m.n_elements());
      write_dataset(pg, "position", H5T_NATIVE_DOUBLE, x.data(), nn, 3);  // Eigen::Vector3d: three packed doubles
      std::vector<std::int32_t> conn;
      conn.reserve(4 * ne);
      for (const auto& q : m.connectivity())
        for (int a : q) conn.push_back(a);
      write_dataset(pg, "connectivity", H5T_NATIVE_INT32, conn.data(), ne, 4);
      const shells::ShellFields f = shells::element_fields(m);
      std::vector<std::int32_t> active(f.active.begin(), f.active.end());
      write_dataset(pg, "active", H5T_NATIVE_INT32, active.data(), ne, 1);
      std::vector<std::int32_t> section(ne);  // 0: the part's section, 1: a blade's leading-edge strip
      for (int e = 0; e < m.n_elements(); ++e) section[e] = m.element_section(e);
      write_dataset(pg, "section", H5T_NATIVE_INT32, section.data(), ne, 1);
      write_dataset(pg, "von_mises", H5T_NATIVE_DOUBLE, f.von_mises.data(), ne, 1);
      write_dataset(pg, "plastic_strain", H5T_NATIVE_DOUBLE, f.plastic_strain.data(), ne, 1);
      for (int mode = 0; mode < 4; ++mode)
        write_dataset(pg, kCellFields[2 + mode], H5T_NATIVE_DOUBLE, f.damage[mode].data(), ne, 1);
    }
    return snapshot_grids();
  });
}

void ShellStage::summarise(nlohmann::json& j, const RunState&) const {
  nlohmann::json parts = nlohmann::json::array();
  std::size_t eroded_total = 0;
  double eroded_mass = 0.0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const shells::ShellModel& p = parts_[k];
    const shells::ShellEnergies e = p.energies();
    std::size_t eroded = 0;
    double vm = 0.0, eps_p = 0.0;
    for (int el = 0; el < p.n_elements(); ++el) {
      if (!p.element_active(el)) {
        ++eroded;
        continue;
      }
      vm = std::max(vm, p.element_von_mises(el));
      eps_p = std::max(eps_p, p.element_plastic_strain(el));
    }
    eroded_total += eroded;
    eroded_mass += p.eroded_mass();
    parts.push_back(
        {{"name", names_[k]},
         {"nodes", p.n_nodes()},
         {"elements", p.n_elements()},
         {"eroded_elements", eroded},
         {"preload_relaxation_steps", preload_steps_[k]},
         {"preload_from_file", static_cast<bool>(preload_from_file_[k])},
         {"eroded_mass_kg", p.eroded_mass()},
         {"mass_kg", p.total_mass()},
         {"max_von_mises_Pa", vm},
         {"max_plastic_strain", eps_p},
         {"energy_J",
          {{"kinetic", e.kinetic}, {"internal", e.internal}, {"hourglass", e.hourglass}, {"eroded", e.eroded()}}}});
    // How far the turning blade's twist is from the twist keys: its untwist
    // for a manufactured shape, the residual for a running one.
    if (std::isfinite(running_twist_error_[k])) parts.back()["running_twist_error_deg"] = running_twist_error_[k];
  }
  monitors_.summarise(parts, parts_);
  j["shells"] = parts;
  j["eroded_elements"] = eroded_total;
  j["eroded_mass_kg"] = eroded_mass;
  const shells::ShellEnergies e = energies();
  j["shell_energy_final_J"] = {
      {"kinetic", e.kinetic}, {"internal", e.internal}, {"hourglass", e.hourglass}, {"eroded", e.eroded()}};
}

nlohmann::json ShellStage::summary() const {
  nlohmann::json j;
  summarise(j, RunState{});
  return j["shells"];
}

ShellContactStage::ShellContactStage(const Scene& scene, ShellStage& shells)
    : Stage("shell_contact"), shells_(shells), coupling_([&] {
        std::vector<contact::ShellCoupling::Pair> pairs;
        for (const ContactSpec& c : scene.contacts) {
          const int k = shells.find(c.master);
          if (k < 0) continue;
          std::size_t body = scene.bodies.size();
          for (std::size_t b = 0; b < scene.bodies.size(); ++b)
            if (scene.bodies[b].name == c.slave) body = b;
          if (body == scene.bodies.size()) throw std::invalid_argument("no body named '" + c.slave + "'");
          pairs.push_back({static_cast<std::size_t>(k),
                           contact::ParticleShellContact({.body = static_cast<std::uint16_t>(body),
                                                          .penalty = c.penalty,
                                                          .gap = c.offset_factor * scene.bodies[body].pitch})});
          pairs.back().contact.set_fixed_nodes(shells.fixed_nodes(static_cast<std::size_t>(k)));
        }
        return contact::ShellCoupling(std::move(pairs), shells.hubs());
      }()) {}

void ShellContactStage::evaluate(sph::ParticleSet& P, const RunState& state) {
  coupling_.apply(P, shells_.parts(), state.dt);
  const contact::ShellLoad total = coupling_.total_load();
  losses_.evaluated(total.damper_power, total.friction_power);
}

void ShellContactStage::end_step(sph::ParticleSet&, RunState& state) {
  coupling_.end_step(state.dt, state.time);
  losses_.book(state.dt, state.contact_damper_energy, state.contact_friction_energy, state.shell_losses);
}

void ShellContactStage::restore(const RunState& state) { losses_.restore(state.shell_losses); }

void ShellContactStage::record(History& H, RunState& state, double& total_force) const {
  if (H.shell_force.size() != coupling_.n_parts()) {
    H.shell_force.resize(coupling_.n_parts());
    H.shell_torque.resize(coupling_.n_parts());
  }
  for (std::size_t k = 0; k < coupling_.n_parts(); ++k) {
    const contact::ShellLoad& load = coupling_.loads()[k];
    total_force += load.normal_force;
    H.shell_force[k].push_back(load.normal_force);
    if (coupling_.spinning(k)) H.shell_torque[k].push_back(coupling_.torque(k));
    state.max_penetration = std::max(state.max_penetration, load.max_penetration);
  }
}

void ShellContactStage::summarise(nlohmann::json& j, const RunState& state) const {
  std::size_t far_side = 0;
  for (std::size_t k = 0; k < coupling_.n_parts(); ++k) {
    const contact::ShellPartRecord& R = coupling_.records()[k];
    far_side = std::max(far_side, R.max_far_side);
    nlohmann::json& part = j["shells"][k];
    part["impulse_Ns"] = R.normal_impulse;
    part["impulse_vector_Ns"] = {R.impulse.x(), R.impulse.y(), R.impulse.z()};
    part["peak_force_N"] = R.peak_normal_force;
    part["contact_work_J"] = R.contact_work;
    part["max_penetration_m"] = R.max_penetration;
    part["max_penetration_time_s"] = R.max_penetration_time;
    part["max_penetration_point_m"] = {R.max_penetration_point.x(), R.max_penetration_point.y(),
                                       R.max_penetration_point.z()};
    part["max_far_side_particles"] = R.max_far_side;
    if (coupling_.spinning(k)) {
      const sph::Vec3& I = R.spinning_frame_impulse;
      part["angular_impulse_Nms"] = R.angular_impulse;
      part["spinning_frame_impulse_Ns"] = {{"radial", I.x()}, {"tangential", I.y()}, {"axial", I.z()}};
    }
  }
  j["max_far_side_particles"] = far_side;
  j["shell_contact_work_J"] = coupling_.contact_work();
  j["particle_contact_work_J"] = state.external_work;
}

}  // namespace foisph::cases
