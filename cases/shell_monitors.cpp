#include "cases/shell_monitors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace foisph::cases {

namespace {

using Eigen::Vector3d;

std::vector<int> union_of_sets(const shells::ShellModel& m, const std::vector<std::string>& sets) {
  std::vector<std::uint8_t> in(static_cast<std::size_t>(m.n_nodes()), 0);
  for (const std::string& s : sets)
    for (int n : m.node_set(s)) in[static_cast<std::size_t>(n)] = 1;
  std::vector<int> nodes;
  for (int n = 0; n < m.n_nodes(); ++n)
    if (in[static_cast<std::size_t>(n)]) nodes.push_back(n);
  return nodes;
}

/// Unit vector from the axis to x, perpendicular to it.
Vector3d from_axis(const Vector3d& x, const Vector3d& point, const Vector3d& axis) {
  const Vector3d d = x - point;
  return (d - d.dot(axis) * axis).normalized();
}

constexpr std::uint8_t kModes[] = {shells::fibre_tension, shells::fibre_compression, shells::matrix_tension,
                                   shells::matrix_compression, shells::point_failed};
constexpr const char* kModeNames[] = {"FT", "FC", "MT", "MC", "F"};

}  // namespace

ShellMonitors::ShellMonitors(const std::vector<shells::ScenePart>& specs,
                             const std::vector<shells::ShellModel>& parts) {
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const shells::ShellPartSpec& spec = specs[k].part;
    const shells::ShellModel& m = parts[k];
    const std::string& name = spec.name;
    Part p;
    std::vector<std::string> clamp_sets, driven_sets;
    for (const shells::FixedBoundary& f : spec.fixed) clamp_sets.push_back(f.nodes.set);
    for (const shells::PrescribedVelocityBoundary& b : spec.prescribed) driven_sets.push_back(b.nodes.set);
    p.clamp = union_of_sets(m, clamp_sets);
    p.driven = union_of_sets(m, driven_sets);
    if (!p.clamp.empty())
      for (const char* c : {"x", "y", "z"}) names_.push_back("clamp_force_" + name + "_" + c + "_N");
    if (!p.driven.empty()) {
      const Vector3d v = spec.prescribed.front().velocity;
      p.direction = v.norm() > 0.0 ? Vector3d(v.normalized()) : Vector3d::UnitX();
      for (int n : p.driven) p.driven_start += m.positions()[n];
      p.driven_start /= static_cast<double>(p.driven.size());
      names_.push_back("prescribed_displacement_" + name + "_m");
      names_.push_back("prescribed_force_" + name + "_N");
    }
    if (const std::optional<shells::RotorFrame> rotor = shells::rotor_frame(spec)) {
      p.spinning = true;
      p.hub_centre = rotor->hub_centre;
      p.axis = rotor->axis;
      p.radial = rotor->radial;
      p.omega = rotor->omega;
      p.r_tip = rotor->r_tip;
      const auto* mesh = std::get_if<shells::MeshedSurface>(&spec.geometry);
      p.tip = !mesh || mesh->node_sets.contains("tip");
      names_.push_back("hub_force_" + name + "_N");
      if (p.tip) names_.push_back("tip_radial_displacement_" + name + "_m");
    }
    parts_.push_back(std::move(p));
  }
}

void ShellMonitors::values(const std::vector<shells::ShellModel>& parts, std::vector<double>& out) const {
  out.clear();
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Part& p = parts_[k];
    const shells::ShellModel& m = parts[k];
    const auto x = m.positions();
    const auto f = m.forces();
    if (!p.clamp.empty()) {
      // The part's internal force on its held nodes: what it puts on the clamp.
      Vector3d F = Vector3d::Zero();
      for (int n : p.clamp) F += f[n];
      out.insert(out.end(), {F.x(), F.y(), F.z()});
    }
    if (!p.driven.empty()) {
      Vector3d mean = Vector3d::Zero();
      double F = 0.0;
      for (int n : p.driven) {
        mean += x[n];
        F -= f[n].dot(p.direction);  // what the drive applies against the part's internal force
      }
      mean /= static_cast<double>(p.driven.size());
      out.push_back((mean - p.driven_start).dot(p.direction));
      out.push_back(F);
    }
    if (p.spinning) {
      // The blade's pull on its hub nodes along the radius (docs/cases.md C4,
      // the root force of Eq. 5), and its tip along the turning stacking line.
      double hub = 0.0;
      for (int n : m.node_set("root")) hub += f[n].dot(from_axis(x[n], p.hub_centre, p.axis));
      out.push_back(hub);
      if (p.tip) {
        const Vector3d e_r = Eigen::AngleAxisd(p.omega * m.time(), p.axis) * p.radial;
        double tip = 0.0;
        const std::vector<int>& tip_nodes = m.node_set("tip");
        for (int n : tip_nodes) tip += (x[n] - p.hub_centre).dot(e_r);
        out.push_back(tip / static_cast<double>(tip_nodes.size()) - p.r_tip);
      }
    }
  }
}

