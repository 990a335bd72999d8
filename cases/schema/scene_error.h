#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

namespace foisph::schema {

/// A scene file (or a --set override) that cannot be run. what() names the
/// file, the line (or "command line"), the key and what was allowed, e.g.
///   cases/scenes/bird_plate.toml:23: body.bird.pitch = -0.001 m: must be in (0, 1] m
/// The loader throws it before anything is created, so a caller can exit
/// with status 2 and leave no output behind.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Longest value echoed in an error message (a message quoting a
/// multi-million-element array would be megabytes long).
inline constexpr std::size_t kMaxShownValue = 200;

/// `value` cut to kMaxShownValue characters, with a note of its full length.
inline std::string capped(const std::string& value) {
  if (value.size() <= kMaxShownValue) return value;
  return value.substr(0, kMaxShownValue) + "... (" + std::to_string(value.size()) + " characters)";
}

}  // namespace foisph::schema
