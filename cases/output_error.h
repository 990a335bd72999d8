#pragma once
#include <stdexcept>
#include <string>

namespace foisph::cases {

/// A write into the run directory failed (disk full, file-size limit, a
/// permission taken away during the run). what() names the file and the
/// reason. The run stops with exit code 4; the files written before the
/// failure stay as they were, since every snapshot and restart is written
/// to a temporary file and renamed only once complete.
class OutputFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace foisph::cases
