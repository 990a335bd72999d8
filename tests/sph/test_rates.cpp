// The neighbour-list rate loop (sph/rates.h) against the brute-force O(N^2)
// loop over the same particles (style.md "Tests", SWIFT's test27cells).
//
// Set-up: a box of 12 x 12 x 10 particles (1440) with jittered positions,
// a converging velocity field plus noise (so the Monaghan viscosity is
// active on most pairs), non-uniform h and density, p and c from
// update_pressure; once with a viscous material (Newtonian mu > 0: the
// two-pass viscous kernel), once inviscid (the single-pass kernel), once
// with two materials of different artificial-viscosity coefficients (their
// pairs take the interface form).
//
// Reference: compute_rates_brute_force on an untouched copy in the original
// order; the neighbour list reorders its particles, so fields are compared
// by id. Tolerance per field: |neighbour - brute| <= 1e-12 x max |brute|
// over the particles (the two loops add the same terms in a different
// order: rounding only). The same comparison on a sparse random cloud
// (about 2.9 neighbours in the support per particle, many with none to
// seven) covers the pair loop's padding to whole fours and its support
// test's tail.
// Conservation (reference: exact pairwise antisymmetry of the SPH sums):
// sum_i m_i a_i = 0 and sum_i m_i (v_i . a_i + de_i) = 0 to 1e-10 of
// sum_i m_i |a_i| and sum_i m_i (|v_i . a_i| + |de_i|).
//
// Interface pairs (two materials, rates.cpp): a water lattice (1000 kg/m^3)
// under a gas lattice (1 kg/m^3) at the same pitch and uniform pressure;
// the interior particles feel no net force to round-off with the interface
// form, against the Eq. 53 form on the same lattice; the pair sums conserve
// momentum and, with the artificial viscosity off, energy to 1e-12; and a
// single water-gas pair shares its volume change in the inverse ratio of
// the impedances rho c.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "eos/eos.h"
#include "sph/eos_update.h"
#include "sph/generators.h"
#include "sph/kernel.h"
#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/rates.h"

