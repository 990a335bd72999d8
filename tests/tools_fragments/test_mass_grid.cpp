// The sparse mass grid: deposits conserve mass, the trilinear splat shares
// a mass among the 8 voxel centres around it, the .vdb file reads back with
// its name, units and values, and memory follows the occupied voxels, not
// the domain.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include <unistd.h>

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include "cases/ingestion/mass_grid.h"

using Eigen::Vector3d;
using foisph::ingestion::Deposit;
using foisph::ingestion::MassGrid;

namespace {

// A debris cloud: nb blobs of particles (Gaussian, sigma 8 mm) plus uniform
// spray in a ball of radius 5 cm around centre; fixed seed.
std::vector<Vector3d> debris(const Vector3d& centre, unsigned seed = 7, int n = 40000) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 8e-3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vector3d> blob_centres;
  for (int b = 0; b < 6; ++b) blob_centres.push_back(centre + 0.04 * Vector3d(u(rng), u(rng), u(rng)));
  std::vector<Vector3d> x;
  for (int k = 0; k < n; ++k) {
    if (k % 4 == 0) {  // spray
      Vector3d d;
      do d = Vector3d(u(rng), u(rng), u(rng));
      while (d.squaredNorm() > 1.0);
      x.push_back(centre + 0.05 * d);
    } else {
      x.push_back(blob_centres[k % 6] + Vector3d(g(rng), g(rng), g(rng)));
    }
  }
  return x;
}

}  // namespace

// total_mass() is the double sum (1e-12 relative); the float voxels hold it
// to 1e-6 relative.
TEST(MassGrid, ConservesMass) {
  for (Deposit d : {Deposit::nearest, Deposit::trilinear}) {
    MassGrid grid(2e-3, d);
    const auto x = debris(Vector3d(0.3, -0.2, 0.1), 3, 5000);
    std::vector<double> m(x.size(), 1e-4);
    grid.add(x, m);
    EXPECT_NEAR(grid.total_mass(), 5000 * 1e-4, 1e-12 * 0.5);  // double sum of 5000 terms
    EXPECT_NEAR(grid.grid_mass(), grid.total_mass(), 1e-6 * grid.total_mass());
    EXPECT_GT(grid.active_voxels(), 100u);
    grid.clear();
    EXPECT_EQ(grid.active_voxels(), 0u);
    EXPECT_EQ(grid.total_mass(), 0.0);
  }
}

// Nearest: a mass at a voxel centre lands in that voxel only. Trilinear: at
// a voxel centre it stays in one voxel; at the centre of a cell of 8 voxel
// centres each gets 1/8 (exact in float for 1 kg).
TEST(MassGrid, NearestAndTrilinearDeposit) {
  const double h = 0.01;
  MassGrid nearest(h, Deposit::nearest);
  nearest.add(Vector3d(3 * h + 0.4 * h, -2 * h, 5 * h), 1.0);
  EXPECT_EQ(nearest.active_voxels(), 1u);
  EXPECT_EQ(nearest.voxel_mass(Vector3d(3 * h, -2 * h, 5 * h)), 1.0);

  MassGrid tri(h, Deposit::trilinear);
  tri.add(Vector3d(3 * h, -2 * h, 5 * h), 1.0);
  EXPECT_EQ(tri.active_voxels(), 1u);
  tri.clear();
  tri.add(Vector3d(3.5 * h, -1.5 * h, 5.5 * h), 1.0);
  EXPECT_EQ(tri.active_voxels(), 8u);
  for (int c = 0; c < 8; ++c)
    EXPECT_EQ(tri.voxel_mass(Vector3d((3 + (c & 1)) * h, (-2 + ((c >> 1) & 1)) * h, (5 + ((c >> 2) & 1)) * h)), 0.125);
}

TEST(MassGrid, RejectsBadInput) {
  EXPECT_THROW(MassGrid(0.0), std::invalid_argument);
  EXPECT_THROW(MassGrid(-1.0), std::invalid_argument);
  MassGrid g(1e-3);
  EXPECT_THROW(g.add(Vector3d(NAN, 0, 0), 1.0), std::invalid_argument);
  EXPECT_THROW(g.add(Vector3d(1e12, 0, 0), 1.0), std::invalid_argument);
}

