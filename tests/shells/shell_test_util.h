#pragma once
// Small helpers shared by the shell verification tests.
#include <omp.h>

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

}  // namespace foisph::shells::testing
