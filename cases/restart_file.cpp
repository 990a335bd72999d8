#include "cases/restart_file.h"

#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "cases/hdf5_io.h"
#include "cases/run_directory.h"

namespace foisph::cases {

namespace {

// Element type traits for the arrays a restart holds.
template <class T>
struct H5Type;
template <>
struct H5Type<double> {
  static hid_t id() { return H5T_NATIVE_DOUBLE; }
  static constexpr int cols = 1;
};
template <>
struct H5Type<std::uint16_t> {
  static hid_t id() { return H5T_NATIVE_UINT16; }
  static constexpr int cols = 1;
};
template <>
struct H5Type<std::uint32_t> {
  static hid_t id() { return H5T_NATIVE_UINT32; }
  static constexpr int cols = 1;
};
template <>
struct H5Type<sph::Vec3> {
  static hid_t id() { return H5T_NATIVE_DOUBLE; }
  static constexpr int cols = 3;
};
template <>
struct H5Type<sph::SymMat3> {
  static hid_t id() { return H5T_NATIVE_DOUBLE; }
  static constexpr int cols = 6;
};

using h5::Handle;

/// FNV-1a over 8-byte words in four interleaved lanes, the tail byte by
/// byte, folded into the running value h. The byte-wise FNV-1a of the
/// scene identity waits on one multiplication per byte: over a fan's
/// 100 MB of shell state, written at every snapshot, that was a tenth of
/// the run.
std::uint64_t array_checksum(const void* data, std::size_t bytes, std::uint64_t h) {
  constexpr std::uint64_t kPrime = 1099511628211ull;
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t lane[4] = {h, h ^ 1, h ^ 2, h ^ 3};
  std::size_t i = 0;
  for (; i + 32 <= bytes; i += 32)
    for (int k = 0; k < 4; ++k) {
      std::uint64_t w;
      std::memcpy(&w, p + i + 8 * k, 8);
      lane[k] = (lane[k] ^ w) * kPrime;
    }
  h = fnv1a(lane, sizeof lane, h);
  return fnv1a(p + i, bytes - i, h);
}

/// Writes every array and keeps the running checksum of their bytes (the
/// reader recomputes it over what it reads, in the same order).
struct ArrayWriter {
  std::uint64_t checksum = fnv1a(nullptr, 0);
  template <class T>
  void operator()(hid_t loc, const std::string& name, const std::vector<T>& data) {
    h5::write_dataset(loc, name.c_str(), H5Type<T>::id(), data.data(), data.size(), H5Type<T>::cols);
    checksum = array_checksum(data.data(), data.size() * sizeof(T), checksum);
  }
};

struct ArrayReader {
  std::string file;
  std::uint64_t checksum = fnv1a(nullptr, 0);
  template <class T>
  void operator()(hid_t loc, const std::string& name, std::vector<T>& data) {
    const Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) throw std::runtime_error(file + ": restart dataset '" + name + "' is missing");
    const Handle space(H5Dget_space(set), H5Sclose);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space, dims, nullptr) < 0 ||
        (rank == 2 ? dims[1] : 1) != static_cast<hsize_t>(H5Type<T>::cols))
      throw std::runtime_error(file + ": restart dataset '" + name + "' has the wrong shape");
    data.resize(dims[0]);
    if (dims[0] > 0 && H5Dread(set, H5Type<T>::id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
      throw std::runtime_error(file + ": restart dataset '" + name + "' cannot be read (truncated file?)");
    checksum = array_checksum(data.data(), data.size() * sizeof(T), checksum);
  }
};

std::string hex(std::uint64_t v) {
  char s[20];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

/// Opens a restart file for reading; throws std::runtime_error naming it.
hid_t open_restart(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::exists(path))
    throw std::runtime_error(name + ": no restart file (a run writes it at each snapshot interval)");
  h5::silence_errors();
  const hid_t file = H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(name + ": not a readable HDF5 restart file (truncated or damaged)");
  return file;
}

// 3: shell state; 4: the energy budget's lines and powers; 5: the word-wise
// checksum; 6: the stages' state (shells and ingestion probes) in group
// "stages", the viscous stress as six components; 7: the shells' elastic
// fast-path state; 8: the time-step spring's gain; 9: the shell points'
// plastic strain, damage and temperature in their own array, filled only
// for parts with a metal section
constexpr const char* kFormat = "foisph restart 9";

/// The run scalars, by name, in one place for writing and reading.
template <class State, class F>
void for_each_scalar(State& s, F&& f) {
  f("time", s.time);
  f("dt", s.dt);
  f("first_dt", s.first_dt);
  f("contact_reference_dt", s.contact_reference_dt);
  f("external_work", s.external_work);
  f("initial_energy", s.initial_energy);
  f("max_energy_error", s.max_energy_error);
  f("max_particle_pressure", s.max_particle_pressure);
  f("max_penetration", s.max_penetration);
  f("first_contact_time", s.first_contact_time);
  f("wall_seconds", s.wall_seconds);
  f("removed_mass", s.removed_mass);
  f("removed_energy", s.removed_energy);
  f("initial_mass", s.initial_mass);
  f("contact_damper_energy", s.contact_damper_energy);
  f("contact_friction_energy", s.contact_friction_energy);
  f("viscous_heat", s.viscous_heat);
  f("contact_stiffening_energy", s.contact_stiffening_energy);
  f("time_step_spring_energy", s.time_step_spring_energy);
  f("wall_damper_power", s.wall_losses.damper);
  f("wall_friction_power", s.wall_losses.friction);
  f("shell_damper_power", s.shell_losses.damper);
  f("shell_friction_power", s.shell_losses.friction);
  f("viscous_heating_power", s.viscous_heating_power);
}

template <class State, class F>
void for_each_count(State& s, F&& f) {
  f("steps", s.steps);
  f("removed_particles", s.removed_particles);
  f("sound_speed_clamps", s.sound_speed_clamps);
  f("tension_clips", s.tension_clips);
}

template <class Particles, class F>
void for_each_particle_array(Particles& P, F&& f) {
  f("x", P.x);
  f("v", P.v);
  f("m", P.m);
  f("rho", P.rho);
  f("h", P.h);
  f("p", P.p);
  f("c", P.c);
  f("material", P.material);
  f("S", P.S);
  f("a", P.a);
  f("drho", P.drho);
  f("de", P.de);
  f("f_ext", P.f_ext);
  f("e", P.e);
  f("h0", P.h0);
  f("eps_min", P.eps_min);
  f("id", P.id);
  f("body", P.body);
  f("v_old", P.v_old);
  f("rho_old", P.rho_old);
  f("e_old", P.e_old);
}

template <class H, class F>
void for_each_history_series(H& h, F&& f) {
  f("time", h.time);
  f("dt", h.dt);
  f("force", h.force);
  f("kinetic", h.kinetic);
  f("internal", h.internal);
  f("contact", h.contact);
  f("total", h.total);
  f("shell_kinetic", h.shell_kinetic);
  f("shell_internal", h.shell_internal);
  f("hourglass", h.hourglass);
  f("eroded", h.eroded);
  f("spring", h.spring);
  f("damper", h.damper);
  f("friction", h.friction);
  f("viscous_heat", h.viscous_heat);
  f("removed", h.removed);
  f("stiffening", h.stiffening);
}

/// The history's lists of series (one series per wall, shell part or
/// monitor column), by name.
template <class H, class F>
void for_each_history_list(H& h, F&& f) {
  f("wall_force", h.wall_force);
  f("wall_disc_pressure", h.wall_disc_pressure);
  f("shell_force", h.shell_force);
  f("shell_torque", h.shell_torque);
  f("shell_monitors", h.shell_monitors);
}

}  // namespace

