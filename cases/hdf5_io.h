#pragma once
// Small helpers over the HDF5 C API shared by the writers in cases/
// (particle and shell snapshots).
#include <hdf5.h>

#include <stdexcept>
#include <string>

namespace foisph::cases::h5 {

/// An n x cols dataset (1-D when cols == 1) of `type` from contiguous data.
inline void write_dataset(hid_t group, const char* name, hid_t type, const void* data, hsize_t n, hsize_t cols) {
  const hsize_t dims[2] = {n, cols};
  const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
  if (n > 0) H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  H5Sclose(space);
}

/// A scalar attribute.
template <class T>
void write_attribute(hid_t object, const char* name, hid_t type, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, &value);
  H5Aclose(attr);
  H5Sclose(space);
}

}  // namespace foisph::cases::h5
