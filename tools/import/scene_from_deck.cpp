#include "tools/import/scene_from_deck.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "shells/gmsh/msh_file.h"
#include "shells/materials.h"
#include "tools/import/scene_text.h"

namespace foisph::deck {
namespace {

namespace fs = std::filesystem;

std::string part_name(const Part& p) {
  std::string s;
  for (char c : p.title)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!s.empty() && s.back() != '_')
      s += '_';
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) s = "part_" + std::to_string(p.id);
  return s;
}

std::string percent(double fraction) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * fraction);
  return b;
}

double field(const Material& m, const char* name) {
  const auto it = m.fields.find(name);
  return it == m.fields.end() ? 0.0 : it->second;
}

/// A MAT_054 card mapped onto foisph's ply fields (docs/physics.md §6), the
/// library ply nearest to it, and the report of each field.
std::string map_composite(const Material& m, std::vector<std::string>& report) {
  const std::string tag = "*MAT_ENHANCED_COMPOSITE_DAMAGE " + std::to_string(m.id);
  const double EA = field(m, "EA"), EB = field(m, "EB");
  if (!(EA > 0.0 && EB > 0.0)) fail(m.where, "MAT_ENHANCED_COMPOSITE_DAMAGE", "EA and EB must be > 0");
  shells::OrthotropicPly ply;
  ply.E1 = EA;
  ply.E2 = EB;
  ply.nu12 = field(m, "PRBA") * EA / EB;  // PRBA is the minor ratio nu_ba = nu21
  ply.G12 = field(m, "GAB");
  ply.G23 = field(m, "GBC");
  ply.G13 = field(m, "GCA");
  ply.rho = field(m, "RO");
  ply.Xt = field(m, "XT");
  ply.Xc = field(m, "XC");
  ply.Yt = field(m, "YT");
  ply.Yc = field(m, "YC");
  ply.Sc = field(m, "SC");
  ply.beta = field(m, "BETA");
  const std::vector<std::tuple<const char*, const char*, double shells::OrthotropicPly::*>> mapped{
      {"EA", "E1", &shells::OrthotropicPly::E1},
      {"EB", "E2", &shells::OrthotropicPly::E2},
      {"PRBA", "nu12 = PRBA EA/EB", &shells::OrthotropicPly::nu12},
      {"GAB", "G12", &shells::OrthotropicPly::G12},
      {"GBC", "G23", &shells::OrthotropicPly::G23},
      {"GCA", "G13", &shells::OrthotropicPly::G13},
      {"RO", "rho", &shells::OrthotropicPly::rho},
      {"XT", "Xt", &shells::OrthotropicPly::Xt},
      {"XC", "Xc", &shells::OrthotropicPly::Xc},
      {"YT", "Yt", &shells::OrthotropicPly::Yt},
      {"YC", "Yc", &shells::OrthotropicPly::Yc},
      {"SC", "Sc", &shells::OrthotropicPly::Sc},
      {"BETA", "beta", &shells::OrthotropicPly::beta}};
  // The nearest library ply: smallest largest relative difference of the mapped fields.
  std::string best;
  double best_diff = 1e300;
  const shells::MaterialLibrary library = shells::builtin_materials();
  for (const auto& [name, material] : library) {
    const auto* lib = std::get_if<shells::OrthotropicPly>(&material);
    if (!lib) continue;
    double worst = 0.0;
    for (const auto& [deck_field, ply_field, member] : mapped) {
      // Stiffness, density and strengths decide; G23, G13 (0 in a library file: G12) and beta do not.
      if (member == &shells::OrthotropicPly::G23 || member == &shells::OrthotropicPly::G13 ||
          member == &shells::OrthotropicPly::beta)
        continue;
      const double a = ply.*member, b = (*lib).*member;
      if (std::max(std::abs(a), std::abs(b)) > 0.0)
        worst = std::max(worst, std::abs(a - b) / std::max(std::abs(a), std::abs(b)));
    }
    if (worst < best_diff) best_diff = worst, best = name;
  }
  const auto& lib = std::get<shells::OrthotropicPly>(library.at(best));
  report.push_back(tag + ": mapped to the ply fields of docs/physics.md §6; the scene names library ply '" + best +
                   "' (largest difference of E1, E2, nu12, G12, rho and the strengths " + percent(best_diff) + "):");
  for (const auto& [deck_field, ply_field, member] : mapped)
    report.push_back("  " + std::string(deck_field) + " -> " + ply_field + " = " + format_number(ply.*member) +
                     " (library " + format_number(lib.*member) + ")");
  for (const char* dropped :
       {"EC",    "PRCA", "PRCB",   "KFAIL", "AOPT",  "2WAY",   "TI",     "XP",  "YP",  "ZP",     "A1",
        "A2",    "A3",   "MANGLE", "V1",    "V2",    "V3",     "D1",     "D2",  "D3",  "DFAILM", "DFAILS",
        "TFAIL", "ALPH", "SOFT",   "FBRT",  "YCFAC", "DFAILT", "DFAILC", "EFS", "CRIT"})
    if (const double v = field(m, dropped); v != 0.0)
      report.push_back("  dropped " + std::string(dropped) + " = " + format_number(v) +
                       " (not modelled: plane-stress plies, element-edge material axes, Chang-Chang failure "
                       "without softening parameters)");
  return best;
}

