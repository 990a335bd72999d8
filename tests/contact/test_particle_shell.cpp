// Particle-shell penalty contact (docs/physics.md §7): one particle against one
// quad, and a particle cluster against a free plate for the momentum balance.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "contact/particle_shell.h"
#include "shells/shells.h"

using namespace foisph;
using contact::ParticleShellContact;
using contact::ShellContactParams;
using contact::ShellLoad;
using sph::Vec3;

namespace {

constexpr double kThickness = 2e-3;
constexpr double kGap = 1e-3;

shells::ShellModel make_plate(double size, double element, bool clamped) {
  shells::ShellPartSpec s;
  s.name = "plate";
  s.geometry = shells::RectangularPlate{.length = size, .width = size, .element_size = element};
  s.section = shells::IsotropicSection{.thickness_m = kThickness, .material = "Al-6061-T6", .n_points = 3};
  if (clamped)
    for (const char* set : {"x_min", "x_max", "y_min", "y_max"})
      s.fixed.push_back(shells::FixedBoundary{.nodes = shells::NodeSelection{.set = set, .box = {}, .ids = {}}});
  shells::ShellModel m = shells::build_shell_model(s, shells::builtin_materials());
  m.compute_forces(0.0);
  return m;
}

sph::ParticleSet particles(const std::vector<Vec3>& x, const Vec3& v, double mass) {
  sph::ParticleSet P;
  P.resize(x.size(), false, false);
  for (std::size_t i = 0; i < x.size(); ++i) {
    P.x[i] = x[i];
    P.v[i] = v;
    P.m[i] = mass;
    P.rho[i] = 900.0;
    P.h[i] = P.h0[i] = 1e-3;
    P.body[i] = 0;
    P.id[i] = static_cast<std::uint32_t>(i);
    P.f_ext[i] = P.a[i] = Vec3::Zero();
  }
  return P;
}

ShellContactParams params(double damping = 0.0) {
  return ShellContactParams{
      .body = 0, .penalty = {.penalty_scale = 0.1, .friction = 0.0, .damping = damping}, .gap = kGap};
}

void zero_forces(shells::ShellModel& m) {
  for (auto& f : m.forces()) f.setZero();
}

}  // namespace

// One particle 0.1 mm inside the upper contact surface (offset t/2 + gap) of
// a single flat quad, at rest: f = SF mu pen / dt^2 along +z (k = SF m / dt^2,
// docs/physics.md §7, m the reduced mass of particle and segment point,
// 1/mu = 1/m_i + sum N_a^2/m_a); node forces are -N_a f (sum = -f), and the
// moments of the pair about the origin cancel (force at the projection point).
TEST(ParticleShellContact, SingleQuadNormalForceEqualOppositeMomentBalance) {
  shells::ShellModel m = make_plate(0.02, 0.02, false);
  ASSERT_EQ(m.n_elements(), 1);
  const double offset = 0.5 * kThickness + kGap, pen = 1e-4, dt = 1e-6, mass = 1e-3;
  sph::ParticleSet P = particles({Vec3(0.013, 0.006, offset - pen)}, Vec3::Zero(), mass);
  zero_forces(m);
  ParticleShellContact c(params());
  const ShellLoad load = c.apply(P, m, dt);
  const auto Nw = contact::quad_shape_functions(0.3, -0.4);
  double compliance = 0.0;
  for (int a = 0; a < 4; ++a) compliance += Nw[a] * Nw[a] / m.masses()[m.connectivity()[0][a]];
  const double mu = mass / (1.0 + mass * compliance);
  const double fn = 0.1 * mu * pen / (dt * dt);
  ASSERT_EQ(load.n_contacts, 1u);
  EXPECT_NEAR(P.f_ext[0].z(), fn, 1e-9 * fn);
  EXPECT_NEAR(P.f_ext[0].head<2>().norm(), 0.0, 1e-9 * fn);
  EXPECT_NEAR(load.normal_force, fn, 1e-9 * fn);
  EXPECT_NEAR(load.max_penetration, pen, 1e-12);

  Vec3 node_sum = Vec3::Zero(), moment = P.x[0].cross(P.f_ext[0]);
  const auto x = m.positions();
  const auto f = m.forces();
  for (int a = 0; a < m.n_nodes(); ++a) {
    node_sum += f[a];
    moment += x[a].cross(f[a]);
  }
  EXPECT_LT((node_sum + P.f_ext[0]).norm(), 1e-12 * fn);
  EXPECT_LT((load.force + P.f_ext[0]).norm(), 1e-12 * fn);
  EXPECT_LT(moment.norm(), 1e-12 * fn * 0.02);
  // Bilinear weights at (s, t) = (0.3, -0.4): node 2 (+1, +1) carries (1.3)(0.6)/4 of it.
  const auto conn = m.connectivity()[0];
  EXPECT_NEAR(-f[conn[2]].z(), 0.25 * 1.3 * 0.6 * fn, 1e-9 * fn);
}

