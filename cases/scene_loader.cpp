#include "cases/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <span>
#include <sstream>

#include <toml++/toml.h>

#include "cases/body_geometry.h"
#include "cases/parameters.h"

namespace foisph::cases {

namespace {

using D = Dimension;

// ---------------------------------------------------------------- schemas
// Each table's keys, with defaults taken from the structs in scene.h so
// that a default lives in one place.

const ParameterSchema& run_schema() {
  static const ParameterSchema s = [] {
    const RunSettings d;
    ParameterSchema p("[run]");
    p.optional_string("name", {}, "run name, used for the output folder (default: the scene file's stem)")
        .required_real("end_time", D::time, Range::positive(), "simulated time")
        .real("cfl", D::dimensionless, d.cfl, Range::open(0, 1), "Courant factor C_cfl (physics.md §2, Eq. 57)")
        .string("integrator", d.integrator, {"leapfrog", "velocity_verlet"},
                "time integrator (leapfrog = drift-kick-drift; scenes with [[shell]] parts use velocity_verlet)")
        .real("first_step_factor", D::dimensionless, d.first_step_factor, Range::open_closed(0, 1),
              "first dt = factor * CFL estimate (safe first step)")
        .real("max_dt_growth", D::dimensionless, d.max_dt_growth, Range::open_closed(1, 2), "dt_{n+1} <= growth * dt_n")
        .real("min_dt_fraction", D::dimensionless, d.min_dt_fraction, Range::open(0, 1),
              "abort when dt < fraction * first dt")
        .real("h_factor", D::dimensionless, d.h_factor, Range::closed(1, 2), "h0 = h_factor * pitch")
        .real("h_min_ratio", D::dimensionless, d.h_min_ratio, Range::open_closed(0, 1),
              "lower bound of h as a fraction of h0 (source §4.5.2: 0.2)")
        .real("h_max_ratio", D::dimensionless, d.h_max_ratio, Range::closed(1, 4),
              "upper bound of h as a multiple of h0 (source §4.5.2: 2.0)")
        .real("neighbour_skin", D::dimensionless, d.neighbour_skin, Range::open_closed(0, 1),
              "Verlet skin as a fraction of h0")
        .real("shell_dt_factor", D::dimensionless, d.shell_dt_factor, Range::open_closed(0, 1),
              "TSSFAC: dt <= factor * shells' stable step (physics.md §2, Eq. 55-56)")
        .vector3("domain_min", D::length, d.domain_min, "lower corner of the domain; particles outside are removed")
        .vector3("domain_max", D::length, d.domain_max, "upper corner of the domain");
    return p;
  }();
  return s;
}

const std::vector<std::string> kSnapshotFields{"velocity",         "density",     "pressure",    "energy",
                                               "smoothing_length", "sound_speed", "acceleration"};

const ParameterSchema& output_schema() {
  static const ParameterSchema s = [] {
    const OutputSettings d;
    ParameterSchema p("[output]");
    p.real("snapshot_interval", D::time, d.snapshot_interval, Range::non_negative(),
           "time between particle snapshots; 0 = only the final state")
        .string_list("fields", d.fields, kSnapshotFields, "particle fields written to snapshots")
        .integer("history_every", d.history_every, Range::closed(1, 1e9), "write a history.csv row every N steps")
        .real("filter_cutoff", D::frequency, d.filter_cutoff, Range::non_negative(),
              "low-pass cutoff for the filtered peak force; 0 = none")
        .real("peak_window", D::time, d.peak_window, Range::positive(), "window for the averaged peak force")
        .boolean("plots", d.plots, "write PNG plots when matplotlib is present");
    return p;
  }();
  return s;
}

const ParameterSchema& material_schema() {
  static const ParameterSchema s = [] {
    const MaterialSpec d;
    ParameterSchema p("[[material]]");
    p.required_string("name", {}, "material name, referenced by [[body]] material")
        .required_real("density", D::density, Range::open_closed(0, 1e5), "reference density rho0")
        .real("viscosity", D::viscosity, d.viscosity, Range::non_negative(),
              "Newtonian dynamic viscosity (Eq. 38-39); 0 = inviscid")
        .real("pressure_cutoff", D::pressure, d.pressure_cutoff, Range::non_negative(),
              "tension limit: p is clipped at -pressure_cutoff")
        .real("initial_energy", D::energy_per_mass, d.initial_energy, Range::non_negative(),
              "specific internal energy at t = 0")
        .table("eos", Presence::required, "equation of state, [material.eos] with type = ...")
        .table("artificial_viscosity", Presence::optional, "Monaghan artificial viscosity (Eq. 54)");
    return p;
  }();
  return s;
}

const std::vector<std::string> kEosTypes{"gruneisen", "tabulated", "polynomial", "ideal_gas"};

const ParameterSchema& eos_schema(const std::string& type) {
  static const std::map<std::string, ParameterSchema> schemas = [] {
    std::map<std::string, ParameterSchema> m;
    const char* type_doc = "equation of state";
    {
      ParameterSchema p("[material.eos] type = \"gruneisen\"");
      p.required_string("type", kEosTypes, type_doc)
          .required_real("C", D::speed, Range::positive(), "bulk sound speed (Us-up intercept)")
          .real("S1", D::dimensionless, 0.0, Range::non_negative(), "Us-up slope")
          .real("S2", D::dimensionless, 0.0, Range::non_negative(), "Us-up quadratic coefficient")
          .real("S3", D::dimensionless, 0.0, Range::non_negative(), "Us-up cubic coefficient")
          .real("gamma0", D::dimensionless, 0.0, Range::any(), "Grüneisen gamma")
          .real("a", D::dimensionless, 0.0, Range::any(), "first-order volume correction to gamma0");
      m.emplace("gruneisen", std::move(p));
    }
    {
      ParameterSchema p("[material.eos] type = \"tabulated\"");
      p.required_string("type", kEosTypes, type_doc)
          .optional_string("table", {"ice"}, "built-in table: \"ice\" (source Table A-2); or give rows")
          .custom("rows", Presence::optional, "[[eps_v, p, K], ...]: eps_v = ln(V/V0) <= 0, p and K in Pa")
          .real("gamma", D::dimensionless, 0.0, Range::any(), "thermal coefficient (Eq. 33)");
      m.emplace("tabulated", std::move(p));
    }
    {
      ParameterSchema p("[material.eos] type = \"polynomial\"");
      p.required_string("type", kEosTypes, type_doc);
      for (const char* k : {"C0", "C1", "C2", "C3"})
        p.real(k, D::pressure, 0.0, Range::any(), std::string("coefficient ") + k + " (Eq. 34)");
      for (const char* k : {"C4", "C5", "C6"})
        p.real(k, D::dimensionless, 0.0, Range::any(), std::string("coefficient ") + k + " of E (Eq. 34)");
      m.emplace("polynomial", std::move(p));
    }
    {
      ParameterSchema p("[material.eos] type = \"ideal_gas\"");
      p.required_string("type", kEosTypes, type_doc)
          .required_real("gamma", D::dimensionless, Range::above(1), "ratio of specific heats");
      m.emplace("ideal_gas", std::move(p));
    }
    return m;
  }();
  return schemas.at(type);
}

const ParameterSchema& eos_type_schema() {
  static const ParameterSchema s = [] {
    ParameterSchema p("[material.eos]");
    p.required_string("type", kEosTypes, "equation of state");
    return p;
  }();
  return s;
}

const ParameterSchema& av_schema() {
  static const ParameterSchema s = [] {
    const ArtificialViscosity d;
    ParameterSchema p("[material.artificial_viscosity]");
    p.real("a", D::dimensionless, d.a, Range::non_negative(), "linear coefficient (Monaghan alpha, Eq. 54)")
        .real("b", D::dimensionless, d.b, Range::non_negative(), "quadratic coefficient (Monaghan beta, Eq. 54)");
    return p;
  }();
  return s;
}

const std::vector<std::string> kShapes{"cylinder", "hemi_cylinder", "sphere", "box"};

const ParameterSchema& body_schema() {
  static const ParameterSchema s = [] {
    const BodySpec d;
    ParameterSchema p("[[body]]");
    p.required_string("name", {}, "body name")
        .required_string("material", {}, "name of a [[material]]")
        .required_string("shape", kShapes, "generator shape")
        .required_real("pitch", D::length, Range::closed(1e-6, 1),
                       "lattice spacing (from 1 um: a finer lattice would not fit in memory)")
        .required_real("mass", D::mass, Range::positive(), "total mass (exact after generation)")
        .real("diameter", D::length, d.diameter, Range::non_negative(),
              "cylinders, sphere; 0 = from mass, density and aspect_ratio")
        .real("length", D::length, d.length, Range::non_negative(),
              "cylinders, total length; 0 = from mass, density and aspect_ratio")
        .real("aspect_ratio", D::dimensionless, d.aspect_ratio, Range::positive(), "cylinders: L/D")
        .optional_vector3("box_size", D::length, "box: edge lengths along x, y, z")
        .vector3("position", D::length, d.position, "position of the leading point (nose)")
        .vector3("direction", D::dimensionless, d.direction, "the way the nose points (normalised)")
        .optional_vector3("velocity", D::speed, "initial velocity (give velocity or speed)")
        .optional_real("speed", D::speed, Range::non_negative(),
                       "initial speed along direction (give velocity or speed)");
    return p;
  }();
  return s;
}

const ParameterSchema& wall_schema() {
  static const ParameterSchema s = [] {
    const WallSpec d;
    ParameterSchema p("[[wall]]");
    p.required_string("name", {}, "wall name, referenced by [[contact]] master")
        .vector3("point", D::length, d.point, "a point on the plane (centre of the pressure disc)")
        .vector3("normal", D::dimensionless, d.normal, "normal towards the particles' side (normalised)")
        .real("pressure_disc_radius", D::length, d.pressure_disc_radius, Range::non_negative(),
              "radius of the centre-pressure disc around point; 0 = none");
    return p;
  }();
  return s;
}

const ParameterSchema& contact_schema() {
  static const ParameterSchema s = [] {
    const ContactSpec d;
    ParameterSchema p("[[contact]]");
    p.required_string("slave", {}, "name of a [[body]]")
        .required_string("master", {}, "name of a [[wall]] or a [[shell]] part")
        .real("penalty_scale", D::dimensionless, d.penalty_scale, Range::open_closed(0, 1),
              "SF in k = SF m / dt^2 (physics.md §7)")
        .real("offset_factor", D::dimensionless, d.offset_factor, Range::closed(0, 2),
              "contact gap = offset_factor * pitch of the slave body")
        .real("friction", D::dimensionless, d.friction, Range::non_negative(), "Coulomb coefficient")
        .real("damping", D::dimensionless, d.damping, Range::closed(0, 1),
              "fraction of critical damping of the penalty spring (stops the contact layer's rebound)");
    return p;
  }();
  return s;
}

const ParameterSchema& probe_schema() {
  static const ParameterSchema s = [] {
    const ProbeSpec d;
    ParameterSchema p("[[probe]]");
    p.required_string("name", {}, "probe name (summary keys and file names)")
        .string("type", d.type, {"ingestion"}, "what the probe measures")
        .vector3("point", D::length, d.point, "centre of the probe plane, on the engine axis")
        .vector3("normal", D::dimensionless, d.normal, "direction of the flow counted as ingestion (normalised)")
        .required_real("splitter_radius", D::length, Range::open(0, 1e3), "core / bypass boundary radius")
        .required_real("outer_radius", D::length, Range::open(0, 1e3), "outer edge of the bypass")
        .real("voxel_size", D::length, 5e-3, Range::open(0, 1), "voxel of the crossing-mass grid");
    return p;
  }();
  return s;
}

const std::vector<std::string> kShellMaterials{"Al-6061-T6", "Ti-6Al-4V", "graphite-epoxy-C3", "IM7/8551-7"};
const std::vector<std::string> kPlyMaterials{"graphite-epoxy-C3", "IM7/8551-7"};

const ParameterSchema& shell_schema() {
  static const ParameterSchema s = [] {
    const ShellSpec d;
    ParameterSchema p("[[shell]]");
    p.required_string("name", {}, "shell part name, referenced by [[contact]] master")
        .string("generator", d.generator, {"plate", "blade"}, "mesh generator")
        .required_real("element_size", D::length, Range::open_closed(0, 1), "target element edge length")
        .real("length", D::length, d.length, Range::non_negative(), "plate: edge along e_length")
        .real("width", D::length, d.width, Range::non_negative(), "plate: edge along e_width")
        .vector3("origin", D::length, d.origin, "plate: corner of the plate")
        .vector3("e_length", D::dimensionless, d.e_length, "plate: direction of the length edge (ply angle 0)")
        .vector3("e_width", D::dimensionless, d.e_width, "plate: direction of the width edge")
        .real("r_root", D::length, d.r_root, Range::non_negative(), "blade: root radius")
        .real("r_tip", D::length, d.r_tip, Range::non_negative(), "blade: tip radius")
        .real("chord_root", D::length, d.chord_root, Range::non_negative(), "blade: chord at the root")
        .real("chord_tip", D::length, d.chord_tip, Range::non_negative(), "blade: chord at the tip")
        .real("twist_root", D::dimensionless, d.twist_root_deg, Range::closed(-90, 90),
              "blade: twist at the root, degrees")
        .real("twist_tip", D::dimensionless, d.twist_tip_deg, Range::closed(-90, 90),
              "blade: twist at the tip, degrees")
        .string("twist_shape", d.twist_shape, {"manufactured", "running"},
                "blade: what twist_root/twist_tip describe: the mesh as built, or the blade turning at omega "
                "after its preload (the manufactured twist is then found by repeated relaxations)")
        .vector3("hub_centre", D::length, d.hub_centre, "blade: hub centre on the rotation axis")
        .vector3("axis", D::dimensionless, d.axis, "blade: rotation axis")
        .vector3("radial", D::dimensionless, d.radial, "blade: stacking line direction")
        .real("omega", D::dimensionless, d.omega, Range::any(),
              "blade: hub speed, rad/s (root nodes on the rotating hub)")
        .boolean("preload", d.preload,
                 "blade with omega != 0: start from the centrifugal preload (dynamic relaxation, physics.md §6); "
                 "false: start in rigid rotation, unstressed")
        .real("preload_damping", D::dimensionless, d.preload_damping, Range::non_negative(),
              "blade: mass damping alpha (1/s) of the preload relaxation; 0 = kinetic damping. About twice the "
              "blade's first bending frequency (rad/s) relaxes it in a few of its periods")
        .real("preload_tolerance", D::dimensionless, d.preload_tolerance, Range::open(0, 1),
              "blade: the relaxation stops when the kinetic energy falls below this fraction of its peak")
        .string("preload_file", "", {},
                "blade: HDF5 file of the preload state, relative to the scene file: used when it was made for this "
                "[[shell]] table, else written after the relaxation (other impact points skip the relaxation)")
        .integer("count", 1, Range::closed(1, 360),
                 "blade: number of blades at equal angles about the axis, parts <name>_1 .. <name>_N")
        .required_string("material", kShellMaterials, "material of the section or of every ply")
        .real("thickness", D::length, d.thickness, Range::non_negative(), "metal section thickness")
        .integer("thickness_points", d.thickness_points, Range::closed(2, 9), "metal: Gauss-Lobatto points")
        .custom("layup", Presence::optional, "ply angles in degrees from the bottom surface, e.g. [0, 90, 90, 0]")
        .real("ply_thickness", D::length, d.ply_thickness, Range::non_negative(), "laminate: thickness of each ply")
        .real("leading_edge_width", D::length, d.leading_edge_width, Range::non_negative(),
              "blade: width along the chord of a metal leading-edge strip (a sheath), 0 = none")
        .string("leading_edge_material", d.leading_edge_material, {"Al-6061-T6", "Ti-6Al-4V"},
                "blade: metal of the leading-edge strip")
        .real("leading_edge_thickness", D::length, d.leading_edge_thickness, Range::non_negative(),
              "blade: thickness of the leading-edge strip")
        .integer("leading_edge_thickness_points", d.leading_edge_thickness_points, Range::closed(2, 7),
                 "blade: Gauss-Lobatto points through the leading-edge strip")
        .real("leading_edge_strain_limit", D::dimensionless, d.leading_edge_strain_limit, Range::non_negative(),
              "blade: erode a leading-edge element at this effective surface strain (0 = off; the metal's own "
              "failure strain still applies)")
        .string("formulation", d.formulation, {"reduced_bt", "full_2x2"}, "element formulation (physics.md §6)")
        .string("hourglass", d.hourglass, {"viscous", "stiffness"}, "hourglass control of reduced_bt")
        .real("hourglass_coefficient", D::dimensionless, d.hourglass_coefficient, Range::open_closed(0, 0.5),
              "hourglass coefficient")
        .string_list("clamp", d.clamp,
                     {"all", "x_min", "x_max", "y_min", "y_max", "root", "tip", "leading_edge", "trailing_edge"},
                     "node sets fixed in all six dofs")
        .integer("erosion_failed_layers", d.erosion_failed_layers, Range::closed(0, 1000),
                 "erode an element when this many layers failed (0 = all)")
        .real("erosion_strain_limit", D::dimensionless, d.erosion_strain_limit, Range::non_negative(),
              "erode at this effective surface strain (0 = off)")
        .real("erosion_time_step_ratio", D::dimensionless, d.erosion_time_step_ratio, Range::closed_open(0, 1),
              "erode an element whose stable step (Eq. 55) falls below this fraction of its initial one (0 = off)")
        .real("mass_damping", D::dimensionless, d.mass_damping, Range::non_negative(), "mass damping alpha, 1/s");
    return p;
  }();
  return s;
}

struct TopTable {
  const char* name;
  bool array;  // [[name]] rather than [name]
  const ParameterSchema& (*schema)();
};

const TopTable kTopTables[] = {
    {"run", false, run_schema},    {"output", false, output_schema}, {"material", true, material_schema},
    {"body", true, body_schema},   {"wall", true, wall_schema},      {"contact", true, contact_schema},
    {"probe", true, probe_schema}, {"shell", true, shell_schema},
};

const TopTable* find_top(const std::string& name) {
  for (const auto& t : kTopTables)
    if (name == t.name) return &t;
  return nullptr;
}

std::string top_list() {
  std::string s;
  for (const auto& t : kTopTables)
    s += (s.empty() ? "" : ", ") + std::string(t.array ? "[[" : "[") + t.name + (t.array ? "]]" : "]");
  return s;
}

std::string element_name(const std::string& kind, const toml::table& t) {
  if (kind == "contact") {
    const auto slave = t["slave"].value<std::string>();
    const auto master = t["master"].value<std::string>();
    return slave.value_or("?") + "-" + master.value_or("?");
  }
  return t["name"].value<std::string>().value_or("");
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

// ---------------------------------------------------------------- overrides

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

void apply_override(toml::table& root, const std::string& text, SceneSource& source) {
  const std::string where = source.file + ": command line (--set " + capped(text) + ")";
  auto fail = [&](const std::string& msg) -> void { throw SceneError(where + ": " + msg); };
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) fail("expected key.path=value, e.g. body.bird.pitch=4e-3");
  const std::string path = trim(text.substr(0, eq));
  const std::string value = trim(text.substr(eq + 1));
  check_scene_limits(value, source.file + ": command line (--set " + capped(text) + ")");
  std::vector<std::string> seg;
  for (std::size_t b = 0;;) {
    const auto dot = path.find('.', b);
    seg.push_back(path.substr(b, dot == std::string::npos ? std::string::npos : dot - b));
    if (dot == std::string::npos) break;
    b = dot + 1;
  }
  for (const auto& s : seg)
    if (s.empty()) fail("empty segment in key path '" + path + "'");

  const TopTable* top = find_top(seg[0]);
  if (!top)
    fail("unknown table '" + seg[0] + "' in key path '" + path +
         "' (allowed: run, output, material, body, wall, contact, probe, shell)");

  toml::table* target = nullptr;
  std::string key;
  std::string element;  // "[[body]] 'bird'"
  if (!top->array) {
    if (seg.size() != 2)
      fail("key path '" + path + "' must be " + seg[0] + ".<key> (keys: " + top->schema().key_list() + ")");
    key = seg[1];
    const ParamDecl* d = top->schema().find(key);
    if (!d || d->type == ParamType::table)
      fail("unknown key '" + key + "' in [" + seg[0] + "] (allowed: " + top->schema().key_list() + ")" +
           top->schema().suggest(key));
    if (!root.contains(seg[0])) root.insert(seg[0], toml::table{});
    target = root[seg[0]].as_table();
    if (!target) fail("'" + seg[0] + "' in the scene file is not a table");
  } else {
    if (seg.size() < 3 || seg.size() > 4)
      fail("key path '" + path + "' must be " + seg[0] + ".<name>.<key>" +
           (seg[0] == "material" ? " or material.<name>.<eos|artificial_viscosity>.<key>" : ""));
    toml::array* arr = root[seg[0]].as_array();
    std::vector<std::string> names;
    if (arr)
      for (auto& e : *arr)
        if (auto* t = e.as_table()) {
          names.push_back(element_name(seg[0], *t));
          if (names.back() == seg[1] && !target) target = t;
        }
    if (!target)
      fail("no [[" + seg[0] + "]] named '" + seg[1] + "' (defined: " + join(names) + ")" +
           (seg[0] == "contact" ? "; a contact is named <slave>-<master>" : ""));
    const ParameterSchema& schema = top->schema();
    if (seg.size() == 3) {
      key = seg[2];
      // A whole sub-table may be replaced too: material.bird.eos={type="ideal_gas", gamma=1.4}.
      if (!schema.find(key))
        fail("unknown key '" + key + "' in [[" + seg[0] + "]] (allowed: " + schema.key_list() + ")" +
             schema.suggest(key));
    } else {
      const ParamDecl* d = schema.find(seg[2]);
      if (!d || d->type != ParamType::table)
        fail("'" + seg[2] + "' is not a sub-table of [[" + seg[0] + "]] in key path '" + path + "'");
      key = seg[3];
      bool known = false;
      std::string allowed;
      if (seg[2] == "eos") {
        for (const auto& t : kEosTypes) {
          known = known || eos_schema(t).find(key);
          allowed += "\n  " + eos_schema(t).header() + ": " + eos_schema(t).key_list();
        }
      } else {
        known = av_schema().find(key) != nullptr;
        allowed = av_schema().key_list();
      }
      if (!known) fail("unknown key '" + key + "' in [" + seg[0] + "." + seg[2] + "] (allowed: " + allowed + ")");
      if (!target->contains(seg[2])) target->insert(seg[2], toml::table{});
      target = (*target)[seg[2]].as_table();
      if (!target) fail("'" + seg[2] + "' in the scene file is not a table");
    }
  }

  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, std::string_view("command line"));
  } catch (const toml::parse_error& e) {
    fail("value '" + value + "' is not a TOML value (" + std::string(e.description()) + "); write numbers bare (" +
         path +
         "=4e-3), a value with a unit as a quoted TOML string "
         "(--set '" +
         path + "=\"1 ms\"'), arrays as [x, y, z], text in quotes");
  }
  if (parsed.size() != 1 || !parsed.contains("v")) fail("value '" + value + "' is not a single TOML value");
  toml::node* node = parsed.get("v");
  node->visit([&](auto&& v) { target->insert_or_assign(key, std::move(v)); });
  source.overrides[path] = text;
}