namespace foisph::sph {
namespace {

/// Pins the thread count (style.md "Tests": a test pins its thread count;
/// also keeps the suite fast on a shared machine).
class OneThread : public ::testing::Environment {
 public:
  void SetUp() override { omp_set_num_threads(1); }
};
[[maybe_unused]] ::testing::Environment* const kOneThread = ::testing::AddGlobalTestEnvironment(new OneThread);

Material water_like(double viscosity, double av_a = 1.0, double av_b = 2.0) {
  Material m;
  m.name = viscosity > 0.0 ? "bird" : "ice";
  m.rho0 = 900.0;
  m.eos = eos::MieGruneisen{.rho0 = 900.0, .C = 1480.0, .S1 = 1.92, .gamma0 = 0.28};
  m.viscosity = viscosity;
  m.pressure_cutoff = 50e6;
  m.av_a = av_a;
  m.av_b = av_b;
  m.c_floor = 1e-3 * reference_sound_speed(m, 0.0);
  return m;
}

/// A jittered box of particles in a converging flow.
ParticleSet make_particles(const std::vector<Material>& materials, std::uint64_t seed) {
  const double pitch = 2e-3;
  BodyGeometry g;
  g.shape = Shape::Box;
  g.pitch = pitch;
  g.mass = 900.0 * 24e-3 * 24e-3 * 20e-3;
  g.box_size = Vec3(24e-3, 24e-3, 20e-3);
  g.nose = Vec3(0.0, 0.0, 0.0);
  const GeneratedBody body = generate_body(g);
  const bool viscous = std::any_of(materials.begin(), materials.end(), [](const Material& m) { return m.viscous(); });
  ParticleSet P;
  P.resize(body.count(), viscous, false);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 centre(0.0, 0.0, 10e-3);  // the box spans z in [0, 20 mm], behind its nose
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.x[i] = body.x[i] + 0.15 * pitch * Vec3(u(rng), u(rng), u(rng));
    // Converging: v = -k (x - centre), about 30 m/s at the corners, plus noise.
    P.v[i] = -1500.0 * (P.x[i] - centre) + 0.5 * Vec3(u(rng), u(rng), u(rng));
    P.m[i] = body.particle_mass * (1.0 + 0.05 * u(rng));
    P.rho[i] = 900.0 * (1.0 + 0.01 * u(rng));
    P.h[i] = P.h0[i] = 1.2 * pitch * (1.0 + 0.25 * u(rng));
    P.e[i] = 50.0 * (1.0 + u(rng));
    P.material[i] = static_cast<std::uint16_t>(materials.size() > 1 && P.x[i].x() > 0.0 ? 1 : 0);
    P.id[i] = static_cast<std::uint32_t>(i);
    if (viscous) P.S[i] = Mat3::Zero();
  }
  EosCounters eos_counters;
  update_pressure(P, materials, eos_counters);
  return P;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
double max_norm(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& x : v) m = std::max(m, x.norm());
  return m;
}

/// The conservation sums of the rates: sum_i m_i a_i and
/// sum_i m_i (de_i + v_i . a_i), each with its scale (the sum of the
/// terms' magnitudes).
struct ConservationSums {
  Vec3 momentum_rate = Vec3::Zero();
  double momentum_scale = 0.0, energy_rate = 0.0, energy_scale = 0.0;
};

ConservationSums conservation_sums(const ParticleSet& P) {
  ConservationSums s;
  for (std::size_t k = 0; k < P.size(); ++k) {
    s.momentum_rate += P.m[k] * P.a[k];
    s.momentum_scale += P.m[k] * P.a[k].norm();
    const double power = P.v[k].dot(P.a[k]);
    s.energy_rate += P.m[k] * (power + P.de[k]);
    s.energy_scale += P.m[k] * (std::abs(power) + std::abs(P.de[k]));
  }
  return s;
}

/// Runs both loops and compares every rate by id; returns the counters.
/// With periodic axes the converging flow is cut at the faces (particles
/// there separate from their images), so the compression checks apply
/// only without them.
RateCounters compare_with_brute_force(const std::vector<Material>& materials, ParticleSet reference,
                                      const PeriodicBox& box = {}, bool converging = true) {
  ParticleSet P = reference;
  compute_rates_brute_force(reference, materials, box);

  NeighbourList list;
  list.set_periodic_box(box);
  list.build(P, 0.2 * 1.2 * 2e-3);
  RateWorkspace workspace;
  RateCounters counters;
  compute_rates(P, list, materials, workspace, counters);

  const std::size_t n = P.size();
  EXPECT_EQ(n, reference.size());
  // The neighbour list has reordered P: the test is only meaningful if it did.
  std::size_t moved = 0;
  for (std::size_t k = 0; k < n; ++k) moved += P.id[k] != k;
  EXPECT_GT(moved, n / 2);

  const double tol_drho = 1e-12 * max_abs(reference.drho);
  const double tol_de = 1e-12 * max_abs(reference.de);
  const double tol_a = 1e-12 * max_norm(reference.a);
  const double tol_S = reference.has_stress() ? 1e-12 *
                                                    [&] {
                                                      double m = 0.0;
                                                      for (const auto& s : reference.S) m = std::max(m, s.norm());
                                                      return m;
                                                    }()
                                              : 0.0;
  EXPECT_GT(tol_drho, 0.0);
  EXPECT_GT(tol_de, 0.0);
  EXPECT_GT(tol_a, 0.0);
  std::size_t bad = 0;
  double worst = 0.0;  // largest deviation in units of its field's tolerance
  for (std::size_t k = 0; k < n && bad < 10; ++k) {
    const std::size_t i = P.id[k];
    worst = std::max({worst, std::abs(P.drho[k] - reference.drho[i]) / tol_drho,
                      std::abs(P.de[k] - reference.de[i]) / tol_de, (P.a[k] - reference.a[i]).norm() / tol_a});
    const bool ok = std::abs(P.drho[k] - reference.drho[i]) <= tol_drho &&
                    std::abs(P.de[k] - reference.de[i]) <= tol_de && (P.a[k] - reference.a[i]).norm() <= tol_a &&
                    (!P.has_stress() || (P.S[k] - reference.S[i]).norm() <= tol_S);
    if (!ok) {
      ++bad;
      ADD_FAILURE() << "particle id " << i << ": drho " << P.drho[k] << " vs " << reference.drho[i] << ", de "
                    << P.de[k] << " vs " << reference.de[i] << ", a " << P.a[k].transpose() << " vs "
                    << reference.a[i].transpose();
    }
  }

  std::printf("neighbour list vs brute force: worst deviation %.3g of the tolerance (%zu particles)\n", worst, n);

  // Conservation of momentum and energy by the pair sums.
  const ConservationSums sums = conservation_sums(P);
  EXPECT_LE(sums.momentum_rate.norm(), 1e-10 * sums.momentum_scale);
  EXPECT_LE(std::abs(sums.energy_rate), 1e-10 * sums.energy_scale);

  // The artificial viscosity has work to do: the flow compresses (drho > 0
  // almost everywhere) and heats (de > 0 on average).
  std::size_t compressing = 0;
  double heating = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    compressing += P.drho[k] > 0.0;
    heating += P.m[k] * P.de[k];
  }
  if (converging && !box.any()) {
    EXPECT_GT(compressing, 9 * n / 10);
    EXPECT_GT(heating, 0.0);
  }
  return counters;
}

