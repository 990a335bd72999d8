#include "shells/mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace foisph::shells {
namespace {

int divisions(double extent, double h) { return std::max(1, static_cast<int>(std::ceil(extent / h - 1e-9))); }

/// Grid of (n1 + 1) x (n2 + 1) nodes, i along direction 1, j along 2.
template <class Position>
QuadMesh grid(int n1, int n2, Position pos, const char* s1min, const char* s1max, const char* s2min,
              const char* s2max) {
  QuadMesh m;
  auto id = [&](int i, int j) { return j * (n1 + 1) + i; };
  for (int j = 0; j <= n2; ++j)
    for (int i = 0; i <= n1; ++i) m.x.push_back(pos(static_cast<double>(i) / n1, static_cast<double>(j) / n2));
  for (int j = 0; j < n2; ++j)
    for (int i = 0; i < n1; ++i) {
      m.conn.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      m.element_uv.push_back({(i + 0.5) / n1, (j + 0.5) / n2});
    }
  auto& all = m.node_sets["all"];
  for (int k = 0; k < static_cast<int>(m.x.size()); ++k) all.push_back(k);
  for (int j = 0; j <= n2; ++j) {
    m.node_sets[s1min].push_back(id(0, j));
    m.node_sets[s1max].push_back(id(n1, j));
  }
  for (int i = 0; i <= n1; ++i) {
    m.node_sets[s2min].push_back(id(i, 0));
    m.node_sets[s2max].push_back(id(i, n2));
  }
  return m;
}

}  // namespace

std::vector<int> leading_edge_elements(const ShellPartSpec& spec, const QuadMesh& mesh) {
  std::vector<int> strip;
  if (!spec.leading_edge) return strip;
  if (std::holds_alternative<MeshedSurface>(spec.geometry)) {
    strip = mesh.element_sets.at(spec.leading_edge->element_group);
    std::sort(strip.begin(), strip.end());
    return strip;
  }
  const auto& b = std::get<FanBlade>(spec.geometry);
  for (int e = 0; e < static_cast<int>(mesh.conn.size()); ++e) {
    const auto [u, v] = mesh.element_uv[e];
    const double chord = b.chord_root + v * (b.chord_tip - b.chord_root);
    if (u * chord < spec.leading_edge->width) strip.push_back(e);
  }
  return strip;
}

QuadMesh generate_mesh(const Geometry& geometry) {
  if (const auto* p = std::get_if<RectangularPlate>(&geometry)) {
    const Eigen::Vector3d a = p->e_length.normalized();
    const Eigen::Vector3d b = (p->e_width - p->e_width.dot(a) * a).normalized();
    const int n1 = divisions(p->length, p->element_size), n2 = divisions(p->width, p->element_size);
    return grid(
        n1, n2, [&](double u, double v) -> Eigen::Vector3d { return p->origin + u * p->length * a + v * p->width * b; },
        "x_min", "x_max", "y_min", "y_max");
  }
  if (const auto* read = std::get_if<MeshedSurface>(&geometry))
    return QuadMesh{.x = read->x,
                    .conn = read->conn,
                    .node_sets = read->node_sets,
                    .element_sets = read->element_sets,
                    .element_uv = {}};
  const auto& bl = std::get<FanBlade>(geometry);
  const Eigen::Vector3d ea = bl.e_axis.normalized();
  const Eigen::Vector3d er = (bl.e_radial - bl.e_radial.dot(ea) * ea).normalized();
  const Eigen::Vector3d et = ea.cross(er);
  const double span = bl.r_tip - bl.r_root;
  const auto [n1, n2] = blade_grid(bl);
  const int rows = n2;  // a structured binding cannot be captured by the lambda before C++20 (clang 14)
  const double deg = std::numbers::pi / 180.0;
  return grid(
      n1, n2,
      [&](double u, double v) -> Eigen::Vector3d {
        const double r = bl.r_root + v * span;
        const double chord = bl.chord_root + v * (bl.chord_tip - bl.chord_root);
        double phi = blade_design_twist_deg(bl, v);
        if (!bl.twist_correction_deg.empty())
          phi += bl.twist_correction_deg[static_cast<std::size_t>(std::lround(v * rows))];
        return bl.hub_centre + r * er + (u - 0.5) * chord * (std::cos(deg * phi) * ea + std::sin(deg * phi) * et);
      },
      "leading_edge", "trailing_edge", "root", "tip");
}

BladeGrid blade_grid(const FanBlade& blade) {
  return {divisions(std::max(blade.chord_root, blade.chord_tip), blade.element_size),
          divisions(blade.r_tip - blade.r_root, blade.element_size)};
}

double blade_design_twist_deg(const FanBlade& blade, double v) {
  if (!blade.inflow_twist) return blade.twist_root_deg + v * (blade.twist_tip_deg - blade.twist_root_deg);
  const InflowTwistRule& rule = *blade.inflow_twist;
  const double r = blade.r_root + v * (blade.r_tip - blade.r_root);
  const double inflow_deg = std::atan(std::abs(rule.omega) * r / rule.axial_speed) * 180.0 / std::numbers::pi;
  return (rule.omega < 0.0 ? 1.0 : -1.0) * (inflow_deg - rule.incidence_deg);
}

std::vector<double> blade_design_twist_deg(const FanBlade& blade) {
  const int n_span = blade_grid(blade).n_span;
  std::vector<double> twist(static_cast<std::size_t>(n_span + 1));
  for (int j = 0; j <= n_span; ++j)
    twist[static_cast<std::size_t>(j)] =
        blade.inflow_twist ? blade_design_twist_deg(blade, static_cast<double>(j) / n_span)
                           : blade.twist_root_deg + (blade.twist_tip_deg - blade.twist_root_deg) * j / n_span;
  return twist;
}

std::vector<double> blade_row_twist_deg(const FanBlade& blade, std::span<const Eigen::Vector3d> x) {
  const Eigen::Vector3d ea = blade.e_axis.normalized();
  const auto [n1, n2] = blade_grid(blade);
  std::vector<double> twist(static_cast<std::size_t>(n2 + 1));
  for (int j = 0; j <= n2; ++j) {
    const Eigen::Vector3d& le = x[static_cast<std::size_t>(j * (n1 + 1))];
    const Eigen::Vector3d& te = x[static_cast<std::size_t>(j * (n1 + 1) + n1)];
    Eigen::Vector3d radial = 0.5 * (le + te) - blade.hub_centre;
    radial = (radial - radial.dot(ea) * ea).normalized();
    const Eigen::Vector3d chord = te - le;
    twist[static_cast<std::size_t>(j)] =
        std::atan2(chord.dot(ea.cross(radial)), chord.dot(ea)) * 180.0 / std::numbers::pi;
  }
  return twist;
}

}  // namespace foisph::shells
