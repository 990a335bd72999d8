#pragma once
// A fan blade described by its twist when it turns. Centrifugal load
// untwists a twisted blade (the tension straightens the twisted strip and
// the chordwise spread of mass pulls the chord towards the plane of
// rotation), so a blade built to the running twist would run at another.
// Blades are designed the other way round: the running ("hot") shape is
// the design, the manufactured ("cold") shape is found from it. This does
// that with the preload itself (docs/physics.md §6): relax, measure each
// spanwise row's twist, correct the manufactured twist by the difference,
// repeat.
#include <functional>
#include <vector>

#include "shells/materials.h"
#include "shells/preload.h"
#include "shells/shell_part_spec.h"

namespace foisph::shells {

struct RunningTwistSettings {
  double tolerance_deg = 1.0;  ///< largest row twist error accepted (relaxations scatter by tenths of a degree)
  int max_iterations = 10;
  /// Called after each relaxation with its number and each row's error
  /// (requested - running twist, degrees, root to tip).
  std::function<void(int, const std::vector<double>&)> on_relaxation;
};

struct RunningTwist {
  /// The relaxed state of the corrected blade; its twist_correction_deg is
  /// the manufactured twist minus the requested one per spanwise row, its
  /// relaxation.steps the steps of all relaxations together.
  PreloadState state;
  int iterations = 0;          ///< relaxations run
  double max_error_deg = 0.0;  ///< largest |running - requested| row twist of `state`
  bool converged = false;      ///< max_error_deg <= tolerance_deg
};

/// Find the manufactured twist of the blade `spec` (a FanBlade with a
/// rigid-rotation boundary) whose relaxed centrifugal state has the twist
/// spec asks for (its linear twist_root/twist_tip; any correction in spec
/// is the first guess). Stops early, not converged, when a relaxation does
/// not converge (state.relaxation says so).
RunningTwist preload_to_running_twist(ShellPartSpec spec, const MaterialLibrary& materials,
                                      const RelaxationSettings& relaxation, const RunningTwistSettings& settings = {});

}  // namespace foisph::shells
