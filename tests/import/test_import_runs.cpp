// Runs through the `foisph` command. (1) Issue 20's mesh round trip: the C1
// bird on the rigid-clamped shell plate (bird_plate_shell_rigid.toml, case
// C1 of docs/cases.md) with its generated plate, and with the same plate
// written by `foisph export --part plate --msh` (ASCII and binary) and read
// back through `mesh = "plate.msh"`, give the same summary figures to a
// relative 1e-12 (the mesh holds the same doubles, so the runs are the same
// arithmetic). (2) The same for bird_plate.toml written as a keyword deck
// and imported. (3) The commands' exit codes: --strict on a deck with a
// keyword outside the subset, a malformed deck, an unknown part.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "cases/run_summary.h"
#include "shells/gmsh/msh_file.h"
#include "shells/mesh.h"

namespace fs = std::filesystem;

namespace {

const std::string kExe = FOISPH_EXE;
const fs::path kSource = FOISPH_SOURCE_DIR;

int run(const std::string& args) {
  const int status = std::system((kExe + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("foisph_import_runs_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Every number of `a` and `b` (walking objects and arrays) agrees to a relative
/// `tol`; the cost of a run (timings, threads), a generated blade's twist
/// record and the text fields are left out.
void expect_same_numbers(const nlohmann::json& a, const nlohmann::json& b, const std::string& path, double tol,
                         int& compared) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), tol * std::max(std::abs(x), std::abs(y))) << path << ": " << x << " vs " << y;
    ++compared;
  } else if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      // The cost of a run, and the generator's own twist record (a meshed
      // part is built as it is read, with no twist to compare).
      const auto& cost = foisph::cases::cost_keys();
      if (std::find(cost.begin(), cost.end(), key) != cost.end() || key == "running_twist_error_deg") continue;
      ASSERT_TRUE(b.contains(key)) << path << "." << key;
      expect_same_numbers(value, b[key], path + "." + key, tol, compared);
    }
  } else if (a.is_array() && b.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_same_numbers(a[i], b[i], path + "[" + std::to_string(i) + "]", tol, compared);
  }
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

/// The C5 fan of fan_bird.toml (docs/cases.md C5) coarse and short: 50 mm
/// elements, 8 plies of the same 18 mm, the bird at 20 mm, 1.5 ms (the first
/// two blades loaded); the twist as built (manufactured), which is what an
/// exported mesh holds.
toml::table coarse_fan() {
  toml::table t = toml::parse_file((kSource / "cases/scenes/fan_bird.toml").string());
  t["run"].as_table()->insert_or_assign("end_time", 0.0015);
  t["output"].as_table()->insert_or_assign("plots", false);
  t["output"].as_table()->insert_or_assign("snapshot_interval", 0.0);
  t["body"][0].as_table()->insert_or_assign("pitch", 0.02);
  toml::table& shell = *t["shell"][0].as_table();
  shell.erase("twist_shape");
  shell.insert_or_assign("element_size", 0.05);
  shell.insert_or_assign("layup", toml::array{0, 90, 90, 0, 0, 90, 90, 0});
  shell.insert_or_assign("ply_thickness", 0.00225);
  return t;
}

}  // namespace

TEST(ImportRuns, GeneratedPlateWrittenAsMshGivesTheSameC1OnPlateFigures) {
  const fs::path dir = temp_dir("c1_plate");
  const fs::path scene = kSource / "cases/scenes/bird_plate_shell_rigid.toml";
  ASSERT_EQ(run("export " + scene.string() + " --part plate --msh " + (dir / "plate_ascii.msh").string()), 0);
  ASSERT_EQ(
      run("export " + scene.string() + " --part plate --msh " + (dir / "plate_binary.msh").string() + " --binary"), 0);
  // The same scene with the plate read from each file instead of generated.
  for (const char* mesh : {"plate_ascii.msh", "plate_binary.msh"}) {
    toml::table t = toml::parse_file(scene.string());
    toml::table& shell = *t["shell"][0].as_table();
    for (const char* key : {"generator", "length", "width", "origin", "element_size"}) shell.erase(key);
    shell.insert("mesh", mesh);
    shell.insert("mesh_units", "m");
    std::ofstream(dir / (std::string(mesh) + ".toml")) << t;
  }
  fs::copy_file(scene, dir / "generated.toml");
  // Coarse and short: 16 mm pitch, 0.3 ms (the first loading of the plate).
  const std::string options =
      " --set body.bird.pitch=0.016 --set run.end_time=0.0003 --set output.plots=false"
      " --set output.snapshot_interval=0 --threads 2 --quiet --out ";
  for (const char* name : {"generated", "plate_ascii.msh", "plate_binary.msh"})
    ASSERT_EQ(run("run " + (dir / (std::string(name) + ".toml")).string() + options +
                  (dir / ("run_" + std::string(name))).string()),
              0)
        << name;
  const nlohmann::json generated = summary(dir / "run_generated");
  ASSERT_TRUE(generated.contains("impulse_Ns"));
  for (const char* name : {"plate_ascii.msh", "plate_binary.msh"}) {
    int compared = 0;
    expect_same_numbers(generated, summary(dir / ("run_" + std::string(name))), name, 1e-12, compared);
    EXPECT_GT(compared, 10) << name;
  }
  fs::remove_all(dir);
}

