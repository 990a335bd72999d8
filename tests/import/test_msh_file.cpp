// Gmsh MSH 4.1 shell meshes (shells/gmsh/msh_file.h). Reference for the
// format: the Gmsh reference manual, section "MSH file format" (version 4.1,
// ASCII and binary). Checks are exact: a generated mesh written and read back
// gives the same doubles (17 significant digits round-trip an IEEE 754
// double), and the three quads a triangle is split into cover its area.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cases/scene_loader.h"
#include "shells/gmsh/msh_file.h"
#include "shells/mesh.h"
#include "shells/shell_model.h"

namespace fs = std::filesystem;
using namespace foisph::shells;
using foisph::shells::gmsh::MshEncoding;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("foisph_msh_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

QuadMesh plate_mesh() {
  RectangularPlate plate;
  plate.length = 0.5;
  plate.width = 0.3;
  plate.element_size = 0.07;
  plate.origin = {-0.25, -0.15, 0.01};
  return generate_mesh(plate);
}

// Two triangles on a 1 mm x 1 mm square in mm, a physical surface "skin"
// and a physical curve "edge" along y = 0.
const char* kTriangles = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
2
1 2 "edge"
2 1 "skin"
$EndPhysicalNames
$Entities
0 1 1 0
1 0 0 0 1 0 0 1 2 0
1 0 0 0 1 1 0 1 1 0
$EndEntities
$Nodes
1 4 1 4
2 1 0 4
1
2
3
4
0 0 0
1 0 0
1 1 0
0 1 0
$EndNodes
$Elements
2 3 1 3
1 1 1 1
3 1 2
2 1 2 2
1 1 2 3
2 1 3 4
$EndElements
)";

}  // namespace

TEST(MshFile, GeneratedPlateReadsBackExactlyInAsciiAndBinary) {
  const QuadMesh mesh = plate_mesh();
  const fs::path dir = temp_dir("roundtrip");
  for (MshEncoding enc : {MshEncoding::ascii, MshEncoding::binary}) {
    const fs::path file = dir / (enc == MshEncoding::ascii ? "plate_ascii.msh" : "plate_binary.msh");
    gmsh::write_msh(file.string(), mesh, "plate", enc);
    const MeshedSurface read = gmsh::read_msh(file.string());
    ASSERT_EQ(read.x.size(), mesh.x.size());
    for (std::size_t i = 0; i < mesh.x.size(); ++i) EXPECT_EQ(read.x[i], mesh.x[i]) << "node " << i;
    EXPECT_EQ(read.conn, mesh.conn);
    // Every generator set comes back (as a physical group), the part's surface group too.
    for (const auto& [name, nodes] : mesh.node_sets) {
      std::vector<int> sorted = nodes;
      std::sort(sorted.begin(), sorted.end());
      ASSERT_TRUE(read.node_sets.contains(name)) << name;
      EXPECT_EQ(read.node_sets.at(name), sorted) << name;
    }
    EXPECT_EQ(read.node_sets.at("plate").size(), mesh.x.size());
    // The surface group selects the part.
    EXPECT_EQ(gmsh::read_msh(file.string(), {.metres_per_unit = 1.0, .surface_group = "plate"}).conn, mesh.conn);
  }
  fs::remove_all(dir);
}

TEST(MshFile, TrianglesAreSplitIntoThreeQuadsCoveringTheTriangle) {
  const fs::path dir = temp_dir("triangles");
  write(dir / "tri.msh", kTriangles);
  const MeshedSurface m =
      gmsh::read_msh((dir / "tri.msh").string(), {.metres_per_unit = 1e-3, .surface_group = "skin"});
  // Two triangles sharing the diagonal 1-3: 4 nodes + 5 edge midpoints + 2 centroids, 6 quads.
  ASSERT_EQ(m.conn.size(), 6u);
  ASSERT_EQ(m.x.size(), 11u);
  EXPECT_EQ(m.x[2], Eigen::Vector3d(1e-3, 1e-3, 0.0));  // mm -> m, the file's nodes first
  EXPECT_EQ(m.conn[0][0], 0);                           // (a, m_ab, g, m_ca) of triangle 1 2 3
  EXPECT_EQ(m.x[m.conn[0][1]], Eigen::Vector3d(0.5e-3, 0.0, 0.0));
  EXPECT_NEAR((m.x[m.conn[0][2]] - Eigen::Vector3d(2e-3 / 3, 1e-3 / 3, 0.0)).norm(), 0.0, 1e-18);
  // Every quad keeps the triangle's orientation (normal +z).
  for (const auto& q : m.conn) EXPECT_GT((m.x[q[2]] - m.x[q[0]]).cross(m.x[q[3]] - m.x[q[1]]).z(), 0.0);
  // The curve group along y = 0 holds its two nodes and the midpoint between them.
  EXPECT_EQ(m.node_sets.at("edge").size(), 3u);
  EXPECT_EQ(m.node_sets.at("all").size(), 11u);
  EXPECT_EQ(m.node_sets.at("skin").size(), 11u);

  // Mass of the part = rho t A with A = 1 mm^2 (two triangles of 0.5 mm^2).
  ShellPartSpec spec;
  spec.name = "skin";
  spec.geometry = m;
  spec.section = IsotropicSection{.thickness_m = 2e-3, .material = "Al-6061-T6", .n_points = 3};
  spec.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "edge", .box = {}, .ids = {}}});
  const MaterialLibrary lib = builtin_materials();
  const ShellModel model = build_shell_model(spec, lib);
  const double rho = density(lib.at("Al-6061-T6"));
  EXPECT_NEAR(model.total_mass(), rho * 2e-3 * 1e-6, 1e-12 * rho * 2e-9);
  EXPECT_GT(model.stable_time_step(), 0.0);
  fs::remove_all(dir);
}

