#pragma once
// What makes a run the same run: the scene as loaded (after --set), key by
// key. A restart file carries it, so that `foisph run --restart` refuses a
// scene that was edited since, and a new run refuses a directory holding
// another scene's restart.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace foisph::cases {

struct SceneIdentity {
  /// Every leaf key of the scene after overrides ("body.bird.pitch") with
  /// its value as TOML text; arrays of tables are keyed by element name,
  /// as --set paths are.
  std::map<std::string, std::string> entries;
  /// FNV-1a 64 of the entries a restart may not change (all but
  /// run.end_time and output.*), in key order.
  std::uint64_t hash() const;
  /// The entries as "key = value" lines, and back.
  std::string text() const;
  static SceneIdentity from_text(const std::string& text);
};

/// Keys a restart may change: the end time and the output settings.
bool may_change_on_restart(const std::string& key);

/// The first key, in key order, whose value differs between `saved` and
/// `now` and may not change on restart; "" when there is none.
std::string first_changed_key(const SceneIdentity& saved, const SceneIdentity& now);

/// FNV-1a 64 over bytes, continued from `h` (the offset basis by default).
std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = 14695981039346656037ull);

}  // namespace foisph::cases