// ---------------------------------------------------------------- readers

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

Vec3 unit_vector(const ParameterReader& r, const std::string& key) {
  Vec3 v = r.vector3(key);
  // Scale by the largest component first so huge entries cannot overflow the norm.
  const double scale = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (!(scale > 0.0) || !std::isfinite(scale))
    r.fail_value(key, "must be a finite, non-zero vector (it is normalised)");
  for (auto& x : v) x /= scale;
  const double n = norm(v);
  for (auto& x : v) x /= n;
  return v;
}

// Names appear in --set key paths (so no '.') and in file names.
void check_name(const ParameterReader& r, const std::string& key, const std::string& name, bool allow_dot = false) {
  if (name.empty()) r.fail_value(key, "must not be empty");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || (allow_dot && c == '.')))
      r.fail_value(key, std::string("may hold only letters, digits, '_', '-'") + (allow_dot ? ", '.'" : "") +
                            " (names are used in --set key paths and file names)");
}

RunSettings read_run(const toml::table& t, const SceneSource& src, const std::string& path) {
  ParameterReader r(t, run_schema(), src, "run", "[run]");
  r.check_keys();
  RunSettings s;
  const auto name = r.optional_string("name");
  s.name = name ? *name : std::filesystem::path(path).stem().string();
  if (name) {
    check_name(r, "name", s.name, /*allow_dot=*/true);
    // The run directory is runs/<name>: "." and ".." would write the run into runs/ or the working directory.
    if (s.name == "." || s.name == "..")
      r.fail_value("name", "must not be \".\" or \"..\" (it names the run directory runs/<name>)");
    if (s.name.size() > kMaxNameLength)
      r.fail_value("name", "is " + std::to_string(s.name.size()) + " characters long; at most " +
                               std::to_string(kMaxNameLength) + " are allowed");
  }
  s.end_time = r.real("end_time");
  s.cfl = r.real("cfl");
  s.integrator = r.string("integrator");
  s.first_step_factor = r.real("first_step_factor");
  s.max_dt_growth = r.real("max_dt_growth");
  s.min_dt_fraction = r.real("min_dt_fraction");
  s.h_factor = r.real("h_factor");
  s.h_min_ratio = r.real("h_min_ratio");
  s.h_max_ratio = r.real("h_max_ratio");
  s.neighbour_skin = r.real("neighbour_skin");
  s.shell_dt_factor = r.real("shell_dt_factor");
  s.domain_min = r.vector3("domain_min");
  s.domain_max = r.vector3("domain_max");
  for (int k = 0; k < 3; ++k)
    if (!(s.domain_min[k] < s.domain_max[k]))
      r.fail_value("domain_max", "every component must exceed domain_min's (" + format_number(s.domain_min[k]) +
                                     " m in " + "xyz"[k] + ")");
  return s;
}