// Issue 20's blade criterion: the C5 fan (fan_bird.toml, docs/cases.md C5)
// made coarse and short (50 mm elements, 8 plies of the same 18 mm, the bird
// at 20 mm, 1.5 ms: the first two blades loaded) with its generated row of
// 18 preloaded blades, and with the first blade written by `foisph export
// --part fan_1 --msh` (ASCII and binary) and read back as a meshed row (`mesh`, `count`, the
// hub keys; the msh's "root" group on the hub). The first blade holds the
// same doubles; the others are the file's nodes turned about the axis, where
// the generator turns the stacking line before it lays them out, so their
// nodes agree to rounding (1e-16 relative) and the runs are the same
// arithmetic up to that rounding, which the contact and the composite's
// failure can amplify. Asserted: every per-blade record and every figure of
// the summary within 1e-9 relative (the blade impulses agree to 4e-14),
// with at least two blades loaded.
TEST(ImportRuns, GeneratedBladeRowWrittenAsMshGivesTheSameFanRecords) {
  const fs::path dir = temp_dir("fan_row");
  toml::table t = coarse_fan();
  toml::table& shell = *t["shell"][0].as_table();
  std::ofstream(dir / "generated.toml") << t;
  const std::string generated_scene = (dir / "generated.toml").string();
  ASSERT_EQ(run("export " + generated_scene + " --part fan_1 --msh " + (dir / "fan_1_ascii.msh").string()), 0);
  ASSERT_EQ(
      run("export " + generated_scene + " --part fan_1 --msh " + (dir / "fan_1_binary.msh").string() + " --binary"), 0);
  for (const char* key : {"generator", "element_size", "r_root", "r_tip", "chord_root", "chord_tip", "twist_rule",
                          "design_axial_speed", "incidence", "radial"})
    shell.erase(key);
  shell.insert("mesh_units", "m");
  for (const char* encoding : {"ascii", "binary"}) {
    shell.insert_or_assign("mesh", "fan_1_" + std::string(encoding) + ".msh");
    std::ofstream(dir / ("meshed_" + std::string(encoding) + ".toml")) << t;
  }
  const std::string options = " --threads 2 --quiet --out ";
  for (const char* name : {"generated", "meshed_ascii", "meshed_binary"})
    ASSERT_EQ(run("run " + (dir / (std::string(name) + ".toml")).string() + options +
                  (dir / ("run_" + std::string(name))).string()),
              0)
        << name;
  const nlohmann::json generated = summary(dir / "run_generated");
  ASSERT_EQ(generated["shells"].size(), 18u);
  int loaded = 0;
  for (const auto& part : generated["shells"]) loaded += part["impulse_Ns"].get<double>() > 1.0;
  EXPECT_GE(loaded, 2);
  for (const char* name : {"meshed_ascii", "meshed_binary"}) {
    const nlohmann::json meshed = summary(dir / ("run_" + std::string(name)));
    int compared = 0;
    expect_same_numbers(generated, meshed, name, 1e-9, compared);
    EXPECT_GT(compared, 100);
    double worst = 0.0;
    for (std::size_t k = 0; k < 18; ++k) {
      const double a = generated["shells"][k]["impulse_Ns"].get<double>(),
                   b = meshed["shells"][k]["impulse_Ns"].get<double>();
      if (a > 0.0) worst = std::max(worst, std::abs(a - b) / a);
    }
    std::cout << name << ": blade impulses within " << worst << " relative (" << loaded << " blades loaded)\n";
  }
  fs::remove_all(dir);
}

