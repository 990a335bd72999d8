#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tools/fragments/fragments.h"

namespace foisph::fragments {

/// Connected components of the particles rasterised onto an OpenVDB grid,
/// a segmentation independent of the cell-list finder.
///
/// Rule: voxels of size v = link_length (1 + 1e-6) in index space; particle
/// x activates the 2x2x2 voxels floor(x/v) + {0,1}^3 (the cloud-in-cell
/// stencil of a grid with voxel centres at k v); openvdb::tools::
/// segmentActiveVoxels joins face-adjacent active voxels. Two particles
/// closer than link_length differ by less than v on each axis, so their
/// stencils overlap: every cell-list component lies in one grid component.
/// Two stencils touch at most 2 voxels apart on one axis and 1 on the
/// others, so a grid component joins cell-list components only through
/// chains of particles closer than sqrt(3^2 + 2^2 + 2^2) v = sqrt(17) v.
struct GridSegmentation {
  double voxel = 0.0;                    ///< v [m]
  std::vector<std::uint32_t> component;  ///< per particle, 0 .. n_components-1
  std::size_t n_components = 0;
  std::size_t active_voxels = 0;
};

/// The merge bound of the rule above, sqrt(17) v, in units of v.
inline constexpr double kGridMergeBoundVoxels = 4.1231056256176606;

/// Segments positions (finite) with link_length > 0; nullopt when a
/// position lies beyond 2^28 voxels of the origin, where OpenVDB's 32-bit
/// coordinates and double rounding no longer keep the rule.
std::optional<GridSegmentation> segment_on_grid(std::span<const Eigen::Vector3d> positions, double link_length);

/// The comparison of the grid segmentation with the cell-list components
/// of one snapshot (components of every size, spray included).
struct PartitionCheck {
  bool checked = false;  ///< false when segment_on_grid declined (see skipped_reason)
  std::string skipped_reason;
  double voxel = 0.0;  ///< [m]
  std::size_t n_components_cell_list = 0, n_components_grid = 0;
  std::size_t n_fragments_cell_list = 0, n_fragments_grid = 0;  ///< components of >= min_particles
  std::size_t n_cell_list_split = 0;      ///< cell-list components spread over several grid components
  std::size_t n_grid_merging = 0;         ///< grid components holding several cell-list components
  std::size_t n_merges_beyond_bound = 0;  ///< of those, ones not joined by links < sqrt(17) v
  bool identical() const { return checked && n_cell_list_split == 0 && n_grid_merging == 0; }
  /// The partitions agree up to the rule: no split, merges only within sqrt(17) v.
  bool within_rule() const { return checked && n_cell_list_split == 0 && n_merges_beyond_bound == 0; }
};

/// Compares segment_on_grid with linked_components for positions already
/// accepted by find_fragments.
PartitionCheck check_partition(std::span<const Eigen::Vector3d> positions, const FragmentOptions& options);

}  // namespace foisph::fragments