class SceneBuilder {
 public:
  SceneBuilder(const Deck& d, const fs::path& out) : d_(d), out_(out) {}

  ImportResult build() {
    if (!(d_.end_time > 0.0))
      throw DeckError(d_.path + ": *CONTROL_TERMINATION (ENDTIM > 0) is required: the scene needs an end time");
    SceneTable& run = text_.section("run", "");
    run.set("end_time", format_number(d_.end_time));
    if (d_.tssfac > 0.0) run.set("cfl", format_number(d_.tssfac));
    run.set("integrator", d_.shells.empty() ? "\"leapfrog\"" : "\"velocity_verlet\"");
    text_.section("output", "");
    for (const auto& [id, p] : d_.parts)
      if (d_.sph_sections.contains(p.section)) sph_part(p);
    for (const auto& [id, p] : d_.parts)
      if (d_.shell_sections.contains(p.section)) shell_part(p);
    // A body's pitch given by a "$ foisph:" line sizes its contact gaps.
    for (const auto& [key, value] : d_.foisph_settings)
      for (auto& [body, pitch] : pitch_)
        if (key == "body." + body + ".pitch") pitch = std::strtod(value.c_str(), nullptr);
    for (std::size_t k = 0; k < d_.walls.size(); ++k) wall(d_.walls[k], k);
    for (const Contact& c : d_.contacts) contact(c);
    for (const auto& [key, value] : d_.foisph_settings) text_.apply(key, value, d_.path);
    r_.report.insert(r_.report.begin(), "foisph import of " + d_.path + " (units: " + d_.units + ")");
    for (const std::string& line : d_.dropped) r_.report.push_back("dropped " + line);
    for (const auto& [name, where] : d_.unsupported) {
      std::string line = "*" + name + " at";
      for (const std::string& w : where) line += " " + w;
      r_.unsupported.push_back(line);
      r_.report.push_back("not read: " + line);
    }
    r_.scene_text = "# Scene imported from the keyword deck " + fs::path(d_.path).filename().string() +
                    " by `foisph import`; what was mapped or dropped: import_report.txt.\n\n" + text_.str();
    return r_;
  }

 private:
  std::vector<long> set_nodes(long set) const {
    if (set == 0) {
      std::vector<long> all;
      for (const auto& [id, x] : d_.nodes) all.push_back(id);
      return all;
    }
    return d_.node_sets.at(set);
  }