// The lower face is a contact surface too: mirror image of the case above.
TEST(ParticleShellContact, BothFacesAreContactSurfaces) {
  shells::ShellModel m = make_plate(0.02, 0.02, false);
  const double offset = 0.5 * kThickness + kGap, pen = 2e-4, dt = 1e-6, mass = 1e-3;
  sph::ParticleSet P = particles({Vec3(0.01, 0.01, -(offset - pen))}, Vec3::Zero(), mass);
  zero_forces(m);
  ParticleShellContact c(params());
  const ShellLoad load = c.apply(P, m, dt);
  EXPECT_EQ(load.n_contacts, 1u);
  EXPECT_LT(P.f_ext[0].z(), 0.0);
  EXPECT_EQ(c.side_of(0), -1);
  // Fixed nodes are infinitely heavy: the spring is SF m_i pen / dt^2.
  c.set_fixed_nodes(std::vector<std::uint8_t>(static_cast<std::size_t>(m.n_nodes()), 1));
  P.f_ext[0].setZero();
  c.apply(P, m, dt);
  EXPECT_NEAR(P.f_ext[0].z(), -0.1 * mass * pen / (dt * dt), 1e-6);
}

// No force outside the contact surface, and (with damping) none on a particle
// leaving faster than the spring pushes: the force never pulls.
TEST(ParticleShellContact, NoForceWhenSeparating) {
  shells::ShellModel m = make_plate(0.02, 0.02, false);
  const double offset = 0.5 * kThickness + kGap, dt = 1e-6, mass = 1e-3;
  {
    sph::ParticleSet P = particles({Vec3(0.01, 0.01, offset + 1e-5)}, Vec3(0, 0, -10), mass);
    zero_forces(m);
    ParticleShellContact c(params(0.25));
    EXPECT_EQ(c.apply(P, m, dt).n_contacts, 0u);
    EXPECT_EQ(P.f_ext[0].norm(), 0.0);
  }
  {
    // pen 1e-5 m: spring SF m pen/dt^2 = 1000 N; damping 2 zeta sqrt(SF)/dt m v = 158 v N
    sph::ParticleSet P = particles({Vec3(0.01, 0.01, offset - 1e-5)}, Vec3(0, 0, 50), mass);
    zero_forces(m);
    ParticleShellContact c(params(0.25));
    EXPECT_EQ(c.apply(P, m, dt).n_contacts, 0u);
    EXPECT_EQ(P.f_ext[0].norm(), 0.0);
    for (const auto& f : m.forces()) EXPECT_EQ(f.norm(), 0.0);
  }
}

