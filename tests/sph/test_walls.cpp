// Boundary-particle walls (sph/wall_particles.h; Adami, Hu & Adams 2012,
// J. Comput. Phys. 231, 7057-7075, "A generalized wall boundary condition
// for smoothed particle hydrodynamics").
//
// References and tolerances:
// - generators: the layer count ceil(2 h / pitch) (Adami Sec. 2.3: the
//   wall particles fill the kernel support) and lattice continuity: fluid
//   lattice + wall = the lattice of the larger shape (exact counts);
// - gas at rest in a closed box (issue: uniform within 1% over 10 sound
//   crossings): with the wall state of Eq. 27 and the EOS inverted, a gas
//   at rest with a small velocity noise keeps p and rho within 1% of the
//   initial state over 10 L / c;
// - a block at uniform pressure p on a plane wall: the force on the wall is
//   p A (the lattice pair sum approximates the surface integral of
//   -p n; 2%), and it balances the fluid's momentum rate,
//   sum_f m_f a_f = -F_wall, exactly in the pair sums (1e-12);
// - the neighbour list against brute force with walls (1e-12, rounding);
// - no-slip against free-slip (Adami Sec. 2.3): a fluid sliding at U past a
//   no-slip wall sees v_w = -U and is dragged (Monaghan viscosity active),
//   past a free-slip wall it feels no tangential force (1e-12 of the
//   normal force);
// - Eq. 27's body-force term: a hydrostatic profile is continued linearly
//   into the wall (exact for a linear field, 1e-12);
// - a wall does not pull: water in tension on it gets no force (exactly 0);
// - similarity: a gas at rest at density rho0/8 and the same pressure in the
//   same box (the low-pressure end of a shock tube) sees the wall as the gas
//   at rho0 does, its accelerations scaled by exactly 8 (a = sum m (p/rho^2)
//   grad W scales as p/rho when every mass scales with rho), once the wall
//   particles take the rest density of the gas beside them (1e-9);
// - results independent of the thread count (bit for bit).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "eos/eos.h"
#include "eos/inverse_density.h"
#include "sph/eos_update.h"
#include "sph/generators.h"
#include "sph/kernel.h"
#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/periodic_box.h"
#include "sph/rates.h"
#include "sph/time_step.h"
#include "sph/wall_particles.h"