RateCounters compare_with_brute_force(const std::vector<Material>& materials, std::uint64_t seed,
                                      const PeriodicBox& box = {}) {
  return compare_with_brute_force(materials, make_particles(materials, seed), box);
}

TEST(Rates, NeighbourListMatchesBruteForceViscous) {
  const std::vector<Material> materials{water_like(4e-3)};
  const RateCounters c = compare_with_brute_force(materials, 11);
  EXPECT_EQ(c.viscous_passes, 1u);
  EXPECT_EQ(c.inviscid_passes, 0u);
}

TEST(Rates, NeighbourListMatchesBruteForceInviscid) {
  const std::vector<Material> materials{water_like(0.0)};
  const RateCounters c = compare_with_brute_force(materials, 12);
  EXPECT_EQ(c.viscous_passes, 0u);
  EXPECT_EQ(c.inviscid_passes, 1u);
}

TEST(Rates, NeighbourListMatchesBruteForcePeriodic) {
  // The particle box (x, y in [-12, 12] mm, z in [0, 20] mm) periodic on
  // all three axes, and on x and y only: the particles next to a face pair
  // with the images of those at the opposite face.
  const PeriodicBox all_axes(Vec3(-12e-3, -12e-3, 0.0), Vec3(12e-3, 12e-3, 20e-3), {true, true, true});
  const PeriodicBox x_and_y(Vec3(-12e-3, -12e-3, 0.0), Vec3(12e-3, 12e-3, 20e-3), {true, true, false});
  EXPECT_EQ(compare_with_brute_force({water_like(0.0)}, 15, all_axes).inviscid_passes, 1u);
  EXPECT_EQ(compare_with_brute_force({water_like(4e-3)}, 16, x_and_y).viscous_passes, 1u);
}

TEST(Rates, NeighbourListMatchesBruteForceTwoMaterials) {
  // A viscous and an inviscid material with different Monaghan coefficients
  // side by side (pair coefficients are the materials' means).
  const std::vector<Material> viscous_pair{water_like(4e-3, 1.0, 2.0), water_like(0.0, 0.5, 1.0)};
  EXPECT_EQ(compare_with_brute_force(viscous_pair, 13).viscous_passes, 1u);
  const std::vector<Material> inviscid_pair{water_like(0.0, 1.0, 2.0), water_like(0.0, 2.5, 0.5)};
  EXPECT_EQ(compare_with_brute_force(inviscid_pair, 14).inviscid_passes, 1u);
}

