#include "tools/import/deck_from_scene.h"

#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "cases/body_geometry.h"
#include "cases/scene_loader.h"
#include "shells/materials.h"
#include "shells/mesh.h"
#include "tools/import/keyword_reader.h"
#include "tools/import/scene_text.h"

namespace foisph::deck {
namespace {

std::string join(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : ", ") + format_number(v);
  return s;
}

std::string toml_value(const toml::node& n) {
  std::ostringstream s;
  n.visit([&s](const auto& v) { s << v; });
  return s.str();
}

/// The keys of a scene table that the deck's cards hold; the others become "$ foisph:" lines.
const std::set<std::string>& card_keys(const std::string& table) {
  static const std::map<std::string, std::set<std::string>> keys{
      {"run", {"end_time", "cfl", "h_factor", "h_min_ratio", "h_max_ratio"}},
      {"output", {}},
      {"material", {"name", "density", "viscosity", "pressure_cutoff", "initial_energy"}},
      {"eos", {"type", "C", "S1", "S2", "S3", "gamma0", "a"}},
      {"artificial_viscosity", {"a", "b"}},
      {"wall", {"name", "point", "normal", "treatment"}},
      {"contact", {"slave", "master", "penalty_scale", "offset_factor", "friction"}},
      // the mesh (*NODE, *ELEMENT_SHELL), *SECTION_SHELL, MAT_054 and the clamps (*BOUNDARY_SPC_SET)
      {"shell",
       {"name", "generator", "length", "width", "origin", "element_size", "mesh", "mesh_units", "mesh_group",
        "material", "layup", "ply_thickness", "formulation", "clamp"}}};
  return keys.at(table);
}

class DeckWriter {
 public:
  DeckWriter(const std::string& path) : path_(path), scene_(cases::load_scene(path)) {
    try {
      table_ = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
      throw DeckError(path + ": " + std::string(e.description()));
    }
  }

  std::string write() {
    if (!scene_.probes.empty()) throw DeckError(path_ + ": [[probe]] tables have no keyword of the subset");
    out_ << "*KEYWORD\n$ units: m kg s\n*TITLE\n" << scene_.run.name << "\n";
    out_ << "*CONTROL_TERMINATION\n$ ENDTIM\n" << format_number(scene_.run.end_time) << "\n";
    out_ << "*CONTROL_TIMESTEP\n$ DTINIT, TSSFAC\n0.0, " << format_number(scene_.run.cfl) << "\n";
    if (scene_.materials.size() == 1) {
      const auto& av = scene_.materials[0].av;
      out_ << "*CONTROL_BULK_VISCOSITY\n$ Q1 (quadratic), Q2 (linear)\n" << join({av.b, av.a}) << "\n";
    }
    long node = 0;
    for (std::size_t b = 0; b < scene_.bodies.size(); ++b) body(b, node);
    for (const shells::ScenePart& part : scene_.shells) shell(part, node);
    walls();
    shell_contacts();
    settings();
    out_ << "*END\n";
    return out_.str();
  }

