#include "tools/import/commands.h"

#include <fstream>
#include <iostream>
#include <memory>

#include "cases/scene_loader.h"
#include "shells/gmsh/msh_file.h"
#include "shells/mesh.h"
#include "tools/command_line/command_line.h"
#include "tools/import/deck.h"
#include "tools/import/deck_from_scene.h"
#include "tools/import/scene_from_deck.h"

namespace foisph::deck {
namespace {

struct ImportOptions {
  std::string deck, out;
  bool strict = false;
};

struct ExportOptions {
  std::string scene, deck, part, msh;
  bool binary = false;
};

int run_import(const ImportOptions& o) {
  if (o.deck.empty() || o.out.empty()) throw cli::UsageError("give DECK and --out DIR");
  const Deck deck = read_deck(o.deck);
  if (o.strict && !deck.unsupported.empty()) {
    std::cerr << "foisph import: --strict: keywords outside the subset:\n";
    for (const auto& [name, where] : deck.unsupported)
      for (const std::string& w : where) std::cerr << "  *" << name << " at " << w << '\n';
    return 2;
  }
  const ImportResult r = import_deck(deck, o.out);
  for (const std::string& line : r.unsupported) std::cout << "not read: " << line << '\n';
  std::cout << "wrote";
  for (const std::string& f : r.files) std::cout << ' ' << o.out << '/' << f;
  std::cout << '\n';
  return 0;
}

int run_export(const ExportOptions& o) {
  if (o.scene.empty()) throw cli::UsageError("give SCENE");
  if (o.deck.empty() == o.msh.empty()) throw cli::UsageError("give one of --deck OUT.k or --part NAME --msh OUT.msh");
  if (!o.deck.empty()) {
    const std::string text = export_deck(o.scene);
    std::ofstream out(o.deck);
    out << text;
    if (!out) throw DeckError(o.deck + ": cannot write the deck");
    std::cout << "wrote " << o.deck << '\n';
    return 0;
  }
  if (o.part.empty()) throw cli::UsageError("--msh needs --part NAME (a [[shell]] part of the scene)");
  const cases::Scene scene = cases::load_scene(o.scene);
  std::string names;
  for (const shells::ScenePart& p : scene.shells) {
    names += (names.empty() ? "" : ", ") + p.part.name;
    if (p.part.name != o.part) continue;
    shells::QuadMesh mesh = shells::generate_mesh(p.part.geometry);
    // A blade's leading-edge strip goes with it as a physical surface group,
    // which a meshed part names in leading_edge_group.
    if (p.part.leading_edge) mesh.element_sets["leading_edge_strip"] = shells::leading_edge_elements(p.part, mesh);
    shells::gmsh::write_msh(o.msh, mesh, p.part.name,
                            o.binary ? shells::gmsh::MshEncoding::binary : shells::gmsh::MshEncoding::ascii);
    std::cout << "wrote " << o.msh << '\n';
    return 0;
  }
  throw cli::UsageError("--part " + o.part +
                        ": no [[shell]] part of that name (the scene's: " + (names.empty() ? "none" : names) + ")");
}

/// Runs a command, reporting bad input (a deck, a scene, a mesh) with exit 2.
template <class F>
int guarded(const char* command, F f) {
  try {
    return f();
  } catch (const cli::UsageError&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "foisph " << command << ": " << e.what() << '\n';
    return 2;
  }
}

}  // namespace

void add_import_command(cli::CommandLine& line) {
  auto o = std::make_shared<ImportOptions>();
  CLI::App& app = line.add_command(
      "import",
      "foisph import DECK --out DIR [--strict]\n"
      "  Reads a keyword deck (*NODE, *ELEMENT_SHELL, *ELEMENT_SPH, *PART, *SECTION_SHELL, *SECTION_SPH,\n"
      "  *MAT_NULL + *EOS_GRUNEISEN, *MAT_ENHANCED_COMPOSITE_DAMAGE, *CONTACT_AUTOMATIC_NODES_TO_SURFACE,\n"
      "  *INITIAL_VELOCITY(_GENERATION), *BOUNDARY_SPC_NODE/SET, *SET_NODE_LIST, *RIGIDWALL_PLANAR(_ID),\n"
      "  *CONTROL_TERMINATION/TIMESTEP/BULK_VISCOSITY, *INCLUDE, *PARAMETER; fixed or free format) and\n"
      "  writes DIR/scene.toml, a particle file per SPH part, a .msh per shell part and import_report.txt.\n"
      "  --strict   exit 2 when the deck holds a keyword outside the subset\n"
      "  Exit 2 for a malformed deck, naming file, line and keyword.\n",
      [o] { return guarded("import", [&] { return run_import(*o); }); });
  app.add_option("DECK", o->deck);
  app.add_option("--out", o->out);
  app.add_flag("--strict", o->strict);
}

void add_export_command(cli::CommandLine& line) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App& app = line.add_command(
      "export",
      "foisph export SCENE (--deck OUT.k | --part NAME --msh OUT.msh [--binary])\n"
      "  --deck OUT.k    the scene as a keyword deck of the subset `foisph import` reads (SPH bodies, rigid walls)\n"
      "  --part NAME     the generated mesh of [[shell]] NAME, written as Gmsh MSH 4.1 to --msh (a blade's\n"
      "                  leading-edge strip as the physical surface group \"leading_edge_strip\")\n"
      "  --binary        write the .msh binary (default ASCII)\n",
      [o] { return guarded("export", [&] { return run_export(*o); }); });
  app.add_option("SCENE", o->scene);
  app.add_option("--deck", o->deck);
  app.add_option("--part", o->part);
  app.add_option("--msh", o->msh);
  app.add_flag("--binary", o->binary);
}

}  // namespace foisph::deck