// A particle that came within reach from above and is then driven past the
// mid-surface is pushed back up (its side is held), never through.
TEST(ParticleShellContact, SideIsHeldSoAParticleIsNotPulledThrough) {
  shells::ShellModel m = make_plate(0.02, 0.02, false);
  const double offset = 0.5 * kThickness + kGap, dt = 1e-6, mass = 1e-3;
  sph::ParticleSet P = particles({Vec3(0.01, 0.01, offset + 1e-4)}, Vec3::Zero(), mass);
  ParticleShellContact c(params());
  zero_forces(m);
  c.apply(P, m, dt);
  EXPECT_EQ(c.side_of(0), 1);
  P.x[0].z() = -0.3e-3;  // past the mid-surface
  P.f_ext[0].setZero();
  zero_forces(m);
  const ShellLoad load = c.apply(P, m, dt);
  EXPECT_GT(P.f_ext[0].z(), 0.0);
  EXPECT_NEAR(load.max_penetration, offset + 0.3e-3, 1e-12);
  EXPECT_EQ(load.n_far_side, 1u);
  // Out of reach the side is forgotten; approached from below it is -1.
  P.x[0].z() = -0.05;
  c.apply(P, m, dt);
  EXPECT_EQ(c.side_of(0), 0);
  P.x[0].z() = -(offset + 1e-4);
  c.apply(P, m, dt);
  EXPECT_EQ(c.side_of(0), -1);
}

// A particle beside the plate (projection outside every quad) is not in contact.
TEST(ParticleShellContact, OutsideTheSegmentsNoContact) {
  shells::ShellModel m = make_plate(0.02, 0.02, false);
  sph::ParticleSet P = particles({Vec3(0.03, 0.01, 0.0)}, Vec3::Zero(), 1e-3);
  ParticleShellContact c(params());
  zero_forces(m);
  EXPECT_EQ(c.apply(P, m, 1e-6).n_contacts, 0u);
}

// A free edge is rounded with the offset as radius: a particle in the
// mid-plane, half an offset beyond the plate's edge x = 0.02, is pushed
// along +x (away from the edge line) by SF mu (offset / 2) / dt^2, the
// reaction going to the edge nodes; at the offset and beyond, no force. So
// a particle met by a leading edge is loaded from the offset on instead of
// being found at depth once it is over the face.
TEST(ParticleShellContact, FreeEdgeIsRoundedWithTheOffset) {
  shells::ShellModel m = make_plate(0.02, 0.02, false);
  const double offset = 0.5 * kThickness + kGap, dt = 1e-6, mass = 1e-3;
  sph::ParticleSet P = particles({Vec3(0.02 + 0.5 * offset, 0.01, 0.0)}, Vec3::Zero(), mass);
  ParticleShellContact c(params());
  zero_forces(m);
  const ShellLoad load = c.apply(P, m, dt);
  ASSERT_EQ(load.n_contacts, 1u);
  EXPECT_EQ(load.n_far_side, 0u);
  double compliance = 0.0;  // the projection is the midpoint of the edge x = 0.02: N = 1/2 on its two nodes
  for (int a = 0; a < m.n_nodes(); ++a)
    if (m.positions()[a].x() > 0.019) compliance += 0.25 / m.masses()[a];
  const double mu = mass / (1.0 + mass * compliance);
  const double expected = 0.1 * mu * 0.5 * offset / (dt * dt);
  EXPECT_NEAR(P.f_ext[0].x(), expected, 1e-9 * expected);
  EXPECT_NEAR(P.f_ext[0].y(), 0.0, 1e-9 * expected);
  EXPECT_NEAR(P.f_ext[0].z(), 0.0, 1e-9 * expected);
  for (int a = 0; a < m.n_nodes(); ++a) {
    const bool edge = m.positions()[a].x() > 0.019;
    EXPECT_NEAR(m.forces()[a].x(), edge ? -0.5 * expected : 0.0, 1e-9 * expected) << "node " << a;
  }
  P.x[0].x() = 0.02 + 1.001 * offset;
  P.f_ext[0].setZero();
  zero_forces(m);
  EXPECT_EQ(c.apply(P, m, dt).n_contacts, 0u);
}