 private:
  void body(std::size_t b, long& node) {
    const cases::BodySpec& spec = scene_.bodies[b];
    const long id = static_cast<long>(b + 1);
    const cases::MaterialSpec* mat = nullptr;
    for (const auto& m : scene_.materials)
      if (m.name == spec.material) mat = &m;
    const auto* mg = std::get_if<eos::MieGruneisen>(&mat->eos);
    if (!mg)
      throw DeckError(path_ + ": material '" + mat->name + "': only a Gruneisen EOS has a keyword of the subset");
    if ((spec.initial_density > 0.0 && spec.initial_density != mat->density) ||
        (spec.initial_energy >= 0.0 && spec.initial_energy != mat->initial_energy))
      throw DeckError(path_ + ": body '" + spec.name + "': a per-body initial state has no keyword of the subset");
    if (spec.velocity_field == "radial")
      throw DeckError(path_ + ": body '" + spec.name + "': a radial velocity field has no keyword of the subset");
    const sph::GeneratedBody g = sph::generate_body(cases::body_geometry(spec, mat->density));
    out_ << "*PART\n"
         << spec.name << "\n$ PID, SECID, MID, EOSID\n"
         << id << ", " << id << ", " << id << ", " << id << "\n";
    // SPHINI: the generator's h = h_factor pitch, which a keyword reader
    // would otherwise work out from the particle spacing (and foisph from
    // each particle's volume m / rho, which is not pitch^3 for the exact
    // total mass).
    out_ << "*SECTION_SPH\n$ SECID, CSLH, HMIN, HMAX, SPHINI\n"
         << id << ", "
         << join(
                {scene_.run.h_factor, scene_.run.h_min_ratio, scene_.run.h_max_ratio, scene_.run.h_factor * spec.pitch})
         << "\n";
    out_ << "*MAT_NULL\n$ MID, RO, PC, MU\n"
         << id << ", " << join({mat->density, mat->pressure_cutoff > 0.0 ? -mat->pressure_cutoff : 0.0, mat->viscosity})
         << "\n";
    out_ << "*EOS_GRUNEISEN\n$ EOSID, C, S1, S2, S3, GAMAO, A, E0\n"
         << id << ", " << join({mg->C, mg->S1, mg->S2, mg->S3, mg->gamma0, mg->a, mat->initial_energy * mat->density})
         << "\n$ V0\n0.0\n";
    const long first = node + 1;
    out_ << "*NODE\n$ NID, X, Y, Z\n";
    for (const auto& x : g.x) out_ << ++node << ", " << join({x.x(), x.y(), x.z()}) << "\n";
    out_ << "*ELEMENT_SPH\n$ NID, PID, MASS\n";
    for (long n = first; n <= node; ++n) out_ << n << ", " << id << ", " << format_number(g.particle_mass) << "\n";
    out_ << "*SET_NODE_LIST\n" << id << "\n";
    std::vector<long> members;
    for (long n = first; n <= node; ++n) members.push_back(n);
    node_list(members);
    if (spec.velocity_field == "rotation") {
      out_ << "*INITIAL_VELOCITY_GENERATION\n$ ID, STYP, OMEGA, VX, VY, VZ\n"
           << id << ", 2, " << join({spec.field_speed, 0.0, 0.0, 0.0}) << "\n$ XC, YC, ZC, NX, NY, NZ\n"
           << join({spec.centre[0], spec.centre[1], spec.centre[2], spec.axis[0], spec.axis[1], spec.axis[2]}) << "\n";
    } else {
      out_ << "*INITIAL_VELOCITY\n$ NSID\n"
           << id << "\n$ VX, VY, VZ\n"
           << join({spec.velocity[0], spec.velocity[1], spec.velocity[2]}) << "\n";
    }
    body_set_[spec.name] = id;
    settings_.push_back("body." + spec.name + ".pitch = " + format_number(spec.pitch));
  }

  /// The node ids of a *SET_NODE_LIST, eight to a card.
  void node_list(const std::vector<long>& ids) {
    for (std::size_t k = 0; k < ids.size(); ++k) out_ << ids[k] << (k % 8 == 7 || k + 1 == ids.size() ? "\n" : ", ");
  }

  /// The pitch of body `name` (the contact gaps are offset_factor x pitch).
  double pitch_of(const std::string& name) const {
    for (const auto& b : scene_.bodies)
      if (b.name == name) return b.pitch;
    return 0.0;
  }

