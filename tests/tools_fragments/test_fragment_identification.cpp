// Fragment identification on synthetic clouds with known components.
// Counts, ids and particle lists are exact; masses are sums of powers of
// two, so they are exact too; the mass balance fragments + spray = total
// holds to 1e-12 relative for arbitrary masses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <vector>

#include "tools/fragments/fragments.h"

using Eigen::Vector3d;
using foisph::fragments::find_fragments;
using foisph::fragments::FragmentOptions;
using foisph::fragments::FragmentSet;
using foisph::fragments::ParticleView;

namespace {

constexpr double pitch = 1.0e-3;  // m

struct Cloud {
  std::vector<std::uint32_t> id;
  std::vector<Vector3d> x, v;
  std::vector<double> m;
  std::vector<std::int32_t> material;

  void add(std::uint32_t pid, const Vector3d& xi, double mi = 0.125, std::int32_t mat = 0,
           const Vector3d& vi = Vector3d::Zero()) {
    id.push_back(pid);
    x.push_back(xi);
    v.push_back(vi);
    m.push_back(mi);
    material.push_back(mat);
  }
  // n^3 particles on a cubic lattice of spacing pitch from corner, ids first_id...
  void add_blob(std::uint32_t first_id, const Vector3d& corner, int n, double mi = 0.125, std::int32_t mat = 0,
                const Vector3d& vi = Vector3d::Zero()) {
    std::uint32_t k = first_id;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int l = 0; l < n; ++l) add(k++, corner + pitch * Vector3d(i, j, l), mi, mat, vi);
  }
  // Shuffles the storage order so that results cannot rely on it.
  void shuffle(unsigned seed) {
    std::vector<std::size_t> p(id.size());
    std::iota(p.begin(), p.end(), 0);
    std::shuffle(p.begin(), p.end(), std::mt19937(seed));
    Cloud c;
    for (std::size_t k : p) c.add(id[k], x[k], m[k], material[k], v[k]);
    *this = c;
  }
  ParticleView view() const { return {id, x, v, m, material}; }
};

FragmentSet run(const Cloud& c, double link = 1.5 * pitch, std::size_t min_particles = 5) {
  FragmentOptions o;
  o.link_length = link;
  o.min_particles = min_particles;
  return find_fragments(c.view(), o);
}

void expect_balance(const FragmentSet& s) {
  EXPECT_NEAR(s.fragment_mass() + s.spray_mass, s.total_mass, 1e-12 * s.total_mass);
}

}  // namespace

// Two 4^3 blobs whose facing layers are one pitch apart (< link length):
// one fragment holding all 128 particles, id 0 (smallest id).
TEST(FragmentIdentification, TouchingBlobsAreOneFragment) {
  Cloud c;
  c.add_blob(0, Vector3d::Zero(), 4);
  c.add_blob(100, Vector3d(4 * pitch, 0, 0), 4);
  c.shuffle(1);
  const FragmentSet s = run(c);
  ASSERT_EQ(s.fragments.size(), 1u);
  EXPECT_EQ(s.fragments[0].id, 0u);
  EXPECT_EQ(s.fragments[0].n_particles, 128u);
  EXPECT_EQ(s.fragments[0].mass, 128 * 0.125);
  EXPECT_EQ(s.spray_mass, 0.0);
  EXPECT_EQ(s.total_mass, 128 * 0.125);
}

// Three blobs 5 pitches apart: exactly three fragments, numbered by their
// smallest particle id, each with its own particle list and mass.
TEST(FragmentIdentification, SeparateBlobsExactCount) {
  Cloud c;
  c.add_blob(2000, Vector3d(0, 0, 0), 3, 0.5);
  c.add_blob(1000, Vector3d(8 * pitch, 0, 0), 4, 0.25);
  c.add_blob(3000, Vector3d(0, 8 * pitch, 0), 2, 0.125);
  c.shuffle(2);
  const FragmentSet s = run(c);
  ASSERT_EQ(s.fragments.size(), 3u);
  EXPECT_EQ(s.fragments[0].id, 1000u);
  EXPECT_EQ(s.fragments[1].id, 2000u);
  EXPECT_EQ(s.fragments[2].id, 3000u);
  EXPECT_EQ(s.fragments[0].mass, 64 * 0.25);
  EXPECT_EQ(s.fragments[1].mass, 27 * 0.5);
  EXPECT_EQ(s.fragments[2].mass, 8 * 0.125);
  std::vector<std::uint32_t> expect(64);
  std::iota(expect.begin(), expect.end(), 1000u);
  EXPECT_EQ(s.fragments[0].particle_ids, expect);
  EXPECT_EQ(s.spray_mass, 0.0);
  expect_balance(s);
}