// A sparse cloud: 400 particles at random in a 20 mm cube, support radius
// 2.4 mm, so about 2.9 neighbours in the support on average and many with
// none to seven: the pair loop's padding to whole fours of pairs (and its
// support test's tail past the last whole eight candidates) on every count.
TEST(Rates, SparseCloudMatchesBruteForce) {
  for (const double viscosity : {0.0, 4e-3}) {
    const std::vector<Material> materials{water_like(viscosity)};
    ParticleSet P;
    P.resize(400, viscosity > 0.0, false);
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.x[i] = 10e-3 * Vec3(u(rng), u(rng), u(rng));
      P.v[i] = 20.0 * Vec3(u(rng), u(rng), u(rng));
      P.m[i] = 7.2e-6 * (1.0 + 0.05 * u(rng));
      P.rho[i] = 900.0 * (1.0 + 0.01 * u(rng));
      P.h[i] = P.h0[i] = 1.2e-3;
      P.e[i] = 50.0 * (1.0 + u(rng));
      P.id[i] = static_cast<std::uint32_t>(i);
    }
    EosCounters eos_counters;
    update_pressure(P, materials, eos_counters);
    compare_with_brute_force(materials, P, {}, false);
  }
}

TEST(Rates, ViscousStressIsTheNewtonianDeviator) {
  // A pure shear flow v = (gamma_dot y, 0, 0) inside a lattice: the SPH
  // velocity gradient at an interior particle reproduces L = grad v to a
  // few percent (lattice sum of the kernel's first moment), so S_xy is close
  // to mu gamma_dot and S stays traceless and symmetric to rounding.
  const double mu = 4e-3, gamma_dot = 1000.0, pitch = 1e-3;
  const std::vector<Material> materials{water_like(mu)};
  ParticleSet P;
  const int m = 9;
  P.resize(std::size_t(m * m * m), true, false);
  std::size_t k = 0, centre = 0;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      for (int c = 0; c < m; ++c, ++k) {
        P.x[k] = pitch * Vec3(a, b, c);
        P.v[k] = Vec3(gamma_dot * P.x[k].y(), 0.0, 0.0);
        P.m[k] = 900.0 * pitch * pitch * pitch;
        P.rho[k] = 900.0;
        P.h[k] = P.h0[k] = 1.2 * pitch;
        P.id[k] = static_cast<std::uint32_t>(k);
        if (a == m / 2 && b == m / 2 && c == m / 2) centre = k;
      }
  EosCounters eos_counters;
  update_pressure(P, materials, eos_counters);
  NeighbourList list;
  list.build(P, 0.2 * pitch);
  RateWorkspace workspace;
  RateCounters counters;
  compute_rates(P, list, materials, workspace, counters);
  const auto it = std::find(P.id.begin(), P.id.end(), static_cast<std::uint32_t>(centre));
  ASSERT_NE(it, P.id.end());
  const Mat3& S = P.S[static_cast<std::size_t>(it - P.id.begin())];
  EXPECT_NEAR(S(0, 1), mu * gamma_dot, 0.05 * mu * gamma_dot);
  EXPECT_NEAR(S(0, 1), S(1, 0), 1e-12 * mu * gamma_dot);
  EXPECT_NEAR(S.trace(), 0.0, 1e-12 * mu * gamma_dot);
}

// ------------------------------------------------------------ interface pairs

/// Water (material 0) for z < 0, gas (material 1) for z >= 0: a cube of
/// n^3 particles at pitch 1 mm, masses rho pitch^3 (the same volume on
/// both sides), h = 1.2 pitch, pressure p0 and sound speeds 1480 and
/// 374 m/s set by hand (compute_rates reads p and c; no EOS needed).
constexpr double kPitch = 1e-3, kRhoWater = 1000.0, kRhoGas = 1.0, kP0 = 101325.0;
constexpr int kSide = 12;