OutputSettings read_output(const toml::table& t, const SceneSource& src) {
  ParameterReader r(t, output_schema(), src, "output", "[output]");
  r.check_keys();
  OutputSettings s;
  s.snapshot_interval = r.real("snapshot_interval");
  s.fields = r.string_list("fields");
  s.history_every = static_cast<int>(r.integer("history_every"));
  s.filter_cutoff = r.real("filter_cutoff");
  s.peak_window = r.real("peak_window");
  s.plots = r.boolean("plots");
  return s;
}

eos::Eos read_eos(const toml::table& t, const SceneSource& src, const std::string& path, const std::string& what,
                  double rho0) {
  const ParameterReader type_reader(t, eos_type_schema(), src, path, what);
  if (!t.contains("type"))
    type_reader.fail_table("missing key 'type' in " + what +
                           " (one of \"gruneisen\", \"tabulated\", \"polynomial\", \"ideal_gas\")");
  const std::string type = type_reader.string("type");
  ParameterReader r(t, eos_schema(type), src, path, what + " with type \"" + type + "\"");
  r.check_keys();
  if (type == "gruneisen") {
    eos::MieGruneisen g{rho0, r.real("C")};
    g.S1 = r.real("S1");
    g.S2 = r.real("S2");
    g.S3 = r.real("S3");
    g.gamma0 = r.real("gamma0");
    g.a = r.real("a");
    return g;
  }
  if (type == "tabulated") {
    const auto table = r.optional_string("table");
    const toml::node* rows = r.node("rows");
    const double gamma = r.real("gamma");
    if (table && rows) r.fail_at("rows", "give either table = \"ice\" or rows in " + r.what() + ", not both");
    if (!table && !rows)
      r.fail_table("missing key 'table' or 'rows' in " + r.what() +
                   " (table = \"ice\" or rows = [[eps_v, p, K], ...])");
    if (table) {
      if (gamma != 0.0) {
        const eos::Tabulated ice = eos::Tabulated::ice(rho0);
        return eos::Tabulated(rho0, ice.rows(), gamma);
      }
      return eos::Tabulated::ice(rho0);
    }
    const std::string form = "must be an array of rows [eps_v, p, K] (eps_v = ln(V/V0) <= 0, p and K in Pa)";
    auto arr = rows->as_array();
    if (!arr) r.fail_value("rows", form);
    std::vector<eos::TableRow> out;
    auto number = [&](const toml::node& n, Dimension dim) {
      if (auto i = n.as_integer()) return static_cast<double>(i->get());
      if (auto f = n.as_floating_point()) return f->get();
      if (auto s = n.as_string()) {
        try {
          return parse_quantity_as(s->get(), dim);
        } catch (const UnitError& e) {
          r.fail_value("rows", e.what());
        }
      }
      r.fail_value("rows", form);
    };
    for (const auto& row : *arr) {
      auto cells = row.as_array();
      if (!cells || cells->size() != 3) r.fail_value("rows", form);
      out.push_back({number(*cells->get(0), D::dimensionless), number(*cells->get(1), D::pressure),
                     number(*cells->get(2), D::pressure)});
      for (double v : {out.back().eps_v, out.back().p, out.back().K})
        if (!std::isfinite(v)) r.fail_value("rows", "values must be finite");
    }
    try {
      return eos::Tabulated(rho0, std::move(out), gamma);
    } catch (const std::invalid_argument& e) {
      r.fail_value("rows", e.what());
    }
  }
  if (type == "polynomial") {
    eos::Polynomial p{rho0};
    p.C0 = r.real("C0");
    p.C1 = r.real("C1");
    p.C2 = r.real("C2");
    p.C3 = r.real("C3");
    p.C4 = r.real("C4");
    p.C5 = r.real("C5");
    p.C6 = r.real("C6");
    return p;
  }
  return eos::Polynomial::ideal_gas(rho0, r.real("gamma"));  // ideal_gas
}

