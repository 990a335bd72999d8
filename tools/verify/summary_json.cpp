#include "tools/verify/summary_json.h"

#include <stdexcept>

namespace foisph::verify {

RunSummary read_summary(const std::filesystem::path& path) { return cases::read_run_summary(path); }

bool summary_is_ok(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return read_summary(path).status == "ok";
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace foisph::verify