  /// A composite [[shell]] part: its mesh as *NODE + *ELEMENT_SHELL, one
  /// *SECTION_SHELL with a point per ply (ICOMP = 1, the ply angles), the
  /// ply material as MAT_054 and each clamp as a node set with
  /// *BOUNDARY_SPC_SET. Nodes are numbered in the mesh's order, which
  /// `foisph import` keeps.
  void shell(const shells::ScenePart& scene_part, long& node) {
    const shells::ShellPartSpec& p = scene_part.part;
    const std::string where = path_ + ": [[shell]] '" + p.name + "': ";
    if (!scene_part.group.empty() || p.rotation || !p.prescribed.empty())
      throw DeckError(where + "a blade row, a turning hub or prescribed nodes have no keyword of the subset");
    if (p.leading_edge) throw DeckError(where + "a leading-edge strip has no keyword of the subset");
    const auto* layup = std::get_if<shells::LayupSection>(&p.section);
    if (!layup || layup->plies.empty())
      throw DeckError(where + "only a composite lay-up (MAT_054) has a keyword of the subset");
    const shells::PlySpec& first = layup->plies.front();
    for (const shells::PlySpec& ply : layup->plies)
      if (ply.material != first.material || ply.thickness_m != first.thickness_m)
        throw DeckError(where + "one *SECTION_SHELL holds plies of one material and one thickness");
    const shells::MaterialLibrary library = shells::builtin_materials();
    const auto lib = library.find(first.material);
    const auto* ply = lib == library.end() ? nullptr : std::get_if<shells::OrthotropicPly>(&lib->second);
    if (!ply) throw DeckError(where + "material '" + first.material + "' is not a ply of the built-in library");
    const shells::QuadMesh mesh = shells::generate_mesh(p.geometry);
    const long id = static_cast<long>(scene_.bodies.size()) + static_cast<long>(++shell_count_);
    const std::size_t nip = layup->plies.size();
    const double t = first.thickness_m * static_cast<double>(nip);
    out_ << "*PART\n" << p.name << "\n$ PID, SECID, MID, EOSID\n" << id << ", " << id << ", " << id << ", 0\n";
    const int elform = p.formulation.kind == shells::ElementFormulation::full_2x2 ? 16 : 2;
    out_ << "*SECTION_SHELL\n$ SECID, ELFORM, SHRF, NIP, PROPT, QR, ICOMP\n"
         << id << ", " << elform << ", 0.0, " << nip << ", 0.0, 0.0, 1\n$ T1, T2, T3, T4\n"
         << join({t, t, t, t}) << "\n$ B1 ... B8: ply angles, bottom to top\n";
    for (std::size_t k = 0; k < nip; ++k)
      out_ << format_number(layup->plies[k].angle_deg) << (k % 8 == 7 || k + 1 == nip ? "\n" : ", ");
    out_ << "*MAT_ENHANCED_COMPOSITE_DAMAGE\n$ " << first.material << "\n$ MID, RO, EA, EB, EC, PRBA, PRCA, PRCB\n"
         << id << ", " << join({ply->rho, ply->E1, ply->E2, 0.0, ply->nu21(), 0.0, 0.0})
         << "\n$ GAB, GBC, GCA, KFAIL, AOPT, 2WAY, TI\n"
         << join({ply->G12, ply->G23, ply->g13(), 0.0, 0.0, 0.0, 0.0})
         << "\n$ XP, YP, ZP, A1, A2, A3, MANGLE\n0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0\n"
         << "$ V1, V2, V3, D1, D2, D3, DFAILM, DFAILS\n0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0\n"
         << "$ TFAIL, ALPH, SOFT, FBRT, YCFAC, DFAILT, DFAILC, EFS\n0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0\n"
         << "$ XC, XT, YC, YT, SC, CRIT, BETA\n"
         << join({ply->Xc, ply->Xt, ply->Yc, ply->Yt, ply->Sc, 54.0, ply->beta}) << "\n";
    const long first_node = node + 1;
    out_ << "*NODE\n$ NID, X, Y, Z\n";
    for (const auto& x : mesh.x) out_ << ++node << ", " << join({x.x(), x.y(), x.z()}) << "\n";
    out_ << "*ELEMENT_SHELL\n$ EID, PID, N1, N2, N3, N4\n";
    for (const auto& q : mesh.conn) {
      out_ << ++element_ << ", " << id;
      for (int n : q) out_ << ", " << first_node + n;
      out_ << "\n";
    }
    for (const shells::FixedBoundary& f : p.fixed) {
      const auto set = mesh.node_sets.find(f.nodes.set);
      if (f.nodes.box || !f.nodes.ids.empty() || set == mesh.node_sets.end())
        throw DeckError(where + "a clamp is exported by node-set name only");
      const long sid = ++node_set_;
      out_ << "*SET_NODE_LIST\n$ " << f.nodes.set << "\n" << sid << "\n";
      std::vector<long> members;
      for (int n : set->second) members.push_back(first_node + n);
      node_list(members);
      out_ << "*BOUNDARY_SPC_SET\n$ NSID, CID, DOFX, DOFY, DOFZ, DOFRX, DOFRY, DOFRZ\n" << sid << ", 0";
      for (bool dof : f.dofs) out_ << ", " << (dof ? 1 : 0);
      out_ << "\n";
    }
    shell_part_[p.name] = id;
  }

