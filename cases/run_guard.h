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
  /// Whether the state at the stop is sound (an interrupt) and may be
  /// written as the final snapshot; a tripped guard's state is not.
  virtual bool state_is_good() const { return false; }
};

/// A run stopped on request (Ctrl-C): the state is sound, the outputs are
/// closed with status "interrupted", and the run can be restarted.
class RunInterrupted : public RunAborted {
 public:
  using RunAborted::RunAborted;
  bool state_is_good() const override { return true; }
};

}  // namespace foisph::cases