ParticleSet two_phase_lattice(bool two_materials) {
  ParticleSet P;
  P.resize(std::size_t(kSide * kSide * kSide), false, false);
  std::size_t k = 0;
  for (int a = 0; a < kSide; ++a)
    for (int b = 0; b < kSide; ++b)
      for (int c = 0; c < kSide; ++c, ++k) {
        P.x[k] = kPitch * Vec3(a, b, c - kSide / 2);
        const bool water = c < kSide / 2;
        P.rho[k] = water ? kRhoWater : kRhoGas;
        P.m[k] = P.rho[k] * kPitch * kPitch * kPitch;
        P.c[k] = water ? 1480.0 : 374.0;
        P.p[k] = kP0;
        P.h[k] = P.h0[k] = 1.2 * kPitch;
        P.material[k] = static_cast<std::uint16_t>(two_materials && !water ? 1 : 0);
        P.id[k] = static_cast<std::uint32_t>(k);
      }
  return P;
}

/// Inviscid materials without artificial viscosity: the pressure part alone.
std::vector<Material> pressure_only_materials() {
  Material water = water_like(0.0, 0.0, 0.0), gas = water_like(0.0, 0.0, 0.0);
  water.name = "water";
  gas.name = "gas";
  return {water, gas};
}

/// More than the kernel support (2.4 pitch) from every outer face: the
/// particle's neighbourhood is a full lattice (the interface runs through it).
bool interior(const Vec3& x) {
  const double lo = 3.0 * kPitch, hi = (kSide - 1 - 3) * kPitch;
  return x.x() >= lo && x.x() <= hi && x.y() >= lo && x.y() <= hi && x.z() >= lo - kSide / 2 * kPitch &&
         x.z() <= hi - kSide / 2 * kPitch;
}

TEST(Rates, InterfaceFormBalancesUniformPressureAcrossA1000To1DensityJump) {
  const std::vector<Material> materials = pressure_only_materials();
  ParticleSet P = two_phase_lattice(true);
  ParticleSet eq53 = two_phase_lattice(false);  // one material: every pair takes Eq. 53
  compute_rates_brute_force(P, materials);
  compute_rates_brute_force(eq53, materials);

  double worst = 0.0, worst_eq53 = 0.0;  // largest interior |a| in units of p0/(rho pitch)
  std::size_t checked = 0, beside_interface = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!interior(P.x[i])) continue;
    ++checked;
    const double scale = kP0 / (P.rho[i] * kPitch);
    worst = std::max(worst, P.a[i].norm() / scale);
    worst_eq53 = std::max(worst_eq53, eq53.a[i].norm() / scale);
    beside_interface += std::abs(P.x[i].z()) < 2.4 * kPitch;
  }
  std::printf("uniform pressure, 1000:1: interior |a| up to %.3g p0/(rho pitch) (Eq. 53: %.3g), %zu particles\n", worst,
              worst_eq53, checked);
  EXPECT_GT(beside_interface, 100u);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(worst_eq53, 1.0);  // Eq. 53 pushes the gas beside the water
  // The free faces do push (the lattice is not in equilibrium there), and
  // the pair sums still cancel.
  const ConservationSums sums = conservation_sums(P);
  EXPECT_GT(sums.momentum_scale, 0.0);
  EXPECT_LE(sums.momentum_rate.norm(), 1e-14 * sums.momentum_scale);
}

