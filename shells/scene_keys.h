#pragma once
// The scene keys of the shell module: the [[shell]] table and the [run]
// key of the shells' step. A [[shell]] table is read straight into the
// ShellPartSpec that build_shell_model() takes, plus what the scene needs
// around the part (where it was defined, its blade row, its preload).
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "cases/schema/parameters.h"
#include "shells/preload.h"
#include "shells/shell_part_spec.h"

namespace foisph::shells {

/// The [run] key of the shells' step.
struct ShellRunSettings {
  double shell_dt_factor = 0.9;  ///< TSSFAC on the shells' stable step (docs/physics.md §2, Eq. 56), (0, 1]
};

/// What a blade's twist keys describe: the mesh as built, or the twist the
/// blade has when it turns after its preload (the preload then finds the
/// manufactured twist, shells/running_twist.h).
enum class TwistShape { manufactured, running };

/// The centrifugal preload of a turning blade (docs/physics.md §6) as its table asks for it.
struct PreloadRequest {
  bool enabled = true;            ///< false: start in rigid rotation, unstressed
  RelaxationSettings relaxation;  ///< the keys set mass_damping and tolerance
  /// Preload state file (resolved against the scene file's folder; empty:
  /// none): read when it was written for this table, else relaxed and written.
  std::string file;
  std::string table_text;  ///< the [[shell]] table as read (less preload_file): the file's fingerprint
};

/// One shell part of a scene. A [[shell]] blade with count = N > 1 becomes
/// N parts at equal angles about the axis, named <group>_1 .. <group>_N
/// (e_radial turned by 2 pi (k - 1) / N); a [[contact]] whose master is the
/// group applies to each.
struct ScenePart {
  ShellPartSpec part;  ///< name, geometry, section, clamps (fixed), hub (rotation), erosion
  std::string where;   ///< file:line of the table, for messages
  std::string group;   ///< the table's name for a part of a blade row, else empty
  TwistShape twist_shape = TwistShape::manufactured;
  PreloadRequest preload;  ///< used by blades that turn (part.rotation)
  /// rad about the hub axis from the table's first part: a copy of a
  /// meshed part in a row (count > 1) is that part turned by it.
  double row_angle = 0.0;
};

/// The shells' keys of [run]; the scene composes them with the other modules'.
const schema::ParameterSchema& run_schema();
const schema::ParameterSchema& shell_schema();

/// The shells' keys of a [run] table read against a schema that includes run_schema().
ShellRunSettings read_run_settings(const schema::ParameterReader& run);

/// The parts of the [[shell]] table named `name` (one, or a blade row).
/// Throws schema::SceneError naming file, line and key.
std::vector<ScenePart> read_shell(const toml::table& table, const schema::SceneSource& source, const std::string& name);

}  // namespace foisph::shells