// The thread count is pinned for the whole test_sph executable (test_rates.cpp).
namespace foisph::sph {
namespace {

// h = 1.3 pitch: on a cubic lattice at 1.2 (and 1.5) pitch the cubic spline
// lets small velocity noise grow by orders of magnitude within a few sound
// crossings, in a fully periodic box without any wall as well (a lattice
// instability, not a wall effect); at 1.3 pitch the lattice is stable.
constexpr double kPitch = 0.01, kH = 1.3 * kPitch, kSkin = 0.1 * kPitch;
constexpr double kRho = 1.2, kP = 1e5, kGamma = 1.4;

Material air() {
  Material m;
  m.name = "air";
  m.rho0 = kRho;
  m.eos = eos::Polynomial::ideal_gas(kRho, kGamma);
  return m;
}

/// Gas on the lattice of a box body [lo, lo + n pitch], at rest, rho = kRho, p = kP.
ParticleSet gas_box(const Eigen::Array3i& n, const Vec3& lo) {
  BodyGeometry g;
  g.shape = Shape::Box;
  g.pitch = kPitch;
  g.box_size = kPitch * n.cast<double>().matrix();
  g.mass = kRho * g.box_size.prod();
  g.direction = Vec3(0.0, 0.0, -1.0);
  g.nose = lo + Vec3(0.5 * g.box_size.x(), 0.5 * g.box_size.y(), 0.0);  // the face towards -z
  const GeneratedBody body = generate_body(g);
  ParticleSet P;
  P.resize(body.count(), false, false);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.x[i] = body.x[i];
    P.m[i] = body.particle_mass;
    P.rho[i] = kRho;
    P.e[i] = kP / ((kGamma - 1.0) * kRho);
    P.h[i] = P.h0[i] = kH;
    P.id[i] = static_cast<std::uint32_t>(i);
  }
  return P;
}

TEST(Walls, InverseDensityInvertsTheEos) {
  // p(rho(p, e), e) = p for the ideal gas (linear: exact) and the bird's
  // Mie-Grüneisen water in compression and expansion (1e-12).
  const eos::Eos gas = eos::Polynomial::ideal_gas(1.2, 1.4);
  EXPECT_NEAR(eos::inverse_density(gas, 1e5, 2.5e5, 1.0), 1e5 / (0.4 * 2.5e5), 1e-14);
  const eos::Eos water = eos::MieGruneisen{.rho0 = 1000.0, .C = 1480.0, .S1 = 1.92, .gamma0 = 0.28};
  for (const double p : {-5e6, 1e5, 3e8, 2e9}) {
    const double rho = eos::inverse_density(water, p, 100.0, 1000.0);
    EXPECT_NEAR(std::get<eos::MieGruneisen>(water).evaluate(rho, 100.0).p, p, 1e-12 * std::max(std::abs(p), 1e6));
  }
}

TEST(Walls, GeneratorsContinueTheFluidLattice) {
  EXPECT_EQ(wall_layers(1.2 * kPitch, kPitch), 3);
  EXPECT_EQ(wall_layers(1.5 * kPitch, kPitch), 3);
  EXPECT_EQ(wall_layers(1.6 * kPitch, kPitch), 4);
  // Closed box: (n + 2 L)^3 - n^3 particles, none inside the box.
  const Vec3 lo(0.1, 0.2, 0.3), hi = lo + kPitch * Vec3(10, 8, 6);
  const GeneratedWall box = generate_wall_box(lo, hi, kPitch, kH);
  EXPECT_EQ(box.x.size(), std::size_t(16 * 14 * 12 - 10 * 8 * 6));
  for (const Vec3& x : box.x) EXPECT_FALSE((x.array() > lo.array()).all() && (x.array() < hi.array()).all());
  EXPECT_NEAR(box.particle_volume, kPitch * kPitch * kPitch, 1e-18);
  // Plane: 3 layers below a 10 x 7 pitch rectangle.
  const GeneratedWall plane =
      generate_wall_plane(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 10 * kPitch, 7 * kPitch, kPitch, kH);
  EXPECT_EQ(plane.x.size(), 210u);
  for (const Vec3& x : plane.x) EXPECT_LT(x.z(), 0.0);
  // Tube: a cylinder of diameter D plus its tube is the cylinder of
  // diameter D + 2 L pitch, point for point.
  BodyGeometry g;
  g.shape = Shape::Cylinder;
  g.pitch = kPitch;
  g.mass = 1.0;
  g.diameter = 0.1;
  g.length = 0.2;
  g.nose = Vec3(0.0, 0.0, 0.5);
  g.direction = Vec3(1.0, 1.0, 0.0).normalized();
  const GeneratedBody inner = generate_body(g);
  const GeneratedWall tube = generate_wall_tube(g.nose, g.direction, g.length, g.diameter, kPitch, kH);
  g.diameter += 2 * tube.layers * kPitch;
  const GeneratedBody outer = generate_body(g);
  EXPECT_EQ(inner.count() + tube.x.size(), outer.count());
  for (const Vec3& x : tube.x) {
    const Vec3 d = x - g.nose;
    const double r = (d - d.dot(g.direction) * g.direction).norm();
    EXPECT_GT(r, 0.05);
    EXPECT_LE(r, 0.05 + 3 * kPitch + 1e-12);
  }
}

/// One evaluation: EOS, wall state, rates.
void evaluate(ParticleSet& P, NeighbourList& list, WallParticles& walls, const std::vector<Material>& materials,
              RateWorkspace& workspace) {
  if (list.needs_rebuild(P)) list.build(P, kSkin);
  EosCounters eos_counters;
  update_pressure(P, materials, eos_counters);
  update_wall_state(walls, P, list, materials, Vec3::Zero());
  RateCounters counters;
  compute_rates(P, list, materials, workspace, counters, walls);
}

TEST(Walls, GasAtRestInAClosedBoxStaysUniform) {
  // 10 x 10 x 10 air particles (1.2 kg/m^3, 1 bar, c = 342 m/s) in a
  // closed box of boundary particles, with a velocity noise of 1e-3 c, run
  // for 10 sound crossings 10 L / c (kick-drift-kick at CFL 0.3).
  const std::vector<Material> materials{air()};
  const Eigen::Array3i n(10, 10, 10);
  ParticleSet P = gas_box(n, Vec3::Zero());
  const Vec3 hi = kPitch * n.cast<double>().matrix();
  const double c = std::sqrt(kGamma * kP / kRho);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Vec3& v : P.v) v = 1e-3 * c * Vec3(u(rng), u(rng), u(rng));
  WallParticles walls;
  walls.add_wall(Wall{.name = "box"}, generate_wall_box(Vec3::Zero(), hi, kPitch, kH), kRho, kH);
  NeighbourList list;
  list.set_walls(walls.x, walls.h_max());
  RateWorkspace workspace;
  evaluate(P, list, walls, materials, workspace);

