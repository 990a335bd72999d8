// Cell list and neighbour list (sph/cell_list.h, sph/neighbour_list.h).
//
// Reference: a brute-force O(N^2) distance test over the same points. The
// comparison is exact (sets of indices); order() must be a permutation of
// 0..N-1 that sorts the points by cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "sph/cell_list.h"
#include "sph/kernel.h"
#include "sph/neighbour_list.h"
#include "sph/particles.h"
#include "tests/sph/cell_candidates.h"

namespace foisph::sph {
namespace {

std::vector<Vec3> random_points(std::size_t n, double extent, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5 * extent, 0.5 * extent);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = Vec3(u(rng), u(rng), 0.3 * u(rng));  // a flat cloud: unequal grid dimensions
  return x;
}

bool is_permutation_of_iota(const std::vector<std::uint32_t>& order, std::size_t n) {
  if (order.size() != n) return false;
  std::vector<char> seen(n, 0);
  for (std::uint32_t k : order) {
    if (k >= n || seen[k]) return false;
    seen[k] = 1;
  }
  return true;
}

void check_finds_all_pairs(const std::vector<Vec3>& x, double radius, int subdivisions) {
  CellList cells;
  cells.build(x, radius, {}, subdivisions);
  ASSERT_TRUE(is_permutation_of_iota(cells.order(), x.size()));
  EXPECT_GE(cells.cell_size(), radius / subdivisions);
  const double r2 = radius * radius;
  std::size_t n_pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::vector<std::uint32_t> found = neighbours_from_cells(cells, x, i, radius);
    std::vector<std::uint32_t> brute;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i && (x[j] - x[i]).squaredNorm() < r2) brute.push_back(static_cast<std::uint32_t>(j));
    ASSERT_EQ(found, brute) << "point " << i;
    n_pairs += brute.size();
  }
  EXPECT_GT(n_pairs, x.size());  // the test is not vacuous
}

TEST(CellList, FindsEveryPairWithinTheRadius) {
  const auto x = random_points(3000, 0.1, 1);
  for (int subdivisions = 1; subdivisions <= CellList::kMaxSubdivisions; ++subdivisions)
    for (double radius : {0.004, 0.0093, 0.021}) {
      SCOPED_TRACE(radius);
      SCOPED_TRACE(subdivisions);
      check_finds_all_pairs(x, radius, subdivisions);
    }
}

TEST(CellList, FarFlungDebrisWidensTheCellsButMissesNoPair) {
  // One particle far away would need ~10^12 cells at the requested size;
  // the grid widens its cells instead and must still find every pair.
  auto x = random_points(2000, 0.05, 2);
  x.emplace_back(40.0, -25.0, 7.0);
  x.emplace_back(40.001, -25.0, 7.0);  // a far pair that must still be found
  CellList cells;
  cells.build(x, 0.003);
  EXPECT_GT(cells.cell_size(), 0.003);
  EXPECT_LE(cells.n_cells(), std::max<std::size_t>(1u << 20, 4 * x.size()));
  check_finds_all_pairs(x, 0.003, 1);
  check_finds_all_pairs(x, 0.003, 2);
}

TEST(CellList, OrderSortsByCellAndIsStable) {
  const auto x = random_points(1500, 0.08, 3);
  CellList cells;
  cells.build(x, 0.01);
  const auto& order = cells.order();
  ASSERT_TRUE(is_permutation_of_iota(order, x.size()));
  // Rebuilding on the sorted points gives the identity: they are in cell order
  // already and the counting sort is stable.
  std::vector<Vec3> sorted(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) sorted[k] = x[order[k]];
  CellList again;
  again.build(sorted, 0.01);
  std::vector<std::uint32_t> identity(x.size());
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_EQ(again.order(), identity);
}

TEST(CellList, EmptyAndSinglePoint) {
  CellList cells;
  cells.build(std::vector<Vec3>{}, 0.01);
  EXPECT_TRUE(cells.order().empty());
  cells.build(std::vector<Vec3>{Vec3(1, 2, 3)}, 0.01);
  ASSERT_EQ(cells.order().size(), 1u);
  std::size_t visits = 0;
  cells.for_each_candidate(Vec3(1, 2, 3), [&](std::uint32_t) { ++visits; });
  EXPECT_EQ(visits, 1u);
  EXPECT_THROW(cells.build(std::vector<Vec3>{Vec3::Zero()}, 0.0), std::invalid_argument);
}

