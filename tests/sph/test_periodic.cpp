// Periodic axes (sph/periodic_box.h): the cell and neighbour lists wrap
// across periodic faces, the rates take minimum-image separations,
// wrap_positions brings particles back and needs_rebuild measures
// displacements across the wrap.
//
// References:
// - translation invariance of a periodic lattice: every particle of a
//   cubic lattice filling a fully periodic box sees the neighbourhood of
//   an interior particle of an unbounded lattice, so it has the same
//   neighbour count and kernel sums as the centre particle of a large
//   non-periodic lattice (to rounding, 1e-12), and under uniform pressure
//   its net force vanishes to 1e-12 of the pressure term
//   sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) |grad_i W_ij| (Eq. 53);
// - the brute-force distance test over all pairs with minimum image: the
//   sets of neighbours found must be equal (exact);
// - Galilean invariance: a uniform flow has v_i - v_j = 0 for every pair,
//   so drho, a and de vanish (to 1e-12 of their scales) however many times
//   the particles wrap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "eos/eos.h"
#include "sph/cell_list.h"
#include "sph/eos_update.h"
#include "sph/kernel.h"
#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/periodic_box.h"
#include "sph/rates.h"
#include "tests/sph/cell_candidates.h"

namespace foisph::sph {
namespace {

// The thread count is pinned for the whole test_sph executable (test_rates.cpp).
constexpr double kPitch = 0.01, kH = 1.3 * kPitch, kSkin = 0.1 * kPitch;

Material ideal_gas() {
  Material m;
  m.name = "gas";
  m.rho0 = 1.0;
  m.eos = eos::Polynomial::ideal_gas(1.0, 1.4);
  return m;
}

/// An n^3 cubic lattice at kPitch starting at origin (cell-centred), gas at
/// rho = 1, e = 2.5 (p = 1 Pa), velocity v.
ParticleSet lattice(int n, const Vec3& origin, const Vec3& v) {
  ParticleSet P;
  P.resize(std::size_t(n) * n * n, false, false);
  std::size_t k = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c, ++k) {
        P.x[k] = origin + kPitch * Vec3(a + 0.5, b + 0.5, c + 0.5);
        P.v[k] = v;
        P.m[k] = kPitch * kPitch * kPitch;
        P.rho[k] = 1.0;
        P.e[k] = 2.5;
        P.h[k] = P.h0[k] = kH;
        P.id[k] = static_cast<std::uint32_t>(k);
      }
  EosCounters counters;
  update_pressure(P, {ideal_gas()}, counters);
  return P;
}

/// Per-particle lattice sums over the listed neighbours.
struct Sums {
  double kernel = 0.0;         // sum_j m_j W_ij
  double pressure_term = 0.0;  // sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) |grad W_ij|
};

Sums lattice_sums(const ParticleSet& P, const NeighbourList& list, std::size_t i) {
  Sums s;
  for (const std::uint32_t j : list.neighbours(i)) {
    const double r = list.periodic_box().minimum_image(P.x[i] - P.x[j]).norm();
    s.kernel += P.m[j] * Kernel3D::value(r, kH);
    s.pressure_term += P.m[j] * (P.p[i] / (P.rho[i] * P.rho[i]) + P.p[j] / (P.rho[j] * P.rho[j])) *
                       std::abs(Kernel3D::derivative(r, kH));
  }
  return s;
}

TEST(Periodic, LatticeInAFullyPeriodicBoxIsAnInteriorLattice) {
  const int n = 8;  // 8 pitches: more than 2 (2 h + skin) = 5.4 pitches
  const PeriodicBox box(Vec3::Zero(), Vec3::Constant(n * kPitch), {true, true, true});
  ParticleSet P = lattice(n, Vec3::Zero(), Vec3::Zero());
  NeighbourList list;
  list.set_periodic_box(box);
  list.build(P, kSkin);
  RateWorkspace workspace;
  RateCounters counters;
  const std::vector<Material> materials{ideal_gas()};
  compute_rates(P, list, materials, workspace, counters);

  // The centre particle of a 15^3 non-periodic lattice (its support, 2.7
  // pitches with the skin, stays 4 pitches clear of the faces).
  ParticleSet big = lattice(15, Vec3::Zero(), Vec3::Zero());
  NeighbourList big_list;
  big_list.build(big, kSkin);
  const std::size_t centre =
      std::size_t(std::find(big.id.begin(), big.id.end(), (7 * 15 + 7) * 15 + 7) - big.id.begin());
  const Sums interior = lattice_sums(big, big_list, centre);
  ASSERT_GT(interior.pressure_term, 0.0);

  double worst_force = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    EXPECT_EQ(list.neighbours(i).size(), big_list.neighbours(centre).size()) << "particle " << P.id[i];
    const Sums s = lattice_sums(P, list, i);
    EXPECT_NEAR(s.kernel, interior.kernel, 1e-12 * interior.kernel);
    EXPECT_NEAR(s.pressure_term, interior.pressure_term, 1e-12 * interior.pressure_term);
    worst_force = std::max(worst_force, P.a[i].norm() / s.pressure_term);
    EXPECT_EQ(P.drho[i], 0.0);  // at rest: every v_i - v_j is exactly zero
  }
  EXPECT_LE(worst_force, 1e-12);
  std::printf("periodic lattice: %zu neighbours each, worst |a| / pressure term %.3g\n", list.neighbours(0).size(),
              worst_force);
}

