#include "cases/restart_file.h"

#include <hdf5.h>

#include "cases/hdf5_io.h"

#include <stdexcept>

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
struct H5Type<sph::Mat3> {
  static hid_t id() { return H5T_NATIVE_DOUBLE; }
  static constexpr int cols = 9;
};

template <class T>
void write_array(hid_t loc, const std::string& name, const std::vector<T>& data) {
  const hsize_t dims[2] = {data.size(), static_cast<hsize_t>(H5Type<T>::cols)};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t set = H5Dcreate2(loc, name.c_str(), H5Type<T>::id(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("restart: cannot write " + name);
  if (!data.empty()) H5Dwrite(set, H5Type<T>::id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(set);
  H5Sclose(space);
}

template <class T>
void read_array(hid_t loc, const std::string& name, std::vector<T>& data, const std::string& file) {
  const hid_t set = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(file + ": restart dataset '" + name + "' is missing");
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  data.resize(dims[0]);
  if (dims[0] > 0) H5Dread(set, H5Type<T>::id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Sclose(space);
  H5Dclose(set);
}

/// The run scalars, by name, in one place for writing and reading.
template <class State, class F>
void for_each_scalar(State& s, F&& f) {
  f("time", s.time);
  f("dt", s.dt);
  f("first_dt", s.first_dt);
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
}

}  // namespace

void write_restart(const std::filesystem::path& path, const Simulation& sim, const std::string& scene_path,
                   const std::vector<std::string>& overrides, std::uint64_t snapshots) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot create " + tmp.string());
  h5::write_string_attribute(file, "scene", scene_path);
  h5::write_string_attribute(file, "format", "foisph restart 1");
  std::string joined;
  for (const auto& o : overrides) joined += o + '\n';
  h5::write_string_attribute(file, "overrides", joined);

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

  const hid_t particles = H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for_each_particle_array(sim.particles(), [&](const char* name, const auto& a) { write_array(particles, name, a); });
  H5Gclose(particles);

  const hid_t neighbours = H5Gcreate2(file, "neighbours", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  write_array(neighbours, "reference_positions", sim.neighbour_list().reference_positions());
  write_array(neighbours, "reference_h_max", std::vector<double>{sim.neighbour_list().reference_h_max()});
  H5Gclose(neighbours);

  const hid_t history = H5Gcreate2(file, "history", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for_each_history_series(sim.history(), [&](const char* name, const auto& s) { write_array(history, name, s); });
  for (std::size_t w = 0; w < sim.history().wall_force.size(); ++w) {
    write_array(history, "wall_force_" + std::to_string(w), sim.history().wall_force[w]);
    write_array(history, "wall_disc_pressure_" + std::to_string(w), sim.history().wall_disc_pressure[w]);
  }
  write_array(history, "n_walls", std::vector<double>{static_cast<double>(sim.history().wall_force.size())});
  H5Gclose(history);
  H5Fclose(file);
  std::filesystem::rename(tmp, path);
}

RestartData read_restart(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::exists(path))
    throw std::runtime_error(name + ": no restart file (a run writes it at each snapshot interval)");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(name + ": not a readable HDF5 restart file");
  RestartData d;
  d.scene_path = h5::read_string_attribute(file, "scene");
  const std::string joined = h5::read_string_attribute(file, "overrides");
  for (std::size_t start = 0, end; (end = joined.find('\n', start)) != std::string::npos; start = end + 1)
    d.overrides.push_back(joined.substr(start, end - start));

  std::vector<double> scalars, counts;
  read_array(file, "state_scalars", scalars, name);
  read_array(file, "state_counts", counts, name);
  std::size_t k = 0;
  for_each_scalar(d.state, [&](const char*, double& v) { v = scalars.at(k++); });
  k = 0;
  for_each_count(d.state, [&](const char*, std::uint64_t& v) { v = static_cast<std::uint64_t>(counts.at(k++)); });
  d.snapshots = static_cast<std::uint64_t>(counts.at(k++));
  d.neighbour_builds = static_cast<std::uint64_t>(counts.at(k++));
  std::vector<sph::Vec3> vectors;
  read_array(file, "state_vectors", vectors, name);
  d.state.initial_momentum = vectors.at(0);
  d.state.removed_momentum = vectors.at(1);

  const hid_t particles = H5Gopen2(file, "particles", H5P_DEFAULT);
  for_each_particle_array(d.particles, [&](const char* field, auto& a) { read_array(particles, field, a, name); });
  H5Gclose(particles);
  const hid_t neighbours = H5Gopen2(file, "neighbours", H5P_DEFAULT);
  read_array(neighbours, "reference_positions", d.neighbour_reference, name);
  std::vector<double> h_max;
  read_array(neighbours, "reference_h_max", h_max, name);
  d.neighbour_h_max = h_max.at(0);
  H5Gclose(neighbours);
  const hid_t history = H5Gopen2(file, "history", H5P_DEFAULT);
  for_each_history_series(d.history, [&](const char* field, auto& s) { read_array(history, field, s, name); });
  std::vector<double> n_walls;
  read_array(history, "n_walls", n_walls, name);
  d.history.wall_force.resize(static_cast<std::size_t>(n_walls.at(0)));
  d.history.wall_disc_pressure.resize(d.history.wall_force.size());
  for (std::size_t w = 0; w < d.history.wall_force.size(); ++w) {
    read_array(history, "wall_force_" + std::to_string(w), d.history.wall_force[w], name);
    read_array(history, "wall_disc_pressure_" + std::to_string(w), d.history.wall_disc_pressure[w], name);
  }
  H5Gclose(history);
  H5Fclose(file);
  return d;
}

}  // namespace foisph::cases