TEST(MshFile, MalformedFilesNameFileAndLine) {
  const fs::path dir = temp_dir("bad");
  auto message = [&](const std::string& text) {
    write(dir / "bad.msh", text);
    try {
      gmsh::read_msh((dir / "bad.msh").string());
    } catch (const gmsh::MshError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string t = kTriangles;
  EXPECT_NE(message("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n").find("bad.msh:2: MSH version 2.2"), std::string::npos);
  std::string missing = t;
  missing.replace(missing.find("2 1 3 4\n"), 8, "2 1 3 9\n");
  EXPECT_NE(message(missing).find("refers to node 9"), std::string::npos) << message(missing);
  std::string second_order = t;
  second_order.replace(second_order.find("2 1 2 2\n"), 8, "2 1 9 2\n");
  EXPECT_NE(message(second_order).find("element type 9 is not supported"), std::string::npos);
  EXPECT_NE(message(t.substr(0, t.size() / 2)).find("bad.msh:"), std::string::npos);
  fs::remove_all(dir);
}

TEST(MshFile, SceneKeysOfAMeshedShell) {
  const fs::path dir = temp_dir("scene");
  write(dir / "tri.msh", kTriangles);
  // The bird of bird_plate.toml (a scene needs a particle body) above the meshed shell.
  std::ifstream in(std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/bird_plate.toml");
  const std::string c1((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t from = c1.find("[[material]]");
  const std::string bird = c1.substr(from, c1.find("[[wall]]") - from);
  const std::string head = R"([run]
end_time = "0.1 ms"
integrator = "velocity_verlet"
)" + bird + R"(
[[shell]]
name = "skin"
mesh = "tri.msh"
material = "Al-6061-T6"
thickness = "1 mm"
)";
  auto error = [&](const std::string& more) {
    try {
      foisph::cases::load_scene_from_string(head + more, (dir / "s.toml").string());
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("clamp = [\"edge\"]\n").find("mesh_units"), std::string::npos);
  EXPECT_NE(error("mesh_units = \"mm\"\nclamp = [\"rim\"]\n").find("'rim' is not a physical group"), std::string::npos);
  EXPECT_NE(error("mesh_units = \"mm\"\nelement_size = \"1 mm\"\n").find("element_size"), std::string::npos);
  EXPECT_NE(error("mesh_units = \"km\"\n").find("mesh_units"), std::string::npos);
  // A meshed part on a turning hub needs its hub nodes as a group "root"
  // (tri.msh has "edge"), and the hub keys mean nothing without omega.
  EXPECT_NE(error("mesh_units = \"mm\"\nomega = 100.0\n").find("physical group \"root\""), std::string::npos);
  EXPECT_NE(error("mesh_units = \"mm\"\ncount = 3\n").find("needs omega != 0"), std::string::npos);
  EXPECT_NE(error("mesh_units = \"mm\"\nomega = 100.0\nradial = [1, 0, 0]\n").find("radial"), std::string::npos);
  // A leading-edge strip on a meshed part is one of its physical surface
  // groups ("skin" is tri.msh's only one), and the strip's metal keys need it.
  EXPECT_NE(error("mesh_units = \"mm\"\nleading_edge_group = \"sheath\"\nleading_edge_thickness = \"1 mm\"\n")
                .find("'sheath' is not a physical surface group"),
            std::string::npos);
  EXPECT_NE(error("mesh_units = \"mm\"\nleading_edge_thickness = \"1 mm\"\n").find("needs leading_edge_width > 0"),
            std::string::npos);
  EXPECT_NE(error("mesh_units = \"mm\"\nleading_edge_width = \"5 mm\"\n").find("does not apply"), std::string::npos);
  const auto strip = foisph::cases::load_scene_from_string(
      head + "mesh_units = \"mm\"\nleading_edge_group = \"skin\"\nleading_edge_thickness = \"1 mm\"\n",
      (dir / "s.toml").string());
  ASSERT_TRUE(strip.shells[0].part.leading_edge);
  EXPECT_EQ(std::get<MeshedSurface>(strip.shells[0].part.geometry).element_sets.at("skin").size(), 6u);
  const auto scene = foisph::cases::load_scene_from_string(head + "mesh_units = \"mm\"\nclamp = [\"edge\"]\n",
                                                           (dir / "s.toml").string());
  ASSERT_EQ(scene.shells.size(), 1u);
  EXPECT_EQ(std::get<MeshedSurface>(scene.shells[0].part.geometry).conn.size(), 6u);  // two triangles, three quads each
  fs::remove_all(dir);
}