// A line of 20 particles spaced 0.999 L (linked) is one fragment; spaced
// 1.001 L nothing links: 20 one-particle fragments with min_particles 1,
// all spray with min_particles 2.
TEST(FragmentIdentification, ChainJustUnderAndJustOverLinkLength) {
  const double link = 1.5 * pitch;
  for (double factor : {0.999, 1.001}) {
    Cloud c;
    for (std::uint32_t k = 0; k < 20; ++k) c.add(19 - k, Vector3d(k * factor * link, 0.3 * pitch, -0.2 * pitch));
    c.shuffle(3);
    if (factor < 1.0) {
      const FragmentSet s = run(c, link, 5);
      ASSERT_EQ(s.fragments.size(), 1u) << "spacing " << factor << " L";
      EXPECT_EQ(s.fragments[0].n_particles, 20u);
      EXPECT_EQ(s.fragments[0].id, 0u);
    } else {
      const FragmentSet one = run(c, link, 1);
      ASSERT_EQ(one.fragments.size(), 20u) << "spacing " << factor << " L";
      for (std::uint32_t k = 0; k < 20; ++k) {
        EXPECT_EQ(one.fragments[k].id, k);
        EXPECT_EQ(one.fragments[k].n_particles, 1u);
      }
      const FragmentSet two = run(c, link, 2);
      EXPECT_EQ(two.fragments.size(), 0u);
      EXPECT_EQ(two.spray_mass, 20 * 0.125);
      EXPECT_EQ(two.n_spray_particles, 20u);
    }
  }
}

// A 3^3 blob and three isolated particles (plus an isolated pair): with
// min_particles 5 the blob is the only fragment; the five others are spray,
// their mass reported, not dropped.
TEST(FragmentIdentification, IsolatedParticlesAreSpray) {
  Cloud c;
  c.add_blob(10, Vector3d::Zero(), 3, 0.25);
  c.add(7, Vector3d(0.02, 0, 0), 0.5);
  c.add(3, Vector3d(0, 0.02, 0), 0.5);
  c.add(50, Vector3d(0, 0, 0.02), 0.5);
  c.add(60, Vector3d(0.02, 0.02, 0.02), 1.0);
  c.add(61, Vector3d(0.02 + pitch, 0.02, 0.02), 1.0);
  c.shuffle(4);
  const FragmentSet s = run(c);
  ASSERT_EQ(s.fragments.size(), 1u);
  EXPECT_EQ(s.fragments[0].id, 10u);
  EXPECT_EQ(s.fragments[0].mass, 27 * 0.25);
  EXPECT_EQ(s.spray_mass, 3 * 0.5 + 2 * 1.0);
  EXPECT_EQ(s.spray_ids, (std::vector<std::uint32_t>{3, 7, 50, 60, 61}));
  EXPECT_EQ(s.fragment_mass() + s.spray_mass, s.total_mass);
}

