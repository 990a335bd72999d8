#include "cases/run_estimate.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "cases/body_geometry.h"

namespace foisph::cases {

RunEstimate estimate_run(const Scene& scene) {
  RunEstimate e;
  for (const BodySpec& body : scene.bodies) {
    double density = 0.0;
    for (const MaterialSpec& m : scene.materials)
      if (m.name == body.material) density = m.density;
    try {
      e.particles += sph::estimate_particle_count(body_geometry(body, density));
    } catch (const std::invalid_argument&) {
      // The generator reports a body it cannot size, with its own message.
    }
  }
  for (const ShellSpec& part : scene.shells) {
    const double area = part.generator == "blade"
                            ? (part.r_tip - part.r_root) * std::max(part.chord_root, part.chord_tip)
                            : part.length * part.width;
    if (part.element_size > 0.0) e.shell_elements += std::max(1.0, area / (part.element_size * part.element_size));
  }
  e.bytes = e.particles * kBytesPerParticle + e.shell_elements * kBytesPerShellElement;
  return e;
}

std::uint64_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return 0;
}

std::string describe(const RunEstimate& e) {
  char s[160];
  std::snprintf(s, sizeof s, "%.3g particles, %.3g shell elements, about %.3g GB", e.particles, e.shell_elements,
                e.bytes / 1e9);
  return s;
}

}  // namespace foisph::cases