MaterialSpec read_material(const toml::table& t, const SceneSource& src, const std::string& name) {
  const std::string path = "material." + name;
  const std::string what = "[[material]] '" + name + "'";
  ParameterReader r(t, material_schema(), src, path, what);
  r.check_keys();
  MaterialSpec m;
  m.name = r.string("name");
  check_name(r, "name", m.name);
  m.density = r.real("density");
  m.viscosity = r.real("viscosity");
  m.pressure_cutoff = r.real("pressure_cutoff");
  m.initial_energy = r.real("initial_energy");
  if (const toml::table* av = r.table("artificial_viscosity")) {
    ParameterReader ar(*av, av_schema(), src, path + ".artificial_viscosity",
                       "[material.artificial_viscosity] of '" + name + "'");
    ar.check_keys();
    m.av.a = ar.real("a");
    m.av.b = ar.real("b");
  }
  const toml::table* eos = r.table("eos");
  m.eos = read_eos(*eos, src, path + ".eos", "[material.eos] of '" + name + "'", m.density);
  return m;
}

// Volume of the shape per D^3 for a cylinder of aspect ratio ar (physics.md §1).
double volume_per_d3(const std::string& shape, double ar) {
  constexpr double pi = std::numbers::pi;
  if (shape == "cylinder") return pi * ar / 4.0;
  if (shape == "hemi_cylinder") return pi / 6.0 + pi * (ar - 1.0) / 4.0;
  return pi / 6.0;  // sphere
}