  const double t_end = 10.0 * hi.x() / c;
  double t = 0.0, worst_p = 0.0, worst_rho = 0.0;
  int steps = 0;
  while (t < t_end) {
    const double dt = std::min(cfl_time_step(P, materials, 0.3), t_end - t);
    // Kick-drift-kick: half kick of v, rho and e with the old rates, drift,
    // the rates with every kicked quantity predicted to the end of the
    // step, then the second half kick with them.
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.v_old[i] = P.v[i] + 0.5 * dt * P.a[i];
      P.rho_old[i] = P.rho[i] + 0.5 * dt * P.drho[i];
      P.e_old[i] = P.e[i] + 0.5 * dt * P.de[i];
      P.x[i] += dt * P.v_old[i];
      P.v[i] = P.v_old[i] + 0.5 * dt * P.a[i];
      P.rho[i] = P.rho_old[i] + 0.5 * dt * P.drho[i];
      P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
    }
    evaluate(P, list, walls, materials, workspace);
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.v[i] = P.v_old[i] + 0.5 * dt * P.a[i];
      P.rho[i] = P.rho_old[i] + 0.5 * dt * P.drho[i];
      P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
    }
    t += dt;
    ++steps;
    evaluate(P, list, walls, materials, workspace);
    for (std::size_t i = 0; i < P.size(); ++i) {
      worst_p = std::max(worst_p, std::abs(P.p[i] - kP) / kP);
      worst_rho = std::max(worst_rho, std::abs(P.rho[i] - kRho) / kRho);
      ASSERT_TRUE((P.x[i].array() > 0.0).all() && (P.x[i].array() < hi.array()).all()) << "particle left the box";
    }
  }
  std::printf("gas at rest, boundary-particle box: %d steps, max |dp|/p %.3g, max |drho|/rho %.3g\n", steps, worst_p,
              worst_rho);
  EXPECT_LE(worst_p, 0.01);
  EXPECT_LE(worst_rho, 0.01);
}

/// A 10 x 10 x 8 gas block on a plane wall at z = 0, periodic across x and
/// y over the wall's 10 x 10 pitch extent.
struct BlockOnWall {
  PeriodicBox box{Vec3(0.0, 0.0, -1.0), Vec3(10 * kPitch, 10 * kPitch, 1.0), {true, true, false}};
  ParticleSet P = gas_box(Eigen::Array3i(10, 10, 8), Vec3::Zero());
  WallParticles walls;
  NeighbourList list;
  BlockOnWall(WallSlip slip, const Vec3& v) {
    walls.add_wall(
        Wall{.name = "floor", .slip = slip},
        generate_wall_plane(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 10 * kPitch, 10 * kPitch, kPitch, kH), kRho,
        kH);
    for (Vec3& vi : P.v) vi = v;
    list.set_periodic_box(box);
    list.set_walls(walls.x, walls.h_max());
  }
};

TEST(Walls, BlockAtRestPressesOnTheWallWithPressureTimesArea) {
  const std::vector<Material> materials{air()};
  BlockOnWall s(WallSlip::NoSlip, Vec3::Zero());
  ParticleSet reference = s.P;  // before the list reorders it
  RateWorkspace workspace;
  evaluate(s.P, s.list, s.walls, materials, workspace);
  const double area = 10 * kPitch * 10 * kPitch;
  const Vec3 F = s.walls.wall_force[0];
  std::printf("block on wall: F_z %.6g N against -p A = %.6g N\n", F.z(), -kP * area);
  EXPECT_NEAR(F.z(), -kP * area, 0.02 * kP * area);
  EXPECT_LE(F.head<2>().norm(), 1e-12 * kP * area);
  // Every wall particle's state is the fluid's (Shepard of a uniform field).
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    if (s.list.fluid_near_wall(w).empty()) continue;
    EXPECT_NEAR(s.walls.p[w], kP, 1e-12 * kP);
    EXPECT_NEAR(s.walls.rho[w], kRho, 1e-12 * kRho);
  }
  // Momentum balance: the fluid-fluid pairs cancel, the wall pairs give -F.
  Vec3 momentum_rate = Vec3::Zero();
  for (std::size_t i = 0; i < s.P.size(); ++i) momentum_rate += s.P.m[i] * s.P.a[i];
  EXPECT_LE((momentum_rate + F).norm(), 1e-12 * F.norm());

  // The same rates and wall force by brute force over all fluid and wall
  // particles (the wall state as extrapolated above).
  WallParticles brute_walls = s.walls;
  EosCounters eos_counters;
  update_pressure(reference, materials, eos_counters);
  compute_rates_brute_force(reference, materials, s.box, &brute_walls);
  const double tol_a = 1e-12 * kP * area / s.P.m[0];
  for (std::size_t k = 0; k < s.P.size(); ++k) {
    const std::size_t i = s.P.id[k];
    EXPECT_LE((s.P.a[k] - reference.a[i]).norm(), tol_a) << "particle id " << i;
  }
  EXPECT_LE((brute_walls.wall_force[0] - F).norm(), 1e-12 * F.norm());
}

