#pragma once
// The [[shell]] parts of a scene, built: each part's model, and for a
// spinning blade its centrifugal preload, relaxed once per blade design and
// turned to the other blades of a row, read from and kept in the scene's
// preload file when it names one (the "relax once, impact many" workflow of
// explicit codes). The file's format belongs to the caller (PreloadStore);
// what is cached, when it is reused and what makes it stale is decided here.
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "shells/preload.h"
#include "shells/scene_keys.h"
#include "shells/shell_model.h"

namespace foisph::shells {

/// Where preloads are kept between runs: `read` gives the state written for
/// `fingerprint` in `file` (nothing when absent or written for another
/// table or build); `write` keeps one.
struct PreloadStore {
  std::function<std::optional<PreloadState>(const std::string& file, const std::string& fingerprint)> read;
  std::function<void(const std::string& file, const std::string& fingerprint, const PreloadState& state)> write;
};

struct BuiltScenePart {
  ShellModel model;
  int preload_steps = 0;           ///< dynamic-relaxation steps of the preload (0: none, or from the file)
  bool preload_from_file = false;  ///< preload read from the scene's preload file
  /// Preloaded blades: largest difference between a spanwise row's twist
  /// when turning and the twist keys, degrees (NaN: not a preloaded blade).
  double running_twist_error_deg = std::numeric_limits<double>::quiet_NaN();
};

/// Builds every part of `parts` in order; `log` gets a line of progress for
/// the long preloads. Throws std::invalid_argument naming the table (file:line)
/// for a part that cannot be built or whose preload does not converge.
std::vector<BuiltScenePart> build_scene_parts(const std::vector<ScenePart>& parts, const PreloadStore& store,
                                              const std::function<void(const std::string&)>& log);

}  // namespace foisph::shells