BodySpec read_body(const toml::table& t, const SceneSource& src, const std::string& name,
                   const std::vector<MaterialSpec>& materials) {
  ParameterReader r(t, body_schema(), src, "body." + name, "[[body]] '" + name + "'");
  r.check_keys();
  BodySpec b;
  b.name = r.string("name");
  check_name(r, "name", b.name);
  b.material = r.string("material");
  const MaterialSpec* mat = nullptr;
  std::vector<std::string> defined;
  for (const auto& m : materials) {
    defined.push_back(m.name);
    if (m.name == b.material) mat = &m;
  }
  if (!mat)
    r.fail_at("material", "body '" + b.name + "' names material '" + b.material +
                              "' which no [[material]] defines (defined: " + join(defined) + ")");
  b.shape = r.string("shape");
  b.pitch = r.real("pitch");
  b.mass = r.real("mass");
  b.diameter = r.real("diameter");
  b.length = r.real("length");
  b.aspect_ratio = r.real("aspect_ratio");
  b.position = r.vector3("position");
  b.direction = unit_vector(r, "direction");

  auto not_for_shape = [&](const char* key) {
    if (r.has(key))
      r.fail_at(key, "key '" + std::string(key) + "' does not apply to shape \"" + b.shape + "\" in [[body]] '" +
                         b.name + "'");
  };
  double smallest = 0.0;  // smallest dimension, for the pitch check
  if (b.shape == "box") {
    for (const char* k : {"diameter", "length", "aspect_ratio"}) not_for_shape(k);
    const auto size = r.optional_vector3("box_size");
    if (!size)
      r.fail_table("missing key 'box_size' in [[body]] '" + b.name +
                   "' (shape \"box\": edge lengths [x, y, z] in m, each > 0)");
    for (double x : *size)
      if (!(x > 0.0)) r.fail_value("box_size", "every edge must be > 0 m");
    b.box_size = *size;
    smallest = std::min({b.box_size[0], b.box_size[1], b.box_size[2]});
  } else {
    not_for_shape("box_size");
    if (b.shape == "sphere") {
      not_for_shape("length");
      not_for_shape("aspect_ratio");
    } else {
      if (b.diameter > 0.0 && b.length > 0.0 && r.has("aspect_ratio"))
        r.fail_at("aspect_ratio",
                  "give two of diameter, length and aspect_ratio in [[body]] '" + b.name + "', not all three");
      if (b.shape == "hemi_cylinder" && b.aspect_ratio < 1.0)
        r.fail_value("aspect_ratio", "must be >= 1 for a hemi_cylinder (the two end caps take one diameter)");
      if (b.diameter > 0.0 && b.length == 0.0) b.length = b.aspect_ratio * b.diameter;
      if (b.length > 0.0 && b.diameter == 0.0) b.diameter = b.length / b.aspect_ratio;
      if (b.shape == "hemi_cylinder" && b.length < b.diameter)
        r.fail_value("length", "must be >= diameter (" + format_number(b.diameter) + " m) for a hemi_cylinder");
    }
    if (b.diameter > 0.0) {
      smallest = b.shape == "sphere" ? b.diameter : std::min(b.diameter, b.length);
    } else {
      const double ar = b.shape == "sphere" ? 1.0 : b.aspect_ratio;
      const double d = std::cbrt(b.mass / (mat->density * volume_per_d3(b.shape, ar)));
      smallest = b.shape == "sphere" ? d : std::min(d, ar * d);
    }
  }
  // With the size fixed the mass still wins (the generator scales the
  // particle mass); a large mismatch with the material density is almost
  // always a unit slip, so it is refused.
  if (b.shape == "box" || b.diameter > 0.0) {
    constexpr double pi = std::numbers::pi;
    double volume = 0.0;
    if (b.shape == "box")
      volume = b.box_size[0] * b.box_size[1] * b.box_size[2];
    else if (b.shape == "sphere")
      volume = pi * std::pow(b.diameter, 3) / 6.0;
    else if (b.shape == "cylinder")
      volume = pi * b.diameter * b.diameter * b.length / 4.0;
    else
      volume = pi * std::pow(b.diameter, 3) / 6.0 + pi * b.diameter * b.diameter * (b.length - b.diameter) / 4.0;
    const double implied = b.mass / volume;
    if (implied > 2.0 * mat->density || implied < 0.5 * mat->density)
      r.fail_value("mass", "in the given size (" + format_number(volume) + " m^3) implies a density of " +
                               format_number(implied) + " kg/m^3, more than a factor 2 from material '" + mat->name +
                               "' (" + format_number(mat->density) +
                               " kg/m^3); check the units of mass and size (the mass wins, the size is kept)");
  }
  if (b.pitch > 0.5 * smallest)
    r.fail_value("pitch", "must be at most half the body's smallest dimension (" + format_number(smallest) +
                              " m) so that at least two particles span it");

  const auto velocity = r.optional_vector3("velocity");
  const auto speed = r.optional_real("speed");
  if (velocity && speed) r.fail_at("speed", "give either velocity or speed in [[body]] '" + b.name + "', not both");
  if (!velocity && !speed)
    r.fail_table("missing key 'velocity' or 'speed' in [[body]] '" + b.name +
                 "' (velocity = [vx, vy, vz] m/s, or speed in m/s along direction)");
  if (velocity)
    b.velocity = *velocity;
  else
    for (int k = 0; k < 3; ++k) b.velocity[k] = *speed * b.direction[k];
  return b;
}

