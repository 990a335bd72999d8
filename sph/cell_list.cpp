#include "sph/cell_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace foisph::sph {

void CellList::build(std::span<const Eigen::Vector3d> x, double radius, const PeriodicBox& box, int subdivisions) {
  if (!(radius > 0.0)) throw std::invalid_argument("CellList: search radius must be > 0");
  if (subdivisions < 1 || subdivisions > kMaxSubdivisions)
    throw std::invalid_argument("CellList: subdivisions must be 1 to 3");
  subdivisions_ = subdivisions;
  const double cell_size = radius / subdivisions;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(0.0), hi = lo;
  if (!x.empty()) {
    lo = hi = x[0];
    for (const auto& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  for (int k = 0; k < 3; ++k) {
    periodic_[k] = box.periodic(k);
    if (periodic_[k]) {
      lo[k] = box.lo()[k];
      hi[k] = box.hi()[k];
    }
  }
  // Cap the grid at a few cells per point (and at least 2^20), growing the
  // cell until the box fits. A periodic axis has floor(L/s) cells of width
  // L/floor(L/s) >= s, the others floor(extent/s) + 1 of width s.
  const double max_cells = std::max<double>(1 << 20, 4.0 * static_cast<double>(x.size()));
  const Eigen::Vector3d extent = hi - lo;
  auto axis_cells = [&](int k, double s) {
    return periodic_[k] ? std::max(1.0, std::floor(extent[k] / s)) : std::floor(extent[k] / s) + 1;
  };
  double size = cell_size;
  auto count = [&](double s) { return axis_cells(0, s) * axis_cells(1, s) * axis_cells(2, s); };
  while (count(size) > max_cells) size *= 1.25;
  cell_size_ = size;
  origin_ = lo;
  for (int k = 0; k < 3; ++k) {
    dims_[k] = static_cast<int>(axis_cells(k, size));
    width_[k] = periodic_[k] ? extent[k] / dims_[k] : size;
  }

  const std::size_t n_cells = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();
  std::vector<std::uint32_t> cell_of(x.size());
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Eigen::Array3i c = cell_coords(x[i]);
    cell_of[i] = static_cast<std::uint32_t>(linear_index(c.x(), c.y(), c.z()));
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Counting sort, stable in point order.
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  sorted_points_.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) sorted_points_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace foisph::sph