// The .vdb file holds the grid under its name with units and total mass
// metadata; as density the values are mass / voxel volume (1e-6 relative,
// float).
TEST(MassGrid, WritesVdb) {
  const double h = 2e-3;
  MassGrid grid(h, Deposit::nearest, "crossing_mass");
  grid.add(Vector3d(0.1, 0.2, 0.3), 0.5);
  grid.add(Vector3d(-0.1, 0.0, 0.0), 0.25);
  const auto dir = std::filesystem::temp_directory_path() / ("foisph_vdb_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "mass.vdb").string();
  grid.write(path, {{"case", "test"}});
  grid.write((dir / "density.vdb").string(), {}, true);

  openvdb::initialize();
  openvdb::io::File file(path);
  file.open();
  EXPECT_EQ(file.getMetadata()->metaValue<std::string>("case"), "test");
  auto base = file.readGrid("crossing_mass");
  file.close();
  auto read = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->metaValue<std::string>("units"), "kg");
  EXPECT_DOUBLE_EQ(read->metaValue<double>("total_mass_kg"), 0.75);
  EXPECT_NEAR(read->transform().voxelSize()[0], h, 1e-15);
  EXPECT_EQ(read->activeVoxelCount(), 2u);
  EXPECT_EQ(read->tree().getValue(openvdb::Coord(50, 100, 150)), 0.5f);

  openvdb::io::File dfile((dir / "density.vdb").string());
  dfile.open();
  auto dgrid = openvdb::gridPtrCast<openvdb::FloatGrid>(dfile.readGrid("crossing_mass"));
  dfile.close();
  EXPECT_EQ(dgrid->metaValue<std::string>("units"), "kg/m^3");
  EXPECT_NEAR(dgrid->tree().getValue(openvdb::Coord(50, 100, 150)), 0.5 / (h * h * h), 1e-6 * 0.5 / (h * h * h));
  std::filesystem::remove_all(dir);
}

// The same debris (40,000 particles, 1 mm voxels) placed at the centre of a
// cubic domain [0, D]^3 with D = 0.25 m, 0.5 m (2x) and 2 m (8x): the
// occupied voxels are the same (1e-3 relative: voxel boundaries round
// differently after the shift) and the memory stays within 10% of the
// smallest domain's, while a dense grid of the domain would grow 8x and
// 512x. Doubling the debris (a second cloud) roughly doubles the memory.
TEST(MassGrid, MemoryScalesWithOccupiedVoxelsNotDomain) {
  const double h = 1e-3;
  std::vector<std::size_t> memory, voxels;
  for (double domain : {0.25, 0.5, 2.0}) {
    MassGrid grid(h);
    const auto x = debris(Vector3d::Constant(domain / 2));
    for (const auto& p : x) grid.add(p, 1e-5);
    memory.push_back(grid.memory_bytes());
    voxels.push_back(grid.active_voxels());
    const double dense_bytes = std::pow(domain / h, 3) * sizeof(float);
    RecordProperty("memory_bytes_D" + std::to_string(domain), std::to_string(grid.memory_bytes()));
    std::printf("domain %.2f m: %zu active voxels, %zu bytes (a dense float grid: %.3g bytes)\n", domain,
                grid.active_voxels(), grid.memory_bytes(), dense_bytes);
  }
  for (std::size_t k = 1; k < memory.size(); ++k) {
    EXPECT_NEAR(static_cast<double>(voxels[k]), static_cast<double>(voxels[0]), 1e-3 * voxels[0]);
    EXPECT_NEAR(static_cast<double>(memory[k]), static_cast<double>(memory[0]), 0.10 * memory[0]);
  }

  MassGrid twice(h);
  for (const auto& p : debris(Vector3d::Constant(0.125))) twice.add(p, 1e-5);
  for (const auto& p : debris(Vector3d(0.125, 0.125, 0.6), 11)) twice.add(p, 1e-5);
  const double ratio = static_cast<double>(twice.memory_bytes()) / memory[0];
  EXPECT_GT(ratio, 1.6);
  EXPECT_LT(ratio, 2.4);
}
