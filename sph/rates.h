#pragma once
#include <cstddef>
#include <vector>

#include "sph/material.h"
#include "sph/neighbour_list.h"
#include "sph/particles.h"
#include "sph/periodic_box.h"
#include "sph/wall_particles.h"

namespace foisph::sph {

/// Which pair kernels ran, counted per particle pass (the pair loop itself
/// stays free of counters). An inviscid scene never runs the viscous one.
struct RateCounters {
  std::size_t inviscid_passes = 0;  ///< evaluations with the kernel without viscous stress
  std::size_t viscous_passes = 0;   ///< evaluations with the viscous-stress kernel
};

/// Scratch space of the rate kernel, kept between steps so the pair loop
/// never allocates.
struct RateWorkspace {
  /// What a pair reads of its neighbour, one record of `record_size`
  /// numbers per particle (kRecord* below), side by side so that a
  /// neighbour's values are loaded from one address, in groups of four: h,
  /// c, rho, m; p/rho^2, m/rho and, when a material is viscous, S/rho^2 xx,
  /// yy; S/rho^2 zz, xy, xz, yz (without viscosity the second group ends in
  /// two unused numbers).
  std::vector<double> record;
  std::size_t record_size = 0;
  enum : std::size_t { kRecordH, kRecordC, kRecordRho, kRecordM, kRecordPOverRho2, kRecordVolume, kRecordS };
  std::vector<double> wall_p_over_rho2, wall_volume;  ///< p_w/rho_w^2, m_w/rho_w
  /// Per particle, the artificial viscosity's part of de (W/kg, >= 0):
  /// sum_j m_j Pi_ij v_ij . grad_i W_ij / 2 (and m_w Pi_iw v_iw . g for
  /// wall pairs), the heat the viscosity makes of the kinetic energy it
  /// takes out. Filled by every evaluation.
  std::vector<double> viscous_heating;
};

/// Sum over particles of m_i times the viscous heating of the last
/// evaluation (W), in particle order.
double viscous_heating_power(const ParticleSet& particles, const RateWorkspace& workspace);

/// Fills drho, a and de of every particle: continuity density (Eq. 52),
/// momentum (Eq. 53) with Monaghan artificial viscosity (Eq. 54) and the
/// Newtonian viscous stress S (Eq. 38-39), and the energy equation
/// (docs/physics.md §2); pairs of two different materials take the multiphase
/// interface form instead (rates.cpp), which balances uniform pressure
/// across a density jump and conserves energy pair by pair. With a viscous
/// material S is used from the particle set and replaced by the one from
/// this evaluation's velocity gradient (one-step lag, one pair pass). Chooses the viscous kernel at compile time, once
/// for the whole loop, when any material is viscous. Separations
/// x_i - x_j are minimum images across the periodic axes of
/// neighbours.periodic_box().
void compute_rates(ParticleSet& particles, const NeighbourList& neighbours, const std::vector<Material>& materials,
                   RateWorkspace& workspace, RateCounters& counters);

/// The same with boundary-particle walls (Adami, Hu & Adams 2012): the
/// fluid also sees the wall particles listed by neighbours (set_walls)
/// with the state update_wall_state extrapolated this evaluation (pair
/// forms in rates.cpp), and walls.force / walls.wall_force receive the
/// fluid's force on each wall particle and on each wall (minus the sum of
/// the wall-pair forces on the fluid). Throws std::invalid_argument if the
/// list holds a different number of wall particles.
void compute_rates(ParticleSet& particles, const NeighbourList& neighbours, const std::vector<Material>& materials,
                   RateWorkspace& workspace, RateCounters& counters, WallParticles& walls);

/// Same rates by brute force over all pairs, O(N^2), one pair at a time in
/// the scalar form (not the SIMD loop compute_rates runs for particles
/// among their own material): the reference for testing the neighbour-list
/// loop. With periodic axes every pair is taken
/// at its nearest image (the box must be at least two supports wide).
void compute_rates_brute_force(ParticleSet& particles, const std::vector<Material>& materials,
                               const PeriodicBox& box = {}, WallParticles* walls = nullptr);

}  // namespace foisph::sph
