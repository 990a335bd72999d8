#include "shells/shell_part_spec.h"

#include "shells/mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace foisph::shells {
namespace {

class Checker {
 public:
  explicit Checker(const std::string& part) : prefix_("shell part '" + part + "': ") {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::invalid_argument(prefix_ + field + " " + what);
  }
  void positive(const std::string& field, double v) const {
    if (!(std::isfinite(v) && v > 0.0)) fail(field, "= " + num(v) + " is out of range (must be > 0)");
  }
  void non_negative(const std::string& field, double v) const {
    if (!(std::isfinite(v) && v >= 0.0)) fail(field, "= " + num(v) + " is out of range (must be >= 0)");
  }
  void finite(const std::string& field, double v) const {
    if (!std::isfinite(v)) fail(field, "= " + num(v) + " must be a finite number");
  }
  void range(const std::string& field, double v, double lo, double hi, bool lo_open) const {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (!ok)
      fail(field,
           "= " + num(v) + " is out of range (allowed " + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + "])");
  }
  void direction(const std::string& field, const Eigen::Vector3d& v) const {
    if (!v.allFinite() || v.norm() == 0.0) fail(field, "must be a non-zero finite vector");
  }
  static std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

 private:
  std::string prefix_;
};

std::string known_names(const MaterialLibrary& lib) {
  std::string s;
  for (const auto& [name, m] : lib) {
    if (!s.empty()) s += ", ";
    s += name;
  }
  return s.empty() ? "none defined" : s;
}

void check_ply_material(const Checker& c, const std::string& f, const OrthotropicPly& p) {
  c.positive(f + ".E1", p.E1);
  c.positive(f + ".E2", p.E2);
  c.positive(f + ".G12", p.G12);
  c.positive(f + ".G23", p.G23);
  c.non_negative(f + ".G13", p.G13);
  c.positive(f + ".rho", p.rho);
  c.range(f + ".nu12", p.nu12, 0.0, 0.999 * std::sqrt(p.E1 / p.E2), false);
  for (auto [n, v] : {std::pair{".Xt", p.Xt}, {".Xc", p.Xc}, {".Yt", p.Yt}, {".Yc", p.Yc}, {".Sc", p.Sc}})
    c.positive(f + n, v);
  c.non_negative(f + ".beta", p.beta);
}

void check_metal(const Checker& c, const std::string& f, const Material& m) {
  if (const auto* e = std::get_if<ElasticLinearHardening>(&m)) {
    c.positive(f + ".E", e->E);
    c.range(f + ".nu", e->nu, 0.0, 0.499, false);
    c.positive(f + ".rho", e->rho);
    if (!(e->sigma0 > 0.0))
      c.fail(f + ".sigma0", "= " + Checker::num(e->sigma0) + " is out of range (must be > 0; inf: elastic)");
    if (!(e->Etan >= 0.0 && e->Etan < e->E))
      c.fail(f + ".Etan", "= " + Checker::num(e->Etan) + " is out of range (allowed [0, E))");
    if (!(e->eps_fail > 0.0))
      c.fail(f + ".eps_fail", "= " + Checker::num(e->eps_fail) + " is out of range (must be > 0; inf: no failure)");
  } else if (const auto* j = std::get_if<JohnsonCook>(&m)) {
    c.positive(f + ".E", j->E);
    c.range(f + ".nu", j->nu, 0.0, 0.499, false);
    c.positive(f + ".rho", j->rho);
    c.positive(f + ".A", j->A);
    c.non_negative(f + ".B", j->B);
    c.positive(f + ".n", j->n);
    c.non_negative(f + ".C", j->C);
    c.positive(f + ".m", j->m);
    c.positive(f + ".eps_dot0", j->eps_dot0);
    if (!(j->T_melt > j->T_room)) c.fail(f + ".T_melt", "must exceed T_room");
  }
}

void check_selection(const Checker& c, const std::string& f, const NodeSelection& s, const Geometry& g) {
  if (s.set.empty() && !s.box && s.ids.empty()) c.fail(f, "selects no nodes (give a set, a box or ids)");
  if (const auto* mesh = std::get_if<MeshedSurface>(&g); mesh && !s.set.empty()) {
    if (!mesh->node_sets.contains(s.set))
      c.fail(f + ".set",
             "'" + s.set + "' is not a node set of mesh " + mesh->file + " (its sets: " + node_set_names(*mesh) + ")");
  } else if (!s.set.empty()) {
    const bool plate = std::holds_alternative<RectangularPlate>(g);
    const char* allowed = plate ? "all, x_min, x_max, y_min, y_max" : "all, root, tip, leading_edge, trailing_edge";
    std::istringstream in(allowed);
    bool ok = false;
    for (std::string n; std::getline(in, n, ',');) {
      while (!n.empty() && n.front() == ' ') n.erase(0, 1);
      ok = ok || n == s.set;
    }
    if (!ok) c.fail(f + ".set", "'" + s.set + "' is not a node set of this generator (allowed: " + allowed + ")");
  }
  for (int id : s.ids)
    if (id < 0) c.fail(f + ".ids", "contains " + std::to_string(id) + " (node ids are >= 0)");
}

/// Checks one section (field prefix f) and returns its number of layers.
int check_section(const Checker& c, const std::string& f, const SectionSpec& section, const MaterialLibrary& lib) {
  int n_layers = 0;
  if (const auto* iso = std::get_if<IsotropicSection>(&section)) {
    c.positive(f + ".thickness_m", iso->thickness_m);
    if (iso->n_points < 2 || iso->n_points > 7)
      c.fail(f + ".n_points", "= " + std::to_string(iso->n_points) + " is out of range (allowed 2..7)");
    n_layers = iso->n_points;
    const auto it = lib.find(iso->material);
    if (it == lib.end())
      c.fail(f + ".material", "'" + iso->material + "' is not defined (known: " + known_names(lib) + ")");
    if (std::holds_alternative<OrthotropicPly>(it->second))
      c.fail(f + ".material", "'" + iso->material +
                                  "' is an orthotropic ply; an isotropic section needs a metal "
                                  "(elastic-linear-hardening or Johnson-Cook)");
    check_metal(c, "material '" + iso->material + "'", it->second);
  } else {
    const auto& lay = std::get<LayupSection>(section);
    if (lay.plies.empty()) c.fail(f + ".plies", "is empty (a lay-up needs at least 1 ply)");
    n_layers = static_cast<int>(lay.plies.size());
    for (std::size_t k = 0; k < lay.plies.size(); ++k) {
      const std::string fp = f + ".plies[" + std::to_string(k) + "]";
      const PlySpec& p = lay.plies[k];
      c.positive(fp + ".thickness_m", p.thickness_m);
      c.range(fp + ".angle_deg", p.angle_deg, -360.0, 360.0, false);
      const auto it = lib.find(p.material);
      if (it == lib.end())
        c.fail(fp + ".material", "'" + p.material + "' is not defined (known: " + known_names(lib) + ")");
      const auto* ply = std::get_if<OrthotropicPly>(&it->second);
      if (!ply) c.fail(fp + ".material", "'" + p.material + "' is not an orthotropic ply material");
      check_ply_material(c, "material '" + p.material + "'", *ply);
    }
  }

  return n_layers;
}

}  // namespace