WallSpec read_wall(const toml::table& t, const SceneSource& src, const std::string& name) {
  ParameterReader r(t, wall_schema(), src, "wall." + name, "[[wall]] '" + name + "'");
  r.check_keys();
  WallSpec w;
  w.name = r.string("name");
  check_name(r, "name", w.name);
  w.point = r.vector3("point");
  w.normal = unit_vector(r, "normal");
  w.pressure_disc_radius = r.real("pressure_disc_radius");
  return w;
}

ProbeSpec read_probe(const toml::table& t, const SceneSource& src, const std::string& name) {
  ParameterReader r(t, probe_schema(), src, "probe." + name, "[[probe]] '" + name + "'");
  r.check_keys();
  ProbeSpec p;
  p.name = r.string("name");
  check_name(r, "name", p.name);
  p.type = r.string("type");
  p.point = r.vector3("point");
  p.normal = unit_vector(r, "normal");
  p.splitter_radius = r.real("splitter_radius");
  p.outer_radius = r.real("outer_radius");
  p.voxel_size = r.real("voxel_size");
  if (p.outer_radius < p.splitter_radius)
    r.fail_at("outer_radius", "probe." + name + ".outer_radius = " + format_number(p.outer_radius) +
                                  " m: must be >= splitter_radius (" + format_number(p.splitter_radius) + " m)");
  return p;
}

/// The blade of a [[shell]] with count = N turned about its axis to each of
/// N equal angles: parts <name>_1 (the table's own radial) .. <name>_N.
std::vector<ShellSpec> blade_row(const ShellSpec& s, int count) {
  if (count == 1) return {s};
  const auto& a = s.axis;  // unit, perpendicular to the unit radial
  const auto& r = s.radial;
  const std::array<double, 3> t{a[1] * r[2] - a[2] * r[1], a[2] * r[0] - a[0] * r[2], a[0] * r[1] - a[1] * r[0]};
  std::vector<ShellSpec> row;
  for (int k = 0; k < count; ++k) {
    ShellSpec b = s;
    b.group = s.name;
    b.name = s.name + "_" + std::to_string(k + 1);
    const double angle = 2.0 * std::numbers::pi * k / count;
    for (int i = 0; i < 3; ++i) b.radial[i] = std::cos(angle) * r[i] + std::sin(angle) * t[i];
    row.push_back(std::move(b));
  }
  return row;
}

