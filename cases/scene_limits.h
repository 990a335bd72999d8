#pragma once
// Limits on scene input, checked before the TOML parser sees the text: the
// parser recurses once per level of a dotted table header, and a header of
// tens of thousands of levels overflows its stack.
#include <cstddef>
#include <string>
#include <string_view>

#include "cases/schema/scene_error.h"

namespace foisph::cases {

/// Largest scene file read: 16 MiB (the scenes in cases/scenes are under
/// 20 KB; a mesh belongs in a mesh file, not inline).
inline constexpr std::size_t kMaxSceneBytes = std::size_t{16} << 20;
/// Deepest nesting of tables: dotted header levels, dotted key levels and
/// inline tables / arrays together. A scene needs 4.
inline constexpr int kMaxSceneDepth = 64;

/// Throws SceneError naming `path` (and the line) when `text` is larger
/// than kMaxSceneBytes or nests deeper than kMaxSceneDepth. A cheap scan:
/// strings and comments are skipped, brackets and dots counted.
void check_scene_limits(std::string_view text, const std::string& path);

using schema::capped;
using schema::SceneError;

}  // namespace foisph::cases