TEST(Rates, InterfaceFormConservesMomentumAndEnergy) {
  // The lattice jittered, in motion, with non-uniform pressure, density and
  // h; artificial viscosity off: the pressure work alone must balance,
  // sum_i m_i (de_i + v_i . a_i) = 0, pair by pair.
  const std::vector<Material> materials = pressure_only_materials();
  ParticleSet P = two_phase_lattice(true);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.x[i] += 0.2 * kPitch * Vec3(u(rng), u(rng), u(rng));
    P.v[i] = Vec3(0.0, 0.0, P.material[i] == 0 ? 100.0 : 0.0) + 20.0 * Vec3(u(rng), u(rng), u(rng));
    P.rho[i] *= 1.0 + 0.05 * u(rng);
    P.p[i] = kP0 * (1.0 + 0.5 * u(rng));
    P.h[i] *= 1.0 + 0.2 * u(rng);
  }
  compute_rates_brute_force(P, materials);
  const ConservationSums sums = conservation_sums(P);
  std::printf("interface form: momentum %.3g, energy %.3g of their scales\n",
              sums.momentum_rate.norm() / sums.momentum_scale, std::abs(sums.energy_rate) / sums.energy_scale);
  EXPECT_GT(sums.energy_scale, 0.0);
  EXPECT_LE(sums.momentum_rate.norm(), 1e-12 * sums.momentum_scale);
  EXPECT_LE(std::abs(sums.energy_rate), 1e-12 * sums.energy_scale);
}

TEST(Rates, InterfacePairSharesItsVolumeChangeByImpedance) {
  // One water and one gas particle approaching: the pair's volume change is
  // that of Eq. 52 (2 V_w V_g v_ij . grad W), split s : 1 - s with
  // s_w = Z_g/(Z_w + Z_g); the pressure part of de is (p/rho^2) drho on
  // each side (first law).
  const std::vector<Material> materials = pressure_only_materials();
  ParticleSet P;
  P.resize(2, false, false);
  const double rho[2] = {kRhoWater, kRhoGas}, c[2] = {1480.0, 374.0}, p[2] = {2e5, 1e5};
  for (std::size_t k = 0; k < 2; ++k) {
    P.x[k] = Vec3(0.0, 0.0, k == 0 ? 0.0 : 1.3 * kPitch);
    P.v[k] = Vec3(0.0, 0.0, k == 0 ? 100.0 : 0.0);
    P.rho[k] = rho[k];
    P.m[k] = rho[k] * kPitch * kPitch * kPitch;
    P.c[k] = c[k];
    P.p[k] = p[k];
    P.h[k] = P.h0[k] = 1.2 * kPitch;
    P.material[k] = static_cast<std::uint16_t>(k);
  }
  compute_rates_brute_force(P, materials);
  const double r = 1.3 * kPitch, V = kPitch * kPitch * kPitch;
  const double vg = P.v[0].z() * (-r) * Kernel3D::derivative(r, 1.2 * kPitch) / r;  // v_wg . grad_w W
  ASSERT_GT(vg, 0.0);                                                               // approaching: both compress
  const double z_w = rho[0] * c[0], z_g = rho[1] * c[1], s_w = z_g / (z_w + z_g);
  const double dvol_w = P.drho[0] / P.rho[0], dvol_g = P.drho[1] / P.rho[1];  // -div v of each
  EXPECT_NEAR(dvol_w, 2.0 * s_w * V * vg, 1e-12 * dvol_g);
  EXPECT_NEAR(dvol_g, 2.0 * (1.0 - s_w) * V * vg, 1e-12 * dvol_g);
  EXPECT_NEAR(V * dvol_w + V * dvol_g, 2.0 * V * V * vg, 1e-12 * V * dvol_g);
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_NEAR(P.de[k], P.p[k] / (P.rho[k] * P.rho[k]) * P.drho[k], 1e-12 * std::abs(P.de[k])) << k;
  // Interface pressure p* = (Z_g p_w + Z_w p_g)/(Z_w + Z_g), about the gas's.
  const double p_star = (z_g * p[0] + z_w * p[1]) / (z_w + z_g);
  const double force =
      2.0 * p_star / (rho[0] * rho[1]) * P.m[0] * P.m[1] * std::abs(Kernel3D::derivative(r, 1.2 * kPitch));
  EXPECT_NEAR(P.m[1] * P.a[1].z(), force, 1e-12 * force);
  EXPECT_NEAR(P.m[0] * P.a[0].z(), -force, 1e-12 * force);
}

}  // namespace
}  // namespace foisph::sph