std::vector<ShellSpec> read_shell(const toml::table& t, const SceneSource& src, const std::string& name) {
  ParameterReader r(t, shell_schema(), src, "shell." + name, "[[shell]] '" + name + "'");
  r.check_keys();
  ShellSpec s;
  s.name = r.string("name");
  check_name(r, "name", s.name);
  s.where = r.where_table();
  s.generator = r.string("generator");
  s.element_size = r.real("element_size");
  const bool plate = s.generator == "plate";
  const char* plate_keys[] = {"length", "width", "origin", "e_length", "e_width"};
  const char* blade_keys[] = {"r_root",
                              "r_tip",
                              "chord_root",
                              "chord_tip",
                              "twist_root",
                              "twist_tip",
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
  for (const char* k : plate ? std::span<const char* const>(blade_keys) : std::span<const char* const>(plate_keys))
    if (r.has(k))
      r.fail_at(k, "key '" + std::string(k) + "' does not apply to generator \"" + s.generator + "\" in [[shell]] '" +
                       s.name + "'");
  if (plate) {
    s.length = r.real("length");
    s.width = r.real("width");
    if (!(s.length > 0.0)) r.fail_value("length", "must be > 0 m for a plate");
    if (!(s.width > 0.0)) r.fail_value("width", "must be > 0 m for a plate");
    s.origin = r.vector3("origin");
    s.e_length = unit_vector(r, "e_length");
    s.e_width = unit_vector(r, "e_width");
    double dot = 0.0;
    for (int k = 0; k < 3; ++k) dot += s.e_length[k] * s.e_width[k];
    if (std::abs(dot) > 1e-9) r.fail_value("e_width", "must be perpendicular to e_length");
    if (s.element_size > std::min(s.length, s.width))
      r.fail_value("element_size",
                   "must not exceed the plate's smaller edge (" + format_number(std::min(s.length, s.width)) + " m)");
  } else {
    s.r_root = r.real("r_root");
    s.r_tip = r.real("r_tip");
    s.chord_root = r.real("chord_root");
    s.chord_tip = r.real("chord_tip");
    if (!(s.r_tip > s.r_root)) r.fail_value("r_tip", "must exceed r_root (" + format_number(s.r_root) + " m)");
    if (!(s.chord_root > 0.0)) r.fail_value("chord_root", "must be > 0 m for a blade");
    if (!(s.chord_tip > 0.0)) r.fail_value("chord_tip", "must be > 0 m for a blade");
    s.twist_root_deg = r.real("twist_root");
    s.twist_tip_deg = r.real("twist_tip");
    s.twist_shape = r.string("twist_shape");
    s.hub_centre = r.vector3("hub_centre");
    s.axis = unit_vector(r, "axis");
    s.radial = unit_vector(r, "radial");
    s.omega = r.real("omega");
    s.preload = r.boolean("preload");
    s.preload_damping = r.real("preload_damping");
    s.preload_tolerance = r.real("preload_tolerance");
    if (s.twist_shape == "running" && !(s.omega != 0.0 && s.preload))
      r.fail_value("twist_shape", "needs a turning, preloaded blade (omega != 0, preload = true)");
    if (const std::string file = r.string("preload_file"); !file.empty()) {
      const std::filesystem::path scene_dir = std::filesystem::path(src.file).parent_path();
      s.preload_file = (scene_dir / file).lexically_normal().string();
      toml::table fingerprint = t;
      fingerprint.erase("preload_file");
      std::ostringstream text;
      text << fingerprint;
      s.table_text = text.str();
    }
    s.leading_edge_width = r.real("leading_edge_width");
    s.leading_edge_material = r.string("leading_edge_material");
    s.leading_edge_thickness = r.real("leading_edge_thickness");
    s.leading_edge_thickness_points = static_cast<int>(r.integer("leading_edge_thickness_points"));
    s.leading_edge_strain_limit = r.real("leading_edge_strain_limit");
    if (s.leading_edge_width > 0.0) {
      const double chord = std::max(s.chord_root, s.chord_tip);
      if (!(s.leading_edge_width < chord))
        r.fail_value("leading_edge_width", "must be below the blade's chord (" + format_number(chord) + " m)");
      if (!(s.leading_edge_thickness > 0.0))
        r.fail_value("leading_edge_thickness", "must be > 0 m when leading_edge_width is set");
    } else {
      for (const char* k : {"leading_edge_material", "leading_edge_thickness", "leading_edge_thickness_points",
                            "leading_edge_strain_limit"})
        if (r.has(k)) r.fail_at(k, "key '" + std::string(k) + "' needs leading_edge_width > 0");
    }
    double along = 0.0;
    for (int k = 0; k < 3; ++k) along += s.axis[k] * s.radial[k];
    if (std::abs(along) > 1e-9) r.fail_value("radial", "must be perpendicular to axis");
  }
  const int count = static_cast<int>(r.integer("count"));
  s.material = r.string("material");
  s.thickness = r.real("thickness");
  s.thickness_points = static_cast<int>(r.integer("thickness_points"));
  s.ply_thickness = r.real("ply_thickness");
  if (const toml::node* layup = r.node("layup")) {
    const toml::array* arr = layup->as_array();
    if (!arr || arr->empty()) r.fail_value("layup", "must be a non-empty array of ply angles in degrees");
    for (const auto& v : *arr) {
      std::optional<double> a;
      if (auto i = v.as_integer()) a = static_cast<double>(i->get());
      if (auto f = v.as_floating_point()) a = f->get();
      if (!a || !(std::abs(*a) <= 180.0))
        r.fail_value("layup", "every ply angle must be a number in [-180, 180] degrees");
      s.layup_deg.push_back(*a);
    }
  }
  const bool ply_material = std::find(kPlyMaterials.begin(), kPlyMaterials.end(), s.material) != kPlyMaterials.end();
  if (ply_material) {
    if (s.layup_deg.empty())
      r.fail_table("missing key 'layup' in [[shell]] '" + s.name + "' (material '" + s.material +
                   "' is a ply material)");
    if (r.has("thickness")) r.fail_at("thickness", "give ply_thickness and layup for a laminate, not thickness");
    if (!(s.ply_thickness > 0.0)) r.fail_value("ply_thickness", "must be > 0 m for a laminate");
  } else {
    if (r.has("layup") || r.has("ply_thickness"))
      r.fail_at(r.has("layup") ? "layup" : "ply_thickness",
                "material '" + s.material + "' is a metal: give thickness, not a lay-up");
    if (!(s.thickness > 0.0)) r.fail_value("thickness", "must be > 0 m for a metal section");
  }
  s.formulation = r.string("formulation");
  s.hourglass = r.string("hourglass");
  s.hourglass_coefficient = r.real("hourglass_coefficient");
  s.clamp = r.string_list("clamp");
  for (const auto& set : s.clamp) {
    const bool plate_set = set == "all" || set.rfind("x_", 0) == 0 || set.rfind("y_", 0) == 0;
    const bool blade_set = set == "all" || !plate_set;
    if ((plate && !plate_set) || (!plate && !blade_set))
      r.fail_value("clamp", "node set '" + set + "' does not exist on a " + s.generator);
  }
  s.erosion_failed_layers = static_cast<int>(r.integer("erosion_failed_layers"));
  s.erosion_strain_limit = r.real("erosion_strain_limit");
  s.erosion_time_step_ratio = r.real("erosion_time_step_ratio");
  s.mass_damping = r.real("mass_damping");
  return blade_row(s, count);
}

ContactSpec read_contact(const toml::table& t, const SceneSource& src, const std::string& name,
                         const std::vector<BodySpec>& bodies, const std::vector<MaterialSpec>& materials,
                         const std::vector<WallSpec>& walls, const std::vector<ShellSpec>& shells) {
  ParameterReader r(t, contact_schema(), src, "contact." + name, "[[contact]] '" + name + "'");
  r.check_keys();
  ContactSpec c;
  c.slave = r.string("slave");
  c.master = r.string("master");
  std::vector<std::string> names;
  const BodySpec* body = nullptr;
  for (const auto& b : bodies) {
    names.push_back(b.name);
    if (b.name == c.slave) body = &b;
  }
  if (!body)
    r.fail_at("slave", "contact '" + name + "' names slave '" + c.slave +
                           "' which no [[body]] defines (defined: " + join(names) + ")");
  names.clear();
  const WallSpec* wall = nullptr;
  for (const auto& w : walls) {
    names.push_back(w.name);
    if (w.name == c.master) wall = &w;
  }
  const ShellSpec* shell = nullptr;
  for (const auto& s : shells) {
    if (!s.group.empty() && !names.empty() && names.back() == s.group) continue;
    names.push_back(s.group.empty() ? s.name : s.group);
    if (s.name == c.master || s.group == c.master) shell = &s;
  }
  if (!wall && !shell)
    r.fail_at("master", "contact '" + name + "' names master '" + c.master +
                            "' which no [[wall]] or [[shell]] defines (defined: " + join(names) + ")");
  c.penalty_scale = r.real("penalty_scale");
  c.offset_factor = r.real("offset_factor");
  c.friction = r.real("friction");
  c.damping = r.real("damping");
  if (!wall) return c;  // a shell part has two contact faces: no side to start on
  double gap = 0.0;
  for (int k = 0; k < 3; ++k) gap += (body->position[k] - wall->point[k]) * wall->normal[k];
  if (gap < 0.0)
    r.fail_at("slave", "body '" + body->name + "' starts behind wall '" + wall->name + "': its nose is " +
                           format_number(gap) + " m along the wall normal (must be >= 0 m)");
  // The rest of the body (tail, sides) must start in front of the wall too:
  // particles behind it are pushed through at once by the penalty force.
  double density = 0.0;
  for (const auto& m : materials)
    if (m.name == body->material) density = m.density;
  try {
    const sph::Vec3 n(wall->normal[0], wall->normal[1], wall->normal[2]);
    const sph::Vec3 p(wall->point[0], wall->point[1], wall->point[2]);
    const double lowest = sph::lowest_point_along(body_geometry(*body, density), n) - n.normalized().dot(p);
    if (lowest < 0.0)
      r.fail_at("slave", "body '" + body->name + "' crosses wall '" + wall->name + "': part of it lies " +
                             format_number(-lowest) +
                             " m behind the wall (the whole body must start on the side the normal points to)");
  } catch (const std::invalid_argument&) {
    // A body that cannot be sized is reported by the generator with its own message.
  }
  return c;
}

// The elements of an array of tables, with their names; a wrong shape of
// the TOML (a [body] table where [[body]] is expected) is an error.
std::vector<std::pair<const toml::table*, std::string>> elements(const toml::table& root, const std::string& kind,
                                                                 const SceneSource& src) {
  std::vector<std::pair<const toml::table*, std::string>> out;
  const toml::node* n = root.get(kind);
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables())
    throw SceneError(where_node(src, n->source()) + ": '" + kind + "' must be an array of tables, written [[" + kind +
                     "]]");
  std::map<std::string, std::string> seen;  // name -> where
  for (const auto& e : *arr) {
    const toml::table& t = *e.as_table();
    const std::string name = element_name(kind, t);
    const std::string where = where_node(src, t.source());
    if (kind != "contact" && !t.contains("name"))
      throw SceneError(where + ": missing key 'name' in [[" + kind +
                       "]] (allowed: " + find_top(kind)->schema().key_list() + ")");
    if (auto it = seen.find(name); it != seen.end())
      throw SceneError(where + ": duplicate [[" + kind + "]] '" + name + "' (first defined at " + it->second +
                       "); names must be unique");
    seen.emplace(name, where);
    out.emplace_back(&t, name);
  }
  return out;
}

