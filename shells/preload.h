#pragma once
// Static states by dynamic relaxation, and the centrifugal preload of a
// rotating part (docs/physics.md §6, source §4.6): relax in the rotating frame
// under the centrifugal body force m Omega^2 r, store the state, start the
// impact run from it with v = Omega x r.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

#include "shells/shell_model.h"

namespace foisph::shells {

struct RelaxationSettings {
  /// Converged when the latest kinetic-energy peak (kinetic damping) or the
  /// current kinetic energy (mass damping) is below tolerance x the largest peak.
  double tolerance = 1e-6;
  int max_steps = 500000;
  int min_steps = 20;
  double dt_scale = 0.9;      ///< time step = dt_scale x stable_time_step()
  double mass_damping = 0.0;  ///< alpha (1/s); 0 selects kinetic damping (velocities zeroed at each peak)
};

struct RelaxationResult {
  int steps = 0;
  double ke_ratio = 1.0;  ///< the ratio the tolerance was checked against
  bool converged = false;
};

/// Relax `model` to static equilibrium. `add_loads(model)` is called after
/// each compute_forces to add external forces (it may read positions).
RelaxationResult relax_to_static(ShellModel& model, const std::function<void(ShellModel&)>& add_loads,
                                 const RelaxationSettings& settings = {});

/// Steady rotating state of a part: positions in the rotating frame at the
/// start of the run, element state, and the rotation it belongs to.
struct PreloadState {
  std::vector<Eigen::Vector3d> x;
  std::vector<PointState> points;
  std::vector<std::array<double, 5>> hourglass;
  std::vector<std::array<double, 6>> strain;
  std::vector<double> element_internal_energy;
  RigidRotationBoundary rotation;
  RelaxationResult relaxation;
  /// FanBlade::twist_correction_deg of the blade it belongs to (empty: none).
  std::vector<double> twist_correction_deg;
};

/// Dynamic relaxation of a copy of `model` (which must have a rigid-rotation
/// boundary) under m Omega^2 r_perp with the hub nodes held.
PreloadState centrifugal_preload(const ShellModel& model, const RelaxationSettings& settings = {});

/// Start `model` from the preload: state copied, v = Omega x r and omega = Omega
/// for every node, hub rotation restarted from these positions.
void apply_preload(ShellModel& model, const PreloadState& state);

}  // namespace foisph::shells
