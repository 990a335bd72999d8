#pragma once
// Runs a projectile-on-rigid-wall scene in-process and reads off the
// figures the verification cases check (docs/cases.md C1, C2).
#include <string>
#include <vector>

#include "cases/scene.h"
#include "cases/simulation.h"

namespace foisph::verification {

struct ImpactFigures {
  double momentum = 0;       ///< N s, |m v| at t = 0
  double impulse = 0;        ///< N s, on the wall
  double speed = 0;          ///< m/s
  double rho0 = 0;           ///< kg/m^3
  double area = 0;           ///< m^2, projectile cross-section
  double length = 0;         ///< m
  double first_contact = 0;  ///< s
  double peak_windowed = 0;  ///< N, highest 10 µs mean of the wall force
  /// Pa, highest pressure of any particle of the nose layer while the
  /// Hugoniot state holds at the wall centre: from first contact until the
  /// lateral release wave reaches the axis, t < (D/2)/c0 (Wilbeck's
  /// soft-body theory; later peaks belong to the stagnation flow).
  double first_layer_p_max = 0;
  double first_layer_p_max_time = 0;     ///< s after contact when it occurred
  double p_max = 0;                      ///< Pa, highest pressure of any particle, any time
  double p_max_early = 0;                ///< Pa, highest pressure of any particle within 2 pitch/v of contact
  double mean_force_window = 0;          ///< N, mean wall force over 0.3-0.8 L/v after contact
  double mean_disc_pressure_window = 0;  ///< Pa, same window, centre disc
  double t95 = 0;                        ///< s after contact to 95% of the final impulse
  double energy_error = 0;               ///< |dE|/E0 at the end
  std::vector<double> time, force, dt;
};

/// Loads `scene_file` (relative to the source tree) with overrides, runs it
/// to the end and measures. `threads` pins OpenMP.
ImpactFigures run_impact(const std::string& scene_file, const std::vector<std::string>& overrides, int threads = 2);

/// Rigid-target Hugoniot pressure (docs/physics.md §1, Eq. 19 with a rigid
/// target, Eq. 32): P_H = rho0 (C + S1 u) u.
inline double rigid_wall_hugoniot(double rho0, double C, double S1, double u) { return rho0 * (C + S1 * u) * u; }

}  // namespace foisph::verification