// A rigid wall pushes and never pulls (rates.cpp, wall_pair): water in
// tension on the floor (rho below rho0, the cutoff far away) feels no
// force from it, the wall none from the water (exactly 0), while the same
// water in compression presses on it (the penalty plane's one-sided
// contact; without the bound the extrapolated tension draws the bird of C1
// through the wall's layers).
TEST(Walls, AWallDoesNotPullOnWaterInTension) {
  for (const double rho0_over_rho : {1.01, 0.99}) {
    Material water;
    water.name = "water";
    water.rho0 = rho0_over_rho * kRho;
    water.pressure_cutoff = 1e12;
    water.eos = eos::MieGruneisen{.rho0 = water.rho0, .C = 100.0, .S1 = 0.0, .gamma0 = 0.0};
    const std::vector<Material> materials{water};
    BlockOnWall s(WallSlip::NoSlip, Vec3::Zero());
    RateWorkspace workspace;
    evaluate(s.P, s.list, s.walls, materials, workspace);
    const double p = s.P.p[0], area = 10 * kPitch * 10 * kPitch;
    if (rho0_over_rho > 1.0) {
      ASSERT_LT(p, 0.0);
      EXPECT_EQ(s.walls.wall_force[0].norm(), 0.0) << "p " << p << " Pa";
    } else {
      ASSERT_GT(p, 0.0);
      EXPECT_NEAR(s.walls.wall_force[0].z(), -p * area, 0.02 * p * area);
    }
  }
}

