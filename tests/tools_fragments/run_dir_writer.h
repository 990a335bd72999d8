#pragma once
// Writes synthetic run directories in the layout of `foisph run`:
// particles.h5 with one /snapshot_NNNNNN group per snapshot, attributes
// time (double) and step (int64), datasets id (uint32), position and
// velocity (double N x 3), mass, density, pressure (double), material (int32).
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <hdf5.h>

#include <Eigen/Core>

namespace foisph::test {

struct SyntheticSnapshot {
  double time = 0.0;
  std::int64_t step = 0;
  std::vector<std::uint32_t> id;
  std::vector<Eigen::Vector3d> position, velocity;
  std::vector<double> mass, density;
  std::vector<double> pressure;  ///< zeros when empty
  std::vector<std::int32_t> material;
};

inline void write_particles_h5(const std::string& path, const std::vector<SyntheticSnapshot>& snapshots) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot create " + path);
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const SyntheticSnapshot& s = snapshots[k];
    char name[32];
    std::snprintf(name, sizeof name, "snapshot_%06zu", k);
    const hid_t g = H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    auto attribute = [&](const char* a, hid_t type, const void* v) {
      const hid_t space = H5Screate(H5S_SCALAR);
      const hid_t id = H5Acreate2(g, a, type, space, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(id, type, v);
      H5Aclose(id);
      H5Sclose(space);
    };
    attribute("time", H5T_NATIVE_DOUBLE, &s.time);
    attribute("step", H5T_NATIVE_INT64, &s.step);
    const hsize_t n = s.id.size();
    auto dataset = [&](const char* d, hid_t file_type, hid_t mem_type, int columns, const void* data) {
      const hsize_t dims[2] = {n, static_cast<hsize_t>(columns)};
      const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
      const hid_t id = H5Dcreate2(g, d, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      if (n > 0) H5Dwrite(id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
      H5Dclose(id);
      H5Sclose(space);
    };
    std::vector<double> pressure = s.pressure;
    pressure.resize(n, 0.0);
    dataset("id", H5T_STD_U32LE, H5T_NATIVE_UINT32, 1, s.id.data());
    dataset("position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, s.position.data());
    dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, s.velocity.data());
    dataset("mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, s.mass.data());
    dataset("material", H5T_STD_I32LE, H5T_NATIVE_INT32, 1, s.material.data());
    dataset("density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, s.density.data());
    dataset("pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, pressure.data());
    H5Gclose(g);
  }
  H5Fclose(file);
}

}  // namespace foisph::test
