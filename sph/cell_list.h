#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace foisph::sph {

/// Uniform-grid cell list over a point cloud. Cells are at least the
/// search radius wide, so every point within that radius of a point lies
/// in one of the 27 cells around it. The grid spans the points' bounding
/// box; if the box would need more than max_cells cells, the cell size
/// grows (correct, only slower) so that scattered debris cannot exhaust
/// memory.
class CellList {
 public:
  /// Bins the points. cell_size > 0 is the smallest allowed cell width.
  void build(std::span<const Eigen::Vector3d> x, double cell_size);

  /// Permutation that sorts the points by cell (stable in point order
  /// inside a cell): sorted position k holds original point order()[k].
  const std::vector<std::uint32_t>& order() const { return sorted_points_; }

  /// Calls f(j) for every point j in the 27 cells around position xi
  /// (candidates only: the caller tests the distance).
  template <class F>
  void for_each_candidate(const Eigen::Vector3d& xi, F&& f) const {
    const Eigen::Array3i c = cell_coords(xi);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = c.z() + dz;
      if (z < 0 || z >= dims_.z()) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = c.y() + dy;
        if (y < 0 || y >= dims_.y()) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = c.x() + dx;
          if (xx < 0 || xx >= dims_.x()) continue;
          const std::size_t cell = linear_index(xx, y, z);
          for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) f(sorted_points_[k]);
        }
      }
    }
  }

  double cell_size() const { return cell_size_; }
  std::size_t n_cells() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

 private:
  Eigen::Array3i cell_coords(const Eigen::Vector3d& x) const {
    Eigen::Array3i c = ((x - origin_).array() / cell_size_).floor().cast<int>();
    return c.max(0).min(dims_ - 1);
  }
  std::size_t linear_index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x;
  }

  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Array3i dims_ = Eigen::Array3i::Ones();
  double cell_size_ = 1.0;
  std::vector<std::uint32_t> cell_start_;     // size n_cells + 1
  std::vector<std::uint32_t> sorted_points_;  // point indices sorted by cell
};

}  // namespace foisph::sph