std::string node_set_names(const MeshedSurface& mesh) {
  std::string names;
  for (const auto& [name, nodes] : mesh.node_sets) names += (names.empty() ? "" : ", ") + name;
  return names;
}

void validate(const ShellPartSpec& spec, const MaterialLibrary& lib) {
  const Checker c(spec.name);
  if (const auto* p = std::get_if<RectangularPlate>(&spec.geometry)) {
    c.positive("plate.length", p->length);
    c.positive("plate.width", p->width);
    c.positive("plate.element_size", p->element_size);
    c.direction("plate.e_length", p->e_length);
    c.direction("plate.e_width", p->e_width);
    if (p->e_length.normalized().cross(p->e_width.normalized()).norm() < 1e-6)
      c.fail("plate.e_width", "must not be parallel to plate.e_length");
    if (!p->origin.allFinite()) c.fail("plate.origin", "must be finite");
  } else if (const auto* mesh = std::get_if<MeshedSurface>(&spec.geometry)) {
    if (mesh->conn.empty()) c.fail("mesh", mesh->file + " has no shell elements");
    for (const Eigen::Vector3d& x : mesh->x)
      if (!x.allFinite()) c.fail("mesh", mesh->file + " has a node with a non-finite coordinate");
    const int n = static_cast<int>(mesh->x.size());
    for (const auto& e : mesh->conn)
      for (int i : e)
        if (i < 0 || i >= n) c.fail("mesh", mesh->file + ": element node " + std::to_string(i) + " is out of range");
  } else {
    const auto& b = std::get<FanBlade>(spec.geometry);
    c.non_negative("blade.r_root", b.r_root);
    if (!(std::isfinite(b.r_tip) && b.r_tip > b.r_root))
      c.fail("blade.r_tip", "= " + Checker::num(b.r_tip) +
                                " is out of range (must be > blade.r_root = " + Checker::num(b.r_root) + ")");
    c.positive("blade.chord_root", b.chord_root);
    c.positive("blade.chord_tip", b.chord_tip);
    c.range("blade.twist_root_deg", b.twist_root_deg, -180.0, 180.0, false);
    c.range("blade.twist_tip_deg", b.twist_tip_deg, -180.0, 180.0, false);
    c.positive("blade.element_size", b.element_size);
    if (b.inflow_twist) {
      c.positive("blade.inflow_twist.axial_speed", b.inflow_twist->axial_speed);
      if (!(std::isfinite(b.inflow_twist->omega) && b.inflow_twist->omega != 0.0))
        c.fail("blade.inflow_twist.omega", "must be a finite, non-zero rotor speed");
      c.range("blade.inflow_twist.incidence_deg", b.inflow_twist->incidence_deg, -30.0, 30.0, false);
    }
    if (!b.twist_correction_deg.empty() && b.element_size > 0.0 && b.r_tip > b.r_root) {
      const std::size_t rows = static_cast<std::size_t>(blade_grid(b).n_span) + 1;
      if (b.twist_correction_deg.size() != rows)
        c.fail("blade.twist_correction_deg", "has " + std::to_string(b.twist_correction_deg.size()) +
                                                 " values, expected one per spanwise node row (" +
                                                 std::to_string(rows) + ")");
      for (double d : b.twist_correction_deg)
        if (!(std::abs(d) < 90.0)) c.fail("blade.twist_correction_deg", "values must lie in (-90, 90) degrees");
    }
    c.direction("blade.e_axis", b.e_axis);
    c.direction("blade.e_radial", b.e_radial);
    if (b.e_axis.normalized().cross(b.e_radial.normalized()).norm() < 1e-6)
      c.fail("blade.e_radial", "must not be parallel to blade.e_axis");
  }

  if (spec.formulation.kind == ElementFormulation::reduced_bt)
    c.range("formulation.hourglass_coefficient", spec.formulation.hourglass_coefficient, 0.0, 0.5, true);

  const int n_layers = check_section(c, "section", spec.section, lib);
  if (spec.leading_edge) {
    if (const auto* mesh = std::get_if<MeshedSurface>(&spec.geometry)) {
      if (!mesh->element_sets.contains(spec.leading_edge->element_group))
        c.fail("leading_edge.element_group",
               "'" + spec.leading_edge->element_group + "' is not a physical surface group of " + mesh->file);
    } else if (const auto* b = std::get_if<FanBlade>(&spec.geometry)) {
      c.range("leading_edge.width", spec.leading_edge->width, 0.0, std::max(b->chord_root, b->chord_tip), true);
    } else {
      c.fail("leading_edge", "is for fan blades and meshed parts only (this part is a plate)");
    }
    check_section(c, "leading_edge.section", spec.leading_edge->section, lib);
    c.non_negative("leading_edge.strain_limit", spec.leading_edge->strain_limit);
  }

  for (std::size_t k = 0; k < spec.fixed.size(); ++k)
    check_selection(c, "fixed[" + std::to_string(k) + "].nodes", spec.fixed[k].nodes, spec.geometry);
  for (std::size_t k = 0; k < spec.prescribed.size(); ++k) {
    const std::string f = "prescribed[" + std::to_string(k) + "]";
    check_selection(c, f + ".nodes", spec.prescribed[k].nodes, spec.geometry);
    if (!spec.prescribed[k].velocity.allFinite()) c.fail(f + ".velocity", "must be finite");
    c.non_negative(f + ".ramp_time", spec.prescribed[k].ramp_time);
  }
  if (spec.rotation) {
    check_selection(c, "rotation.nodes", spec.rotation->nodes, spec.geometry);
    c.direction("rotation.axis", spec.rotation->axis);
    c.finite("rotation.omega", spec.rotation->omega);
    if (!spec.rotation->axis_point.allFinite()) c.fail("rotation.axis_point", "must be finite");
  }
  if (spec.erosion.failed_layers < 0 || spec.erosion.failed_layers > n_layers)
    c.fail("erosion.failed_layers", "= " + std::to_string(spec.erosion.failed_layers) +
                                        " is out of range (allowed 0..." + std::to_string(n_layers) +
                                        ", 0 = all layers)");
  c.non_negative("erosion.strain_limit", spec.erosion.strain_limit);
  if (!(spec.erosion.time_step_ratio >= 0.0 && spec.erosion.time_step_ratio < 1.0))
    c.fail("erosion.time_step_ratio",
           "= " + std::to_string(spec.erosion.time_step_ratio) + " is out of range (allowed [0, 1), 0 = off)");
  c.non_negative("mass_damping", spec.mass_damping);
}