// A blade with a thinner leading-edge strip (one element wide): the contact
// surface is half the thickness plus the gap (docs/physics.md §7), the
// thickness interpolated from the nodes' (each the mean over its elements),
// so it is the body's own over the body and ramps across the strip instead
// of stepping (a step of 3 mm here would meet a particle that slides over
// it 3 mm deep at once). Checked: the body's offset over the body, the
// strip's at the leading edge, the bilinear value inside the strip
// element, and no jump across the strip's inner edge.
TEST(ParticleShellContact, OffsetFollowsEachElementsSection) {
  shells::ShellPartSpec s;
  s.name = "blade";  // untwisted: the blade is the x-z plane (radial x, chord z), normal y
  s.geometry =
      shells::FanBlade{.r_root = 0.4, .r_tip = 0.6, .chord_root = 0.2, .chord_tip = 0.2, .element_size = 0.025};
  const double t_body = 0.01, t_strip = 0.004;
  s.section = shells::IsotropicSection{.thickness_m = t_body, .material = "Al-6061-T6", .n_points = 3};
  s.leading_edge = shells::LeadingEdgeStrip{
      .width = 0.02,
      .section = shells::IsotropicSection{.thickness_m = t_strip, .material = "Ti-6Al-4V", .n_points = 3}};
  shells::ShellModel m = shells::build_shell_model(s, shells::builtin_materials());
  m.compute_forces(0.0);
  const double dt = 1e-6, mass = 1e-3, y = 0.5 * t_strip + kGap - 2e-4;
  // Nodes at the leading edge (z = -0.1) belong to strip elements only; the
  // strip's inner nodes (z = -0.075, r between root and tip) to two strip
  // and two body elements: mean (t_strip + t_body) / 2.
  const double t_inner = 0.5 * (t_strip + t_body);
  auto penetration_at = [&](const Vec3& x) {
    ParticleShellContact c(params());
    sph::ParticleSet P = particles({x}, Vec3::Zero(), mass);
    zero_forces(m);
    const ShellLoad load = c.apply(P, m, dt);
    EXPECT_EQ(load.n_contacts, 1u) << "at z = " << x.z();
    return load.max_penetration;
  };
  const double r = 0.5125;  // mid-element radially
  EXPECT_NEAR(penetration_at({r, y, 0.0}), 0.5 * t_body + kGap - y, 1e-12) << "over the body";
  EXPECT_NEAR(penetration_at({r, y, -0.1}), 0.5 * t_strip + kGap - y, 1e-12) << "at the leading edge";
  const double u = 0.008 / 0.025;  // 8 mm into the 25 mm strip element
  EXPECT_NEAR(penetration_at({r, y, -0.1 + 0.008}), 0.5 * ((1 - u) * t_strip + u * t_inner) + kGap - y, 1e-12)
      << "inside the strip element";
  // The surface's slope is 0.06 on either side: over 2 eps it moves 1.2e-10 m.
  const double inner_edge = -0.075, eps = 1e-9;
  EXPECT_NEAR(penetration_at({r, y, inner_edge - eps}), penetration_at({r, y, inner_edge + eps}), 1e-9)
      << "no step at the strip's inner edge (a step would be " << 0.5 * (t_body - t_strip) << " m)";
}

