#include "shells/preload.h"

#include <algorithm>
#include <stdexcept>

namespace foisph::shells {

struct PreloadAccess {
  static void save(ShellModel& m, PreloadState& s) {
    m.store_elastic_points();  // the file holds the plies' stresses themselves
    s.x = m.x_;
    s.points = m.points_;
    s.hourglass = m.hg_;
    s.strain = m.strain_;
    s.element_internal_energy = m.e_int_;
  }
  static void load(ShellModel& m, const PreloadState& s) {
    if (s.x.size() != m.x_.size() || s.points.size() != m.points_.size())
      throw std::invalid_argument("preload state does not match the shell part (" + std::to_string(s.x.size()) +
                                  " nodes, " + std::to_string(m.x_.size()) + " expected)");
    m.x_ = s.x;
    m.points_ = s.points;
    m.hg_ = s.hourglass;
    m.strain_ = s.strain;
    m.e_int_ = s.element_internal_energy;
    std::fill(m.elastic_.begin(), m.elastic_.end(), ElasticPoint{});  // the next step starts them again
    m.refresh_element_flags();
  }
};

namespace {
double kinetic(const ShellModel& m) {
  double ke = 0.0;
  const auto v = m.velocities();
  const auto w = m.angular_velocities();
  const auto ms = m.masses();
  const auto in = m.rotational_inertias();
  for (int i = 0; i < m.n_nodes(); ++i) ke += 0.5 * ms[i] * v[i].squaredNorm() + 0.5 * in[i] * w[i].squaredNorm();
  return ke;
}
}  // namespace

RelaxationResult relax_to_static(ShellModel& model, const std::function<void(ShellModel&)>& add_loads,
                                 const RelaxationSettings& st) {
  RelaxationResult res;
  const bool kinetic_damping = st.mass_damping <= 0.0;
  const double alpha_saved = model.mass_damping();
  model.set_mass_damping(kinetic_damping ? 0.0 : st.mass_damping);
  model.compute_forces(0.0);
  if (add_loads) add_loads(model);
  double dt = st.dt_scale * model.stable_time_step();
  double ke_prev = 0.0, peak_max = 0.0;
  for (int n = 1; n <= st.max_steps; ++n) {
    if (n % 16 == 0) dt = st.dt_scale * model.stable_time_step();
    model.kick(0.5 * dt);
    model.drift(dt);
    model.compute_forces(dt);
    if (add_loads) add_loads(model);
    model.kick(0.5 * dt);
    const double ke = kinetic(model);
    res.steps = n;
    if (kinetic_damping) {
      if (ke < ke_prev) {  // passed a peak: restart from rest
        peak_max = std::max(peak_max, ke_prev);
        res.ke_ratio = ke_prev / peak_max;
        for (auto& v : model.velocities()) v.setZero();
        for (auto& w : model.angular_velocities()) w.setZero();
        ke_prev = 0.0;
        if (n >= st.min_steps && res.ke_ratio < st.tolerance) {
          res.converged = true;
          break;
        }
        continue;
      }
      ke_prev = ke;
    } else {
      peak_max = std::max(peak_max, ke);
      res.ke_ratio = peak_max > 0.0 ? ke / peak_max : 0.0;
      if (n >= st.min_steps && peak_max > 0.0 && res.ke_ratio < st.tolerance) {
        res.converged = true;
        break;
      }
    }
  }
  model.set_mass_damping(alpha_saved);
  return res;
}

PreloadState centrifugal_preload(const ShellModel& source, const RelaxationSettings& st) {
  if (!source.rotation())
    throw std::invalid_argument("centrifugal preload needs a shell part with a rigid-rotation boundary");
  ShellModel m = source;
  const RigidRotationBoundary rot = *source.rotation();
  const Eigen::Vector3d a = rot.axis.normalized();
  const double w2 = rot.omega * rot.omega;
  m.hold_rotating_nodes(true);
  for (auto& v : m.velocities()) v.setZero();
  for (auto& w : m.angular_velocities()) w.setZero();
  auto centrifugal = [&](ShellModel& s) {
    const auto x = s.positions();
    const auto ms = s.masses();
    auto f = s.forces();
    for (int i = 0; i < s.n_nodes(); ++i) {
      const Eigen::Vector3d d = x[i] - rot.axis_point;
      f[i] += ms[i] * w2 * (d - d.dot(a) * a);
    }
  };
  PreloadState out;
  out.relaxation = relax_to_static(m, centrifugal, st);
  out.rotation = rot;
  PreloadAccess::save(m, out);
  return out;
}

void apply_preload(ShellModel& model, const PreloadState& s) {
  PreloadAccess::load(model, s);
  model.hold_rotating_nodes(false);
  model.set_rigid_rotation_velocity(s.rotation.axis_point, s.rotation.axis, s.rotation.omega);
  model.reset_rotation_reference();
  model.compute_forces(0.0);
}

}  // namespace foisph::shells
