#include "cases/run_summary.h"

#include <fstream>
#include <stdexcept>

namespace foisph::cases {

namespace {

using nlohmann::json;

/// Visits every typed field with its key: f(key, member). One list for
/// writing and reading, so the two cannot drift apart.
template <class Summary, class F>
void for_each_field(Summary& s, F&& f) {
  f("schema_version", s.schema_version);
  f("scene", s.scene);
  f("name", s.name);
  f("status", s.status);
  f("reason", s.reason);
  f("particles", s.particles);
  f("steps", s.steps);
  f("snapshots", s.snapshots);
  f("threads", s.threads);
  f("wall_s", s.wall_s);
  f("cpu_s", s.cpu_s);
  f("ns_per_particle_step", s.ns_per_particle_step);
  f("peak_rss_bytes", s.peak_rss_bytes);
  f("stage_seconds", s.stage_seconds);
  f("sim_time_s", s.sim_time_s);
  f("mass_kg", s.mass_kg);
  f("momentum_Ns", s.momentum_Ns);
  f("pitch_m", s.pitch_m);
  f("impulse_Ns", s.impulse_Ns);
  f("peak_force_N", s.peak_force_N);
  f("peak_force_window_s", s.peak_force_window_s);
  f("peak_force_windowed_N", s.peak_force_windowed_N);
  f("peak_force_filtered_N", s.peak_force_filtered_N);
  f("filter_cutoff_Hz", s.filter_cutoff_Hz);
  f("filter_skipped", s.filter_skipped);
  f("max_wall_pressure_Pa", s.max_wall_pressure_Pa);
  f("max_particle_pressure_Pa", s.max_particle_pressure_Pa);
  f("max_penetration_m", s.max_penetration_m);
  f("first_contact_s", s.first_contact_s);
  f("impulse_95_after_contact_s", s.impulse_95_after_contact_s);
  f("energy_initial_J", s.energy_initial_J);
  f("energy_error", s.energy_error);
  f("energy_error_max", s.energy_error_max);
  f("bodies", s.bodies);
}

template <class T>
void put(json& j, const char* key, const T& v) {
  j[key] = v;
}
template <class T>
void put(json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}
void put(json& j, const char* key, const std::vector<BodySummary>& bodies) {
  json a = json::array();
  for (const BodySummary& b : bodies)
    a.push_back({{"name", b.name},
                 {"particles", b.particles},
                 {"pitch_m", b.pitch_m},
                 {"particle_mass_kg", b.particle_mass_kg},
                 {"diameter_m", b.diameter_m},
                 {"length_m", b.length_m},
                 {"volume_m3", b.volume_m3},
                 {"cross_section_m2", b.cross_section_m2}});
  j[key] = a;
}

template <class T>
void get(const json& j, const char* key, T& v) {
  j.get_to(v);
  (void)key;
}
template <class T>
void get(const json& j, const char* key, std::optional<T>& v) {
  v = j.get<T>();
  (void)key;
}
void get(const json& j, const char*, std::vector<BodySummary>& bodies) {
  bodies.clear();
  for (const json& b : j) {
    BodySummary s;
    auto read = [&b](const char* k, auto& v) {
      if (b.contains(k)) b.at(k).get_to(v);
    };
    read("name", s.name);
    read("particles", s.particles);
    read("pitch_m", s.pitch_m);
    read("particle_mass_kg", s.particle_mass_kg);
    read("diameter_m", s.diameter_m);
    read("length_m", s.length_m);
    read("volume_m3", s.volume_m3);
    read("cross_section_m2", s.cross_section_m2);
    bodies.push_back(std::move(s));
  }
}

}  // namespace

json to_json(const RunSummary& s) {
  json j = s.figures.is_object() ? s.figures : json::object();
  for_each_field(s, [&j](const char* key, const auto& v) { put(j, key, v); });
  return j;
}

RunSummary run_summary_from_json(const json& j) {
  if (!j.is_object()) throw std::runtime_error("not a JSON object");
  RunSummary s;
  s.schema_version = 1;  // files written before the version was recorded
  for_each_field(s, [&j](const char* key, auto& v) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return;
    try {
      get(*it, key, v);
    } catch (const json::exception& e) {
      throw std::runtime_error(std::string("key '") + key + "' has the wrong type (" + e.what() + ")");
    }
  });
  if (s.schema_version > kSummarySchemaVersion)
    throw std::runtime_error("summary schema version " + std::to_string(s.schema_version) + " is newer than " +
                             std::to_string(kSummarySchemaVersion) + ", the newest this foisph reads");
  s.figures = json::object();
  for (auto it = j.begin(); it != j.end(); ++it) s.figures[it.key()] = it.value();
  for_each_field(s, [&s](const char* key, const auto&) { s.figures.erase(key); });
  return s;
}

RunSummary read_run_summary(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  try {
    return run_summary_from_json(j);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace foisph::cases
