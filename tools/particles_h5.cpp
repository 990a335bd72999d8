#include "tools/particles_h5.h"

#include <algorithm>
#include <stdexcept>

#include <hdf5.h>

namespace foisph::tools {

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "N x 3 datasets are read straight into Vector3d");

namespace {

// Keeps HDF5 from printing its error stack while we probe; our own
// exceptions say what went wrong.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

bool is_snapshot_name(const std::string& s) {
  const std::string prefix = "snapshot_";
  return s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0 &&
         std::all_of(s.begin() + prefix.size(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

herr_t collect(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

}  // namespace

ParticleFile::ParticleFile(const std::string& path) : path_(path) {
  QuietHdf5 quiet;
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error(path + ": cannot open as HDF5");
  std::vector<std::string> all;
  if (H5Literate(file_, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect, &all) < 0)
    throw std::runtime_error(path + ": cannot list groups");
  for (const std::string& n : all)
    if (is_snapshot_name(n)) names_.push_back(n);
  std::sort(names_.begin(), names_.end(), [](const std::string& a, const std::string& b) {
    return std::stoull(a.substr(9)) < std::stoull(b.substr(9));
  });
}

ParticleFile::~ParticleFile() {
  if (file_ >= 0) H5Fclose(file_);
}

ParticleSnapshot ParticleFile::read(const std::string& name) const {
  QuietHdf5 quiet;
  const std::string where = path_ + ":/" + name;
  Handle group{H5Gopen2(file_, name.c_str(), H5P_DEFAULT), H5Gclose};
  if (group.id < 0) throw std::runtime_error(where + ": no such group");

  ParticleSnapshot s;
  s.name = name;
  s.index = is_snapshot_name(name) ? std::stoull(name.substr(9)) : 0;

  auto read_attribute = [&](const char* attr, hid_t type, void* value, bool required) {
    if (H5Aexists(group.id, attr) <= 0) {
      if (required) throw std::runtime_error(where + ": attribute '" + attr + "' missing");
      return;
    }
    Handle a{H5Aopen(group.id, attr, H5P_DEFAULT), H5Aclose};
    if (a.id < 0 || H5Aread(a.id, type, value) < 0)
      throw std::runtime_error(where + ": cannot read attribute '" + attr + "'");
  };
  read_attribute("time", H5T_NATIVE_DOUBLE, &s.time, true);
  read_attribute("step", H5T_NATIVE_INT64, &s.step, false);

  // Reads dataset `field` into out (resized to rows × columns values);
  // returns the row count, or -1 when absent and optional.
  auto read_dataset = [&](const char* field, hid_t type, std::size_t columns, auto& out, bool required) -> long {
    if (H5Lexists(group.id, field, H5P_DEFAULT) <= 0) {
      if (required) throw std::runtime_error(where + ": dataset '" + field + "' missing");
      return -1;
    }
    Handle d{H5Dopen2(group.id, field, H5P_DEFAULT), H5Dclose};
    if (d.id < 0) throw std::runtime_error(where + ": cannot open dataset '" + field + "'");
    Handle space{H5Dget_space(d.id), H5Sclose};
    const int rank = H5Sget_simple_extent_ndims(space.id);
    hsize_t dims[2] = {0, 0};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0)
      throw std::runtime_error(where + ": dataset '" + field + "' has an unexpected rank");
    const std::size_t cols = rank == 2 ? dims[1] : 1;
    if (cols != columns)
      throw std::runtime_error(where + ": dataset '" + field + "' has " + std::to_string(cols) + " columns, expected " +
                               std::to_string(columns));
    out.resize(dims[0]);
    if (dims[0] > 0 && H5Dread(d.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      throw std::runtime_error(where + ": cannot read dataset '" + field + "'");
    return static_cast<long>(dims[0]);
  };
  const long n = read_dataset("id", H5T_NATIVE_UINT32, 1, s.id, true);
  auto check_rows = [&](const char* field, long rows) {
    if (rows >= 0 && rows != n)
      throw std::runtime_error(where + ": dataset '" + field + "' has " + std::to_string(rows) + " rows, 'id' has " +
                               std::to_string(n));
  };
  check_rows("position", read_dataset("position", H5T_NATIVE_DOUBLE, 3, s.position, true));
  check_rows("mass", read_dataset("mass", H5T_NATIVE_DOUBLE, 1, s.mass, true));
  check_rows("velocity", read_dataset("velocity", H5T_NATIVE_DOUBLE, 3, s.velocity, false));
  check_rows("material", read_dataset("material", H5T_NATIVE_INT32, 1, s.material, false));
  check_rows("density", read_dataset("density", H5T_NATIVE_DOUBLE, 1, s.density, false));
  check_rows("pressure", read_dataset("pressure", H5T_NATIVE_DOUBLE, 1, s.pressure, false));
  check_rows("energy", read_dataset("energy", H5T_NATIVE_DOUBLE, 1, s.energy, false));
  return s;
}

}  // namespace foisph::tools
