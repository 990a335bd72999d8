#pragma once
#include <cstddef>
#include <vector>

#include "sph/material.h"
#include "sph/particles.h"

namespace foisph::sph {

struct EosCounters {
  std::size_t sound_speed_clamps = 0;  ///< particles whose c^2 fell below the floor
  std::size_t tension_clips = 0;       ///< particles held at the pressure cutoff
};

/// Stage 2 of the step: p and c of every particle from its EOS, with the
/// pressure cutoff p >= -PC (docs/physics.md §2) and the sound-speed floor.
/// The EOS variant is visited once per material, outside the particle loop.
void update_pressure(ParticleSet& particles, const std::vector<Material>& materials, EosCounters& counters);

/// Sound speed of a material at its reference state (rho0, e), m/s.
double reference_sound_speed(const Material& material, double e);

}  // namespace foisph::sph