TEST(NeighbourList, ListsEveryPairInTheSupportFromBothSides) {
  // Random particles with non-uniform h; the list must hold every pair
  // closer than 2 h_max + skin (brute force by id), symmetric and sorted.
  const std::size_t n = 1500;
  const auto x = random_points(n, 0.05, 4);
  ParticleSet P;
  P.resize(n, false, false);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> hs(0.8e-3, 1.6e-3);
  for (std::size_t i = 0; i < n; ++i) {
    P.x[i] = x[i];
    P.h[i] = hs(rng);
    P.id[i] = static_cast<std::uint32_t>(i);
  }
  const double skin = 0.4e-3;
  NeighbourList list;
  list.build(P, skin);
  const double h_max = *std::max_element(P.h.begin(), P.h.end());
  const double radius = Kernel3D::kSupport * h_max + skin;
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::size_t i = 0; i < n; ++i) {
    const auto nb = list.neighbours(i);
    EXPECT_TRUE(std::is_sorted(nb.begin(), nb.end()));
    for (std::uint32_t j : nb) {
      ASSERT_NE(j, i);
      listed.insert({P.id[i], P.id[j]});
    }
  }
  std::size_t n_brute = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || (x[i] - x[j]).norm() >= radius) continue;
      ++n_brute;
      ASSERT_TRUE(listed.count({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)}))
          << "pair " << i << "-" << j << " missing";
      ASSERT_TRUE(listed.count({static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(i)}));
    }
  EXPECT_EQ(listed.size(), n_brute);
  EXPECT_EQ(list.n_pairs(), n_brute);
  EXPECT_FALSE(list.needs_rebuild(P));
  // A rigid translation never forces a rebuild; a relative displacement
  // of 0.6 skin of one particle (1.2 skin between a pair) does.
  for (auto& xi : P.x) xi += Vec3(0.01, 0.0, 0.0);
  EXPECT_FALSE(list.needs_rebuild(P));
  P.x[0] += Vec3(0.0, 0.0, 0.6 * skin);
  EXPECT_TRUE(list.needs_rebuild(P));
}

/// Particles at points x (ids in order), all with smoothing length h.
ParticleSet particles_at(const std::vector<Vec3>& x, double h) {
  ParticleSet P;
  P.resize(x.size(), false, false);
  for (std::size_t i = 0; i < x.size(); ++i) {
    P.x[i] = x[i];
    P.h[i] = h;
    P.id[i] = static_cast<std::uint32_t>(i);
  }
  return P;
}

/// Every row of `list` against a brute-force search over P's current
/// positions (the order build left them in; separations by minimum image
/// in `box`), exact.
void expect_rows_match_brute_force(const ParticleSet& P, const NeighbourList& list, double radius,
                                   const PeriodicBox& box = {}) {
  std::size_t n_brute = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    std::vector<std::uint32_t> brute;
    for (std::size_t j = 0; j < P.size(); ++j)
      if (j != i && box.minimum_image(P.x[j] - P.x[i]).norm() < radius) brute.push_back(static_cast<std::uint32_t>(j));
    const auto nb = list.neighbours(i);
    ASSERT_EQ(std::vector<std::uint32_t>(nb.begin(), nb.end()), brute) << "particle " << i;
    n_brute += brute.size();
  }
  EXPECT_EQ(list.n_pairs(), n_brute);
}

TEST(NeighbourList, ListLongerThanItsFirstReservationAndShorterAfterIt) {
  // The entries live in one arena reserved for 256 neighbours per particle
  // (sph/entry_arena.h); a denser list must take a larger arena and redo
  // the pass, and a later, shorter list must reuse it from its start.
  // 1,200 particles in a cube of 4 mm with 2 h + skin = 8 mm: each is
  // every other's neighbour (1,199 per row, over four times the first
  // reservation); then spread over 0.1 m (a few per row).
  const std::size_t n = 1200;
  const auto x = random_points(n, 0.004, 8);
  ParticleSet P = particles_at(x, 3.8e-3);
  const double skin = 0.4e-3, radius = Kernel3D::kSupport * 3.8e-3 + skin;
  NeighbourList list;
  list.build(P, skin);
  ASSERT_EQ(list.n_pairs(), n * (n - 1));
  expect_rows_match_brute_force(P, list, radius);
  for (auto& xi : P.x) xi *= 25.0;
  list.build(P, skin);
  EXPECT_LT(list.n_pairs(), n * 20);
  EXPECT_GT(list.n_pairs(), n);  // the test is not vacuous
  expect_rows_match_brute_force(P, list, radius);
}

/// An nx x ny x nz lattice of `pitch` from the origin, each point moved by
/// up to 0.1 pitch per axis (uniform, seeded).
std::vector<Vec3> jittered_lattice(int nx, int ny, int nz, double pitch, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.1 * pitch, 0.1 * pitch);
  std::vector<Vec3> x;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        x.emplace_back(i * pitch + jitter(rng), j * pitch + jitter(rng), k * pitch + jitter(rng));
  return x;
}

