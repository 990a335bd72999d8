#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sph/generators.h"
#include "sph/material.h"
#include "sph/particles.h"
#include "sph/periodic_box.h"

namespace foisph::sph {

class NeighbourList;

/// How a boundary-particle wall acts on the fluid's viscous terms.
enum class WallSlip : std::uint8_t {
  NoSlip,    ///< viscous terms see v_w = 2 v_wall - v~ (Adami et al. 2012, Eq. 22-23)
  FreeSlip,  ///< no viscous term between fluid and wall (Adami et al. 2012, Sec. 2.3)
};

/// One rigid wall made of boundary particles. The particles never move;
/// velocity and acceleration are those the boundary condition prescribes
/// (a wall in a moving frame), zero for a fixed wall.
struct Wall {
  std::string name;
  WallSlip slip = WallSlip::NoSlip;
  Vec3 velocity = Vec3::Zero();      ///< m/s
  Vec3 acceleration = Vec3::Zero();  ///< m/s^2
};

/// The boundary particles of every wall, structure of arrays, apart from
/// the fluid's ParticleSet: they never move and carry no state of their own
/// (pressure, density and velocity are extrapolated from the fluid at every
/// evaluation), so keeping them out of the fluid set leaves the integrator,
/// reordering, output, contact and the energy budget untouched and adds no
/// per-pair branch to the fluid-fluid loop.
struct WallParticles {
  std::vector<Wall> walls;

  // fixed, per particle
  std::vector<Vec3> x;
  std::vector<double> m, h;           ///< mass (rest density x lattice cell), smoothing length
  std::vector<std::uint16_t> wall;    ///< index into walls
  std::vector<Vec3> v_wall, a_wall;   ///< the wall's prescribed motion
  std::vector<std::uint8_t> no_slip;  ///< 1 for a no-slip wall

  // extrapolated from the fluid each evaluation (update_wall_state)
  std::vector<double> p, rho, c, e;
  std::vector<Vec3> v_viscous;          ///< velocity the viscous terms see
  std::vector<std::uint16_t> material;  ///< material the density was taken with

  // written by compute_rates
  std::vector<Vec3> force;       ///< N, force of the fluid on each wall particle
  std::vector<Vec3> wall_force;  ///< N, per wall: the sum over its particles

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }
  double h_max() const;

  /// Adds a wall made of the generated particles, each of mass
  /// rest_density x particle_volume and smoothing length h (the fluid's
  /// at the same pitch); returns the wall's index.
  std::size_t add_wall(const Wall& wall, const GeneratedWall& particles, double rest_density, double h);

  /// Gives the particles of wall `index` the rest density of the fluid
  /// they start beside: each takes the density of the nearest fluid
  /// particle within `radius` at the start (its mass becomes that density
  /// x its lattice cell, the mass of the fluid particle it continues), and
  /// keeps add_wall's rest density where none is that near (a wall the
  /// fluid reaches later, as a plate the bird flies at). Without this a
  /// wall beside a gas lighter than its material's rho0 (the low-pressure
  /// end of a shock tube) carries rho0/rho times the mass of the gas it
  /// mirrors and blows it away from the wall.
  void take_rest_density_from_fluid(std::size_t index, const ParticleSet& fluid, double radius,
                                    const PeriodicBox& box);
};

/// The wall particles' state from the fluid within their kernel support
/// (Adami et al. 2012, Sec. 2.3), W_wf = W(|x_w - x_f|, (h_w + h_f)/2),
/// r_wf the minimum-image x_w - x_f:
///   p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf   (Eq. 27)
///   v_w = 2 v_wall - sum_f v_f W_wf / sum_f W_wf   (no-slip, Eq. 22-23)
/// and e_w, c_w Shepard-interpolated like v~. The density is the EOS
/// inverted at (p_w, e_w) (eos/inverse_density.h) for the material of the
/// fluid neighbour of largest weight: the generalisation of Adami's Eq. 28,
/// rho_w = rho0 (p_w / p0 + 1)^(1/gamma), which is their Tait EOS inverted,
/// to any EOS of foisph; for an ideal gas e_w interpolated from the fluid
/// makes the wall adiabatic. p_w is held at the material's tension limit
/// p >= -pressure_cutoff like the fluid's; the inversion starts from the
/// Shepard-interpolated fluid density. A wall particle with no fluid in
/// its support keeps p = 0, rho = rho0 of material 0 and takes no part in
/// any pair. Call after update_pressure, before compute_rates; body_force
/// is g (m/s^2), zero without gravity.
void update_wall_state(WallParticles& walls, const ParticleSet& fluid, const NeighbourList& neighbours,
                       const std::vector<Material>& materials, const Vec3& body_force);

}  // namespace foisph::sph