std::optional<RotorFrame> rotor_frame(const ShellPartSpec& spec) {
  if (!spec.rotation || spec.rotation->omega == 0.0) return std::nullopt;
  RotorFrame f;
  f.omega = spec.rotation->omega;
  if (const auto* blade = std::get_if<FanBlade>(&spec.geometry)) {
    f.hub_centre = blade->hub_centre;
    f.axis = blade->e_axis.normalized();
    f.radial = blade->e_radial.normalized();
    f.r_tip = blade->r_tip;
    return f;
  }
  f.hub_centre = spec.rotation->axis_point;
  f.axis = spec.rotation->axis.normalized();
  const std::vector<Eigen::Vector3d> x = generate_mesh(spec.geometry).x;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : x) {
    const Eigen::Vector3d d = p - f.hub_centre;
    f.r_tip = std::max(f.r_tip, (d - d.dot(f.axis) * f.axis).norm());
    centroid += p;
  }
  centroid /= static_cast<double>(std::max<std::size_t>(x.size(), 1));
  const Eigen::Vector3d d = centroid - f.hub_centre;
  const Eigen::Vector3d radial = d - d.dot(f.axis) * f.axis;
  if (radial.norm() < 1e-9 * std::max(f.r_tip, 1e-30))
    throw std::invalid_argument("a turning part's nodes must lie off its axis (their centroid is on it)");
  f.radial = radial.normalized();
  return f;
}

}  // namespace foisph::shells
