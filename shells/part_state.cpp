#include "shells/part_state.h"

#include <stdexcept>

namespace foisph::shells {

namespace {

// How many doubles one item of each array type takes, and its copy to and from them.
template <class T>
struct Codec;
template <>
struct Codec<double> {
  static constexpr std::size_t width = 1;
  static void put(const double& v, double* d) { d[0] = v; }
  static void get(double& v, const double* d) { v = d[0]; }
};
template <>
struct Codec<std::uint8_t> {
  static constexpr std::size_t width = 1;
  static void put(const std::uint8_t& v, double* d) { d[0] = v; }
  static void get(std::uint8_t& v, const double* d) { v = static_cast<std::uint8_t>(d[0]); }
};
template <>
struct Codec<Eigen::Vector3d> {
  static constexpr std::size_t width = 3;
  static void put(const Eigen::Vector3d& v, double* d) { d[0] = v.x(), d[1] = v.y(), d[2] = v.z(); }
  static void get(Eigen::Vector3d& v, const double* d) { v = {d[0], d[1], d[2]}; }
};
template <std::size_t N>
struct Codec<std::array<double, N>> {
  static constexpr std::size_t width = N;
  static void put(const std::array<double, N>& v, double* d) { std::copy(v.begin(), v.end(), d); }
  static void get(std::array<double, N>& v, const double* d) { std::copy(d, d + N, v.begin()); }
};
template <>
struct Codec<std::array<Eigen::Vector3d, 8>> {
  static constexpr std::size_t width = 24;
  static void put(const std::array<Eigen::Vector3d, 8>& v, double* d) {
    for (std::size_t i = 0; i < 8; ++i) Codec<Eigen::Vector3d>::put(v[i], d + 3 * i);
  }
  static void get(std::array<Eigen::Vector3d, 8>& v, const double* d) {
    for (std::size_t i = 0; i < 8; ++i) Codec<Eigen::Vector3d>::get(v[i], d + 3 * i);
  }
};
/// A point's stress and failure flags; its plastic strain, damage and
/// temperature go in their own array (MetalPointFields), which only parts
/// with a metal section fill: a laminate's points never change them, and
/// they would be a third of a composite fan's restart file.
template <>
struct Codec<PointState> {
  static constexpr std::size_t width = 6;
  static void put(const PointState& p, double* d) {
    std::copy(p.s, p.s + 5, d);
    d[5] = p.flags;
  }
  static void get(PointState& p, const double* d) {
    std::copy(d, d + 5, p.s);
    p.flags = static_cast<std::uint8_t>(d[5]);
  }
};
struct MetalPointFields {
  static constexpr std::size_t width = 3;
  static void put(const PointState& p, double* d) { d[0] = p.eps_p, d[1] = p.damage, d[2] = p.T; }
  static void get(PointState& p, const double* d) { p.eps_p = d[0], p.damage = d[1], p.T = d[2]; }
};

template <>
struct Codec<ElasticPoint> {
  static constexpr std::size_t width = 23;
  static void put(const ElasticPoint& p, double* d) {
    std::copy(p.R, p.R + 8, d);
    std::copy(p.P, p.P + 8, d + 8);
    std::copy(p.lambda, p.lambda + 6, d + 16);
    d[22] = p.live ? 1.0 : 0.0;
  }
  static void get(ElasticPoint& p, const double* d) {
    std::copy(d, d + 8, p.R);
    std::copy(d + 8, d + 16, p.P);
    std::copy(d + 16, d + 22, p.lambda);
    p.live = d[22] != 0.0;
  }
};

template <class T>
std::vector<double> pack(const std::vector<T>& items) {
  std::vector<double> d(items.size() * Codec<T>::width);
  for (std::size_t i = 0; i < items.size(); ++i) Codec<T>::put(items[i], d.data() + i * Codec<T>::width);
  return d;
}

void expect_size(const std::vector<double>& d, std::size_t need, const std::string& name) {
  if (d.size() != need)
    throw std::invalid_argument("saved shell array '" + name + "' holds " + std::to_string(d.size()) +
                                " values, the part needs " + std::to_string(need));
}

template <class T>
void unpack(const std::vector<double>& d, std::vector<T>& items, const std::string& name) {
  expect_size(d, items.size() * Codec<T>::width, name);
  for (std::size_t i = 0; i < items.size(); ++i) Codec<T>::get(items[i], d.data() + i * Codec<T>::width);
}

}  // namespace

struct PartStateAccess {
  /// Calls f(name, array) for every per-node and per-element array of the state.
  template <class Model, class F>
  static void arrays(Model& m, F&& f) {
    f("x", m.x_);
    f("v", m.v_);
    f("f", m.f_);
    f("w", m.w_);
    f("moment", m.mom_);
    f("x_ref", m.x_ref_);
    f("mass", m.m_);
    f("inertia", m.inertia_);
    f("node_active", m.node_active_);
    f("element_active", m.elem_active_);
    f("erode_flag", m.erode_flag_);
    f("points", m.points_);
    f("elastic_points", m.elastic_);  // the fast path's accumulated strain (points holds the plies' stored stress)
    f("hourglass", m.hg_);
    f("strain", m.strain_);
    f("e_int", m.e_int_);
    f("e_hg", m.e_hg_);
    f("de_int", m.de_int_);
    f("de_hg", m.de_hg_);
    f("element_forces", m.fe_);
  }
  template <class Model, class F>
  static void scalars(Model& m, F&& f) {
    f(m.time_);
    f(m.rotation_t0_);
    f(m.e_int_eroded_);
    f(m.e_kin_eroded_);
    f(m.e_hg_total_);
    f(m.eroded_mass_);
    f(m.alpha_);
  }

