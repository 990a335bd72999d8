#pragma once
#include <cstddef>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace foisph::ingestion {

/// How a point mass is shared among voxels.
enum class Deposit {
  nearest,    ///< all of it into the voxel whose centre is nearest
  trilinear,  ///< cloud-in-cell: among the 8 surrounding voxel centres
};

/// Sparse mass accumulation on a uniform voxel grid (OpenVDB FloatGrid;
/// voxel (i,j,k) is centred at (i,j,k)·voxel_size). Only voxels that
/// received mass are stored, so memory follows the debris footprint, not
/// the domain. Voxel values are float kg; the exact total is kept apart in
/// double so that mass balances do not inherit float rounding.
class MassGrid {
 public:
  /// voxel_size > 0 [m]; name is the grid name in the .vdb file.
  explicit MassGrid(double voxel_size, Deposit deposit = Deposit::nearest, std::string name = "mass");
  ~MassGrid();
  MassGrid(MassGrid&&) noexcept;
  MassGrid& operator=(MassGrid&&) noexcept;
  MassGrid(const MassGrid&) = delete;
  MassGrid& operator=(const MassGrid&) = delete;

  /// Deposits mass [kg] at position [m].
  void add(const Eigen::Vector3d& position, double mass);
  void add(std::span<const Eigen::Vector3d> positions, std::span<const double> masses);
  /// Removes every voxel; keeps voxel size, deposit rule and name.
  void clear();

  /// Sum of every mass added since construction or clear() [kg].
  double total_mass() const { return total_mass_; }
  /// Sum of the stored voxel values [kg] (float; ~1e-7 relative of total_mass()).
  double grid_mass() const;
  /// Mass stored in the voxel whose centre is nearest to position [kg].
  double voxel_mass(const Eigen::Vector3d& position) const;
  std::size_t active_voxels() const;
  /// OpenVDB's own estimate of the tree's memory (Grid::memUsage) [bytes].
  std::size_t memory_bytes() const;
  double voxel_size() const { return voxel_size_; }
  const std::string& name() const { return name_; }
  /// Bounds of the occupied voxels' centres [m]; both zero when empty.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;

  /// Writes this grid alone to a .vdb file (see write_vdb).
  void write(const std::string& path, const std::map<std::string, std::string>& metadata = {},
             bool as_density = false) const;

  struct Impl;  // OpenVDB types live in mass_grid.cpp only
  const Impl& impl() const { return *impl_; }

 private:
  double voxel_size_;
  Deposit deposit_;
  std::string name_;
  double total_mass_ = 0.0;
  std::unique_ptr<Impl> impl_;
};

/// Writes grids into one .vdb file. Each grid carries metadata "units"
/// ("kg" per voxel, or "kg/m^3" when as_density: values divided by the
/// voxel volume), "voxel_size_m", "total_mass_kg", plus the given
/// metadata (file-level). Throws std::runtime_error on I/O failure.
void write_vdb(const std::string& path, const std::vector<const MassGrid*>& grids,
               const std::map<std::string, std::string>& metadata = {}, bool as_density = false);

}  // namespace foisph::ingestion