TEST(NeighbourList, JitteredLatticeAtABirdsDensity) {
  // The vector search tests the consecutive points of one cell together
  // (groups of up to eight sharing their candidates). At a bird's density
  // (pitch p, h = 1.3 p, skin 0.4 h: about four points per cell of half
  // the list radius) most points lie in a group of several; every row must
  // still be exactly the brute-force row, in memory order.
  const double pitch = 1e-3, h = 1.3 * pitch, skin = 0.4 * h;
  ParticleSet P = particles_at(jittered_lattice(14, 12, 10, pitch, 11), h);
  NeighbourList list;
  list.build(P, skin);
  const double radius = Kernel3D::kSupport * h + skin;
  expect_rows_match_brute_force(P, list, radius);
  // Not vacuous: in the order the build left, most points share their cell
  // (the list's cells: half the list radius) with the point before them.
  CellList cells;
  cells.build(P.x, radius, {}, 2);
  std::size_t grouped = 0;
  for (std::size_t i = 1; i < P.size(); ++i) grouped += cells.cell_index(P.x[i]) == cells.cell_index(P.x[i - 1]);
  EXPECT_GT(grouped, P.size() / 2);
}

TEST(NeighbourList, JitteredLatticeInAPeriodicBox) {
  // The same search across periodic faces (a shock tube's box): x and z
  // periodic, z only 7 pitches wide (four cells of half the list radius,
  // fewer than the five a point's block spans, so every z cell is a
  // candidate once), and a few points outside the box, as they are after
  // crossing a face between two builds. Every row must be exactly the
  // brute-force row by minimum image, in memory order, with pairs through
  // both faces among them.
  const double pitch = 1e-3, h = 1.3 * pitch, skin = 0.4 * h;
  const PeriodicBox box(Vec3(-0.5 * pitch, -0.5 * pitch, -0.5 * pitch), Vec3(13.5 * pitch, 11.5 * pitch, 6.5 * pitch),
                        {true, false, true});
  std::vector<Vec3> x = jittered_lattice(14, 12, 7, pitch, 12);
  for (std::size_t i = 0; i < x.size(); i += 37) x[i].x() += box.length().x();  // outside, past the top face
  for (std::size_t i = 5; i < x.size(); i += 41) x[i].z() -= box.length().z();  // outside, below the bottom face
  ParticleSet P = particles_at(x, h);
  NeighbourList list;
  list.set_periodic_box(box);
  list.build(P, skin);
  const double radius = Kernel3D::kSupport * h + skin;
  expect_rows_match_brute_force(P, list, radius, box);
  std::size_t through_x = 0, through_z = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (const std::uint32_t j : list.neighbours(i)) {
      through_x += std::abs(P.x[j].x() - P.x[i].x()) > 0.5 * box.length().x();
      through_z += std::abs(P.x[j].z() - P.x[i].z()) > 0.5 * box.length().z();
    }
  EXPECT_GT(through_x, P.size());  // not vacuous: many pairs are images
  EXPECT_GT(through_z, P.size());
}

TEST(NeighbourList, RestoreRepeatsTheListOfTheLastBuild) {
  // A restart restores the list from the build's reference positions after
  // the particles have moved and grown: it must be the built list itself,
  // the same neighbours in the same order (exact), so pair sums add in the
  // same order; the moved positions would give another list.
  const std::size_t n = 1500;
  const auto x = random_points(n, 0.05, 6);
  ParticleSet P = particles_at(x, 1.2e-3);
  const double skin = 0.4e-3;
  NeighbourList built;
  built.build(P, skin);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.2 * skin, 0.2 * skin);
  for (std::size_t i = 0; i < n; ++i) {
    P.x[i] += Vec3(u(rng), u(rng), u(rng));
    P.h[i] *= 1.02;
  }
  NeighbourList restored;
  restored.restore(P, skin, built.reference_positions(), built.reference_h_max(), built.n_builds());
  ASSERT_EQ(restored.n_pairs(), built.n_pairs());
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = built.neighbours(i), b = restored.neighbours(i);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "particle " << i;
  }
  EXPECT_EQ(restored.n_builds(), built.n_builds());
  EXPECT_EQ(restored.needs_rebuild(P), built.needs_rebuild(P));
  NeighbourList from_moved;
  from_moved.build(P, skin);
  EXPECT_NE(from_moved.n_pairs(), built.n_pairs());  // the test is not vacuous
}

}  // namespace
}  // namespace foisph::sph
