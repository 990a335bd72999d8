#pragma once
// Small helpers shared by the shell verification tests.
#include <omp.h>

#include <Eigen/Core>
#include <functional>

#include "shells/shells.h"

namespace foisph::shells::testing {

/// Tests pin their thread count: one thread, unless a test sets another
/// (the determinism test runs 1 and 2).
inline const bool kPinnedToOneThread = (omp_set_num_threads(1), true);

inline MaterialLibrary steel_library() {
  MaterialLibrary lib = builtin_materials();
  lib["steel-elastic"] = ElasticLinearHardening{.E = 200e9, .nu = 0.3, .rho = 7850.0};
  return lib;
}

/// Run n steps of the documented coupled-step order; `loads` adds external
/// forces after compute_forces (where contact would), `each` observes.
inline void run_steps(ShellModel& m, int n, double dt, const std::function<void(ShellModel&)>& loads,
                      const std::function<void(const ShellModel&)>& each) {
  for (int i = 0; i < n; ++i) {
    m.kick(0.5 * dt);
    m.drift(dt);
    m.compute_forces(dt);
    if (loads) loads(m);
    m.kick(0.5 * dt);
    if (each) each(m);
  }
}

/// Relax a rotating blade to its centrifugal state (docs/physics.md §6) and
/// start it from there (when the relaxation converged, which the result says).
inline RelaxationResult start_preloaded(ShellModel& m, double tolerance) {
  RelaxationSettings rs;
  rs.tolerance = tolerance;
  const PreloadState pre = centrifugal_preload(m, rs);
  if (pre.relaxation.converged) apply_preload(m, pre);
  return pre.relaxation;
}

/// Radial force (about the z axis) the blade puts on its hub nodes ("root").
inline double hub_radial_force(const ShellModel& m) {
  double F = 0.0;
  for (int n : m.node_set("root")) {
    Eigen::Vector3d r = m.positions()[n];
    r.z() = 0.0;
    F += m.forces()[n].dot(r.normalized());
  }
  return F;
}

}  // namespace foisph::shells::testing
