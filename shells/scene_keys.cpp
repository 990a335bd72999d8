#include "shells/scene_keys.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>

#include <Eigen/Geometry>

#include "shells/gmsh/cad.h"
#include "shells/gmsh/msh_file.h"

namespace foisph::shells {

namespace {

using schema::format_number;
using schema::ParameterReader;
using schema::ParameterSchema;
using schema::Range;
using schema::Vec3;
using D = schema::Dimension;

Eigen::Vector3d to_eigen(const Vec3& a) { return {a[0], a[1], a[2]}; }
Vec3 to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

const std::vector<std::string> kShellMaterials{"Al-6061-T6", "Ti-6Al-4V", "graphite-epoxy-C3", "IM7/8551-7"};
const std::vector<std::string> kPlyMaterials{"graphite-epoxy-C3", "IM7/8551-7"};
const char* const kLeadingEdgeMaterial = "Ti-6Al-4V";  // a titanium sheath, as on composite fan blades

const char* formulation_name(ElementFormulation f) {
  return f == ElementFormulation::full_2x2 ? "full_2x2" : "reduced_bt";
}
const char* hourglass_name(HourglassControl h) { return h == HourglassControl::stiffness ? "stiffness" : "viscous"; }

}  // namespace

const ParameterSchema& run_schema() {
  static const ParameterSchema s = [] {
    const ShellRunSettings d;
    ParameterSchema p("[run] (shells)");
    p.real("shell_dt_factor", D::dimensionless, d.shell_dt_factor, Range::open_closed(0, 1),
           "TSSFAC: dt <= factor * shells' stable step (docs/physics.md §2, Eq. 55-56)");
    return p;
  }();
  return s;
}

ShellRunSettings read_run_settings(const ParameterReader& r) { return {.shell_dt_factor = r.real("shell_dt_factor")}; }

const ParameterSchema& shell_schema() {
  static const ParameterSchema s = [] {
    const RectangularPlate plate;
    const FanBlade blade;
    const PreloadRequest preload;
    const IsotropicSection metal;
    const LeadingEdgeStrip strip;
    const FormulationSpec formulation;
    const ErosionSpec erosion;
    ParameterSchema p("[[shell]]");
    p.required_string("name", {}, "shell part name, referenced by [[contact]] master")
        .string("generator", "plate", {"plate", "blade"}, "mesh generator (not with mesh)")
        .optional_string("mesh", {},
                         "Gmsh MSH 4.1 file (ASCII or binary) of the part, relative to the scene file, instead of a "
                         "generator; a triangle is split into three quads, named physical groups become node sets. A "
                         "CAD file (.step, .stp, .iges, .igs, .brep) is meshed by the gmsh command at element_size "
                         "(quads, its unit converted to m)")
        .optional_string("mesh_units", {"m", "mm"},
                         "unit of the mesh file's coordinates (required with a .msh mesh; a CAD file states its own)")
        .optional_string("mesh_group", {},
                         "mesh: the physical surface group that forms this part (default: every "
                         "triangle and quadrangle of the file)")
        .optional_real("element_size", D::length, Range::open_closed(0, 1),
                       "target element edge length (required with a generator and with a CAD file in mesh)")
        .real("length", D::length, plate.length, Range::non_negative(), "plate: edge along e_length")
        .real("width", D::length, plate.width, Range::non_negative(), "plate: edge along e_width")
        .vector3("origin", D::length, to_array(plate.origin), "plate: corner of the plate")
        .vector3("e_length", D::dimensionless, to_array(plate.e_length),
                 "plate: direction of the length edge (ply angle 0)")
        .vector3("e_width", D::dimensionless, to_array(plate.e_width), "plate: direction of the width edge")
        .real("r_root", D::length, blade.r_root, Range::non_negative(), "blade: root radius")
        .real("r_tip", D::length, blade.r_tip, Range::non_negative(), "blade: tip radius")
        .real("chord_root", D::length, blade.chord_root, Range::non_negative(), "blade: chord at the root")
        .real("chord_tip", D::length, blade.chord_tip, Range::non_negative(), "blade: chord at the tip")
        .real("twist_root", D::dimensionless, blade.twist_root_deg, Range::closed(-90, 90),
              "blade: twist at the root, degrees")
        .real("twist_tip", D::dimensionless, blade.twist_tip_deg, Range::closed(-90, 90),
              "blade: twist at the tip, degrees")
        .string("twist_rule", "linear", {"linear", "inflow"},
                "blade: linear twist twist_root -> twist_tip, or the inflow rule phi(r) = -(atan(omega r / "
                "design_axial_speed) - incidence) (shells/shell_part_spec.h, docs/fan)")
        .real("design_axial_speed", D::speed, 0.0, Range::non_negative(),
              "blade, twist_rule = \"inflow\": axial inflow speed at the fan face at the design point")
        .real("incidence", D::dimensionless, 0.0, Range::closed(-30, 30),
              "blade, twist_rule = \"inflow\": design incidence, degrees (flow onto the pressure face)")
        .string("twist_shape", "manufactured", {"manufactured", "running"},
                "blade: what twist_root/twist_tip describe: the mesh as built, or the blade turning at omega "
                "after its preload (the manufactured twist is then found by repeated relaxations)")
        .vector3("hub_centre", D::length, to_array(blade.hub_centre), "blade: hub centre on the rotation axis")
        .vector3("axis", D::dimensionless, to_array(blade.e_axis), "blade: rotation axis")
        .vector3("radial", D::dimensionless, to_array(blade.e_radial), "blade: stacking line direction")
        .real("omega", D::dimensionless, RigidRotationBoundary{}.omega, Range::any(),
              "blade: hub speed, rad/s (root nodes on the rotating hub)")
        .boolean("preload", preload.enabled,
                 "blade with omega != 0: start from the centrifugal preload (dynamic relaxation, docs/physics.md §6); "
                 "false: start in rigid rotation, unstressed")
        .real("preload_damping", D::dimensionless, preload.relaxation.mass_damping, Range::non_negative(),
              "blade: mass damping alpha (1/s) of the preload relaxation; 0 = kinetic damping. About twice the "
              "blade's first bending frequency (rad/s) relaxes it in a few of its periods")
        .real("preload_tolerance", D::dimensionless, preload.relaxation.tolerance, Range::open(0, 1),
              "blade: the relaxation stops when the kinetic energy falls below this fraction of its peak")
        .string("preload_file", preload.file, {},
                "blade: HDF5 file of the preload state, relative to the scene file: used when it was made for this "
                "[[shell]] table, else written after the relaxation (other impact points skip the relaxation)")
        .integer("count", 1, Range::closed(1, 360),
                 "blade: number of blades at equal angles about the axis, parts <name>_1 .. <name>_N")
        .required_string("material", kShellMaterials, "material of the section or of every ply")
        .real("thickness", D::length, metal.thickness_m, Range::non_negative(), "metal section thickness")
        .integer("thickness_points", metal.n_points, Range::closed(2, 9), "metal: Gauss-Lobatto points")
        .custom("layup", schema::Presence::optional,
                "ply angles in degrees from the bottom surface, e.g. [0, 90, 90, 0]")
        .real("ply_thickness", D::length, PlySpec{}.thickness_m, Range::non_negative(),
              "laminate: thickness of each ply")
        .real("leading_edge_width", D::length, strip.width, Range::non_negative(),
              "blade: width along the chord of a metal leading-edge strip (a sheath), 0 = none")
        .string("leading_edge_material", kLeadingEdgeMaterial, {"Al-6061-T6", "Ti-6Al-4V"},
                "blade: metal of the leading-edge strip")
        .real("leading_edge_thickness", D::length, metal.thickness_m, Range::non_negative(),
              "blade: thickness of the leading-edge strip")
        .integer("leading_edge_thickness_points", metal.n_points, Range::closed(2, 7),
                 "blade: Gauss-Lobatto points through the leading-edge strip")
        .real("leading_edge_strain_limit", D::dimensionless, strip.strain_limit, Range::non_negative(),
              "blade: erode a leading-edge element at this effective surface strain (0 = off; the metal's own "
              "failure strain still applies)")
        .string("leading_edge_group", "", {},
                "mesh: physical surface group of the file whose elements are the metal leading-edge strip (with "
                "the leading_edge_material, _thickness, _thickness_points and _strain_limit keys); \"\" = none")
        .string("formulation", formulation_name(formulation.kind), {"reduced_bt", "full_2x2"},
                "element formulation (docs/physics.md §6)")
        .string("hourglass", hourglass_name(formulation.hourglass), {"viscous", "stiffness"},
                "hourglass control of reduced_bt")
        .real("hourglass_coefficient", D::dimensionless, formulation.hourglass_coefficient, Range::open_closed(0, 0.5),
              "hourglass coefficient")
        .string_list("clamp", {}, {},
                     "node sets fixed in all six dofs: plate all, x_min, x_max, y_min, y_max; blade all, root, tip, "
                     "leading_edge, trailing_edge; mesh all or a physical group of the file")
        .string("prescribed_nodes", "",
                {"", "all", "x_min", "x_max", "y_min", "y_max", "root", "tip", "leading_edge", "trailing_edge"},
                "node set driven at prescribed_velocity (its rotations held at 0): a displacement-driven load, "
                "e.g. the pulled end of a coupon; \"\" = none")
        .vector3("prescribed_velocity", D::speed, to_array(PrescribedVelocityBoundary{}.velocity),
                 "velocity of the prescribed_nodes, m/s; the displacement is its integral over the ramp")
        .real("prescribed_ramp_time", D::time, PrescribedVelocityBoundary{}.ramp_time, Range::non_negative(),
              "the prescribed velocity rises from 0 by a half cosine over this time (0 = at once), so that a "
              "quasi-static pull starts without a stress wave")
        .integer("erosion_failed_layers", erosion.failed_layers, Range::closed(0, 1000),
                 "erode an element when this many layers failed (0 = all)")
        .real("erosion_strain_limit", D::dimensionless, erosion.strain_limit, Range::non_negative(),
              "erode at this effective surface strain (0 = off)")
        .real("erosion_time_step_ratio", D::dimensionless, erosion.time_step_ratio, Range::closed_open(0, 1),
              "erode an element whose stable step (Eq. 55) falls below this fraction of its initial one (0 = off)")
        .real("mass_damping", D::dimensionless, ShellPartSpec{}.mass_damping, Range::non_negative(),
              "mass damping alpha, 1/s")
        .boolean("elastic_fast_path", ShellPartSpec{}.elastic_fast_path,
                 "laminate points whose plies are intact and provably cannot fail in a step take their "
                 "resultants from the section stiffness instead of updating every ply (shells/elastic_point.h); "
                 "the results are those of the ply update up to rounding");
    return p;
  }();
  return s;
}

namespace {

/// The blade of a [[shell]] with count = N turned about its axis to each of
/// N equal angles: parts <name>_1 (the table's own radial) .. <name>_N.
std::vector<ScenePart> blade_row(const ScenePart& s, int count) {
  if (count == 1) return {s};
  if (std::holds_alternative<MeshedSurface>(s.part.geometry)) {
    // A meshed part has no radial of its own: its nodes turn about the hub axis.
    const RigidRotationBoundary& hub = *s.part.rotation;
    std::vector<ScenePart> row;
    for (int k = 0; k < count; ++k) {
      ScenePart b = s;
      b.group = s.part.name;
      b.part.name = s.part.name + "_" + std::to_string(k + 1);
      b.row_angle = 2.0 * std::numbers::pi * k / count;
      if (k == 0) {  // the file's own part, its nodes as read
        row.push_back(std::move(b));
        continue;
      }
      const Eigen::Matrix3d turn = Eigen::AngleAxisd(b.row_angle, hub.axis.normalized()).toRotationMatrix();
      for (Eigen::Vector3d& x : std::get<MeshedSurface>(b.part.geometry).x)
        x = hub.axis_point + turn * (x - hub.axis_point);
      row.push_back(std::move(b));
    }
    return row;
  }
  const FanBlade& blade = std::get<FanBlade>(s.part.geometry);
  const Eigen::Vector3d& a = blade.e_axis;  // unit, perpendicular to the unit radial
  const Eigen::Vector3d& r = blade.e_radial;
  const Eigen::Vector3d t{a[1] * r[2] - a[2] * r[1], a[2] * r[0] - a[0] * r[2], a[0] * r[1] - a[1] * r[0]};
  std::vector<ScenePart> row;
  for (int k = 0; k < count; ++k) {
    ScenePart b = s;
    b.group = s.part.name;
    b.part.name = s.part.name + "_" + std::to_string(k + 1);
    const double angle = 2.0 * std::numbers::pi * k / count;
    Eigen::Vector3d& radial = std::get<FanBlade>(b.part.geometry).e_radial;
    for (int i = 0; i < 3; ++i) radial[i] = std::cos(angle) * r[i] + std::sin(angle) * t[i];
    row.push_back(std::move(b));
  }
  return row;
}

double dot(const Vec3& a, const Vec3& b) {
  double d = 0.0;
  for (int k = 0; k < 3; ++k) d += a[k] * b[k];
  return d;
}

/// The plate keys of a [[shell]] table.
RectangularPlate read_plate(const ParameterReader& r, double element_size) {
  RectangularPlate p;
  p.element_size = element_size;
  p.length = r.real("length");
  p.width = r.real("width");
  if (!(p.length > 0.0)) r.fail_value("length", "must be > 0 m for a plate");
  if (!(p.width > 0.0)) r.fail_value("width", "must be > 0 m for a plate");
  p.origin = to_eigen(r.vector3("origin"));
  const Vec3 e_length = schema::unit_vector(r, "e_length");
  const Vec3 e_width = schema::unit_vector(r, "e_width");
  if (std::abs(dot(e_length, e_width)) > 1e-9) r.fail_value("e_width", "must be perpendicular to e_length");
  p.e_length = to_eigen(e_length);
  p.e_width = to_eigen(e_width);
  if (element_size > std::min(p.length, p.width))
    r.fail_value("element_size",
                 "must not exceed the plate's smaller edge (" + format_number(std::min(p.length, p.width)) + " m)");
  return p;
}

/// The part read from the [[shell]]'s mesh file (mesh, mesh_units, mesh_group
/// keys), or meshed from its CAD file at element_size.
MeshedSurface read_mesh(const ParameterReader& r, const schema::SceneSource& src) {
  const std::filesystem::path file = std::filesystem::path(src.file).parent_path() / r.string("mesh");
  const bool cad = gmsh::is_cad_file(file.string());
  gmsh::MshReadOptions options;
  if (r.has("mesh_group")) options.surface_group = r.string("mesh_group");
  if (cad) {
    if (r.has("mesh_units"))
      r.fail_at("mesh_units", "a CAD file states its own unit (Gmsh converts it to m): leave out 'mesh_units'");
    if (!r.has("element_size")) r.fail_table("key 'element_size' is required with a CAD file in 'mesh'");
  } else {
    if (!r.has("mesh_units")) r.fail_table("key 'mesh_units' (\"m\" or \"mm\") is required with 'mesh'");
    options.metres_per_unit = r.string("mesh_units") == "mm" ? 1e-3 : 1.0;
  }
  try {
    if (cad) return gmsh::mesh_cad(file.lexically_normal().string(), r.real("element_size"), options);
    return gmsh::read_msh(file.lexically_normal().string(), options);
  } catch (const gmsh::MshError& e) {
    r.fail_value("mesh", e.what());
  }
}

/// The strip's metal keys (leading_edge_material, _thickness,
/// _thickness_points, _strain_limit); `chosen` names the key that made the
/// strip (leading_edge_width or leading_edge_group), "" when there is none.
std::optional<LeadingEdgeStrip> read_strip_metal(const ParameterReader& r, const char* chosen) {
  constexpr const char* kMetalKeys[] = {"leading_edge_material", "leading_edge_thickness",
                                        "leading_edge_thickness_points", "leading_edge_strain_limit"};
  if (*chosen == '\0') {
    for (const char* k : kMetalKeys)
      if (r.has(k))
        r.fail_at(k, "key '" + std::string(k) +
                         "' needs leading_edge_width > 0 (a generated blade) or "
                         "leading_edge_group (a part read from a mesh)");
    return std::nullopt;
  }
  IsotropicSection metal;
  metal.material = r.string("leading_edge_material");
  metal.thickness_m = r.real("leading_edge_thickness");
  metal.n_points = static_cast<int>(r.integer("leading_edge_thickness_points"));
  if (!(metal.thickness_m > 0.0))
    r.fail_value("leading_edge_thickness", "must be > 0 m when " + std::string(chosen) + " is set");
  return LeadingEdgeStrip{.section = metal, .strain_limit = r.real("leading_edge_strain_limit")};
}

/// The metal leading-edge strip of a blade (leading_edge_* keys), if its width is set.
std::optional<LeadingEdgeStrip> read_leading_edge(const ParameterReader& r, const FanBlade& blade) {
  const double width = r.real("leading_edge_width");
  std::optional<LeadingEdgeStrip> strip = read_strip_metal(r, width > 0.0 ? "leading_edge_width" : "");
  if (!strip) return strip;
  const double chord = std::max(blade.chord_root, blade.chord_tip);
  if (!(width < chord))
    r.fail_value("leading_edge_width", "must be below the blade's chord (" + format_number(chord) + " m)");
  strip->width = width;
  return strip;
}

/// The metal leading-edge strip of a part read from a mesh: the elements of
/// its physical surface group leading_edge_group, if that key is set.
std::optional<LeadingEdgeStrip> read_mesh_leading_edge(const ParameterReader& r, const MeshedSurface& mesh) {
  const std::string group = r.string("leading_edge_group");
  std::optional<LeadingEdgeStrip> strip = read_strip_metal(r, group.empty() ? "" : "leading_edge_group");
  if (!strip) return strip;
  if (!mesh.element_sets.contains(group)) {
    std::string names;
    for (const auto& [name, elements] : mesh.element_sets) names += (names.empty() ? "" : ", ") + name;
    r.fail_value("leading_edge_group", "'" + group + "' is not a physical surface group of " + mesh.file +
                                           " (its surface groups: " + (names.empty() ? "none" : names) + ")");
  }
  strip->element_group = group;
  return strip;
}

/// The preload keys of a turning part (preload, preload_damping,
/// preload_tolerance, preload_file); the file's fingerprint is the table
/// without preload_file.
void read_preload(const ParameterReader& r, ScenePart& s, const toml::table& t, const schema::SceneSource& src) {
  s.preload.enabled = r.boolean("preload");
  s.preload.relaxation.mass_damping = r.real("preload_damping");
  s.preload.relaxation.tolerance = r.real("preload_tolerance");
  if (const std::string file = r.string("preload_file"); !file.empty()) {
    const std::filesystem::path scene_dir = std::filesystem::path(src.file).parent_path();
    s.preload.file = (scene_dir / file).lexically_normal().string();
    toml::table fingerprint = t;
    fingerprint.erase("preload_file");
    std::ostringstream text;
    text << fingerprint;
    s.preload.table_text = text.str();
  }
}

/// The hub keys of a part read from a mesh (hub_centre, axis, omega and the
/// preload keys): with omega != 0 the nodes of its physical group "root"
/// turn with the hub, as a generated blade's root row does.
void read_mesh_rotor(const ParameterReader& r, ScenePart& s, const toml::table& t, const schema::SceneSource& src) {
  const double omega = r.real("omega");
  if (omega == 0.0) {
    for (const char* k :
         {"hub_centre", "axis", "count", "preload", "preload_damping", "preload_tolerance", "preload_file"})
      if (r.has(k))
        r.fail_at(
            k, "key '" + std::string(k) + "' of a part read from a mesh needs omega != 0 (a turning part on its hub)");
    return;
  }
  const Vec3 axis = schema::unit_vector(r, "axis");
  read_preload(r, s, t, src);
  const auto& mesh = std::get<MeshedSurface>(s.part.geometry);
  if (!mesh.node_sets.contains("root"))
    r.fail_value("omega", "a turning part read from a mesh needs a physical group \"root\" (the nodes on the hub); " +
                              mesh.file + " has: " + node_set_names(mesh));
  // The hub is also the axis a row (count > 1) is turned about.
  s.part.rotation = RigidRotationBoundary{.nodes = NodeSelection{.set = "root", .box = {}, .ids = {}},
                                          .axis_point = to_eigen(r.vector3("hub_centre")),
                                          .axis = to_eigen(axis),
                                          .omega = omega};
}

/// The blade keys of a [[shell]] table (the hub, the preload and the strip too).
FanBlade read_blade(const ParameterReader& r, double element_size, ScenePart& s, const toml::table& t,
                    const schema::SceneSource& src) {
  FanBlade b;
  b.element_size = element_size;
  b.r_root = r.real("r_root");
  b.r_tip = r.real("r_tip");
  b.chord_root = r.real("chord_root");
  b.chord_tip = r.real("chord_tip");
  if (!(b.r_tip > b.r_root)) r.fail_value("r_tip", "must exceed r_root (" + format_number(b.r_root) + " m)");
  if (!(b.chord_root > 0.0)) r.fail_value("chord_root", "must be > 0 m for a blade");
  if (!(b.chord_tip > 0.0)) r.fail_value("chord_tip", "must be > 0 m for a blade");
  b.twist_root_deg = r.real("twist_root");
  b.twist_tip_deg = r.real("twist_tip");
  const double omega = r.real("omega");
  if (r.string("twist_rule") == "inflow") {
    for (const char* key : {"twist_root", "twist_tip"})
      if (r.has(key)) r.fail_value(key, "is not used with twist_rule = \"inflow\" (the rule sets the twist)");
    if (!(r.real("design_axial_speed") > 0.0))
      r.fail_value("design_axial_speed", "must be > 0 m/s with twist_rule = \"inflow\"");
    if (omega == 0.0) r.fail_value("twist_rule", "\"inflow\" needs a turning blade (omega != 0)");
    b.inflow_twist = InflowTwistRule{
        .axial_speed = r.real("design_axial_speed"), .omega = omega, .incidence_deg = r.real("incidence")};
  } else {
    for (const char* key : {"design_axial_speed", "incidence"})
      if (r.has(key)) r.fail_value(key, "is used only with twist_rule = \"inflow\"");
  }
  s.twist_shape = r.string("twist_shape") == "running" ? TwistShape::running : TwistShape::manufactured;
  b.hub_centre = to_eigen(r.vector3("hub_centre"));
  const Vec3 axis = schema::unit_vector(r, "axis");
  const Vec3 radial = schema::unit_vector(r, "radial");
  b.e_axis = to_eigen(axis);
  b.e_radial = to_eigen(radial);
  read_preload(r, s, t, src);
  if (s.twist_shape == TwistShape::running && !(omega != 0.0 && s.preload.enabled))
    r.fail_value("twist_shape", "needs a turning, preloaded blade (omega != 0, preload = true)");
  s.part.leading_edge = read_leading_edge(r, b);
  if (std::abs(dot(axis, radial)) > 1e-9) r.fail_value("radial", "must be perpendicular to axis");
  if (omega != 0.0)  // the root nodes turn with the hub
    s.part.rotation = RigidRotationBoundary{.nodes = NodeSelection{.set = "root", .box = {}, .ids = {}},
                                            .axis_point = b.hub_centre,
                                            .axis = b.e_axis,
                                            .omega = omega};
  return b;
}

/// The section keys: a metal with a thickness, or a lay-up of plies.
SectionSpec read_section(const ParameterReader& r, const std::string& part) {
  const std::string material = r.string("material");
  const double thickness = r.real("thickness");
  const int thickness_points = static_cast<int>(r.integer("thickness_points"));
  const double ply_thickness = r.real("ply_thickness");
  std::vector<double> layup_deg;
  if (const toml::node* layup = r.node("layup")) {
    const toml::array* arr = layup->as_array();
    if (!arr || arr->empty()) r.fail_value("layup", "must be a non-empty array of ply angles in degrees");
    for (const auto& v : *arr) {
      std::optional<double> a;
      if (auto i = v.as_integer()) a = static_cast<double>(i->get());
      if (auto f = v.as_floating_point()) a = f->get();
      if (!a || !(std::abs(*a) <= 180.0))
        r.fail_value("layup", "every ply angle must be a number in [-180, 180] degrees");
      layup_deg.push_back(*a);
    }
  }
  if (std::find(kPlyMaterials.begin(), kPlyMaterials.end(), material) == kPlyMaterials.end()) {
    if (r.has("layup") || r.has("ply_thickness"))
      r.fail_at(r.has("layup") ? "layup" : "ply_thickness",
                "material '" + material + "' is a metal: give thickness, not a lay-up");
    if (!(thickness > 0.0)) r.fail_value("thickness", "must be > 0 m for a metal section");
    return IsotropicSection{.thickness_m = thickness, .material = material, .n_points = thickness_points};
  }
  if (layup_deg.empty())
    r.fail_table("missing key 'layup' in [[shell]] '" + part + "' (material '" + material + "' is a ply material)");
  if (r.has("thickness")) r.fail_at("thickness", "give ply_thickness and layup for a laminate, not thickness");
  if (!(ply_thickness > 0.0)) r.fail_value("ply_thickness", "must be > 0 m for a laminate");
  LayupSection lay;
  for (double a : layup_deg)
    lay.plies.push_back(PlySpec{.angle_deg = a, .thickness_m = ply_thickness, .material = material});
  return lay;
}

constexpr const char* kPlateKeys[] = {"length", "width", "origin", "e_length", "e_width"};
constexpr const char* kBladeKeys[] = {"r_root",
                                      "r_tip",
                                      "chord_root",
                                      "chord_tip",
                                      "twist_root",
                                      "twist_tip",
                                      "twist_rule",
                                      "design_axial_speed",
                                      "incidence",
                                      "twist_shape",
                                      "hub_centre",
                                      "axis",
                                      "radial",
                                      "omega",
                                      "preload",
                                      "preload_damping",
                                      "preload_tolerance",
                                      "preload_file",
                                      "count",
                                      "leading_edge_width",
                                      "leading_edge_material",
                                      "leading_edge_thickness",
                                      "leading_edge_thickness_points",
                                      "leading_edge_strain_limit"};

/// The blade keys that a part read from a mesh takes too: the hub (a meshed
/// blade row) and the strip's metal (its elements a physical group).
constexpr const char* kRotorKeys[] = {"hub_centre",        "axis",         "omega", "preload", "preload_damping",
                                      "preload_tolerance", "preload_file", "count"};
constexpr const char* kMeshStripKeys[] = {"leading_edge_material", "leading_edge_thickness",
                                          "leading_edge_thickness_points", "leading_edge_strain_limit"};

}  // namespace

std::vector<ScenePart> read_shell(const toml::table& t, const schema::SceneSource& src, const std::string& name) {
  const ParameterReader r = schema::element_reader(t, shell_schema(), src, "shell", name);
  r.check_keys();
  ScenePart s;
  ShellPartSpec& p = s.part;
  p.name = r.string("name");
  schema::check_name(r, "name", p.name);
  s.where = r.where_table();
  const bool meshed = r.has("mesh");
  const std::string generator = meshed ? "mesh" : r.string("generator");
  const bool plate = generator == "plate";
  if (meshed) {
    if (r.has("generator")) r.fail_at("generator", "key 'generator' does not apply to a part read from 'mesh'");
    if (r.has("element_size") && !gmsh::is_cad_file(r.string("mesh")))
      r.fail_at("element_size",
                "key 'element_size' does not apply to a part read from a .msh 'mesh' (only to a "
                "CAD file, which Gmsh meshes)");
    for (auto keys : {std::span<const char* const>(kBladeKeys), std::span<const char* const>(kPlateKeys)})
      for (const char* k : keys)
        if (r.has(k) &&
            std::find(std::begin(kRotorKeys), std::end(kRotorKeys), std::string_view(k)) == std::end(kRotorKeys) &&
            std::find(std::begin(kMeshStripKeys), std::end(kMeshStripKeys), std::string_view(k)) ==
                std::end(kMeshStripKeys))
          r.fail_at(k, "key '" + std::string(k) + "' does not apply to a part read from 'mesh'");
    p.geometry = read_mesh(r, src);
    p.leading_edge = read_mesh_leading_edge(r, std::get<MeshedSurface>(p.geometry));
    if (std::any_of(std::begin(kRotorKeys), std::end(kRotorKeys), [&r](const char* k) { return r.has(k); }))
      read_mesh_rotor(r, s, t, src);
  } else {
    for (const char* k : {"mesh_units", "mesh_group", "leading_edge_group"})
      if (r.has(k)) r.fail_at(k, "key '" + std::string(k) + "' needs 'mesh'");
    if (!r.has("element_size")) r.fail_table("missing key 'element_size' in [[shell]] '" + p.name + "'");
    const double element_size = r.real("element_size");
    for (const char* k : plate ? std::span<const char* const>(kBladeKeys) : std::span<const char* const>(kPlateKeys))
      if (r.has(k))
        r.fail_at(k, "key '" + std::string(k) + "' does not apply to generator \"" + generator + "\" in [[shell]] '" +
                         p.name + "'");
    if (plate)
      p.geometry = read_plate(r, element_size);
    else
      p.geometry = read_blade(r, element_size, s, t, src);
  }
  const int count = static_cast<int>(r.integer("count"));
  p.section = read_section(r, p.name);
  p.formulation.kind =
      r.string("formulation") == "full_2x2" ? ElementFormulation::full_2x2 : ElementFormulation::reduced_bt;
  p.formulation.hourglass =
      r.string("hourglass") == "stiffness" ? HourglassControl::stiffness : HourglassControl::viscous;
  p.formulation.hourglass_coefficient = r.real("hourglass_coefficient");
  for (const auto& set : r.string_list("clamp")) {
    if (const auto* mesh = std::get_if<MeshedSurface>(&p.geometry)) {
      if (!mesh->node_sets.contains(set))
        r.fail_value("clamp", "node set '" + set + "' is not a physical group of " + mesh->file +
                                  " (its groups: " + node_set_names(*mesh) + ")");
      p.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = set, .box = {}, .ids = {}}});
      continue;
    }
    const bool plate_set = set == "all" || set.rfind("x_", 0) == 0 || set.rfind("y_", 0) == 0;
    const bool blade_set = set == "all" || !plate_set;
    if ((plate && !plate_set) || (!plate && !blade_set))
      r.fail_value("clamp", "node set '" + set + "' does not exist on a " + generator);
    p.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = set, .box = {}, .ids = {}}});
  }
  if (const std::string set = r.string("prescribed_nodes"); !set.empty()) {
    const bool plate_set = set == "all" || set.rfind("x_", 0) == 0 || set.rfind("y_", 0) == 0;
    if (plate != plate_set && set != "all")
      r.fail_value("prescribed_nodes", "node set '" + set + "' does not exist on a " + generator);
    for (const FixedBoundary& clamp : p.fixed)
      if (clamp.nodes.set == set || clamp.nodes.set == "all" || set == "all")
        r.fail_value("prescribed_nodes", "node set '" + set + "' overlaps clamp '" + clamp.nodes.set + "'");
    if (p.rotation && (set == "root" || set == "all"))
      r.fail_value("prescribed_nodes", "node set '" + set + "' holds the hub nodes of a turning blade");
    p.prescribed.push_back(PrescribedVelocityBoundary{.nodes = NodeSelection{.set = set, .box = {}, .ids = {}},
                                                      .velocity = to_eigen(r.vector3("prescribed_velocity")),
                                                      .ramp_time = r.real("prescribed_ramp_time")});
  } else {
    for (const char* k : {"prescribed_velocity", "prescribed_ramp_time"})
      if (r.has(k)) r.fail_at(k, "key '" + std::string(k) + "' needs prescribed_nodes");
  }
  p.erosion = ErosionSpec{.failed_layers = static_cast<int>(r.integer("erosion_failed_layers")),
                          .strain_limit = r.real("erosion_strain_limit"),
                          .time_step_ratio = r.real("erosion_time_step_ratio")};
  p.mass_damping = r.real("mass_damping");
  p.elastic_fast_path = r.boolean("elastic_fast_path");
  return blade_row(s, count);
}

}  // namespace foisph::shells