  /// Particle-to-shell contacts as *CONTACT_AUTOMATIC_NODES_TO_SURFACE: the
  /// body's node set (SSTYP 4) on the shell part (MSTYP 3); FS friction,
  /// VDC the damping in % of critical, SFS the penalty scale, SST the gap.
  void shell_contacts() {
    for (const cases::ContactSpec& c : scene_.contacts) {
      const auto part = shell_part_.find(c.master);
      if (part == shell_part_.end()) continue;
      const double pitch = pitch_of(c.slave);
      out_ << "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n$ SSID, MSID, SSTYP, MSTYP\n"
           << body_set_.at(c.slave) << ", " << part->second << ", 4, 3\n"
           << "$ FS, FD, DC, VC, VDC\n"
           << join({c.penalty.friction, 0.0, 0.0, 0.0, 100.0 * c.penalty.damping}) << "\n"
           << "$ SFS, SFM, SST, MST\n"
           << join({c.penalty.penalty_scale, 1.0, c.offset_factor * pitch, 0.0}) << "\n";
    }
  }

  void walls() {
    long id = 0;
    for (const cases::WallSpec& w : scene_.walls) {
      if (w.treatment != "penalty")
        throw DeckError(path_ + ": wall '" + w.name + "': a particle wall has no keyword of the subset");
      for (const cases::ContactSpec& c : scene_.contacts) {
        if (c.master != w.name) continue;
        const double pitch = pitch_of(c.slave);
        out_ << "*RIGIDWALL_PLANAR_ID\n$ ID, HEADING\n" << ++id << ", " << w.name << "\n";
        out_ << "$ NSID, NSIDEX, BOXID, OFFSET, BIRTH, DEATH, RWKSF\n"
             << body_set_.at(c.slave) << ", 0, 0, "
             << join({c.offset_factor * pitch, 0.0, 0.0, c.penalty.penalty_scale}) << "\n";
        out_ << "$ XT, YT, ZT, XH, YH, ZH, FRIC\n"
             << join({w.point[0], w.point[1], w.point[2], w.point[0] + w.normal[0], w.point[1] + w.normal[1],
                      w.point[2] + w.normal[2], c.penalty.friction})
             << "\n";
      }
    }
  }

  /// Every scene key no card holds, as "$ foisph: table.name.key = value".
  void settings() {
    for (const auto& [key, node] : table_) {
      const std::string kind(key.str());
      if (kind == "run" || kind == "output") {
        for (const auto& [k, v] : *node.as_table())
          if (!card_keys(kind).contains(std::string(k.str())))
            settings_.push_back(kind + "." + std::string(k.str()) + " = " + toml_value(v));
      } else if (kind == "material" || kind == "wall" || kind == "contact" || kind == "shell") {
        for (const auto& element : *node.as_array()) {
          const toml::table& t = *element.as_table();
          const std::string name = kind == "contact"
                                       ? t["slave"].value_or(std::string()) + "-" + t["master"].value_or(std::string())
                                       : t["name"].value_or(std::string());
          for (const auto& [k, v] : t) {
            const std::string sub(k.str());
            if (v.is_table()) {
              const bool cards = sub == "eos" || (sub == "artificial_viscosity" && scene_.materials.size() == 1);
              for (const auto& [k2, v2] : *v.as_table())
                if (!cards || !card_keys(sub).contains(std::string(k2.str())))
                  settings_.push_back(kind + "." + name + "." + sub + "." + std::string(k2.str()) + " = " +
                                      toml_value(v2));
            } else if (!card_keys(kind).contains(sub)) {
              settings_.push_back(kind + "." + name + "." + sub + " = " + toml_value(v));
            }
          }
        }
      } else if (kind != "body") {
        throw DeckError(path_ + ": [" + kind + "] has no keyword of the subset");
      }
    }
    out_ << "$ foisph settings that no card holds (read back by foisph import):\n";
    for (const std::string& s : settings_) out_ << "$ foisph: " << s << "\n";
  }

  std::string path_;
  cases::Scene scene_;
  toml::table table_;
  std::ostringstream out_;
  std::map<std::string, long> body_set_;
  std::map<std::string, long> shell_part_;  ///< [[shell]] name -> its *PART id
  std::size_t shell_count_ = 0;
  long element_ = 0;
  long node_set_ = 1000;  ///< clamp node sets, apart from the bodies' (their part ids)
  std::vector<std::string> settings_;
};

}  // namespace

std::string export_deck(const std::string& scene_path) { return DeckWriter(scene_path).write(); }

}  // namespace foisph::deck
