#pragma once
// What a user of a shell part reads from a run besides its energies and
// contact loads (docs/cases.md C3, C4): per step, the force the part puts
// on its clamps, the displacement of its prescribed nodes and the force
// that drives them, a spinning blade's hub force and tip extension; over
// the run, its first failed layer, its first erosion, the failed layers by
// mode and how closely a spinning blade turns with its hub.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "shells/scene_keys.h"
#include "shells/shell_model.h"

namespace foisph::cases {

class ShellMonitors {
 public:
  ShellMonitors() = default;
  /// `parts` as built (after any preload): the prescribed nodes' start positions are taken from them.
  ShellMonitors(const std::vector<shells::ScenePart>& specs, const std::vector<shells::ShellModel>& parts);

  /// History columns, with units in the name, in the order values() gives them.
  const std::vector<std::string>& column_names() const { return names_; }
  /// The columns at the current state (forces: those of the last evaluation).
  void values(const std::vector<shells::ShellModel>& parts, std::vector<double>& out) const;
  /// After a step: notes each part's first failed layer (modes of a ply or a metal point).
  void end_step(const std::vector<shells::ShellModel>& parts, std::uint64_t step, double time);
  /// Adds the per-part figures to summary.json's "shells" array (one object per part).
  void summarise(nlohmann::json& parts_json, const std::vector<shells::ShellModel>& parts) const;

  /// The state a restart keeps (the first failures found so far), and its restore.
  std::vector<double> state() const;
  /// Throws std::invalid_argument when `s` was saved for other parts.
  void restore(const std::vector<double>& s);

 private:
  struct FirstFailure {
    bool found = false;
    std::uint64_t step = 0;
    double time = 0.0;
    int element = -1, layer = -1;
    std::uint8_t modes = 0;
  };
  struct Part {
    std::vector<int> clamp;                                  ///< nodes of the clamp sets
    std::vector<int> driven;                                 ///< nodes of the prescribed-velocity sets
    Eigen::Vector3d direction;                               ///< unit, of the prescribed velocity
    Eigen::Vector3d driven_start = Eigen::Vector3d::Zero();  ///< mean start position of `driven`
    bool spinning = false;
    bool tip = false;  ///< the part has a node set "tip" (a generated blade, or a mesh with that group)
    Eigen::Vector3d hub_centre = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d radial = Eigen::Vector3d::UnitX();  ///< the blade's stacking line at t = 0
    double omega = 0.0, r_tip = 0.0;
    FirstFailure first;
  };
  std::vector<Part> parts_;
  std::vector<std::string> names_;
};

}  // namespace foisph::cases
