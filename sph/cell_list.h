#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sph/periodic_box.h"

namespace foisph::sph {

/// Uniform-grid cell list over a point cloud. Cells are at least the
/// search radius wide, so every point within that radius of a point lies
/// in one of the 27 cells around it. The grid spans the points' bounding
/// box; if the box would need more than max_cells cells, the cell size
/// grows (correct, only slower) so that scattered debris cannot exhaust
/// memory. On the periodic axes of a PeriodicBox the grid spans the box
/// instead, with a whole number of cells, and the cells next to a periodic
/// face are neighbours of those on the opposite face (a point outside the
/// box on such an axis is binned as its image inside).
class CellList {
 public:
  /// Bins the points. cell_size > 0 is the smallest allowed cell width.
  void build(std::span<const Eigen::Vector3d> x, double cell_size, const PeriodicBox& box = {});

  /// Permutation that sorts the points by cell (stable in point order
  /// inside a cell): sorted position k holds original point order()[k].
  const std::vector<std::uint32_t>& order() const { return sorted_points_; }

  /// Calls f(j) for every point j in the 27 cells around position xi
  /// (candidates only: the caller tests the distance), each point once and
  /// in increasing cell index (a periodic axis of two cells has only two
  /// distinct neighbour cells).
  template <class F>
  void for_each_candidate(const Eigen::Vector3d& xi, F&& f) const {
    for_each_candidate_range(xi, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) f(sorted_points_[k]);
    });
  }

  /// The same candidates as ranges [begin, end) of sorted positions (points
  /// order()[begin..end)), one per cell, in increasing cell index.
  template <class F>
  void for_each_candidate_range(const Eigen::Vector3d& xi, F&& f) const {
    const Eigen::Array3i c = cell_coords(xi);
    std::array<int, 3> cx, cy, cz;
    const int nx = neighbour_cells(c.x(), 0, cx), ny = neighbour_cells(c.y(), 1, cy),
              nz = neighbour_cells(c.z(), 2, cz);
    for (int kz = 0; kz < nz; ++kz)
      for (int ky = 0; ky < ny; ++ky)
        for (int kx = 0; kx < nx; ++kx) {
          const std::size_t cell = linear_index(cx[kx], cy[ky], cz[kz]);
          if (cell_start_[cell] < cell_start_[cell + 1]) f(cell_start_[cell], cell_start_[cell + 1]);
        }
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
  /// The distinct cells c-1, c, c+1 along an axis that exist (wrapped on a
  /// periodic axis), in increasing order; returns how many.
  int neighbour_cells(int c, int axis, std::array<int, 3>& out) const {
    const int d = dims_[axis];
    if (!periodic_[axis]) {
      int n = 0;
      for (int v = std::max(c - 1, 0); v <= std::min(c + 1, d - 1); ++v) out[n++] = v;
      return n;
    }
    if (d <= 2) {
      for (int v = 0; v < d; ++v) out[v] = v;
      return d;
    }
    const int below = c == 0 ? d - 1 : c - 1, above = c == d - 1 ? 0 : c + 1;
    if (c == 0)
      out = {0, 1, below};
    else if (c == d - 1)
      out = {above, c - 1, c};
    else
      out = {below, c, above};
    return 3;
  }
  std::size_t linear_index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x;
  }

  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Array3i dims_ = Eigen::Array3i::Ones();
  double cell_size_ = 1.0;                         // smallest cell width
  Eigen::Array3d width_ = Eigen::Array3d::Ones();  // cell width per axis
  std::array<bool, 3> periodic_{false, false, false};
  std::vector<std::uint32_t> cell_start_;     // size n_cells + 1
  std::vector<std::uint32_t> sorted_points_;  // point indices sorted by cell
};

}  // namespace foisph::sph