// Issue 20's sections per physical group: the same coarse fan with a 25 mm
// Ti-6Al-4V leading-edge strip 8 mm thick (fan_bird.toml's titanium
// option), generated, and with fan_1 written by `foisph export --part fan_1
// --msh` (its strip as the physical surface group "leading_edge_strip") and
// read back as a meshed row whose strip is that group (leading_edge_group).
// The strip must hold elements and not all of them; every per-blade record
// and summary figure within 1e-9 relative (as the row without a strip):
// the blades' masses agree only if the same elements carry the metal.
TEST(ImportRuns, MeshedBladeRowTakesItsLeadingEdgeStripFromAPhysicalGroup) {
  const fs::path dir = temp_dir("fan_strip");
  toml::table t = coarse_fan();
  toml::table& shell = *t["shell"][0].as_table();
  shell.insert_or_assign("leading_edge_width", 0.025);
  shell.insert_or_assign("leading_edge_material", "Ti-6Al-4V");
  shell.insert_or_assign("leading_edge_thickness", 0.008);
  std::ofstream(dir / "generated.toml") << t;
  ASSERT_EQ(run("export " + (dir / "generated.toml").string() + " --part fan_1 --msh " + (dir / "fan_1.msh").string()),
            0);
  const foisph::shells::MeshedSurface read = foisph::shells::gmsh::read_msh((dir / "fan_1.msh").string());
  ASSERT_TRUE(read.element_sets.contains("leading_edge_strip"));
  const std::size_t strip = read.element_sets.at("leading_edge_strip").size();
  EXPECT_GT(strip, 0u);
  EXPECT_LT(strip, read.conn.size());
  for (const char* key : {"generator", "element_size", "r_root", "r_tip", "chord_root", "chord_tip", "twist_rule",
                          "design_axial_speed", "incidence", "radial", "leading_edge_width"})
    shell.erase(key);
  shell.insert("mesh_units", "m");
  shell.insert_or_assign("mesh", "fan_1.msh");
  shell.insert_or_assign("leading_edge_group", "leading_edge_strip");
  std::ofstream(dir / "meshed.toml") << t;
  const std::string options = " --threads 2 --quiet --out ";
  for (const char* name : {"generated", "meshed"})
    ASSERT_EQ(run("run " + (dir / (std::string(name) + ".toml")).string() + options +
                  (dir / ("run_" + std::string(name))).string()),
              0)
        << name;
  const nlohmann::json generated = summary(dir / "run_generated"), meshed = summary(dir / "run_meshed");
  ASSERT_EQ(generated["shells"].size(), 18u);
  int compared = 0;
  expect_same_numbers(generated, meshed, "meshed", 1e-9, compared);
  EXPECT_GT(compared, 100);
  fs::remove_all(dir);
}

// The same rigid-clamped plate cut into triangles (each quad into two; the
// reader splits each into three quads): the bird's impulse on a surface that
// cannot move does not depend on its facets, so it must match the quad
// plate's to 2%, the tolerance bird_plate_shell_rigid.toml holds against the
// rigid wall (its header; issue 5).
TEST(ImportRuns, TriangulatedRigidPlateGivesTheQuadPlatesImpulse) {
  const fs::path dir = temp_dir("triangles");
  const fs::path scene = kSource / "cases/scenes/bird_plate_shell_rigid.toml";
  foisph::shells::RectangularPlate plate;
  plate.length = plate.width = 0.5;
  plate.element_size = 0.01;
  plate.origin = {-0.25, -0.25, 0.0};
  const foisph::shells::QuadMesh quads = foisph::shells::generate_mesh(plate);
  std::ofstream msh(dir / "triangles.msh");
  msh.precision(17);
  msh << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 " << quads.x.size() << " 1 " << quads.x.size() << "\n2 1 0 "
      << quads.x.size() << "\n";
  for (std::size_t i = 0; i < quads.x.size(); ++i) msh << i + 1 << "\n";
  for (const auto& x : quads.x) msh << x.x() << ' ' << x.y() << ' ' << x.z() << "\n";
  const std::size_t n = 2 * quads.conn.size();
  msh << "$EndNodes\n$Elements\n1 " << n << " 1 " << n << "\n2 1 2 " << n << "\n";
  std::size_t tag = 0;
  for (const auto& q : quads.conn) {
    msh << ++tag << ' ' << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << "\n";
    msh << ++tag << ' ' << q[0] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << "\n";
  }
  msh << "$EndElements\n";
  msh.close();
  toml::table t = toml::parse_file(scene.string());
  toml::table& shell = *t["shell"][0].as_table();
  for (const char* key : {"generator", "length", "width", "origin", "element_size"}) shell.erase(key);
  shell.insert("mesh", "triangles.msh");
  shell.insert("mesh_units", "m");
  std::ofstream(dir / "triangles.toml") << t;
  const std::string options =
      " --set body.bird.pitch=0.016 --set run.end_time=0.0006 --set output.plots=false"
      " --set output.snapshot_interval=0 --threads 2 --quiet --out ";
  ASSERT_EQ(run("run " + scene.string() + options + (dir / "run_quads").string()), 0);
  ASSERT_EQ(run("run " + (dir / "triangles.toml").string() + options + (dir / "run_triangles").string()), 0);
  const double quad = summary(dir / "run_quads")["impulse_Ns"].get<double>();
  const double tri = summary(dir / "run_triangles")["impulse_Ns"].get<double>();
  EXPECT_GT(quad, 0.0);
  EXPECT_NEAR(tri, quad, 0.02 * quad) << "quads " << quad << " N s, triangles " << tri << " N s";
  std::cout << "impulse: quads " << quad << " N s, triangles " << tri << " N s\n";
  fs::remove_all(dir);
}