Scene read_scene(toml::table& root, const std::string& path, const std::vector<std::string>& overrides) {
  SceneSource src{path, {}};
  for (const auto& o : overrides) apply_override(root, o, src);

  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    const TopTable* top = find_top(key);
    if (!top)
      throw SceneError(where_node(src, k.source()) + ": unknown table or key '" + key +
                       "' at the top level (allowed: " + top_list() + ")");
    if (!top->array && !v.is_table())
      throw SceneError(where_node(src, v.source()) + ": '" + key + "' must be a table, written [" + key + "]");
  }

  Scene scene;
  scene.path = path;
  const toml::table* run = root["run"].as_table();
  if (!run) throw SceneError(path + ": missing table [run] (end_time is required)");
  scene.run = read_run(*run, src, path);
  if (const toml::table* out = root["output"].as_table()) scene.output = read_output(*out, src);

  for (const auto& [t, name] : elements(root, "material", src)) scene.materials.push_back(read_material(*t, src, name));
  const auto bodies = elements(root, "body", src);
  if (bodies.empty()) throw SceneError(path + ": no [[body]] defined; a scene needs at least one particle body");
  for (const auto& [t, name] : bodies) scene.bodies.push_back(read_body(*t, src, name, scene.materials));
  for (const auto& [t, name] : elements(root, "wall", src)) scene.walls.push_back(read_wall(*t, src, name));
  for (const auto& [t, name] : elements(root, "shell", src)) {
    for (ShellSpec& part : read_shell(*t, src, name)) {
      for (const auto& other : scene.shells)
        if (other.name == part.name || other.group == part.name || (!part.group.empty() && other.name == part.group))
          throw SceneError(part.where + ": [[shell]] part '" + part.name + "' has the name of another part; " +
                           "part names must be unique");
      scene.shells.push_back(std::move(part));
    }
    for (const auto& w : scene.walls)
      if (w.name == scene.shells.back().name || w.name == scene.shells.back().group)
        throw SceneError(scene.shells.back().where + ": [[shell]] '" + w.name +
                         "' has the name of a [[wall]]; contact masters must be unique");
  }
  if (!scene.shells.empty() && scene.run.integrator == "leapfrog") {
    // Shells step kick-drift-kick; the coupled step needs velocity Verlet.
    if (run->contains("integrator"))
      throw SceneError(
          ParameterReader(*run, run_schema(), src, "run", "[run]").where("integrator") +
          ": run.integrator = \"leapfrog\": a scene with [[shell]] parts needs \"velocity_verlet\" "
          "(shells step kick-drift-kick, and contact forces must act at the same time level on both sides)");
    scene.run.integrator = "velocity_verlet";
  }
  for (const auto& [t, name] : elements(root, "contact", src)) {
    const ContactSpec c = read_contact(*t, src, name, scene.bodies, scene.materials, scene.walls, scene.shells);
    bool group = false;
    for (const auto& part : scene.shells)
      if (part.group == c.master) {  // one contact per blade of the row
        ContactSpec per_part = c;
        per_part.master = part.name;
        scene.contacts.push_back(per_part);
        group = true;
      }
    if (!group) scene.contacts.push_back(c);
  }
  for (const auto& [t, name] : elements(root, "probe", src)) scene.probes.push_back(read_probe(*t, src, name));
  return scene;
}

std::string parse_error_message(const std::string& path, const toml::parse_error& e) {
  const auto& b = e.source().begin;
  return path + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
         ": malformed TOML: " + capped(std::string(e.description()));
}

toml::table parse_scene(std::string_view toml_text, const std::string& path) {
  check_scene_limits(toml_text, path);
  try {
    return toml::parse(toml_text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    throw SceneError(parse_error_message(path, e));
  }
}

std::string read_scene_file(const std::string& path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxSceneBytes)
    throw SceneError(path + ": the scene file is " + std::to_string(bytes) + " bytes; at most " +
                     std::to_string(kMaxSceneBytes) + " bytes (16 MiB) are read");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Leaf keys as --set paths (arrays of tables keyed by element name) with their TOML text.
void flatten(const toml::node& node, const std::string& key, const std::string& kind,
             std::map<std::string, std::string>& out) {
  if (const toml::table* t = node.as_table()) {
    for (auto&& [k, v] : *t)
      flatten(v, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()), std::string(k.str()), out);
    return;
  }
  if (const toml::array* a = node.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& e = *a->get(i)->as_table();
      const std::string name = element_name(kind, e);
      flatten(e, key + "." + (name.empty() ? std::to_string(i) : name), "", out);
    }
    return;
  }
  std::ostringstream os;
  node.visit([&](auto&& v) { os << v; });
  std::string text = os.str();
  for (char& c : text)
    if (c == '\n') c = ' ';  // one line per key
  out[key] = text;
}

}  // namespace

Scene load_scene_from_string(std::string_view toml_text, const std::string& path,
                             const std::vector<std::string>& overrides) {
  toml::table root = parse_scene(toml_text, path);
  return read_scene(root, path, overrides);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scene_from_string(read_scene_file(path), path, overrides);
}

SceneIdentity scene_identity(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root = parse_scene(read_scene_file(path), path);
  SceneSource src{path, {}};
  for (const auto& o : overrides) apply_override(root, o, src);
  SceneIdentity id;
  flatten(root, "", "", id.entries);
  return id;
}

std::string scene_reference() {
  std::string s;
  for (const auto& t : kTopTables) {
    s += t.schema().document();
    if (std::string(t.name) == "material") {
      s += av_schema().document();
      for (const auto& type : kEosTypes) s += eos_schema(type).document();
    }
  }
  return s;
}

}  // namespace foisph::cases
