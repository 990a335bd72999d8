#pragma once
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

}  // namespace foisph::schema