  void sph_part(const Part& p) {
    const std::string name = part_name(p);
    const Material& m = d_.materials.at(p.material);
    const std::string tag = "*PART " + std::to_string(p.id) + " '" + name + "'";
    if (m.type != "NULL") fail(p.where, "PART", "SPH part " + std::to_string(p.id) + " needs *MAT_NULL");
    if (p.eos == 0) fail(p.where, "PART", "SPH part " + std::to_string(p.id) + " needs an EOS (*EOS_GRUNEISEN)");
    const GruneisenEos& e = d_.eos.at(p.eos);
    const double rho0 = field(m, "RO");
    if (!(rho0 > 0.0)) fail(m.where, "MAT_NULL", "RO must be > 0");
    const double rho = e.V0 > 0.0 ? rho0 / e.V0 : rho0;
    const double energy = e.E0 / rho0;  // E0 is per unit reference volume
    SceneTable& mat = text_.section("material", name);
    mat.set("name", quote(name));
    mat.set("density", format_number(rho0));
    mat.set("viscosity", format_number(field(m, "MU")));
    mat.set("pressure_cutoff", format_number(-std::min(0.0, field(m, "PC"))));
    mat.set("initial_energy", format_number(energy));
    SceneTable& eos = mat.sub("eos");
    eos.set("type", "\"gruneisen\"");
    eos.set("C", format_number(e.C));
    eos.set("S1", format_number(e.S1));
    eos.set("S2", format_number(e.S2));
    eos.set("S3", format_number(e.S3));
    eos.set("gamma0", format_number(e.GAMAO));
    eos.set("a", format_number(e.A));
    r_.report.push_back(tag + ": *MAT_NULL " + std::to_string(m.id) +
                        " RO -> density, MU -> viscosity, -PC -> pressure_cutoff; *EOS_GRUNEISEN " +
                        std::to_string(e.id) + " C, S1, S2, S3, GAMAO -> gamma0, A -> a, E0/RO -> initial_energy");
    if (field(m, "PC") > 0.0)
      r_.report.push_back("  dropped PC = " + format_number(field(m, "PC")) + " (> 0: no tension limit)");
    for (const char* f : {"TEROD", "CEROD", "YM", "PR"})
      if (field(m, f) != 0.0)
        r_.report.push_back("  dropped " + std::string(f) + " = " + format_number(field(m, f)) +
                            " (no erosion or deviatoric stiffness for a fluid)");
    if (d_.q1 >= 0.0) {
      SceneTable& av = mat.sub("artificial_viscosity");
      av.set("a", format_number(d_.q2));
      av.set("b", format_number(d_.q1));
      r_.report.push_back("  *CONTROL_BULK_VISCOSITY Q2 -> artificial_viscosity.a (linear), Q1 -> b (quadratic)");
    }
    const SphSection& s = d_.sph_sections.at(p.section);
    SceneTable& run = text_.section("run", "");
    run.set("h_factor", format_number(s.cslh));
    run.set("h_min_ratio", format_number(s.hmin));
    run.set("h_max_ratio", format_number(s.hmax));

    // Particles with their velocities: *INITIAL_VELOCITY then *INITIAL_VELOCITY_GENERATION.
    std::map<long, Eigen::Vector3d> v;
    double mass = 0.0;
    std::vector<const SphElement*> elements;
    for (const SphElement& el : d_.sph)
      if (el.part == p.id) elements.push_back(&el), v[el.node] = Eigen::Vector3d::Zero(), mass += el.mass;
    if (elements.empty()) fail(p.where, "PART", "SPH part " + std::to_string(p.id) + " has no *ELEMENT_SPH nodes");
    for (const InitialVelocity& iv : d_.velocities) {
      if (iv.generation && iv.set == p.id)
        for (auto& [id, vi] : v) vi = iv.v + iv.omega * iv.axis.cross(d_.nodes.at(id) - iv.centre);
      if (!iv.generation)
        for (long id : set_nodes(iv.set))
          if (v.contains(id)) v[id] = iv.v;
    }
    const std::string csv = name + ".csv";
    std::ofstream out(out_ / csv);
    out << "x,y,z,vx,vy,vz,rho,e,m\n";
    for (const SphElement* el : elements) {
      const Eigen::Vector3d& x = d_.nodes.at(el->node);
      const Eigen::Vector3d& vi = v[el->node];
      out << format_number(x.x()) << ',' << format_number(x.y()) << ',' << format_number(x.z()) << ','
          << format_number(vi.x()) << ',' << format_number(vi.y()) << ',' << format_number(vi.z()) << ','
          << format_number(rho) << ',' << format_number(energy) << ',' << format_number(el->mass) << '\n';
    }
    if (!out) throw DeckError((out_ / csv).string() + ": cannot write the particle file");
    r_.files.push_back(csv);
    // The lattice pitch of equal particles: (m / rho)^(1/3).
    const double pitch = std::cbrt(mass / static_cast<double>(elements.size()) / rho);
    pitch_[name] = pitch;
    SceneTable& body = text_.section("body", name);
    body.set("name", quote(name));
    body.set("material", quote(name));
    body.set("shape", "\"file\"");
    body.set("file", quote(csv));
    body.set("pitch", format_number(pitch));
    if (s.sphini > 0.0) body.set("smoothing_length", format_number(s.sphini));
    r_.report.push_back(tag + ": " + std::to_string(elements.size()) + " particles, " + format_number(mass) +
                        " kg -> " + csv + "; pitch (m/rho)^(1/3) = " + format_number(pitch) + " m; *SECTION_SPH " +
                        std::to_string(s.id) + " CSLH -> run.h_factor, HMIN -> h_min_ratio, HMAX -> h_max_ratio" +
                        (s.sphini > 0.0 ? ", SPHINI -> body.smoothing_length" : ""));
    for (const SphElement* el : elements) body_of_node_[el->node] = name;
  }

