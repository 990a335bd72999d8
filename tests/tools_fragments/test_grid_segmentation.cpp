// The OpenVDB segmentation of the rasterised particles against the
// cell-list finder on synthetic clouds with known components. The rule
// (tools/fragments/grid_segmentation.h): voxel v = L (1 + 1e-6) for link
// length L; every cell-list component lies in one grid component; grid
// components join cell-list components only through particles closer than
// sqrt(17) v; clouds apart by >= 3 v along an axis stay apart. Counts are
// exact.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tools/fragments/fragments.h"
#include "tools/fragments/grid_segmentation.h"

using Eigen::Vector3d;
using foisph::fragments::check_partition;
using foisph::fragments::FragmentOptions;
using foisph::fragments::PartitionCheck;
using foisph::fragments::segment_on_grid;

namespace {

constexpr double pitch = 1.0e-3;             // m
constexpr double link_length = 1.5 * pitch;  // m

// n^3 particles on a cubic lattice of spacing pitch from corner.
void add_blob(std::vector<Vector3d>& x, const Vector3d& corner, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) x.push_back(corner + pitch * Vector3d(i, j, k));
}

PartitionCheck check(const std::vector<Vector3d>& x, std::size_t min_particles = 5) {
  FragmentOptions options;
  options.link_length = link_length;
  options.min_particles = min_particles;
  return check_partition(x, options);
}

}  // namespace

TEST(GridSegmentation, TwoBlobsFarApartAreTwoByBoth) {
  std::vector<Vector3d> x;
  add_blob(x, Vector3d::Zero(), 4);
  add_blob(x, Vector3d(0.05, 0.02, -0.03), 4);
  const PartitionCheck c = check(x);
  ASSERT_TRUE(c.checked);
  EXPECT_EQ(c.n_fragments_cell_list, 2u);
  EXPECT_EQ(c.n_fragments_grid, 2u);
  EXPECT_EQ(c.n_components_grid, 2u);
  EXPECT_TRUE(c.identical());
  EXPECT_TRUE(c.within_rule());

  // Each particle's grid component is that of its blob.
  const auto grid = segment_on_grid(x, link_length);
  ASSERT_TRUE(grid);
  for (std::size_t i = 0; i < 64; ++i) EXPECT_EQ(grid->component[i], grid->component[0]);
  for (std::size_t i = 64; i < 128; ++i) EXPECT_EQ(grid->component[i], grid->component[64]);
  EXPECT_NE(grid->component[0], grid->component[64]);
}

// A chain along a diagonal at spacing 0.999 L: consecutive particles fall
// in diagonal voxels, which the 2x2x2 stencil joins through shared voxels.
TEST(GridSegmentation, ChainJustUnderTheLinkLengthIsOneByBoth) {
  std::vector<Vector3d> x;
  const Vector3d step = 0.999 * link_length * Vector3d(1, 1, 1).normalized();
  for (int i = 0; i < 40; ++i) x.push_back(Vector3d(1e-4, 2e-4, 3e-4) + i * step);
  std::vector<Vector3d> axis;
  for (int i = 0; i < 40; ++i) axis.push_back(Vector3d(i * 0.999 * link_length, 0, 0));
  for (const auto& cloud : {x, axis}) {
    const PartitionCheck c = check(cloud);
    ASSERT_TRUE(c.checked);
    EXPECT_EQ(c.n_components_cell_list, 1u);
    EXPECT_EQ(c.n_components_grid, 1u);
    EXPECT_TRUE(c.identical());
  }
}

// Gap between the blobs' facing layers of L + 2 v plus 10%: more than the
// 3 v the stencils can bridge along one axis.
TEST(GridSegmentation, GapBeyondLinkPlusTwoVoxelsIsTwoByBoth) {
  const double v = link_length * (1.0 + 1e-6);
  const double gap = 1.1 * (link_length + 2.0 * v);
  for (const Vector3d& direction : {Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)}) {
    std::vector<Vector3d> x;
    add_blob(x, Vector3d(3e-4, -2e-4, 1e-4), 4);
    add_blob(x, Vector3d(3e-4, -2e-4, 1e-4) + (3 * pitch + gap) * direction, 4);
    const PartitionCheck c = check(x);
    ASSERT_TRUE(c.checked);
    EXPECT_EQ(c.n_fragments_cell_list, 2u);
    EXPECT_EQ(c.n_fragments_grid, 2u);
    EXPECT_TRUE(c.identical());
  }
}

// A gap of 1.2 L is no link, but the stencils of the facing layers touch:
// the grid merges the two blobs, which the rule allows (1.2 L < sqrt(17) v).
TEST(GridSegmentation, MergeCloserThanTheBoundIsWithinTheRule) {
  std::vector<Vector3d> x;
  add_blob(x, Vector3d::Zero(), 4);
  add_blob(x, Vector3d(3 * pitch + 1.2 * link_length, 0, 0), 4);
  const PartitionCheck c = check(x);
  ASSERT_TRUE(c.checked);
  EXPECT_EQ(c.n_fragments_cell_list, 2u);
  EXPECT_EQ(c.n_fragments_grid, 1u);
  EXPECT_EQ(c.n_grid_merging, 1u);
  EXPECT_EQ(c.n_cell_list_split, 0u);
  EXPECT_EQ(c.n_merges_beyond_bound, 0u);
  EXPECT_FALSE(c.identical());
  EXPECT_TRUE(c.within_rule());
}

// Random sparse clouds near the percolation density: many components of
// every size; the rule holds on each.
TEST(GridSegmentation, RandomCloudsKeepTheRule) {
  std::mt19937 rng(7);
  std::size_t merging = 0;
  for (int trial = 0; trial < 5; ++trial) {
    std::uniform_real_distribution<double> u(-0.02, 0.02);
    std::vector<Vector3d> x(3000);
    for (Vector3d& p : x) p = Vector3d(u(rng), u(rng), u(rng));
    const PartitionCheck c = check(x, 1);
    ASSERT_TRUE(c.checked);
    EXPECT_GT(c.n_components_cell_list, 100u);
    EXPECT_LE(c.n_components_grid, c.n_components_cell_list);
    EXPECT_EQ(c.n_cell_list_split, 0u);
    EXPECT_EQ(c.n_merges_beyond_bound, 0u);
    EXPECT_TRUE(c.within_rule());
    merging += c.n_grid_merging;
  }
  EXPECT_GT(merging, 0u);  // the sqrt(17) v bound was exercised
}

TEST(GridSegmentation, EmptyAndFarCloud) {
  const PartitionCheck empty = check({});
  EXPECT_TRUE(empty.checked);
  EXPECT_EQ(empty.n_components_grid, 0u);
  EXPECT_TRUE(empty.identical());
  // 2^28 voxels of 1.5 mm is 403 km: beyond it the check declines.
  const PartitionCheck far = check({Vector3d::Zero(), Vector3d(5e5, 0, 0)});
  EXPECT_FALSE(far.checked);
  EXPECT_FALSE(far.skipped_reason.empty());
  EXPECT_FALSE(far.within_rule());
}
