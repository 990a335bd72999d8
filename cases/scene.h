#pragma once
// What a scene file describes, after validation: plain data in SI units.
// Each module declares and reads its own tables (<module>/scene_keys.h);
// the loader (scene_loader.h) composes them; the simulation reads the result.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cases/ingestion/scene_keys.h"
#include "contact/scene_keys.h"
#include "shells/scene_keys.h"
#include "sph/scene_keys.h"

namespace foisph::cases {

/// [run]: the keys of the run and its time loop, composed with the [run]
/// keys the modules declare (sph/scene_keys.h, shells/scene_keys.h).
struct RunSettings : sph::SphRunSettings, shells::ShellRunSettings {
  std::string name;                     ///< run name (default: scene file stem)
  double end_time = 0.0;                ///< s, > 0
  std::string integrator = "leapfrog";  ///< "leapfrog" (drift-kick-drift) | "velocity_verlet" (kick-drift-kick)
  double first_step_factor = 0.5;       ///< first dt = factor * CFL estimate, (0, 1]
  double max_dt_growth = 1.2;           ///< dt_{n+1} <= growth * dt_n, (1, 2]
  double min_dt_fraction = 1e-4;        ///< abort when dt < fraction * first dt (issue 7 guard)
  std::array<double, 3> domain_min{-1e30, -1e30, -1e30};  ///< m; particles outside are removed
  std::array<double, 3> domain_max{1e30, 1e30, 1e30};
  /// Axes ("x", "y", "z") on which the domain box is periodic: a particle
  /// leaving through one face comes back through the opposite one
  /// (sph/periodic_box.h); domain_min/max must be finite on them.
  std::vector<std::string> periodic;
  /// The periodic axes as flags, x y z.
  std::array<bool, 3> periodic_axes() const {
    std::array<bool, 3> a{false, false, false};
    for (const std::string& axis : periodic) a[axis[0] - 'x'] = true;
    return a;
  }
};

struct OutputSettings {
  double snapshot_interval = 0.0;                                      ///< s; 0 = only the final state
  std::vector<std::string> fields{"velocity", "density", "pressure"};  ///< extra snapshot fields
  int history_every = 1;                                               ///< write a history.csv row every N steps, >= 1
  double filter_cutoff = 0.0;                                          ///< Hz; 0 = no filtered peak in the summary
  double peak_window = 10e-6;                                          ///< s; window for the averaged peak force
  bool plots = true;                                                   ///< write PNG plots when matplotlib is present
  /// restart.h5 at every N-th snapshot (>= 1); also at the end and at an
  /// interrupt, so N only sets what a crash (SIGKILL, power loss) loses.
  int restart_every = 1;
};

// The tables each module declares and reads, under the names the loop uses.
using contact::ContactSpec;
using contact::WallSpec;
using ingestion::ProbeSpec;
using sph::ArtificialViscosity;
using sph::BodySpec;
using sph::MaterialSpec;

struct Scene {
  std::string path;  ///< the file it came from
  RunSettings run;
  OutputSettings output;
  std::vector<MaterialSpec> materials;
  std::vector<BodySpec> bodies;
  std::vector<WallSpec> walls;
  std::vector<ContactSpec> contacts;
  std::vector<shells::ScenePart> shells;
  std::vector<ProbeSpec> probes;
};

}  // namespace foisph::cases
