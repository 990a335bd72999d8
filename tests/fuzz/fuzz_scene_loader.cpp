// libFuzzer target for the scene loader (issue 7, "Input robustness"):
// every input, however malformed, must end in a SceneError. Any other
// exception (std::terminate -> abort), a crash, a sanitizer report, a hang
// (-timeout) or a memory blow-up (-rss_limit_mb) is a finding.
//
// Build and run: see tests/fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cases/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)foisph::cases::load_scene_from_string(text, "fuzz.toml", {});
  } catch (const foisph::cases::SceneError&) {
    // The one allowed outcome besides a valid scene.
  }
  return 0;
}