// Per-fragment figures of a 4^3 blob of two materials: mass-weighted
// centroid and velocity (exact to 1e-15 relative), box, dominant material.
TEST(FragmentIdentification, FragmentProperties) {
  Cloud c;
  const Vector3d corner(0.01, -0.02, 0.03);
  c.add_blob(0, corner, 4, 0.125, 2, Vector3d(100, 0, 0));
  c.add_blob(64, corner + Vector3d(4 * pitch, 0, 0), 2, 0.5, 1, Vector3d(-100, 50, 0));
  const FragmentSet s = run(c);
  ASSERT_EQ(s.fragments.size(), 1u);
  const auto& f = s.fragments[0];
  const double m1 = 64 * 0.125, m2 = 8 * 0.5;
  EXPECT_EQ(f.mass, m1 + m2);
  const Vector3d c1 = corner + 1.5 * pitch * Vector3d::Ones();
  const Vector3d c2 = corner + Vector3d(4.5 * pitch, 0.5 * pitch, 0.5 * pitch);
  EXPECT_LT((f.centroid - (m1 * c1 + m2 * c2) / (m1 + m2)).norm(), 1e-15);
  EXPECT_LT((f.velocity - (m1 * Vector3d(100, 0, 0) + m2 * Vector3d(-100, 50, 0)) / (m1 + m2)).norm(), 1e-12);
  EXPECT_LT((f.box_min - corner).norm(), 1e-15);
  EXPECT_LT((f.box_max - (corner + Vector3d(5 * pitch, 3 * pitch, 3 * pitch))).norm(), 1e-15);
  EXPECT_EQ(f.material, 2);  // 8 kg of material 2 against 4 kg of material 1
}

// Random cloud, random masses: components equal those of a brute-force
// O(N^2) union-find (same partition, same ids), and fragments + spray =
// total mass to 1e-12 relative. Run twice: as is (cell-list path), and with
// 30 particles flung up to a kilometre away, which makes the cell list widen
// its cells, so the hashed-grid path links the pairs.
namespace {

void check_against_brute_force(const Cloud& c, double link, std::size_t min_particles) {
  const FragmentSet s = run(c, link, min_particles);
  expect_balance(s);
  const std::size_t n = c.id.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if ((c.x[i] - c.x[j]).norm() < link) parent[find(i)] = find(j);
  std::map<std::size_t, std::vector<std::uint32_t>> groups;
  for (std::size_t i = 0; i < n; ++i) groups[find(i)].push_back(c.id[i]);
  std::vector<std::vector<std::uint32_t>> expected;
  std::size_t n_spray = 0;
  for (auto& [root, ids] : groups) {
    std::sort(ids.begin(), ids.end());
    if (ids.size() >= min_particles)
      expected.push_back(ids);
    else
      n_spray += ids.size();
  }
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(s.fragments.size(), expected.size());
  ASSERT_GT(expected.size(), 5u);  // the cloud must have several fragments to mean anything
  ASSERT_GT(n_spray, 0u);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(s.fragments[k].particle_ids, expected[k]);
    EXPECT_EQ(s.fragments[k].id, expected[k].front());
  }
  EXPECT_EQ(s.n_spray_particles, n_spray);
}

}  // namespace

TEST(FragmentIdentification, MatchesBruteForceAndBalancesMass) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 0.03), um(0.001, 0.01), far(-1000.0, 1000.0);
  Cloud c;
  for (std::uint32_t k = 0; k < 1500; ++k) c.add(3 * k + 1, Vector3d(u(rng), u(rng), u(rng)), um(rng));
  check_against_brute_force(c, 1.5 * pitch, 3);
  // Outliers in pairs (a two-particle component each) and alone.
  for (std::uint32_t k = 0; k < 15; ++k) {
    const Vector3d x(far(rng), far(rng), far(rng));
    c.add(10000 + 2 * k, x, um(rng));
    c.add(10001 + 2 * k, x + Vector3d(0, 0, pitch), um(rng));
  }
  c.add(20000, Vector3d(far(rng), far(rng), far(rng)));
  check_against_brute_force(c, 1.5 * pitch, 2);
}

TEST(FragmentIdentification, EmptyCloudAndBadOptions) {
  Cloud c;
  const FragmentSet s = run(c);
  EXPECT_TRUE(s.fragments.empty());
  EXPECT_EQ(s.total_mass, 0.0);
  c.add(0, Vector3d::Zero());
  EXPECT_THROW(run(c, 0.0), std::invalid_argument);
  EXPECT_THROW(run(c, -1.0), std::invalid_argument);
  EXPECT_THROW(run(c, 1e-3, 0), std::invalid_argument);
  c.x[0] = Vector3d(NAN, 0, 0);
  EXPECT_THROW(run(c), std::invalid_argument);
  c.m.push_back(1.0);  // mismatched lengths
  EXPECT_THROW(run(c), std::invalid_argument);
}
