#include "contact/particle_shell.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace foisph::contact {

namespace {
// Projections this far outside [-1, 1] still count, so that a particle over
// a shared edge is never in neither segment.
constexpr double kEdgeTolerance = 1e-6;
}  // namespace

ShellLoad& ShellLoad::operator+=(const ShellLoad& o) {
  force += o.force;
  normal_force += o.normal_force;
  if (o.max_penetration > max_penetration) {
    max_penetration = o.max_penetration;
    deepest_point = o.deepest_point;
  }
  power += o.power;
  spring_energy += o.spring_energy;
  damper_power += o.damper_power;
  friction_power += o.friction_power;
  n_contacts += o.n_contacts;
  n_far_side += o.n_far_side;
  return *this;
}

QuadProjection project_on_quad(const Vec3& p, const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3) {
  // X(s, t) = sum N_a x_a = c + s a + t b + s t w (bilinear, Eq. 40-43).
  const Vec3 c = 0.25 * (x0 + x1 + x2 + x3);
  const Vec3 a = 0.25 * (-x0 + x1 + x2 - x3);
  const Vec3 b = 0.25 * (-x0 - x1 + x2 + x3);
  const Vec3 w = 0.25 * (x0 - x1 + x2 - x3);
  QuadProjection q;
  double s = 0.0, t = 0.0;
  for (int it = 0; it < 6; ++it) {
    const Vec3 X = c + s * a + t * b + s * t * w;
    const Vec3 Xs = a + t * w, Xt = b + s * w;
    const Vec3 r = p - X;
    const double A = Xs.dot(Xs), B = Xs.dot(Xt), C = Xt.dot(Xt);
    const double det = A * C - B * B;
    if (!(det > 0.0)) break;
    const double rs = Xs.dot(r), rt = Xt.dot(r);
    const double ds = (C * rs - B * rt) / det, dt = (A * rt - B * rs) / det;
    s += ds;
    t += dt;
    if (std::abs(ds) + std::abs(dt) < 1e-12) break;
    // Far outside the quad the answer only has to say "outside".
    if (std::abs(s) > 4.0 || std::abs(t) > 4.0) break;
  }
  q.s = s;
  q.t = t;
  q.point = c + s * a + t * b + s * t * w;
  const Vec3 n = (a + t * w).cross(b + s * w);
  const double nn = n.norm();
  q.normal = nn > 0.0 ? Vec3(n / nn) : Vec3::UnitZ();
  return q;
}

void ParticleShellContact::set_node_thickness(const shells::ShellModel& shell) {
  const auto conn = shell.connectivity();
  const std::size_t n_nodes = static_cast<std::size_t>(shell.n_nodes());
  std::vector<double> sum(n_nodes, 0.0), lo(n_nodes, std::numeric_limits<double>::infinity()), hi(n_nodes, 0.0);
  std::vector<int> count(n_nodes, 0);
  for (int e = 0; e < shell.n_elements(); ++e)
    for (const int a : conn[e]) {
      const double t = shell.element_thickness(e);
      sum[a] += t;
      ++count[a];
      lo[a] = std::min(lo[a], t);
      hi[a] = std::max(hi[a], t);
    }
  node_thickness_.assign(n_nodes, 0.0);
  for (std::size_t a = 0; a < n_nodes; ++a)
    if (count[a] > 0) node_thickness_[a] = sum[a] / count[a];
  // Graded: a node of the element also belongs to an element of another
  // thickness (compared exactly; elsewhere the element's own offset is used,
  // since the mean of equal values may round).
  graded_.assign(static_cast<std::size_t>(shell.n_elements()), 0);
  for (int e = 0; e < shell.n_elements(); ++e)
    for (const int a : conn[e]) graded_[e] |= lo[a] != hi[a];
}