// A face the particle does not touch does not hide a free edge that it is
// inside (an element left standing alone by erosion, beside a face farther
// off; docs/physics.md §7: penetration = offset - distance to the edge, to
// 1e-12 m, force along the line from the edge point). Two loose quads: B
// flat at z = 0, A upright in the plane y = 11 mm with its lower edge at
// z = 5.5 mm. The particle at 4 mm over B is within
// the reach of B's face (held side) but outside its contact surface (offset
// t/2 + gap = 2 mm), and 1.8 mm from A's lower edge: it is pushed away from
// that edge, 0.2 mm deep. (When the face won every time, the particle met
// the edge only once its projection left B, then 0.2 mm or far deeper at once.)
TEST(ParticleShellContact, PenetratedEdgeWinsOverAFaceOutOfContact) {
  shells::MeshedSurface mesh;
  mesh.file = "two_quads";
  mesh.x = {{0, 0, 0},          {0.02, 0, 0},          {0.02, 0.02, 0},       {0, 0.02, 0},
            {0, 0.011, 0.0055}, {0.02, 0.011, 0.0055}, {0.02, 0.011, 0.0255}, {0, 0.011, 0.0255}};
  mesh.conn = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  shells::ShellPartSpec s;
  s.name = "loose";
  s.geometry = mesh;
  s.section = shells::IsotropicSection{.thickness_m = kThickness, .material = "Al-6061-T6", .n_points = 3};
  shells::ShellModel m = shells::build_shell_model(s, shells::builtin_materials());
  m.compute_forces(0.0);
  const double dt = 1e-6, mass = 1e-3, offset = 0.5 * kThickness + kGap;
  const Vec3 p(0.01, 0.01, 0.004), edge_point(0.01, 0.011, 0.0055);
  sph::ParticleSet P = particles({p}, Vec3::Zero(), mass);
  ParticleShellContact c(params());
  zero_forces(m);
  const ShellLoad load = c.apply(P, m, dt);
  ASSERT_EQ(load.n_contacts, 1u);
  const double dist = (p - edge_point).norm();
  EXPECT_NEAR(load.max_penetration, offset - dist, 1e-12);
  const Vec3 away = (p - edge_point) / dist;
  EXPECT_NEAR(P.f_ext[0].normalized().dot(away), 1.0, 1e-12) << "pushed along the line from the edge point";
  // The same particle with A removed: B's face alone, out of contact.
  shells::MeshedSurface only_b = mesh;
  only_b.x.resize(4);
  only_b.conn.resize(1);
  s.geometry = only_b;
  shells::ShellModel b = shells::build_shell_model(s, shells::builtin_materials());
  b.compute_forces(0.0);
  sph::ParticleSet Q = particles({p}, Vec3::Zero(), mass);
  ParticleShellContact c_b(params());
  EXPECT_EQ(c_b.apply(Q, b, dt).n_contacts, 0u);
}

