#pragma once
// Small helpers over the HDF5 C API shared by the writers in cases/
// (particle snapshots, restart and preload files). Every write is checked:
// a failed one throws OutputFailed naming the file and HDF5's reason, after
// the handles it opened are closed (an HDF5 file left open with failed
// writes crashes the library's clean-up at exit).
#include <hdf5.h>

#include <stdexcept>
#include <string>

#include "cases/output_error.h"

namespace foisph::cases::h5 {

/// Owns an HDF5 identifier and closes it with the close function of its kind.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now and reports whether the close succeeded (a file's close
  /// writes its metadata, so it can fail like a write).
  bool close() {
    const herr_t rc = id_ >= 0 ? close_(id_) : 0;
    id_ = -1;
    return rc >= 0;
  }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// Keeps HDF5 from printing its error stack: the writers report failures
/// themselves, with the file name.
inline void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

/// The innermost message of HDF5's current error stack (the one that names
/// the system error, e.g. "... errno = 27, error message = 'File too large'").
inline std::string error_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &reason);
  return reason.empty() ? "unknown HDF5 error" : reason;
}

/// The name of the file `object` lives in.
inline std::string file_name(hid_t object) {
  char name[4096] = {};
  return H5Fget_name(object, name, sizeof name) > 0 ? std::string(name) : std::string("HDF5 file");
}

[[noreturn]] inline void fail(hid_t object, const std::string& what) {
  throw OutputFailed(file_name(object) + ": " + what + ": " + error_reason());
}

/// Closes `file` and throws OutputFailed (naming `path`) when the close,
/// which writes the file's metadata, fails.
inline void close_file(Handle& file, const std::string& path) {
  if (!file.close()) throw OutputFailed(path + ": closing the HDF5 file failed: " + error_reason());
}

/// An n x cols dataset (1-D when cols == 1) of `type` from contiguous data.
inline void write_dataset(hid_t group, const char* name, hid_t type, const void* data, hsize_t n, hsize_t cols) {
  const hsize_t dims[2] = {n, cols};
  const Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  const Handle set(H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail(group, std::string("cannot create dataset ") + name);
  if (n > 0 && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(group, std::string("writing dataset ") + name + " failed");
}

/// A group; throws OutputFailed when it cannot be created.
inline hid_t create_group(hid_t parent, const std::string& name) {
  const hid_t group = H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (group < 0) fail(parent, "cannot create group " + name);
  return group;
}

/// A scalar attribute.
template <class T>
void write_attribute(hid_t object, const char* name, hid_t type, T value) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle attr(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(object, std::string("cannot create attribute ") + name);
  if (H5Awrite(attr, type, &value) < 0) fail(object, std::string("writing attribute ") + name + " failed");
}

/// A scalar fixed-length string attribute.
inline void write_string_attribute(hid_t object, const char* name, const std::string& value) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.size() + 1);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle attr(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(object, std::string("cannot create attribute ") + name);
  if (H5Awrite(attr, type, value.c_str()) < 0) fail(object, std::string("writing attribute ") + name + " failed");
}

/// The string attribute `name`, or "" when the object has none.
inline std::string read_string_attribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return {};
  const Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  const Handle type(H5Aget_type(attr), H5Tclose);
  std::string value(H5Tget_size(type), '\0');
  if (H5Aread(attr, type, value.data()) < 0)
    throw std::runtime_error(file_name(object) + ": attribute '" + name + "' cannot be read");
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

}  // namespace foisph::cases::h5