double ParticleShellContact::offset(const shells::ShellModel& shell, int e, double s, double t) const {
  if (!graded_[e]) return 0.5 * shell.element_thickness(e) + params_.gap;
  const auto& q = shell.connectivity()[e];
  const auto N = quad_shape_functions(s, t);
  double thickness = 0.0;
  for (int a = 0; a < 4; ++a) thickness += N[a] * node_thickness_[q[a]];
  return 0.5 * thickness + params_.gap;
}

double ParticleShellContact::reach(const shells::ShellModel& shell) const {
  // A margin of one offset beyond the contact surface: far more than a
  // particle moves in one step, so the side is set before contact.
  return 2.0 * max_offset(shell) + 0.5 * shell.max_thickness();
}

std::size_t ParticleShellContact::bytes() const {
  return centroid_.capacity() * sizeof(Vec3) + node_force_.capacity() * sizeof(Vec3) +
         segment_element_.capacity() * sizeof(int) + side_.capacity() * sizeof(std::int8_t) +
         hits_.capacity() * sizeof(Hit) + cells_.n_cells() * sizeof(std::uint32_t) +
         centroid_.capacity() * sizeof(std::uint32_t);
}

void ParticleShellContact::save_state(const std::string& prefix, shells::NamedArrays& out) const {
  out.emplace_back(prefix + "side", std::vector<double>(side_.begin(), side_.end()));
  std::vector<double> f;
  for (const Vec3& v : node_force_) f.insert(f.end(), {v.x(), v.y(), v.z()});
  out.emplace_back(prefix + "node_force", std::move(f));
}

void ParticleShellContact::restore_state(const std::string& prefix, const shells::NamedArrays& saved) {
  const std::vector<double>& side = shells::find_array(saved, prefix + "side");
  const std::vector<double>& f = shells::find_array(saved, prefix + "node_force");
  if (f.size() % 3 != 0) throw std::invalid_argument("saved shell array '" + prefix + "node_force' is damaged");
  side_.assign(side.size(), 0);
  for (std::size_t i = 0; i < side.size(); ++i) side_[i] = static_cast<std::int8_t>(side[i]);
  node_force_.resize(f.size() / 3);
  for (std::size_t a = 0; a < node_force_.size(); ++a) node_force_[a] = {f[3 * a], f[3 * a + 1], f[3 * a + 2]};
}

ShellLoad ParticleShellContact::apply(sph::ParticleSet& P, shells::ShellModel& shell, double dt) {
  ShellLoad load;
  node_force_.assign(static_cast<std::size_t>(shell.n_nodes()), Vec3::Zero());
  const auto xs = shell.positions();
  const auto vs = shell.velocities();
  const auto conn = shell.connectivity();

  // Broad phase over the live segments.
  centroid_.clear();
  segment_element_.clear();
  double radius = 0.0;  // largest centroid-to-node distance
  for (int e = 0; e < shell.n_elements(); ++e) {
    if (!shell.element_active(e)) continue;
    const auto& q = conn[e];
    const Vec3 c = 0.25 * (xs[q[0]] + xs[q[1]] + xs[q[2]] + xs[q[3]]);
    for (int k = 0; k < 4; ++k) radius = std::max(radius, (xs[q[k]] - c).norm());
    centroid_.push_back(c);
    segment_element_.push_back(e);
  }
  if (centroid_.empty()) {
    std::fill(side_.begin(), side_.end(), std::int8_t{0});
    return load;
  }
  if (graded_.size() != static_cast<std::size_t>(shell.n_elements())) set_node_thickness(shell);
  const double off_max = max_offset(shell), reach_d = reach(shell);
  cells_.build(centroid_, radius + reach_d);
  const double search2 = (radius + reach_d) * (radius + reach_d);
  // The centroids' box grown by the search radius (and a margin for its
  // rounding): a particle outside it is farther than that from every
  // centroid, so it would find no candidate. On a fan most particles are
  // outside most blades' boxes.
  Vec3 box_lo = centroid_[0], box_hi = centroid_[0];
  for (const Vec3& c : centroid_) {
    box_lo = box_lo.cwiseMin(c);
    box_hi = box_hi.cwiseMax(c);
  }
  const double box_grow = (radius + reach_d) * (1.0 + 1e-9);
  box_lo.array() -= box_grow;
  box_hi.array() += box_grow;

  // Scratch sized outside the particle loop.
  const std::size_t n = P.size();
  std::uint32_t max_id = 0;
  for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, P.id[i]);
  if (side_.size() <= max_id) side_.resize(static_cast<std::size_t>(max_id) + 1, 0);
  if (hits_.size() < n) hits_.resize(n);

  const double kpm = params_.penalty.stiffness_per_mass(dt);  // k / m
  const std::uint16_t body = params_.body;
  const auto ms = shell.masses();
  const bool any_fixed = !fixed_.empty();