// Momentum: a 5 x 5 cluster of free particles (no SPH forces) strikes a free
// (unsupported) plate at 40 m/s and bounces. Over the whole contact the
// particles' momentum change is minus the recorded impulse on the plate and
// the plate's momentum change is the impulse, each within 1% (issue 5);
// particle + plate momentum is conserved.
TEST(ParticleShellContact, MomentumOfParticlesAndShellBalancesTheImpulse) {
  shells::ShellModel m = make_plate(0.1, 0.01, false);
  std::vector<Vec3> x;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) x.push_back(Vec3(0.03 + 0.01 * i + 0.0013, 0.03 + 0.01 * j + 0.0027, 0.004));
  const double mass = 2e-3;
  sph::ParticleSet P = particles(x, Vec3(0, 0, -40), mass);
  ParticleShellContact c(params(0.25));
  auto momentum_p = [&] {
    Vec3 s = Vec3::Zero();
    for (std::size_t i = 0; i < P.size(); ++i) s += P.m[i] * P.v[i];
    return s;
  };
  auto momentum_s = [&] {
    Vec3 s = Vec3::Zero();
    for (int a = 0; a < m.n_nodes(); ++a) s += m.masses()[a] * m.velocities()[a];
    return s;
  };
  const Vec3 p0 = momentum_p(), s0 = momentum_s();
  const double dt = 0.5 * m.stable_time_step();
  Vec3 impulse = Vec3::Zero();
  std::size_t contacts = 0;
  int quiet = 0;
  // Contact work, trapezoid rule on the half-step velocities (as the time loop does).
  double work_p = 0.0, work_s = 0.0;
  double ke0 = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) ke0 += 0.5 * P.m[i] * P.v[i].squaredNorm();
  for (int step = 0; step < 20000 && quiet < 50; ++step) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.v[i] += 0.5 * dt * P.f_ext[i] / P.m[i];
      work_p += 0.5 * dt * P.f_ext[i].dot(P.v[i]);
      P.x[i] += dt * P.v[i];
      P.f_ext[i].setZero();
    }
    m.kick(0.5 * dt);
    for (std::size_t a = 0; a < c.node_forces().size(); ++a)
      work_s += 0.5 * dt * c.node_forces()[a].dot(m.velocities()[a]);
    m.drift(dt);
    m.compute_forces(dt);
    const ShellLoad load = c.apply(P, m, dt);
    for (std::size_t i = 0; i < P.size(); ++i) work_p += 0.5 * dt * P.f_ext[i].dot(P.v[i]);
    work_s += 0.5 * dt * load.power;
    impulse += load.force * dt;
    contacts += load.n_contacts;
    quiet = contacts > 0 && load.n_contacts == 0 ? quiet + 1 : 0;
    m.kick(0.5 * dt);
    for (std::size_t i = 0; i < P.size(); ++i) P.v[i] += 0.5 * dt * P.f_ext[i] / P.m[i];
  }
  ASSERT_GT(contacts, 0u);
  ASSERT_LT(impulse.z(), 0.0);  // the plate is pushed down
  // Particles have left: no force pending.
  for (std::size_t i = 0; i < P.size(); ++i) ASSERT_EQ(P.f_ext[i].norm(), 0.0);
  const Vec3 dp = momentum_p() - p0, ds = momentum_s() - s0;
  EXPECT_NEAR(dp.z(), -impulse.z(), 0.01 * std::abs(impulse.z()));
  EXPECT_NEAR(ds.z(), impulse.z(), 0.01 * std::abs(impulse.z()));
  EXPECT_LT((dp + impulse).norm(), 0.01 * impulse.norm());
  EXPECT_LT((dp + ds).norm(), 1e-9 * impulse.norm());
  // Energy: the trapezoid contact work is the particles' kinetic energy
  // change exactly (velocity Verlet; forces zero at both ends), and the
  // contact energy -(W_p + W_s) is what the dampers took: >= 0.
  double ke1 = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) ke1 += 0.5 * P.m[i] * P.v[i].squaredNorm();
  EXPECT_NEAR(ke1 - ke0, work_p, 1e-9 * ke0);
  EXPECT_GE(-(work_p + work_s), -1e-9 * ke0);
  EXPECT_LT(-(work_p + work_s), ke0);
}

// Thread-count independence: the same contact sequence on 1 and 2 threads
// gives bit-identical particle and node states (per-particle search into
// slots, serial sums in particle order).
TEST(ParticleShellContact, ThreadCountIndependent) {
  auto simulate = [](int threads) {
    omp_set_num_threads(threads);
    shells::ShellModel m = make_plate(0.1, 0.01, true);
    std::vector<Vec3> x;
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) x.push_back(Vec3(0.02 + 0.005 * i + 0.0011, 0.02 + 0.005 * j + 0.0023, 0.0035));
    sph::ParticleSet P = particles(x, Vec3(3.0, 0, -60), 1e-3);
    ParticleShellContact c(ShellContactParams{
        .body = 0, .penalty = {.penalty_scale = 0.1, .friction = 0.3, .damping = 0.25}, .gap = kGap});
    const double dt = 0.5 * m.stable_time_step();
    for (int step = 0; step < 300; ++step) {
      for (std::size_t i = 0; i < P.size(); ++i) {
        P.v[i] += 0.5 * dt * P.f_ext[i] / P.m[i];
        P.x[i] += dt * P.v[i];
        P.f_ext[i].setZero();
      }
      m.kick(0.5 * dt);
      m.drift(dt);
      m.compute_forces(dt);
      c.apply(P, m, dt);
      m.kick(0.5 * dt);
      for (std::size_t i = 0; i < P.size(); ++i) P.v[i] += 0.5 * dt * P.f_ext[i] / P.m[i];
    }
    std::vector<Vec3> state(P.x.begin(), P.x.end());
    for (const auto& y : m.positions()) state.push_back(y);
    return state;
  };
  const std::vector<Vec3> one = simulate(1), two = simulate(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << k;
}