TEST(Walls, WallPressureContinuesTheHydrostaticProfile) {
  // Adami Eq. 27 with gravity g = -9.81 z: for the hydrostatic fluid
  // p_f = p0 + rho g (H - z_f) the extrapolated wall pressure is the same
  // linear profile at the wall particle, p0 + rho g (H - z_w) (exact for a
  // linear field: 1e-12 of p0).
  const std::vector<Material> materials{air()};
  BlockOnWall s(WallSlip::NoSlip, Vec3::Zero());
  const double g = 9.81, H = 8 * kPitch;
  for (std::size_t i = 0; i < s.P.size(); ++i)
    s.P.e[i] = (kP + kRho * g * (H - s.P.x[i].z())) / ((kGamma - 1.0) * kRho);
  s.list.build(s.P, kSkin);
  EosCounters eos_counters;
  update_pressure(s.P, materials, eos_counters);
  update_wall_state(s.walls, s.P, s.list, materials, Vec3(0.0, 0.0, -g));
  std::size_t checked = 0;
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    if (s.list.fluid_near_wall(w).empty()) continue;
    EXPECT_NEAR(s.walls.p[w], kP + kRho * g * (H - s.walls.x[w].z()), 1e-12 * kP) << "wall particle " << w;
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

TEST(Walls, RatesDoNotDependOnTheThreadCount) {
  // The sliding block on a no-slip floor with 1 and 3 threads: every rate
  // and the wall force bit for bit (each particle and wall particle is
  // written by one gather, the per-wall sum runs in particle order).
  const std::vector<Material> materials{air()};
  BlockOnWall one(WallSlip::NoSlip, Vec3(10.0, 0.0, -2.0)), three(WallSlip::NoSlip, Vec3(10.0, 0.0, -2.0));
  RateWorkspace w1, w3;
  evaluate(one.P, one.list, one.walls, materials, w1);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(3);
  evaluate(three.P, three.list, three.walls, materials, w3);
  omp_set_num_threads(threads);
  for (std::size_t i = 0; i < one.P.size(); ++i) {
    ASSERT_EQ(one.P.a[i], three.P.a[i]);
    ASSERT_EQ(one.P.drho[i], three.P.drho[i]);
    ASSERT_EQ(one.P.de[i], three.P.de[i]);
  }
  EXPECT_EQ(one.walls.wall_force[0], three.walls.wall_force[0]);
}

TEST(Walls, AWallTakesTheRestDensityOfTheGasBesideIt) {
  // The pressure rises by 30% along x, so that the wall pushes back
  // unevenly and the accelerations are not zero by symmetry.
  const std::vector<Material> materials{air()};  // rho0 = kRho
  const Eigen::Array3i n(8, 8, 8);
  const Vec3 hi = kPitch * n.cast<double>().matrix();
  const double cell = kPitch * kPitch * kPitch;
  std::vector<Vec3> accelerations[2];
  for (const double scale : {1.0, 0.125}) {
    ParticleSet P = gas_box(n, Vec3::Zero());
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.m[i] *= scale;
      P.rho[i] *= scale;
      P.e[i] = kP * (1.0 + 0.3 * P.x[i].x() / hi.x()) / ((kGamma - 1.0) * P.rho[i]);
    }
    WallParticles walls;
    walls.add_wall(Wall{.name = "box"}, generate_wall_box(Vec3::Zero(), hi, kPitch, kH), kRho, kH);
    walls.take_rest_density_from_fluid(0, P, Kernel3D::kSupport * kH, PeriodicBox{});
    for (std::size_t w = 0; w < walls.size(); ++w) {
      double nearest = INFINITY;
      for (const Vec3& x : P.x) nearest = std::min(nearest, (walls.x[w] - x).norm());
      const double rest = nearest < Kernel3D::kSupport * kH ? scale * kRho : kRho;
      EXPECT_NEAR(walls.m[w], rest * cell, 1e-12 * kRho * cell) << "wall particle " << w;
    }
    NeighbourList list;
    list.set_walls(walls.x, walls.h_max());
    RateWorkspace workspace;
    evaluate(P, list, walls, materials, workspace);
    accelerations[scale < 1.0] = P.a;
  }
  double largest = 0.0;
  for (const Vec3& a : accelerations[0]) largest = std::max(largest, a.norm());
  ASSERT_GT(largest, 1e-3 * kP / (kRho * kPitch));
  for (std::size_t i = 0; i < accelerations[0].size(); ++i)
    EXPECT_NEAR((accelerations[1][i] - 8.0 * accelerations[0][i]).norm(), 0.0, 1e-9 * 8.0 * largest) << i;
}

TEST(Walls, NoSlipDragsAndFreeSlipDoesNot) {
  // The block slides at U = 10 m/s along x over the floor (inviscid air:
  // the Monaghan term is the viscous one).
  const std::vector<Material> materials{air()};
  const double U = 10.0;
  double drag[2] = {0.0, 0.0};
  for (const WallSlip slip : {WallSlip::NoSlip, WallSlip::FreeSlip}) {
    BlockOnWall s(slip, Vec3(U, 0.0, 0.0));
    RateWorkspace workspace;
    evaluate(s.P, s.list, s.walls, materials, workspace);
    for (std::size_t w = 0; w < s.walls.size(); ++w) {
      if (!s.list.fluid_near_wall(w).empty() && slip == WallSlip::NoSlip) {
        EXPECT_NEAR((s.walls.v_viscous[w] - Vec3(-U, 0.0, 0.0)).norm(), 0.0, 1e-12 * U);
      }
    }
    double fluid_x = 0.0;
    for (std::size_t i = 0; i < s.P.size(); ++i) fluid_x += s.P.m[i] * s.P.a[i].x();
    drag[slip == WallSlip::FreeSlip] = fluid_x;
    EXPECT_NEAR(s.walls.wall_force[0].x(), -fluid_x, 1e-12 * std::abs(s.walls.wall_force[0].z()));
  }
  const double normal = kP * 10 * kPitch * 10 * kPitch;
  std::printf("sliding block: tangential force on the fluid %.4g N (no-slip), %.3g N (free-slip)\n", drag[0], drag[1]);
  EXPECT_LT(drag[0], -1e-6 * normal);
  EXPECT_LE(std::abs(drag[1]), 1e-12 * normal);
}

}  // namespace
}  // namespace foisph::sph
