#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace foisph::fragments {

/// The particle fields fragment identification reads (structure of arrays,
/// all the same length; velocities and materials may be empty).
struct ParticleView {
  std::span<const std::uint32_t> ids;           ///< original particle ids, unique
  std::span<const Eigen::Vector3d> positions;   ///< [m]
  std::span<const Eigen::Vector3d> velocities;  ///< [m/s], or empty (taken as 0)
  std::span<const double> masses;               ///< [kg]
  std::span<const std::int32_t> materials;      ///< material index, or empty (taken as 0)
};

struct FragmentOptions {
  double link_length = 0.0;       ///< particles closer than this are linked [m], > 0
  std::size_t min_particles = 5;  ///< smaller components are spray, >= 1
};

/// A connected component of at least min_particles particles.
struct Fragment {
  std::uint32_t id = 0;                                ///< smallest particle id it holds (deterministic numbering)
  double mass = 0.0;                                   ///< [kg]
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< mass-weighted [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< mass-weighted, momentum / mass [m/s]
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();   ///< particle-position bounds [m]
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
  std::size_t n_particles = 0;              ///< kept when particle_ids is released
  std::int32_t material = 0;                ///< material holding most of its mass (smaller index on ties)
  std::vector<std::uint32_t> particle_ids;  ///< ascending
};

/// Fragments of one snapshot, ordered by id, plus the spray.
struct FragmentSet {
  std::vector<Fragment> fragments;
  double spray_mass = 0.0;  ///< mass of components below min_particles [kg]
  std::size_t n_spray_particles = 0;
  std::vector<std::uint32_t> spray_ids;  ///< ascending
  double total_mass = 0.0;               ///< of all particles [kg]

  /// Sum of the fragments' masses [kg].
  double fragment_mass() const;
};

/// Connected components of the graph linking particles i, j when
/// |x_i - x_j| < link_length: the label of particle i is the smallest index
/// in its component. Positions must be finite and link_length > 0 (checked
/// by find_fragments, not here).
std::vector<std::uint32_t> linked_components(std::span<const Eigen::Vector3d> positions, double link_length);

/// Fragments of linked_components: union-find over sph::CellList candidates, or
/// over a hashed grid when the cloud is so spread out that the cell list
/// widens its cells. The result does not depend on the particle order.
/// Throws std::invalid_argument on mismatched spans, bad options or a
/// non-finite position.
FragmentSet find_fragments(const ParticleView& particles, const FragmentOptions& options);

}  // namespace foisph::fragments
