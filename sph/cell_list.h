#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sph/periodic_box.h"

namespace foisph::sph {

/// Uniform-grid cell list over a point cloud. Cells are at least
/// radius / subdivisions wide, so every point within the search radius of a
/// point lies in the (2 subdivisions + 1)^3 cells around it (27 for one
/// subdivision). Finer cells fit that block closer to the sphere of the
/// radius: at two subdivisions the candidates fill 15.6 r^3 instead of
/// 27 r^3, for a sphere of 4.2 r^3. The grid spans the points' bounding
/// box; if the box would need more than max_cells cells, the cell size
/// grows (correct, only slower) so that scattered debris cannot exhaust
/// memory. On the periodic axes of a PeriodicBox the grid spans the box
/// instead, with a whole number of cells, and the cells next to a periodic
/// face are neighbours of those on the opposite face (a point outside the
/// box on such an axis is binned as its image inside).
class CellList {
 public:
  /// Bins the points. radius > 0 is the search radius; subdivisions (1 to
  /// kMaxSubdivisions) how many cells span it.
  void build(std::span<const Eigen::Vector3d> x, double radius, const PeriodicBox& box = {}, int subdivisions = 1);
  static constexpr int kMaxSubdivisions = 3;

  /// Permutation that sorts the points by cell (stable in point order
  /// inside a cell): sorted position k holds original point order()[k].
  const std::vector<std::uint32_t>& order() const { return sorted_points_; }

  /// Calls f(j) for every point j in the cells around position xi
  /// (candidates only: the caller tests the distance), each point once and
  /// in increasing cell index (on a periodic axis of few cells the wrapped
  /// neighbours are distinct cells only once).
  template <class F>
  void for_each_candidate(const Eigen::Vector3d& xi, F&& f) const {
    for_each_candidate_range(xi, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) f(sorted_points_[k]);
    });
  }

  /// The same candidates as ranges [begin, end) of sorted positions (points
  /// order()[begin..end)), in increasing cell index: one per run of cells
  /// that are consecutive along x (consecutive in memory).
  template <class F>
  void for_each_candidate_range(const Eigen::Vector3d& xi, F&& f) const {
    const Eigen::Array3i c = cell_coords(xi);
    std::array<int, 2 * kMaxSubdivisions + 1> cx, cy, cz;
    const int nx = neighbour_cells(c.x(), 0, cx), ny = neighbour_cells(c.y(), 1, cy),
              nz = neighbour_cells(c.z(), 2, cz);
    for (int kz = 0; kz < nz; ++kz)
      for (int ky = 0; ky < ny; ++ky) {
        const std::size_t row = linear_index(0, cy[ky], cz[kz]);
        for (int kx = 0; kx < nx;) {
          int last = kx;  // extend the run while the next cell is the next in memory
          while (last + 1 < nx && cx[last + 1] == cx[last] + 1) ++last;
          const std::uint32_t begin = cell_start_[row + cx[kx]], end = cell_start_[row + cx[last] + 1];
          if (begin < end) f(begin, end);
          kx = last + 1;
        }
      }
  }

  /// The cell whose neighbourhood for_each_candidate_range visits for xi:
  /// positions with the same cell index have the same candidates.
  std::size_t cell_index(const Eigen::Vector3d& xi) const {
    const Eigen::Array3i c = cell_coords(xi);
    return linear_index(c.x(), c.y(), c.z());
  }

  double cell_size() const { return cell_size_; }
  std::size_t n_cells() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

 private:
  Eigen::Array3i cell_coords(const Eigen::Vector3d& x) const {
    Eigen::Array3i c = ((x - origin_).array() / width_).floor().cast<int>();
    for (int k = 0; k < 3; ++k)
      c[k] = periodic_[k] ? ((c[k] % dims_[k]) + dims_[k]) % dims_[k] : std::clamp(c[k], 0, dims_[k] - 1);
    return c;
  }
  /// The distinct cells c-k .. c+k (k = subdivisions) along an axis that
  /// exist (wrapped on a periodic axis), in increasing order; returns how
  /// many.
  int neighbour_cells(int c, int axis, std::array<int, 2 * kMaxSubdivisions + 1>& out) const {
    const int d = dims_[axis], k = subdivisions_;
    int n = 0;
    if (!periodic_[axis]) {
      for (int v = std::max(c - k, 0); v <= std::min(c + k, d - 1); ++v) out[n++] = v;
      return n;
    }
    if (d <= 2 * k + 1) {
      for (int v = 0; v < d; ++v) out[n++] = v;
      return n;
    }
    // d > 2k + 1: the cells wrapped past the top face come first (smallest
    // indices), then the unwrapped ones, then those wrapped past the bottom.
    for (int o = -k; o <= k; ++o)
      if (c + o >= d) out[n++] = c + o - d;
    for (int o = -k; o <= k; ++o)
      if (c + o >= 0 && c + o < d) out[n++] = c + o;
    for (int o = -k; o <= k; ++o)
      if (c + o < 0) out[n++] = c + o + d;
    return n;
  }
  std::size_t linear_index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x;
  }

  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Array3i dims_ = Eigen::Array3i::Ones();
  double cell_size_ = 1.0;                         // smallest cell width
  int subdivisions_ = 1;                           // cells per search radius
  Eigen::Array3d width_ = Eigen::Array3d::Ones();  // cell width per axis
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<std::uint32_t> cell_start_;     // size n_cells + 1
  std::vector<std::uint32_t> sorted_points_;  // point indices sorted by cell
};

}  // namespace foisph::sph