  void shell_part(const Part& p) {
    const std::string name = part_name(p);
    const std::string tag = "*PART " + std::to_string(p.id) + " '" + name + "'";
    const ShellSection& s = d_.shell_sections.at(p.section);
    const Material& m = d_.materials.at(p.material);
    // The part's nodes in the deck's id order (a mesh numbered as it was
    // built, as `foisph export` writes it, comes back in its own order).
    shells::QuadMesh mesh;
    std::map<long, int> local;
    for (const ShellElement& e : d_.shells)
      if (e.part == p.id)
        for (long n : e.nodes) local.emplace(n, 0);
    for (auto& [id, index] : local) {
      index = static_cast<int>(mesh.x.size());
      mesh.x.push_back(d_.nodes.at(id));
    }
    for (const ShellElement& e : d_.shells)
      if (e.part == p.id)
        mesh.conn.push_back({local.at(e.nodes[0]), local.at(e.nodes[1]), local.at(e.nodes[2]), local.at(e.nodes[3])});
    if (mesh.conn.empty()) fail(p.where, "PART", "shell part " + std::to_string(p.id) + " has no *ELEMENT_SHELL");
    std::vector<std::string> clamp;
    for (const Spc& spc : d_.spcs) {
      std::vector<int> nodes;
      for (long id : spc.set ? d_.node_sets.at(spc.target) : std::vector<long>{spc.target})
        if (const auto it = local.find(id); it != local.end()) nodes.push_back(it->second);
      if (nodes.empty()) continue;
      const bool all_dofs = std::all_of(spc.dofs.begin(), spc.dofs.end(), [](bool b) { return b; });
      const std::string set = (spc.set ? "spc_set_" : "spc_node_") + std::to_string(spc.target);
      if (!all_dofs) {
        r_.report.push_back(tag + ": dropped *BOUNDARY_SPC at " + spc.where.str() +
                            " (not all six dofs: foisph's clamp fixes all six)");
        continue;
      }
      std::sort(nodes.begin(), nodes.end());
      mesh.node_sets[set] = nodes;
      clamp.push_back(set);
    }
    const std::string msh = name + ".msh";
    shells::gmsh::write_msh((out_ / msh).string(), mesh, name, shells::gmsh::MshEncoding::ascii);
    r_.files.push_back(msh);
    SceneTable& shell = text_.section("shell", name);
    shell.set("name", quote(name));
    shell.set("mesh", quote(msh));
    shell.set("mesh_units", "\"m\"");
    shell.set("formulation", s.elform == 16 ? "\"full_2x2\"" : "\"reduced_bt\"");
    if (s.elform != 2 && s.elform != 16)
      r_.report.push_back(tag + ": ELFORM = " + std::to_string(s.elform) +
                          " taken as reduced_bt (Belytschko-Tsay, ELFORM 2); full_2x2 is ELFORM 16");
    if (m.type == "ENHANCED_COMPOSITE_DAMAGE") {
      shell.set("material", quote(map_composite(m, r_.report)));
      std::string layup;
      std::vector<double> angles = s.angles_deg;
      if (angles.empty()) angles.assign(static_cast<std::size_t>(std::max(1, s.nip)), 0.0);
      for (double a : angles) layup += (layup.empty() ? "" : ", ") + format_number(a);
      shell.set("layup", "[" + layup + "]");
      shell.set("ply_thickness", format_number(s.thickness / static_cast<double>(angles.size())));
      r_.report.push_back(tag + ": *SECTION_SHELL " + std::to_string(s.id) + " NIP = " + std::to_string(s.nip) +
                          " plies, angles B1.. -> layup, T1..T4 mean / NIP -> ply_thickness");
    } else {
      fail(m.where, "MAT_" + m.type,
           "a shell part needs *MAT_ENHANCED_COMPOSITE_DAMAGE (part " + std::to_string(p.id) + ")");
    }
    if (!clamp.empty()) {
      std::string list;
      for (const std::string& c : clamp) list += (list.empty() ? "" : ", ") + quote(c);
      shell.set("clamp", "[" + list + "]");
    }
    for (const InitialVelocity& iv : d_.velocities)
      if (iv.generation && iv.set == p.id)
        r_.report.push_back(tag + ": dropped *INITIAL_VELOCITY_GENERATION at " + iv.where.str() +
                            " (a meshed [[shell]] part starts at rest)");
    shell_of_part_[p.id] = name;
    r_.report.push_back(tag + ": " + std::to_string(mesh.conn.size()) + " shells, " + std::to_string(mesh.x.size()) +
                        " nodes -> " + msh);
  }