void write_restart(const std::filesystem::path& path, const Simulation& sim, const std::string& scene_path,
                   const std::vector<std::string>& overrides, const SceneIdentity& scene, std::uint64_t snapshots) {
  h5::silence_errors();
  const std::filesystem::path tmp = path.string() + ".tmp";
  Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw OutputFailed(tmp.string() + ": cannot create the restart file: " + h5::error_reason());
  h5::write_string_attribute(file, "scene", scene_path);
  h5::write_string_attribute(file, "format", kFormat);
  std::string joined;
  for (const auto& o : overrides) joined += o + '\n';
  h5::write_string_attribute(file, "overrides", joined);
  h5::write_string_attribute(file, "scene_entries", scene.text());
  h5::write_string_attribute(file, "scene_hash", hex(scene.hash()));

  ArrayWriter write_array;
  const RunState& state = sim.state();
  std::vector<double> scalars;
  for_each_scalar(state, [&](const char*, double v) { scalars.push_back(v); });
  write_array(file, "state_scalars", scalars);
  std::vector<double> counts;
  for_each_count(state, [&](const char*, std::uint64_t v) { counts.push_back(static_cast<double>(v)); });
  counts.push_back(static_cast<double>(snapshots));
  counts.push_back(static_cast<double>(sim.neighbour_list().n_builds()));
  write_array(file, "state_counts", counts);
  write_array(file, "state_vectors", std::vector<sph::Vec3>{state.initial_momentum, state.removed_momentum});
  {
    const Handle particles(h5::create_group(file, "particles"), H5Gclose);
    for_each_particle_array(sim.particles(), [&](const char* name, const auto& a) { write_array(particles, name, a); });
  }
  {
    const Handle neighbours(h5::create_group(file, "neighbours"), H5Gclose);
    write_array(neighbours, "reference_positions", sim.neighbour_list().reference_positions());
    write_array(neighbours, "reference_h_max", std::vector<double>{sim.neighbour_list().reference_h_max()});
  }
  {
    const Handle history(h5::create_group(file, "history"), H5Gclose);
    for_each_history_series(sim.history(), [&](const char* name, const auto& s) { write_array(history, name, s); });
    for_each_history_list(sim.history(), [&](const std::string& name, const auto& list) {
      write_array(history, "n_" + name, std::vector<double>{static_cast<double>(list.size())});
      for (std::size_t k = 0; k < list.size(); ++k) write_array(history, name + "_" + std::to_string(k), list[k]);
    });
  }
  if (const shells::NamedArrays stage_state = sim.stage_state(); !stage_state.empty()) {
    const Handle stages(h5::create_group(file, "stages"), H5Gclose);
    std::string names;  // the arrays' names, in order, each ended by a newline
    for (const auto& [name, values] : stage_state) {
      write_array(stages, name, values);
      names += name + '\n';
    }
    h5::write_string_attribute(stages, "arrays", names);
  }
  h5::write_string_attribute(file, "checksum", hex(write_array.checksum));
  h5::close_file(file, tmp.string());
  commit_file(tmp, path);
}

