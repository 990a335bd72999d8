#pragma once
#include <stdexcept>
#include <string>

namespace foisph::cases {

/// Thrown when a run guard trips (non-finite state, time step collapse, ...):
/// the run stops with exit code 3 after writing its last good state and a
/// complete summary with "status": "aborted" and this reason.
class RunAborted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace foisph::cases
