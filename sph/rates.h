#pragma once
#include <cstddef>
#include <vector>

#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/particles.h"

namespace foisph::sph {

/// Which pair kernels ran, counted per particle pass (the pair loop itself
/// stays free of counters). An inviscid scene never runs the viscous one.
struct RateCounters {
  std::size_t inviscid_passes = 0;  ///< single-pass kernel without viscous stress
  std::size_t viscous_passes = 0;   ///< velocity-gradient pass + viscous force pass
};

/// Scratch space of the rate kernels, kept between steps so the pair loops
/// never allocate: per-pair kernel-gradient factors from the first pass,
/// and per-particle p/rho^2 and S/rho^2.
struct RateWorkspace {
  std::vector<double> grad_factor;  ///< dW/dr / r for each listed pair (0 outside the support)
  std::vector<double> p_over_rho2;
  std::vector<Mat3> S_over_rho2;
};

/// Fills drho, a and de of every particle (and S for viscous materials):
/// continuity density (Eq. 52), momentum (Eq. 53) with Monaghan artificial
/// viscosity (Eq. 54) and Newtonian viscous stress (Eq. 38-39), and the
/// energy equation (physics.md §2). Chooses the viscous kernel at compile
/// time, once for the whole loop, when any material is viscous.
void compute_rates(ParticleSet& particles, const NeighbourList& neighbours,
                   const std::vector<Material>& materials, RateWorkspace& workspace,
                   RateCounters& counters);

/// Same rates by brute force over all pairs, O(N^2): the reference for
/// testing the neighbour-list loop.
void compute_rates_brute_force(ParticleSet& particles, const std::vector<Material>& materials);

}  // namespace foisph::sph
