#pragma once
// The size of a run, estimated from the scene before anything is
// allocated, so a pitch or element size far too small for the machine is
// refused at once with the numbers instead of ending in bad_alloc.
#include <cstdint>
#include <string>

#include "cases/scene.h"

namespace foisph::cases {

struct RunEstimate {
  double particles = 0.0;       ///< sum over bodies of volume / pitch^3
  double shell_elements = 0.0;  ///< sum over shell parts of area / element_size^2
  double bytes = 0.0;           ///< memory of the run's arrays
};

/// Bytes per particle and per shell element. Upper bounds for the arrays a
/// run holds: ParticleSet (about 60 doubles a particle with the predictor
/// copies), the neighbour list (about 60 neighbours of 4 bytes, reserved
/// twice over) and the rate workspace; a shell element's nodes, integration
/// points through the thickness and contact segments.
inline constexpr double kBytesPerParticle = 1024.0;
inline constexpr double kBytesPerShellElement = 4096.0;

RunEstimate estimate_run(const Scene& scene);

/// MemAvailable from /proc/meminfo in bytes; 0 when it cannot be read.
std::uint64_t available_memory_bytes();

/// "1.2e+15 particles, 0 shell elements, about 1.2 PB".
std::string describe(const RunEstimate& estimate);

}  // namespace foisph::cases