  /// Bodies holding the nodes of `set` (0: every body).
  std::vector<std::string> bodies_of_set(long set) const {
    std::set<std::string> names;
    for (long id : set_nodes(set))
      if (const auto it = body_of_node_.find(id); it != body_of_node_.end()) names.insert(it->second);
    return {names.begin(), names.end()};
  }

  void wall(const RigidWall& w, std::size_t k) {
    const std::string name = w.heading.empty() ? "wall_" + std::to_string(k + 1) : w.heading;
    SceneTable& t = text_.section("wall", name);
    const Eigen::Vector3d n = (w.head - w.tail).normalized();
    t.set("name", quote(name));
    t.set("point", vec(w.tail));
    t.set("normal", vec(n));
    for (const std::string& body : bodies_of_set(w.nsid)) {
      SceneTable& c = text_.section("contact", body + "-" + name);
      c.set("slave", quote(body));
      c.set("master", quote(name));
      c.set("penalty_scale", format_number(w.rwksf));
      c.set("offset_factor", format_number(w.offset / pitch_.at(body)));
      c.set("friction", format_number(w.fric));
    }
    r_.report.push_back("*RIGIDWALL_PLANAR at " + w.where.str() + " -> [[wall]] '" + name +
                        "' (XT YT ZT -> point, head - tail -> normal) and a penalty [[contact]] per body of NSID: "
                        "RWKSF -> penalty_scale, OFFSET / pitch -> offset_factor, FRIC -> friction");
  }

  void contact(const Contact& k) {
    std::vector<std::string> slaves;
    if (k.sstyp == 4) {
      slaves = bodies_of_set(k.slave);
    } else if (k.sstyp == 3 && d_.parts.contains(k.slave)) {
      slaves = {part_name(d_.parts.at(k.slave))};
    } else {
      fail(k.where, "CONTACT_AUTOMATIC_NODES_TO_SURFACE",
           "SSTYP = " + std::to_string(k.sstyp) + " with SSID = " + std::to_string(k.slave) +
               ": the slave must be a node set (4) or an SPH part (3)");
    }
    if (k.mstyp != 3 || !shell_of_part_.contains(k.master))
      fail(k.where, "CONTACT_AUTOMATIC_NODES_TO_SURFACE",
           "MSTYP = " + std::to_string(k.mstyp) + " with MSID = " + std::to_string(k.master) +
               ": the master must be a shell part (3)");
    const std::string master = shell_of_part_.at(k.master);
    for (const std::string& body : slaves) {
      SceneTable& c = text_.section("contact", body + "-" + master);
      c.set("slave", quote(body));
      c.set("master", quote(master));
      c.set("penalty_scale", format_number(k.sfs));
      c.set("friction", format_number(k.fs));
      c.set("damping", format_number(k.vdc / 100.0));
      if (k.sst > 0.0) c.set("offset_factor", format_number(k.sst / pitch_.at(body)));
    }
    r_.report.push_back("*CONTACT_AUTOMATIC_NODES_TO_SURFACE at " + k.where.str() +
                        ": SFS -> penalty_scale (SF in k = SF m / dt^2), FS -> friction, VDC / 100 -> damping, "
                        "SST / pitch -> offset_factor; SFM, MST dropped (the shell side of the gap is t/2)");
  }

  static std::string quote(const std::string& s) { return "\"" + s + "\""; }
  static std::string vec(const Eigen::Vector3d& v) {
    return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
  }

  const Deck& d_;
  fs::path out_;
  SceneText text_;
  ImportResult r_;
  std::map<std::string, double> pitch_;
  std::map<long, std::string> body_of_node_;
  std::map<long, std::string> shell_of_part_;
};

}  // namespace

ImportResult import_deck(const Deck& deck, const std::string& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw DeckError(out_dir + ": cannot create the scene folder (" + ec.message() + ")");
  ImportResult r = SceneBuilder(deck, out_dir).build();
  auto write = [&](const std::string& file, const std::string& text) {
    std::ofstream out(fs::path(out_dir) / file);
    out << text;
    if (!out) throw DeckError((fs::path(out_dir) / file).string() + ": cannot write");
    r.files.push_back(file);
  };
  write("scene.toml", r.scene_text);
  std::string report;
  for (const std::string& line : r.report) report += line + "\n";
  write("import_report.txt", report);
  return r;
}

}  // namespace foisph::deck
