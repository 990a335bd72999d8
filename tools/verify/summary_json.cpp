#include "tools/verify/summary_json.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace foisph::verify {
namespace {

double number_or_zero(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

}  // namespace

RunSummary read_summary(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw std::runtime_error(path.string() + ": not a JSON object");
  RunSummary s;
  if (auto it = j.find("scene"); it != j.end() && it->is_string()) s.scene = it->get<std::string>();
  if (auto it = j.find("status"); it != j.end() && it->is_string()) s.status = it->get<std::string>();
  s.particles = number_or_zero(j, "particles");
  s.steps = number_or_zero(j, "steps");
  s.wall_s = number_or_zero(j, "wall_s");
  s.ns_per_particle_step = number_or_zero(j, "ns_per_particle_step");
  s.sim_time_s = number_or_zero(j, "sim_time_s");
  s.mass_kg = number_or_zero(j, "mass_kg");
  s.impulse_Ns = number_or_zero(j, "impulse_Ns");
  s.peak_force_N = number_or_zero(j, "peak_force_N");
  if (auto it = j.find("peak_force_filtered_N"); it != j.end() && it->is_number())
    s.peak_force_filtered_N = it->get<double>();
  return s;
}

bool summary_is_ok(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return read_summary(path).status == "ok";
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace foisph::verify
