#pragma once
// The scene keys of cases/ itself: the [run] table (the run and its time
// loop, composed with the modules' [run] keys) and [output].
#include <string>

#include <toml++/toml.h>

#include "cases/scene.h"
#include "cases/schema/parameters.h"

namespace foisph::cases {

/// Longest run.name: it becomes a directory name.
inline constexpr std::size_t kMaxNameLength = 128;

/// Every key of [run]: the run's own, then the SPH step's, the shells', and the time loop's.
const schema::ParameterSchema& run_schema();
const schema::ParameterSchema& output_schema();

/// [run] of the scene file `path` (its stem is the default run name).
RunSettings read_run(const toml::table& table, const schema::SceneSource& source, const std::string& path);
OutputSettings read_output(const toml::table& table, const schema::SceneSource& source);

}  // namespace foisph::cases
