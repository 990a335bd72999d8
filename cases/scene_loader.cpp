#include "cases/scene_loader.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <toml++/toml.h>
#include <Eigen/Geometry>

#include "cases/body_geometry.h"
#include "cases/ingestion/scene_keys.h"
#include "cases/particle_file.h"
#include "cases/scene_keys.h"
#include "contact/scene_keys.h"
#include "eos/scene_keys.h"
#include "shells/scene_keys.h"
#include "sph/scene_keys.h"

namespace foisph::cases {

namespace {

using schema::format_number;
using schema::name_list;
using schema::ParamDecl;
using schema::ParameterReader;
using schema::ParameterSchema;
using schema::ParamType;
using schema::SceneSource;
using schema::where_node;

// ---------------------------------------------------------------- tables
// The top-level tables; each module declares the keys of its own
// (<module>/scene_keys.h), the loader only composes them.

struct TopTable {
  const char* name;
  bool array;  // [[name]] rather than [name]
  const ParameterSchema& (*schema)();
};

const TopTable kTopTables[] = {
    {"run", false, run_schema},
    {"output", false, output_schema},
    {"material", true, sph::material_schema},
    {"body", true, sph::body_schema},
    {"wall", true, contact::wall_schema},
    {"contact", true, contact::contact_schema},
    {"probe", true, ingestion::probe_schema},
    {"shell", true, shells::shell_schema},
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
      fail("no [[" + seg[0] + "]] named '" + seg[1] + "' (defined: " + name_list(names) + ")" +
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
        for (const auto& t : eos::eos_types()) {
          known = known || eos::eos_schema(t).find(key);
          allowed += "\n  " + eos::eos_schema(t).header() + ": " + eos::eos_schema(t).key_list();
        }
      } else {
        known = sph::artificial_viscosity_schema().find(key) != nullptr;
        allowed = sph::artificial_viscosity_schema().key_list();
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

// ---------------------------------------------------------------- particle files

// A [[body]] with shape = "file": its particles, from the file named
// relative to the scene file. What the file does not give is the body's
// scene value: velocity (its velocity field), density, energy; a
// particle's mass is its density * pitch^3 without an m column.
void read_body_file(BodySpec& b, const toml::table& t, const SceneSource& src) {
  const ParameterReader r = schema::element_reader(t, sph::body_schema(), src, "body", b.name);
  const std::filesystem::path given(b.file);
  b.file_path = (given.is_absolute() ? given : std::filesystem::path(src.file).parent_path() / given).string();
  ParticleFileContents contents;
  try {
    contents = read_particle_file(b.file_path, b.snapshot);
  } catch (const ParticleFileError& e) {
    r.fail_value("file", e.what());
  }
  sph::FileParticles& P = contents.particles;
  if (!b.velocity_given && P.v.empty())
    r.fail_table("missing key 'velocity' or 'speed' in [[body]] '" + b.name + "': its particle file " +
                 contents.source + " gives no velocities (vx, vy, vz)");
  P.source = contents.source;
  if (P.v.empty()) P.from_scene.push_back("velocity");
  if (P.rho.empty()) P.from_scene.push_back("density");
  if (P.e.empty()) P.from_scene.push_back("energy");
  if (P.m.empty()) P.from_scene.push_back("mass (density * pitch^3)");
  if (P.m.empty()) {
    const double cell = b.pitch * b.pitch * b.pitch;
    P.m.resize(P.x.size());
    for (std::size_t i = 0; i < P.m.size(); ++i) P.m[i] = (P.rho.empty() ? b.initial_density : P.rho[i]) * cell;
  }
  b.mass = 0.0;
  for (double m : P.m) b.mass += m;
  b.particles = std::make_shared<const sph::FileParticles>(std::move(P));
}

// ---------------------------------------------------------------- cross-table checks

// A [[contact]] (its keys read by contact/) whose slave must be a [[body]]
// and whose master a [[wall]] or a [[shell]] part; a body must not start
// behind the wall it meets.
ContactSpec read_contact(const toml::table& t, const SceneSource& src, const std::string& name, const Scene& scene) {
  const ContactSpec c = contact::read_contact(t, src, name);
  const ParameterReader r = schema::element_reader(t, contact::contact_schema(), src, "contact", name);
  std::vector<std::string> names;
  const BodySpec* body = nullptr;
  for (const auto& b : scene.bodies) {
    names.push_back(b.name);
    if (b.name == c.slave) body = &b;
  }
  if (!body)
    r.fail_at("slave", "contact '" + name + "' names slave '" + c.slave +
                           "' which no [[body]] defines (defined: " + name_list(names) + ")");
  names.clear();
  const WallSpec* wall = nullptr;
  for (const auto& w : scene.walls) {
    names.push_back(w.name);
    if (w.name == c.master) wall = &w;
  }
  const shells::ScenePart* shell = nullptr;
  for (const auto& s : scene.shells) {
    if (!s.group.empty() && !names.empty() && names.back() == s.group) continue;
    names.push_back(s.group.empty() ? s.part.name : s.group);
    if (s.part.name == c.master || s.group == c.master) shell = &s;
  }
  if (!wall && !shell)
    r.fail_at("master", "contact '" + name + "' names master '" + c.master +
                            "' which no [[wall]] or [[shell]] defines (defined: " + name_list(names) + ")");
  if (!wall) return c;  // a shell part has two contact faces: no side to start on
  if (wall->treatment == "particles")
    r.fail_at("master", "contact '" + name + "' names wall '" + wall->name +
                            "', a wall of boundary particles: it acts through the SPH rates and takes no [[contact]]");
  double gap = 0.0;
  for (int k = 0; k < 3; ++k) gap += (body->position[k] - wall->point[k]) * wall->normal[k];
  if (gap < 0.0)
    r.fail_at("slave", "body '" + body->name + "' starts behind wall '" + wall->name + "': its nose is " +
                           format_number(gap) + " m along the wall normal (must be >= 0 m)");
  // The rest of the body (tail, sides) must start in front of the wall too:
  // particles behind it are pushed through at once by the penalty force.
  double density = 0.0;
  for (const auto& m : scene.materials)
    if (m.name == body->material) density = m.density;
  try {
    const sph::Vec3 n(wall->normal[0], wall->normal[1], wall->normal[2]);
    const sph::Vec3 p(wall->point[0], wall->point[1], wall->point[2]);
    const double lowest = lowest_point_along(*body, density, n) - n.normalized().dot(p);
    if (lowest < 0.0)
      r.fail_at("slave", "body '" + body->name + "' crosses wall '" + wall->name + "': part of it lies " +
                             format_number(-lowest) +
                             " m behind the wall (the whole body must start on the side the normal points to)");
  } catch (const std::invalid_argument&) {
    // A body that cannot be sized is reported by the generator with its own message.
  }
  return c;
}

// On a periodic axis every body must lie inside the domain box (its
// particles would otherwise overlap their own images across the face), and
// a wall must not cross the faces: a plane is invariant along a periodic
// axis only when its normal has no component on it.
void check_periodic_faces(const Scene& scene, const std::vector<std::pair<const toml::table*, std::string>>& bodies,
                          const std::vector<std::pair<const toml::table*, std::string>>& walls,
                          const SceneSource& src) {
  const std::array<bool, 3> periodic = scene.run.periodic_axes();
  for (std::size_t bi = 0; bi < scene.bodies.size(); ++bi) {
    const BodySpec& b = scene.bodies[bi];
    double density = 0.0;
    for (const auto& m : scene.materials)
      if (m.name == b.material) density = m.density;
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      sph::Vec3 e = sph::Vec3::Zero();
      e[k] = 1.0;
      const double lo = scene.run.domain_min[k], hi = scene.run.domain_max[k];
      const double tol = 1e-9 * (hi - lo);
      double body_lo = 0.0, body_hi = 0.0;
      try {
        body_lo = lowest_point_along(b, density, e);
        body_hi = -lowest_point_along(b, density, -e);
      } catch (const std::invalid_argument&) {
        break;  // a body that cannot be sized is reported by the generator with its own message
      }
      if (body_lo < lo - tol || body_hi > hi + tol)
        schema::element_reader(*bodies[bi].first, sph::body_schema(), src, "body", b.name)
            .fail_at(b.shape == "file" ? "file" : "position",
                     "body '" + b.name + "' spans " + format_number(body_lo) + " to " + format_number(body_hi) +
                         " m in " + "xyz"[k] + ", across a face of the periodic domain [" + format_number(lo) + ", " +
                         format_number(hi) + "] m (run.periodic): it must lie inside the box");
    }
  }
  for (std::size_t wi = 0; wi < scene.walls.size(); ++wi) {
    const WallSpec& w = scene.walls[wi];
    if (w.treatment == "particles" && !scene.run.periodic.empty()) {
      // Its layers continue across the periodic faces only when the plane's
      // rectangle tiles the periodic box exactly (the end wall of a tube
      // periodic across its cross-section); a box wall never does.
      auto reader = schema::element_reader(*walls[wi].first, contact::wall_schema(), src, "wall", w.name);
      if (w.shape != "plane")
        reader.fail_at("shape", "wall '" + w.name + "' of boundary particles in a scene with periodic axes must be a "
                                                    "\"plane\" that spans the periodic box (a box wall would cross its faces)");
      const sph::Vec3 n = sph::Vec3(w.normal[0], w.normal[1], w.normal[2]).normalized();
      const sph::Vec3 u = sph::Vec3(w.u[0], w.u[1], w.u[2]).normalized(), v = n.cross(u);
      for (int k = 0; k < 3; ++k) {
        if (!periodic[k]) continue;
        const double lo = scene.run.domain_min[k], hi = scene.run.domain_max[k], tol = 1e-9 * (hi - lo);
        const double edge = std::abs(u[k]) > 0.5 ? w.extent[0] : w.extent[1];
        const bool aligned = std::abs(std::abs(u[k]) + std::abs(v[k]) - 1.0) < 1e-9 &&
                             (std::abs(u[k]) < 1e-9 || std::abs(v[k]) < 1e-9);
        if (!aligned || std::abs(w.point[k] - 0.5 * (lo + hi)) > tol || std::abs(edge - (hi - lo)) > tol)
          reader.fail_at("extent", "wall '" + w.name + "' of boundary particles: extent must span the periodic box along " +
                                       "xyz"[k] + " (run.periodic): an edge (u or normal x u) along " + "xyz"[k] +
                                       " of length " + format_number(hi - lo) + " m centred at " +
                                       format_number(0.5 * (lo + hi)) + " m, so that its layers tile the faces");
      }
    }
    for (int k = 0; k < 3; ++k)
      if (periodic[k] && std::abs(w.normal[k]) > 1e-12)
        schema::element_reader(*walls[wi].first, contact::wall_schema(), src, "wall", w.name)
            .fail_at("normal", "wall '" + w.name + "' crosses the periodic faces in " + "xyz"[k] +
                                   " (run.periodic): its normal must have no " + "xyz"[k] + " component");
  }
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

  for (const auto& [t, name] : elements(root, "material", src))
    scene.materials.push_back(sph::read_material(*t, src, name));
  const auto bodies = elements(root, "body", src);
  for (const auto& [t, name] : bodies) {
    scene.bodies.push_back(sph::read_body(*t, src, name, scene.materials));
    BodySpec& b = scene.bodies.back();
    if (b.shape == "file") read_body_file(b, *t, src);
  }
  const auto walls = elements(root, "wall", src);
  for (const auto& [t, name] : walls) scene.walls.push_back(contact::read_wall(*t, src, name));
  check_periodic_faces(scene, bodies, walls, src);
  for (const auto& [t, name] : elements(root, "shell", src)) {
    for (shells::ScenePart& part : shells::read_shell(*t, src, name)) {
      const std::string& part_name = part.part.name;
      for (const auto& other : scene.shells)
        if (other.part.name == part_name || other.group == part_name ||
            (!part.group.empty() && other.part.name == part.group))
          throw SceneError(part.where + ": [[shell]] part '" + part_name + "' has the name of another part; " +
                           "part names must be unique");
      scene.shells.push_back(std::move(part));
    }
    for (const auto& w : scene.walls)
      if (w.name == scene.shells.back().part.name || w.name == scene.shells.back().group)
        throw SceneError(scene.shells.back().where + ": [[shell]] '" + w.name +
                         "' has the name of a [[wall]]; contact masters must be unique");
  }
  // A shell-only scene (a coupon, a spinning blade) has no particles.
  if (bodies.empty() && scene.shells.empty())
    throw SceneError(path + ": no [[body]] or [[shell]] defined; a scene needs a particle body or a shell part");
  if (bodies.empty())
    for (std::size_t wi = 0; wi < scene.walls.size(); ++wi)
      if (scene.walls[wi].treatment == "particles")
        throw SceneError(where_node(src, walls[wi].first->source()) + ": [[wall]] '" + scene.walls[wi].name +
                         "' has treatment = \"particles\", whose layers are laid on the lattice of a [[body]]; "
                         "this scene has none");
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
    const ContactSpec c = read_contact(*t, src, name, scene);
    bool group = false;
    for (const auto& part : scene.shells)
      if (part.group == c.master) {  // one contact per blade of the row
        ContactSpec per_part = c;
        per_part.master = part.part.name;
        scene.contacts.push_back(per_part);
        group = true;
      }
    if (!group) scene.contacts.push_back(c);
  }
  for (const auto& [t, name] : elements(root, "probe", src))
    scene.probes.push_back(ingestion::read_probe(*t, src, name));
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
      s += sph::artificial_viscosity_schema().document();
      for (const auto& type : eos::eos_types()) s += eos::eos_schema(type).document();
    }
  }
  return s;
}

}  // namespace foisph::cases
