#pragma once
#include <vector>

#include "sph/material.h"
#include "sph/particles.h"

namespace foisph::sph {

/// CFL time step (docs/physics.md §2, Eq. 57): dt = C_cfl min_i h_i / (c_i + |v_i|),
/// the force criterion 0.25 sqrt(h_i / |a_i|) (a_i with the contact force)
/// and the viscous diffusion limit 0.125 rho h^2 / mu for viscous materials.
/// Without particles: +infinity.
double cfl_time_step(const ParticleSet& particles, const std::vector<Material>& materials, double cfl);

}  // namespace foisph::sph
