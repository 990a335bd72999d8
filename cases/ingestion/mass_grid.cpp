#include "cases/ingestion/mass_grid.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

namespace foisph::ingestion {

namespace {

void initialize_openvdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// Voxel index of a coordinate expressed in voxel units; rejects values an
// int32 Coord cannot hold (a particle flung to infinity must not wrap).
int to_index(double u) {
  if (!std::isfinite(u) || std::abs(u) > 1.0e9)
    throw std::invalid_argument("MassGrid: position outside the representable voxel range");
  return static_cast<int>(u);
}

}  // namespace

struct MassGrid::Impl {
  explicit Impl(double voxel_size) : grid(openvdb::FloatGrid::create(0.0f)), accessor(grid->getAccessor()) {
    grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel_size));
  }
  void deposit(const openvdb::Coord& ijk, double mass) {
    const float m = static_cast<float>(mass);
    accessor.modifyValue(ijk, [m](float& v) { v += m; });
  }
  openvdb::FloatGrid::Ptr grid;
  openvdb::FloatGrid::Accessor accessor;
};

MassGrid::MassGrid(double voxel_size, Deposit deposit, std::string name)
    : voxel_size_(voxel_size), deposit_(deposit), name_(std::move(name)) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size))
    throw std::invalid_argument("MassGrid: voxel size must be > 0 and finite");
  initialize_openvdb();
  impl_ = std::make_unique<Impl>(voxel_size);
  impl_->grid->setName(name_);
}

MassGrid::~MassGrid() = default;
MassGrid::MassGrid(MassGrid&&) noexcept = default;
MassGrid& MassGrid::operator=(MassGrid&&) noexcept = default;

void MassGrid::add(const Eigen::Vector3d& position, double mass) {
  const Eigen::Vector3d u = position / voxel_size_;
  if (deposit_ == Deposit::nearest) {
    impl_->deposit(openvdb::Coord(to_index(std::floor(u.x() + 0.5)), to_index(std::floor(u.y() + 0.5)),
                                  to_index(std::floor(u.z() + 0.5))),
                   mass);
  } else {
    // Cloud-in-cell: weights (1-f) and f per axis, f the offset from the
    // lower voxel centre in voxel units; the 8 weights sum to 1.
    const Eigen::Vector3d lo = u.array().floor();
    const Eigen::Vector3d f = u - lo;
    const int i0 = to_index(lo.x()), j0 = to_index(lo.y()), k0 = to_index(lo.z());
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      const double w = (di ? f.x() : 1.0 - f.x()) * (dj ? f.y() : 1.0 - f.y()) * (dk ? f.z() : 1.0 - f.z());
      if (w > 0.0) impl_->deposit(openvdb::Coord(i0 + di, j0 + dj, k0 + dk), w * mass);
    }
  }
  total_mass_ += mass;
}

void MassGrid::add(std::span<const Eigen::Vector3d> positions, std::span<const double> masses) {
  if (positions.size() != masses.size())
    throw std::invalid_argument("MassGrid::add: positions and masses differ in length");
  for (std::size_t i = 0; i < positions.size(); ++i) add(positions[i], masses[i]);
}

void MassGrid::clear() {
  impl_ = std::make_unique<Impl>(voxel_size_);
  impl_->grid->setName(name_);
  total_mass_ = 0.0;
}

double MassGrid::grid_mass() const {
  double sum = 0.0;
  for (auto it = impl_->grid->cbeginValueOn(); it; ++it)
    sum += static_cast<double>(*it) * static_cast<double>(it.getVoxelCount());
  return sum;
}

double MassGrid::voxel_mass(const Eigen::Vector3d& position) const {
  const Eigen::Vector3d u = position / voxel_size_;
  const openvdb::Coord ijk(to_index(std::floor(u.x() + 0.5)), to_index(std::floor(u.y() + 0.5)),
                           to_index(std::floor(u.z() + 0.5)));
  return impl_->grid->tree().getValue(ijk);
}

std::size_t MassGrid::active_voxels() const { return impl_->grid->activeVoxelCount(); }

std::size_t MassGrid::memory_bytes() const { return impl_->grid->memUsage(); }

std::pair<Eigen::Vector3d, Eigen::Vector3d> MassGrid::bounds() const {
  const openvdb::CoordBBox box = impl_->grid->evalActiveVoxelBoundingBox();
  if (box.empty() || active_voxels() == 0) return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const auto lo = box.min(), hi = box.max();
  return {Eigen::Vector3d(lo.x(), lo.y(), lo.z()) * voxel_size_, Eigen::Vector3d(hi.x(), hi.y(), hi.z()) * voxel_size_};
}

void MassGrid::write(const std::string& path, const std::map<std::string, std::string>& metadata,
                     bool as_density) const {
  write_vdb(path, {this}, metadata, as_density);
}

void write_vdb(const std::string& path, const std::vector<const MassGrid*>& grids,
               const std::map<std::string, std::string>& metadata, bool as_density) {
  initialize_openvdb();
  openvdb::GridCPtrVec out;
  for (const MassGrid* g : grids) {
    if (g == nullptr) continue;
    openvdb::FloatGrid::ConstPtr source = g->impl().grid;
    if (as_density) {
      // rho = m / h^3 per voxel
      openvdb::FloatGrid::Ptr scaled = source->deepCopy();
      const float scale = static_cast<float>(1.0 / std::pow(g->voxel_size(), 3));
      for (auto it = scaled->beginValueOn(); it; ++it) it.setValue(*it * scale);
      source = scaled;
    }
    openvdb::MetaMap meta(*source);
    meta.insertMeta(openvdb::GridBase::META_GRID_NAME, openvdb::StringMetadata(g->name()));
    meta.insertMeta("units", openvdb::StringMetadata(as_density ? "kg/m^3" : "kg"));
    meta.insertMeta("quantity", openvdb::StringMetadata(as_density ? "mass density" : "mass per voxel"));
    meta.insertMeta("voxel_size_m", openvdb::DoubleMetadata(g->voxel_size()));
    meta.insertMeta("total_mass_kg", openvdb::DoubleMetadata(g->total_mass()));
    meta.insertMeta("voxel_centres", openvdb::StringMetadata("(i,j,k) * voxel_size_m"));
    out.push_back(source->copyReplacingMetadata(meta));
  }
  openvdb::MetaMap file_meta;
  for (const auto& [key, value] : metadata) file_meta.insertMeta(key, openvdb::StringMetadata(value));
  try {
    openvdb::io::File file(path);
    file.write(out, file_meta);
    file.close();
  } catch (const openvdb::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
}

}  // namespace foisph::ingestion