  static bool has_metal_section(const ShellModel& m) {
    for (const auto& S : m.sections_)
      if (!S.laminate) return true;
    return false;
  }

  static void save(const ShellModel& m, const std::string& prefix, NamedArrays& out) {
    arrays(m, [&](const char* name, const auto& a) { out.emplace_back(prefix + name, pack(a)); });
    std::vector<double> metal(has_metal_section(m) ? m.points_.size() * MetalPointFields::width : 0);
    for (std::size_t i = 0; !metal.empty() && i < m.points_.size(); ++i)
      MetalPointFields::put(m.points_[i], metal.data() + i * MetalPointFields::width);
    out.emplace_back(prefix + "points_metal", std::move(metal));
    std::vector<double> s;
    scalars(m, [&](const double& v) { s.push_back(v); });
    s.push_back(m.hold_rotating_ ? 1.0 : 0.0);
    out.emplace_back(prefix + "scalars", std::move(s));
    // Erosion log: per event time, element, layer count, then (layer, modes)
    // pairs; the reasons as character codes, each ended by a 0.
    std::vector<double> events, reasons;
    for (const ErosionEvent& ev : m.erosion_log_) {
      events.insert(events.end(), {ev.time, static_cast<double>(ev.element), static_cast<double>(ev.layers.size())});
      for (const LayerFailure& l : ev.layers)
        events.insert(events.end(), {static_cast<double>(l.layer), 1.0 * l.modes});
      for (unsigned char c : ev.reason) reasons.push_back(c);
      reasons.push_back(0.0);
    }
    out.emplace_back(prefix + "erosion_events", std::move(events));
    out.emplace_back(prefix + "erosion_reasons", std::move(reasons));
  }

  static void restore(ShellModel& m, const std::string& prefix, const NamedArrays& saved) {
    arrays(m, [&](const char* name, auto& a) { unpack(find_array(saved, prefix + name), a, prefix + name); });
    const std::vector<double>& metal = find_array(saved, prefix + "points_metal");
    const std::size_t metal_size = has_metal_section(m) ? m.points_.size() * MetalPointFields::width : 0;
    expect_size(metal, metal_size, prefix + "points_metal");
    for (std::size_t i = 0; i < metal_size / MetalPointFields::width; ++i)
      MetalPointFields::get(m.points_[i], metal.data() + i * MetalPointFields::width);
    m.refresh_element_flags();
    const std::vector<double>& s = find_array(saved, prefix + "scalars");
    std::size_t k = 0, n_scalars = 1;
    scalars(m, [&](const double&) { ++n_scalars; });
    if (s.size() != n_scalars) throw std::invalid_argument("saved shell array '" + prefix + "scalars' is damaged");
    scalars(m, [&](double& v) { v = s[k++]; });
    m.hold_rotating_ = s[k] != 0.0;
    const std::vector<double>& events = find_array(saved, prefix + "erosion_events");
    const std::vector<double>& reasons = find_array(saved, prefix + "erosion_reasons");
    m.erosion_log_.clear();
    std::size_t r = 0;
    for (std::size_t i = 0; i < events.size();) {
      if (i + 3 > events.size()) throw std::invalid_argument("saved '" + prefix + "erosion_events' is damaged");
      ErosionEvent ev;
      ev.time = events[i];
      ev.element = static_cast<int>(events[i + 1]);
      const std::size_t n = static_cast<std::size_t>(events[i + 2]);
      i += 3;
      if (i + 2 * n > events.size()) throw std::invalid_argument("saved '" + prefix + "erosion_events' is damaged");
      for (std::size_t l = 0; l < n; ++l, i += 2)
        ev.layers.push_back({static_cast<int>(events[i]), static_cast<std::uint8_t>(events[i + 1])});
      for (; r < reasons.size() && reasons[r] != 0.0; ++r) ev.reason.push_back(static_cast<char>(reasons[r]));
      ++r;
      m.erosion_log_.push_back(std::move(ev));
    }
  }
};

const std::vector<double>& find_array(const NamedArrays& saved, const std::string& name) {
  for (const auto& [n, a] : saved)
    if (n == name) return a;
  throw std::invalid_argument("saved shell state has no array '" + name + "'");
}

void save_state(const ShellModel& m, const std::string& prefix, NamedArrays& out) {
  PartStateAccess::save(m, prefix, out);
}

void restore_state(ShellModel& m, const std::string& prefix, const NamedArrays& saved) {
  PartStateAccess::restore(m, prefix, saved);
}

}  // namespace foisph::shells