/// Brute-force neighbour sets with minimum image.
std::vector<std::vector<std::uint32_t>> brute_force_neighbours(const std::vector<Vec3>& x, const PeriodicBox& box,
                                                               double radius) {
  std::vector<std::vector<std::uint32_t>> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i && box.minimum_image(x[j] - x[i]).squaredNorm() < radius * radius)
        out[i].push_back(static_cast<std::uint32_t>(j));
  return out;
}

TEST(Periodic, CellListWrapsAcrossTheFaces) {
  // Random points in a box periodic on x and z (y open), with the x axis
  // only 2.2 radii wide: two cells, whose -1 and +1 neighbours coincide.
  const double radius = 0.05;
  const PeriodicBox box(Vec3(-0.11, 0.0, 0.0), Vec3(0.0, 0.4, 0.3), {true, false, true});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-0.11, 0.0), uy(0.0, 0.4), uz(0.0, 0.3);
  std::vector<Vec3> x(1500);
  for (auto& p : x) p = Vec3(ux(rng), uy(rng), uz(rng));
  x[0] = Vec3(-0.11 + 1e-3, 0.2, 1e-3);  // at a corner of two periodic faces
  x[1] = Vec3(-1e-3, 0.2, 0.3 - 1e-3);   // its image neighbour across both faces
  const auto brute = brute_force_neighbours(x, box, radius);
  // One to three cells per radius: the x axis then has 2, 4 and 6 cells,
  // fewer than the 3, 5 and 7 a point's block spans.
  for (int subdivisions = 1; subdivisions <= CellList::kMaxSubdivisions; ++subdivisions) {
    SCOPED_TRACE(subdivisions);
    CellList cells;
    cells.build(x, radius, box, subdivisions);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::vector<std::uint32_t> found = neighbours_from_cells(cells, x, i, radius, box);
      ASSERT_EQ(found, brute[i]) << "point " << i;
    }
  }
  EXPECT_NE(std::find(brute[0].begin(), brute[0].end(), 1u), brute[0].end());
}

TEST(Periodic, ParticleNearAFaceFindsItsImageNeighbours) {
  // A 6^3 lattice periodic on x only: the particle in the first x layer
  // lists the particles of the last layer (5 pitches away directly, one
  // pitch through the face), and its neighbour set is the brute-force one.
  const int n = 6;
  const PeriodicBox box(Vec3::Zero(), Vec3::Constant(n * kPitch), {true, false, false});
  ParticleSet P = lattice(n, Vec3::Zero(), Vec3::Zero());
  const std::vector<Vec3> x_original = P.x;
  NeighbourList list;
  list.set_periodic_box(box);
  list.build(P, kSkin);
  const double radius = Kernel3D::kSupport * kH + kSkin;
  const auto brute = brute_force_neighbours(x_original, box, radius);
  std::size_t image_pairs = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    std::vector<std::uint32_t> found;
    for (const std::uint32_t j : list.neighbours(i)) {
      found.push_back(P.id[j]);
      image_pairs += std::abs(P.x[j].x() - P.x[i].x()) > 0.5 * n * kPitch;
    }
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, brute[P.id[i]]) << "particle id " << P.id[i];
  }
  EXPECT_GT(image_pairs, 0u);
  // The face particle (0.5, 2.5, 2.5) pitches has its image neighbour at
  // x = 5.5 pitches, directly across the face.
  const std::uint32_t face = (0 * n + 2) * n + 2, across = (5 * n + 2) * n + 2;
  const std::size_t i = std::size_t(std::find(P.id.begin(), P.id.end(), face) - P.id.begin());
  bool found_across = false;
  for (const std::uint32_t j : list.neighbours(i)) found_across |= P.id[j] == across;
  EXPECT_TRUE(found_across);
}