SceneIdentity read_restart_scene(const std::filesystem::path& path) {
  const Handle file(open_restart(path), H5Fclose);
  return SceneIdentity::from_text(h5::read_string_attribute(file, "scene_entries"));
}

RestartData read_restart(const std::filesystem::path& path) try {
  const std::string name = path.string();
  const Handle file(open_restart(path), H5Fclose);
  if (const std::string format = h5::read_string_attribute(file, "format"); format != kFormat)
    throw std::runtime_error(name + ": restart format '" + format + "', this build reads '" + kFormat +
                             "' (run the scene again)");
  RestartData d;
  d.scene_path = h5::read_string_attribute(file, "scene");
  const std::string joined = h5::read_string_attribute(file, "overrides");
  for (std::size_t start = 0, end; (end = joined.find('\n', start)) != std::string::npos; start = end + 1)
    d.overrides.push_back(joined.substr(start, end - start));
  d.scene = SceneIdentity::from_text(h5::read_string_attribute(file, "scene_entries"));
  if (h5::read_string_attribute(file, "scene_hash") != hex(d.scene.hash()))
    throw std::runtime_error(name + ": the scene recorded in the restart file does not match its hash (damaged file)");

  ArrayReader read_array{name};
  std::vector<double> scalars, counts;
  read_array(file, "state_scalars", scalars);
  read_array(file, "state_counts", counts);
  std::size_t k = 0;
  for_each_scalar(d.state, [&](const char*, double& v) { v = scalars.at(k++); });
  k = 0;
  for_each_count(d.state, [&](const char*, std::uint64_t& v) { v = static_cast<std::uint64_t>(counts.at(k++)); });
  d.snapshots = static_cast<std::uint64_t>(counts.at(k++));
  d.neighbour_builds = static_cast<std::uint64_t>(counts.at(k++));
  std::vector<sph::Vec3> vectors;
  read_array(file, "state_vectors", vectors);
  d.state.initial_momentum = vectors.at(0);
  d.state.removed_momentum = vectors.at(1);
  {
    const Handle particles(H5Gopen2(file, "particles", H5P_DEFAULT), H5Gclose);
    for_each_particle_array(d.particles, [&](const char* field, auto& a) { read_array(particles, field, a); });
  }
  {
    const Handle neighbours(H5Gopen2(file, "neighbours", H5P_DEFAULT), H5Gclose);
    read_array(neighbours, "reference_positions", d.neighbour_reference);
    std::vector<double> h_max;
    read_array(neighbours, "reference_h_max", h_max);
    d.neighbour_h_max = h_max.at(0);
  }
  {
    const Handle history(H5Gopen2(file, "history", H5P_DEFAULT), H5Gclose);
    for_each_history_series(d.history, [&](const char* field, auto& s) { read_array(history, field, s); });
    for_each_history_list(d.history, [&](const std::string& list_name, auto& list) {
      std::vector<double> n;
      read_array(history, "n_" + list_name, n);
      if (n.size() != 1 || !(n[0] >= 0.0 && n[0] < 65536.0))
        throw std::runtime_error(name + ": restart dataset 'n_" + list_name + "' is damaged");
      list.resize(static_cast<std::size_t>(n[0]));
      for (std::size_t k = 0; k < list.size(); ++k) read_array(history, list_name + "_" + std::to_string(k), list[k]);
    });
  }
  if (H5Lexists(file, "stages", H5P_DEFAULT) > 0) {
    const Handle stages(H5Gopen2(file, "stages", H5P_DEFAULT), H5Gclose);
    const std::string names = h5::read_string_attribute(stages, "arrays");
    for (std::size_t start = 0, end; (end = names.find('\n', start)) != std::string::npos; start = end + 1) {
      d.stage_state.emplace_back(names.substr(start, end - start), std::vector<double>{});
      read_array(stages, d.stage_state.back().first, d.stage_state.back().second);
    }
  }
  if (h5::read_string_attribute(file, "checksum") != hex(read_array.checksum))
    throw std::runtime_error(name + ": the restart arrays do not match their checksum (damaged file)");
  return d;
} catch (const std::out_of_range&) {
  throw std::runtime_error(path.string() + ": a restart dataset holds too few values (damaged file)");
}

}  // namespace foisph::cases