// Issue 20's CAD item: the same rigid-clamped plate as a STEP file (a
// 500 mm square, written by Gmsh's OpenCASCADE kernel in mm), meshed by the
// gmsh command through `mesh = "plate.step"` at element_size 10 mm (Gmsh's
// quads, the unit converted to m): the bird's impulse on it must match the
// generated quad plate's to the 2% of bird_plate_shell_rigid.toml's header.
// Needs the gmsh command (scripts/setup.sh installs it); without it the
// scene must be refused naming the command.
TEST(ImportRuns, CadPlateMeshedByGmshGivesTheQuadPlatesImpulse) {
  const fs::path dir = temp_dir("cad");
  const fs::path scene = kSource / "cases/scenes/bird_plate_shell_rigid.toml";
  toml::table t = toml::parse_file(scene.string());
  toml::table& shell = *t["shell"][0].as_table();
  for (const char* key : {"generator", "length", "width", "origin"}) shell.erase(key);
  shell.insert("mesh", "plate.step");
  std::ofstream(dir / "cad.toml") << t;
  if (std::system("gmsh --version > /dev/null 2>&1") != 0) {
    EXPECT_EQ(run("run " + (dir / "cad.toml").string() + " --quiet --out " + (dir / "run_cad").string()), 2);
    GTEST_SKIP() << "the gmsh command is not installed (apt-get install gmsh)";
  }
  std::ofstream(dir / "plate.geo") << "SetFactory(\"OpenCASCADE\");\nRectangle(1) = {-250, -250, 0, 500, 500};\n";
  ASSERT_EQ(std::system(("gmsh " + (dir / "plate.geo").string() + " -0 -o " + (dir / "plate.step").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  const std::string options =
      " --set body.bird.pitch=0.016 --set run.end_time=0.0006 --set output.plots=false"
      " --set output.snapshot_interval=0 --threads 2 --quiet --out ";
  ASSERT_EQ(run("run " + scene.string() + options + (dir / "run_quads").string()), 0);
  ASSERT_EQ(run("run " + (dir / "cad.toml").string() + options + (dir / "run_cad").string()), 0);
  const nlohmann::json quads = summary(dir / "run_quads"), cad = summary(dir / "run_cad");
  EXPECT_GT(cad["shells"][0]["elements"].get<int>(), 2000);  // 500 mm at 10 mm: about 2500 quads
  const double quad = quads["impulse_Ns"].get<double>(), meshed = cad["impulse_Ns"].get<double>();
  EXPECT_GT(quad, 0.0);
  EXPECT_NEAR(meshed, quad, 0.02 * quad) << "quads " << quad << " N s, CAD " << meshed << " N s";
  std::cout << "impulse: quads " << quad << " N s, CAD plate meshed by Gmsh " << meshed << " N s ("
            << cad["shells"][0]["elements"].get<int>() << " elements)\n";
  fs::remove_all(dir);
}

namespace {

/// Writes the scene `t` made coarse and short (16 mm pitch, 0.3 ms) to DIR,
/// exports it as a deck, imports that under --strict and runs both; the
/// summaries agree to a relative 1e-12 in more than `min_compared` numbers.
/// The body's nominal cylinder (diameter, length and its cross-section)
/// belongs to the generator; a file body reports its particles' extent
/// instead. Its particles, pitch, particle mass and volume are compared.
void expect_deck_runs_as_the_toml_scene(toml::table t, const fs::path& dir, int min_compared) {
  t["body"][0].as_table()->insert_or_assign("pitch", 0.016);
  t["run"].as_table()->insert_or_assign("end_time", 0.0003);
  t["output"].as_table()->insert_or_assign("plots", false);
  t["output"].as_table()->insert_or_assign("snapshot_interval", 0.0);
  std::ofstream(dir / "coarse.toml") << t;
  ASSERT_EQ(run("export " + (dir / "coarse.toml").string() + " --deck " + (dir / "coarse.k").string()), 0);
  ASSERT_EQ(run("import " + (dir / "coarse.k").string() + " --out " + (dir / "imported").string() + " --strict"), 0);
  const std::string options = " --threads 2 --quiet --out ";
  ASSERT_EQ(run("run " + (dir / "coarse.toml").string() + options + (dir / "run_toml").string()), 0);
  ASSERT_EQ(run("run " + (dir / "imported" / "scene.toml").string() + options + (dir / "run_deck").string()), 0);
  nlohmann::json toml_run = summary(dir / "run_toml"), deck_run = summary(dir / "run_deck");
  ASSERT_GT(toml_run["impulse_Ns"].get<double>(), 0.0);
  for (nlohmann::json* s : {&toml_run, &deck_run})
    for (nlohmann::json& body : (*s)["bodies"])
      for (const char* key : {"diameter_m", "length_m", "cross_section_m2"}) body.erase(key);
  int compared = 0;
  expect_same_numbers(toml_run, deck_run, "summary", 1e-12, compared);
  EXPECT_GT(compared, min_compared);
}

}  // namespace

// Issue 20's deck criterion: bird_plate.toml (case C1 of docs/cases.md, the
// bird on a rigid planar wall), coarse and short, written by `foisph export
// --deck`, read back by `foisph import` and run gives the TOML scene's
// summary figures to a relative 1e-12: the deck holds the generated
// particles' doubles, so the two runs are the same arithmetic.
TEST(ImportRuns, ExportedBirdPlateDeckRunsAsTheTomlScene) {
  const fs::path dir = temp_dir("bird_plate_deck");
  expect_deck_runs_as_the_toml_scene(toml::parse_file((kSource / "cases/scenes/bird_plate.toml").string()), dir, 30);
  fs::remove_all(dir);
}

// The same for a composite plate: bird_plate_composite.toml (case C1 on the
// 16-ply graphite-epoxy plate, docs/cases.md) with 25 mm elements, written
// as a deck with the plate as *NODE + *ELEMENT_SHELL, *SECTION_SHELL (a
// point per ply), MAT_054, *BOUNDARY_SPC_SET clamps and
// *CONTACT_AUTOMATIC_NODES_TO_SURFACE: every summary figure, the plate's
// included, within a relative 1e-12 of the TOML scene's (the mesh comes back
// in its own node order, so the two runs are the same arithmetic).
TEST(ImportRuns, ExportedCompositePlateDeckRunsAsTheTomlScene) {
  const fs::path dir = temp_dir("composite_deck");
  toml::table t = toml::parse_file((kSource / "cases/scenes/bird_plate_composite.toml").string());
  t["shell"][0].as_table()->insert_or_assign("element_size", 0.025);
  expect_deck_runs_as_the_toml_scene(t, dir, 40);
  fs::remove_all(dir);
}

TEST(ImportRuns, ExitCodesOfImportAndExport) {
  const fs::path dir = temp_dir("exit_codes");
  const fs::path decks = kSource / "tests/import/decks";
  // *DATABASE_BINARY_D3PLOT is outside the subset: listed, and under --strict exit 2.
  EXPECT_EQ(run("import " + (decks / "bird_wall_fixed.k").string() + " --out " + (dir / "a").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "a" / "scene.toml"));
  EXPECT_TRUE(fs::exists(dir / "a" / "bird.csv"));
  EXPECT_TRUE(fs::exists(dir / "a" / "import_report.txt"));
  EXPECT_EQ(run("import " + (decks / "bird_wall_fixed.k").string() + " --out " + (dir / "b").string() + " --strict"),
            2);
  EXPECT_EQ(
      run("import " + (kSource / "tests/import/corpus/bad_column_width.k").string() + " --out " + (dir / "c").string()),
      2);
  EXPECT_EQ(run("export " + (kSource / "cases/scenes/bird_plate_shell_rigid.toml").string() + " --part blade --msh " +
                (dir / "x.msh").string()),
            2);
  EXPECT_EQ(run("export " + (kSource / "cases/scenes/bird_plate_shell_rigid.toml").string() + " --deck " +
                (dir / "x.k").string()),
            2);  // a metal [[shell]] part has no card of the subset (MAT_054 plies only)
  EXPECT_EQ(run("export " + (kSource / "cases/scenes/bird_plate.toml").string() + " --deck " + (dir / "bp.k").string()),
            0);
  EXPECT_EQ(run("import " + (dir / "bp.k").string() + " --out " + (dir / "bp").string() + " --strict"), 0);
  fs::remove_all(dir);
}
