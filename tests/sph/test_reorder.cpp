// Reordering keeps every particle whole (sph/particles.h permute,
// sph/neighbour_list.h build): the tabulated-EOS history eps_min, and every
// other array, moves with its particle.
//
// Reference: values set from each particle's id before the build, checked
// by id afterwards (exact equality: a permutation copies values). The EOS
// stage after the reorder must give each particle the pressure its own
// history implies (exact: same inputs, same arithmetic).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "eos/eos.h"
#include "sph/eos_update.h"
#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/particles.h"

namespace foisph::sph {
namespace {

/// A shuffled lattice (so that sorting by cell is a real permutation) whose
/// every field is a distinct function of the particle id.
ParticleSet shuffled_lattice(bool with_stress, bool with_history) {
  const int m = 14;
  const double pitch = 1e-3;
  std::vector<std::uint32_t> ids(std::size_t(m * m * m));
  std::iota(ids.begin(), ids.end(), 0u);
  std::mt19937_64 rng(21);
  std::shuffle(ids.begin(), ids.end(), rng);
  ParticleSet P;
  P.resize(ids.size(), with_stress, with_history);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::uint32_t id = ids[k];
    const double f = static_cast<double>(id);
    P.x[k] = pitch * Vec3(id % m, (id / m) % m, id / (m * m));
    P.v[k] = Vec3(f, -f, 2.0 * f);
    P.m[k] = 1e-6 * (1.0 + 1e-4 * f);
    P.rho[k] = 900.0 * (1.0 + 1e-5 * f);
    P.h[k] = 1.2e-3;
    P.h0[k] = 1.2e-3 + 1e-9 * f;
    P.p[k] = 3.0 * f;
    P.c[k] = 4.0 * f;
    P.e[k] = 5.0 * f;
    P.a[k] = Vec3(6.0 * f, 0.0, 0.0);
    P.drho[k] = 7.0 * f;
    P.de[k] = 8.0 * f;
    P.f_ext[k] = Vec3(0.0, 9.0 * f, 0.0);
    P.v_old[k] = Vec3(0.0, 0.0, 10.0 * f);
    P.rho_old[k] = 11.0 * f;
    P.e_old[k] = 12.0 * f;
    P.material[k] = static_cast<std::uint16_t>(id % 3);
    P.body[k] = static_cast<std::uint16_t>(id % 5);
    P.id[k] = id;
    if (with_stress) P.S[k] = f * Mat3::Identity();
    // Peak volumetric strains from 0 to -0.05 (the ice table's plateau and beyond).
    if (with_history) P.eps_min[k] = -0.05 * f / static_cast<double>(ids.size());
  }
  return P;
}

void expect_fields_follow_id(const ParticleSet& P) {
  const double n = static_cast<double>(P.size());
  for (std::size_t k = 0; k < P.size(); ++k) {
    const std::uint32_t id = P.id[k];
    const double f = static_cast<double>(id);
    SCOPED_TRACE(id);
    ASSERT_EQ(P.v[k], Vec3(f, -f, 2.0 * f));
    ASSERT_EQ(P.m[k], 1e-6 * (1.0 + 1e-4 * f));
    ASSERT_EQ(P.rho[k], 900.0 * (1.0 + 1e-5 * f));
    ASSERT_EQ(P.h0[k], 1.2e-3 + 1e-9 * f);
    ASSERT_EQ(P.p[k], 3.0 * f);
    ASSERT_EQ(P.c[k], 4.0 * f);
    ASSERT_EQ(P.e[k], 5.0 * f);
    ASSERT_EQ(P.a[k], Vec3(6.0 * f, 0.0, 0.0));
    ASSERT_EQ(P.drho[k], 7.0 * f);
    ASSERT_EQ(P.de[k], 8.0 * f);
    ASSERT_EQ(P.f_ext[k], Vec3(0.0, 9.0 * f, 0.0));
    ASSERT_EQ(P.v_old[k], Vec3(0.0, 0.0, 10.0 * f));
    ASSERT_EQ(P.rho_old[k], 11.0 * f);
    ASSERT_EQ(P.e_old[k], 12.0 * f);
    ASSERT_EQ(P.material[k], id % 3);
    ASSERT_EQ(P.body[k], id % 5);
    if (P.has_stress()) {
      ASSERT_EQ(P.S[k], Mat3(f * Mat3::Identity()));
    }
    if (P.has_eos_history()) {
      ASSERT_EQ(P.eps_min[k], -0.05 * f / n);
    }
  }
}

std::size_t n_moved(const std::vector<std::uint32_t>& before, const std::vector<std::uint32_t>& after) {
  std::size_t moved = 0;
  for (std::size_t k = 0; k < before.size(); ++k) moved += before[k] != after[k];
  return moved;
}

TEST(Reorder, EosHistoryMovesWithItsParticle) {
  ParticleSet P = shuffled_lattice(false, true);
  ASSERT_TRUE(P.has_eos_history());
  ASSERT_FALSE(P.has_stress());
  const std::vector<std::uint32_t> ids_before = P.id;
  NeighbourList list;
  list.build(P, 0.2e-3);
  EXPECT_GT(n_moved(ids_before, P.id), P.size() / 2);
  EXPECT_EQ(P.eps_min.size(), P.size());
  EXPECT_TRUE(P.S.empty()) << "reordering must not allocate the stress array";
  expect_fields_follow_id(P);
  // The ids are still a permutation of 0..n-1.
  std::vector<std::uint32_t> sorted = P.id;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
}

TEST(Reorder, StressAndHistoryBothMove) {
  ParticleSet P = shuffled_lattice(true, true);
  const std::vector<std::uint32_t> ids_before = P.id;
  NeighbourList list;
  list.build(P, 0.2e-3);
  EXPECT_GT(n_moved(ids_before, P.id), P.size() / 2);
  expect_fields_follow_id(P);
}

TEST(Reorder, TabulatedPressureFollowsEachParticlesHistory) {
  // Ice (Table A-2) particles at the reference density with different peak
  // strains: each unloads along its own K(eps_min), so its pressure is a
  // function of its own history. Pressures before and after the reorder
  // must agree by id.
  Material ice;
  ice.name = "ice";
  ice.rho0 = 900.0;
  ice.eos = eos::Tabulated::ice(900.0);
  ice.pressure_cutoff = 4.93e6;
  ice.c_floor = 1.0;
  const std::vector<Material> materials{ice, ice, ice};  // material ids 0..2 in the lattice
  ParticleSet P = shuffled_lattice(false, true);
  for (std::size_t k = 0; k < P.size(); ++k) {
    P.rho[k] = 900.0 * (1.0 + 0.004 * (P.id[k] % 7) / 7.0);  // some below, some past their peak
    P.e[k] = 0.0;
  }
  EosCounters counters;
  update_pressure(P, materials, counters);
  std::vector<double> p_by_id(P.size()), c_by_id(P.size()), eps_by_id(P.size());
  for (std::size_t k = 0; k < P.size(); ++k) {
    p_by_id[P.id[k]] = P.p[k];
    c_by_id[P.id[k]] = P.c[k];
    eps_by_id[P.id[k]] = P.eps_min[k];
  }
  // The history makes a difference: pressures are not a function of rho alone.
  const double p_lo = *std::min_element(p_by_id.begin(), p_by_id.end());
  const double p_hi = *std::max_element(p_by_id.begin(), p_by_id.end());
  EXPECT_LT(p_lo, 0.0);
  EXPECT_GT(p_hi, 0.0);

  const std::vector<std::uint32_t> ids_before = P.id;
  NeighbourList list;
  list.build(P, 0.2e-3);
  ASSERT_GT(n_moved(ids_before, P.id), P.size() / 2);
  update_pressure(P, materials, counters);
  for (std::size_t k = 0; k < P.size(); ++k) {
    const std::uint32_t id = P.id[k];
    ASSERT_EQ(P.eps_min[k], eps_by_id[id]) << "id " << id;
    ASSERT_EQ(P.p[k], p_by_id[id]) << "id " << id;
    ASSERT_EQ(P.c[k], c_by_id[id]) << "id " << id;
  }
}

}  // namespace
}  // namespace foisph::sph