TEST(Periodic, UniformFlowThroughThePeriodicBoxKeepsZeroRates) {
  // A 6^3 gas lattice (p = 1 Pa) drifting at 3 pitches per unit time along
  // a skew direction through a fully periodic box: 40 drifts of 0.26
  // pitch along x (the lattice crosses the box 1.7 times), wrapped each time.
  // Uniform flow never uses up the skin: the list is rebuilt only each
  // quarter box of travel (needs_rebuild), the particles stay in the box,
  // and the rates stay zero to 1e-12 of their scales: |a| against the
  // pressure term, |drho| against rho |v| / h.
  const int n = 6;
  const PeriodicBox box(Vec3::Zero(), Vec3::Constant(n * kPitch), {true, true, true});
  const Vec3 v = 3.0 * kPitch * Vec3(1.0, 0.6, -0.3);
  ParticleSet P = lattice(n, Vec3::Zero(), v);
  NeighbourList list;
  list.set_periodic_box(box);
  list.build(P, kSkin);
  const std::vector<Material> materials{ideal_gas()};
  RateWorkspace workspace;
  RateCounters counters;
  const double dt = 0.26 * kPitch / v.x();
  double worst_a = 0.0, worst_drho = 0.0, worst_de = 0.0;
  for (int step = 0; step < 40; ++step) {
    for (std::size_t i = 0; i < P.size(); ++i) P.x[i] += dt * P.v[i];
    wrap_positions(P, box);
    for (const Vec3& x : P.x) {
      ASSERT_TRUE((x.array() >= box.lo().array()).all() && (x.array() < box.hi().array()).all()) << x.transpose();
    }
    // Travel along x is 0.26 (step + 1) pitches: a quarter box (1.5 pitches)
    // is passed on every sixth drift.
    EXPECT_EQ(list.needs_rebuild(P), (step + 1) % 6 == 0) << "step " << step;
    if (list.needs_rebuild(P)) list.build(P, kSkin);
    compute_rates(P, list, materials, workspace, counters);
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Sums s = lattice_sums(P, list, i);
      worst_a = std::max(worst_a, P.a[i].norm() / s.pressure_term);
      worst_drho = std::max(worst_drho, std::abs(P.drho[i]) * kH / (P.rho[i] * v.norm()));
      worst_de = std::max(worst_de, std::abs(P.de[i]) / (v.norm() * s.pressure_term));
    }
  }
  EXPECT_EQ(list.n_builds(), 1u + 40u / 6u);
  EXPECT_LE(worst_a, 1e-12);
  EXPECT_LE(worst_drho, 1e-12);
  EXPECT_LE(worst_de, 1e-12);
}

TEST(Periodic, OneParticleCrossingAFaceIsASmallDisplacement) {
  // needs_rebuild sees the step, not the box length: one particle moved a
  // tenth of the skin across the x face keeps the list; moved half the box
  // inside it (a true large displacement) does not. The lattice's first
  // x layer lies 0.02 skin inside the face.
  const int n = 6;
  const PeriodicBox box(Vec3::Zero(), Vec3::Constant(n * kPitch), {true, true, true});
  ParticleSet P = lattice(n, Vec3(0.02 * kSkin - 0.5 * kPitch, 0.0, 0.0), Vec3::Zero());
  NeighbourList list;
  list.set_periodic_box(box);
  list.build(P, kSkin);
  const std::size_t i =
      std::size_t(std::min_element(P.x.begin(), P.x.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); }) -
                  P.x.begin());
  ParticleSet moved = P;
  moved.x[i].x() -= 0.1 * kSkin;  // through the face at x = 0
  wrap_positions(moved, box);
  EXPECT_GT(moved.x[i].x(), 0.5 * n * kPitch);
  EXPECT_FALSE(list.needs_rebuild(moved));
  moved.x[i].x() = P.x[i].x() + 0.5 * n * kPitch;
  EXPECT_TRUE(list.needs_rebuild(moved));
}

TEST(Periodic, BoxNarrowerThanTwoRadiiIsRejected) {
  // 5 pitches < 2 (2 h + skin) = 5.4 pitches.
  const PeriodicBox box(Vec3::Zero(), Vec3::Constant(5 * kPitch), {false, true, false});
  ParticleSet P = lattice(5, Vec3::Zero(), Vec3::Zero());
  NeighbourList list;
  list.set_periodic_box(box);
  EXPECT_THROW(list.build(P, kSkin), std::invalid_argument);
  EXPECT_THROW(PeriodicBox(Vec3::Zero(), Vec3(1.0, 0.0, 1.0), {false, true, false}), std::invalid_argument);
}

}  // namespace
}  // namespace foisph::sph