#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Hit& hit = hits_[i];
    hit.element = -1;
    hit.spring_energy = hit.damper_power = hit.friction_power = 0.0;
    if (P.body[i] != body) continue;
    const Vec3 p = P.x[i];
    if ((p.array() < box_lo.array()).any() || (p.array() > box_hi.array()).any()) {
      side_[P.id[i]] = 0;  // out of reach, as below: the side is free again
      continue;
    }
    // Narrow phase: the nearest segment whose projection lies inside it;
    // failing that, the nearest point of a segment's boundary within the
    // offset (a free edge: the part's outline or an eroded hole's rim).
    double best = std::numeric_limits<double>::infinity(), best_edge = off_max;
    int best_seg = -1, edge_seg = -1;
    QuadProjection best_q, edge_q;
    cells_.for_each_candidate(p, [&](std::uint32_t k) {
      if ((centroid_[k] - p).squaredNorm() > search2) return;
      const auto& q = conn[segment_element_[k]];
      const QuadProjection pr = project_on_quad(p, xs[q[0]], xs[q[1]], xs[q[2]], xs[q[3]]);
      if (std::abs(pr.s) > 1.0 + kEdgeTolerance || std::abs(pr.t) > 1.0 + kEdgeTolerance) {
        QuadProjection on_edge = pr;
        on_edge.s = std::clamp(pr.s, -1.0, 1.0);
        on_edge.t = std::clamp(pr.t, -1.0, 1.0);
        const auto N = quad_shape_functions(on_edge.s, on_edge.t);
        on_edge.point = N[0] * xs[q[0]] + N[1] * xs[q[1]] + N[2] * xs[q[2]] + N[3] * xs[q[3]];
        const double dist = (p - on_edge.point).norm();
        if (dist >= offset(shell, segment_element_[k], on_edge.s, on_edge.t)) return;
        if (dist < best_edge || (dist == best_edge && edge_seg >= 0 && static_cast<int>(k) < edge_seg)) {
          best_edge = dist;
          edge_seg = static_cast<int>(k);
          edge_q = on_edge;
        }
        return;
      }
      const double dist = std::abs((p - pr.point).dot(pr.normal));
      if (dist >= reach_d) return;
      if (dist < best || (dist == best && static_cast<int>(k) < best_seg)) {
        best = dist;
        best_seg = static_cast<int>(k);
        best_q = pr;
      }
    });
    std::int8_t& side = side_[P.id[i]];
    Vec3 n_out;
    double penetration;
    int seg;
    QuadProjection at;
    const bool edge_within_offset = edge_seg >= 0 && best_edge > 0.0;
    bool on_face = false;
    if (best_seg >= 0) {
      const double d = (p - best_q.point).dot(best_q.normal);  // signed distance from the mid-surface
      if (side == 0) side = d >= 0.0 ? 1 : -1;
      n_out = static_cast<double>(side) * best_q.normal;  // towards the particle's side
      penetration = offset(shell, segment_element_[best_seg], best_q.s, best_q.t) - static_cast<double>(side) * d;
      hit.far_side = static_cast<double>(side) * d < 0.0;
      // A face the particle does not touch gives way to a free edge that it
      // is inside (an element left alone by erosion beside a face farther
      // off): ignoring that edge until the face's projection leaves would
      // meet the particle deep inside it at once.
      if (penetration <= 0.0 && (hit.far_side || !edge_within_offset)) {
        if (hit.far_side) hit.element = -2;  // counted, no force
        continue;
      }
      on_face = penetration > 0.0;
      if (on_face) {
        seg = best_seg;
        at = best_q;
      }
    }
    if (!on_face) {
      if (!edge_within_offset) {
        side = 0;  // out of reach: the side is free again
        continue;
      }
      // Round edge of radius `off` (the offset surface closes around a free
      // edge): the push is along the line from the edge point, so a
      // particle met by a leading edge or an eroded rim is loaded from the
      // offset on, not first seen at depth when it reaches the face.
      n_out = (p - edge_q.point) / best_edge;
      penetration = offset(shell, segment_element_[edge_seg], edge_q.s, edge_q.t) - best_edge;
      hit.far_side = false;
      // No side is held at an edge: the push is away from the edge line, and
      // a particle that goes round it takes the face it arrives at.
      side = (p - edge_q.point).dot(edge_q.normal) >= 0.0 ? 1 : -1;
      seg = edge_seg;
      at = edge_q;
    }
    const int e = segment_element_[seg];
    const auto& q = conn[e];
    const auto N = quad_shape_functions(at.s, at.t);
    const Vec3 v_seg = N[0] * vs[q[0]] + N[1] * vs[q[1]] + N[2] * vs[q[2]] + N[3] * vs[q[3]];
    const Vec3 v_rel = P.v[i] - v_seg;
    const double vn = v_rel.dot(n_out);
    // Reduced mass of the particle and the segment point (compliance sum N_a^2 / m_a).
    double compliance = 0.0;
    for (int a = 0; a < 4; ++a)
      if (!(any_fixed && fixed_[q[a]]) && ms[q[a]] > 0.0) compliance += N[a] * N[a] / ms[q[a]];
    const double mu = P.m[i] / (1.0 + P.m[i] * compliance);
    const NormalPenalty np = normal_penalty(params_.penalty, mu, kpm, penetration, vn);
    hit.spring_energy = np.stored;
    hit.damper_power = np.damper_power;
    const double fn = np.force;
    if (fn == 0.0) {
      hit.element = -2;  // counted (far side) or booked (spring and damper), no force
      continue;
    }
    Vec3 f = fn * n_out;
    if (params_.penalty.friction > 0.0) {
      const Vec3 vt = v_rel - vn * n_out;
      const double speed = vt.norm();
      if (speed > 0.0) {
        const double ft = friction_force(params_.penalty, fn, mu, speed, dt);
        f -= ft * (vt / speed);
        hit.friction_power = ft * speed;
      }
    }
    hit.element = e;
    hit.s = at.s;
    hit.t = at.t;
    hit.force = f;
    hit.normal_force = fn;
    hit.penetration = penetration;
  }

  // Serial scatter in particle order: thread-count independent sums.
  auto forces = shell.forces();
  for (std::size_t i = 0; i < n; ++i) {
    const Hit& hit = hits_[i];
    if (hit.element == -1) continue;
    load.spring_energy += hit.spring_energy;
    load.damper_power += hit.damper_power;
    load.friction_power += hit.friction_power;
    if (hit.far_side) ++load.n_far_side;
    if (hit.element < 0) continue;
    const auto& q = conn[hit.element];
    const auto N = quad_shape_functions(hit.s, hit.t);
    P.f_ext[i] += hit.force;
    for (int a = 0; a < 4; ++a) {
      const Vec3 fa = -N[a] * hit.force;
      forces[q[a]] += fa;
      node_force_[q[a]] += fa;
      load.power += fa.dot(vs[q[a]]);
    }
    load.force -= hit.force;
    load.normal_force += hit.normal_force;
    if (hit.penetration > load.max_penetration) {
      load.max_penetration = hit.penetration;
      load.deepest_point = P.x[i];
    }
    ++load.n_contacts;
  }
  return load;
}

}  // namespace foisph::contact