void ShellMonitors::end_step(const std::vector<shells::ShellModel>& parts, std::uint64_t step, double time) {
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    FirstFailure& first = parts_[k].first;
    if (first.found) continue;
    const shells::ShellModel& m = parts[k];
    const int e = m.first_failed_element();
    if (e < 0) continue;
    for (int l = 0; l < m.n_layers(m.element_section(e)); ++l)
      if (const std::uint8_t modes = m.layer_failure(e, l)) {
        first = {true, step, time, e, l, modes};
        break;
      }
  }
}

void ShellMonitors::summarise(nlohmann::json& parts_json, const std::vector<shells::ShellModel>& parts) const {
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const Part& p = parts_[k];
    const shells::ShellModel& m = parts[k];
    nlohmann::json& j = parts_json[k];
    // Layers (plies, or metal points) failed by mode, over live and eroded elements.
    nlohmann::json failed = nlohmann::json::object();
    for (std::size_t b = 0; b < std::size(kModes); ++b) {
      std::size_t count = 0;
      for (int e = 0; e < m.n_elements(); ++e)
        for (int l = 0; l < m.n_layers(m.element_section(e)); ++l)
          if (m.layer_failure(e, l) & kModes[b]) ++count;
      failed[kModeNames[b]] = count;
    }
    j["failed_layers"] = failed;
    if (p.first.found)
      j["first_layer_failure"] = {{"time_s", p.first.time},
                                  {"step", p.first.step},
                                  {"element", p.first.element},
                                  {"layer", p.first.layer},
                                  {"modes", shells::mode_names(p.first.modes)}};
    if (!m.erosion_log().empty()) {
      const shells::ErosionEvent& ev = m.erosion_log().front();
      nlohmann::json layers = nlohmann::json::array();
      for (const shells::LayerFailure& l : ev.layers)
        layers.push_back({{"layer", l.layer}, {"modes", shells::mode_names(l.modes)}});
      j["first_erosion"] = {{"time_s", ev.time}, {"element", ev.element}, {"reason", ev.reason}, {"layers", layers}};
    }
    if (p.spinning) {
      // How closely the blade turns with its hub: v_t = Omega r along the span.
      const auto x = m.positions();
      const auto v = m.velocities();
      double worst = 0.0;
      for (int n = 0; n < m.n_nodes(); ++n) {
        if (!m.node_active(n)) continue;
        const Vector3d d = x[n] - p.hub_centre;
        const Vector3d r = d - d.dot(p.axis) * p.axis;
        const double vt = v[n].dot(p.axis.cross(r).normalized());
        worst = std::max(worst, std::abs(vt / (p.omega * r.norm()) - 1.0));
      }
      if (p.tip) {
        double tip_vt = 0.0;
        const std::vector<int>& tip = m.node_set("tip");
        for (int n : tip) tip_vt += v[n].dot(p.axis.cross(from_axis(x[n], p.hub_centre, p.axis)));
        j["tip_tangential_velocity_m_s"] = tip_vt / static_cast<double>(tip.size());
      }
      j["tangential_velocity_error"] = worst;
    }
  }
}

std::vector<double> ShellMonitors::state() const {
  std::vector<double> s;
  for (const Part& p : parts_)
    s.insert(s.end(), {p.first.found ? 1.0 : 0.0, static_cast<double>(p.first.step), p.first.time,
                       static_cast<double>(p.first.element), static_cast<double>(p.first.layer),
                       static_cast<double>(p.first.modes)});
  return s;
}

void ShellMonitors::restore(const std::vector<double>& s) {
  if (s.size() != 6 * parts_.size())
    throw std::invalid_argument("the saved shell monitors are for " + std::to_string(s.size() / 6) +
                                " parts, the scene has " + std::to_string(parts_.size()));
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const double* v = &s[6 * k];
    parts_[k].first = {v[0] != 0.0,
                       static_cast<std::uint64_t>(v[1]),
                       v[2],
                       static_cast<int>(v[3]),
                       static_cast<int>(v[4]),
                       static_cast<std::uint8_t>(v[5])};
  }
}

}  // namespace foisph::cases
