#include "cases/preload_file.h"

#include <hdf5.h>
#include <unistd.h>

#include <stdexcept>
#include <vector>

#include "cases/hdf5_io.h"
#include "cases/run_directory.h"

namespace foisph::cases {
namespace {

// PointState as 9 doubles: s[5], eps_p, damage, T, flags.
constexpr int kPointCols = 9;

std::vector<double> read_doubles(hid_t file, const char* name, std::size_t cols, const std::string& where) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(where + ": preload dataset '" + name + "' is missing");
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (H5Sget_simple_extent_ndims(space) == 1) dims[1] = 1;
  H5Sclose(space);
  if (dims[1] != cols) {
    H5Dclose(set);
    throw std::runtime_error(where + ": preload dataset '" + name + "' has " + std::to_string(dims[1]) +
                             " columns, expected " + std::to_string(cols));
  }
  std::vector<double> out(dims[0] * dims[1]);
  const bool read = out.empty() || H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
  H5Dclose(set);
  if (!read) throw std::runtime_error(where + ": preload dataset '" + name + "' cannot be read (truncated file?)");
  return out;
}

}  // namespace

std::optional<shells::PreloadState> read_preload(const std::filesystem::path& path, const std::string& fingerprint) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  const std::string where = path.string();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(where.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(where + ": not a readable HDF5 preload file (remove it to relax again)");
  if (h5::read_string_attribute(file, "fingerprint") != fingerprint) {
    H5Fclose(file);
    return std::nullopt;
  }
  shells::PreloadState s;
  try {
    const auto x = read_doubles(file, "position", 3, where);
    for (std::size_t i = 0; i < x.size(); i += 3) s.x.emplace_back(x[i], x[i + 1], x[i + 2]);
    const auto p = read_doubles(file, "point_state", kPointCols, where);
    for (std::size_t i = 0; i < p.size(); i += kPointCols) {
      shells::PointState q;
      for (int c = 0; c < 5; ++c) q.s[c] = p[i + c];
      q.eps_p = p[i + 5];
      q.damage = p[i + 6];
      q.T = p[i + 7];
      q.flags = static_cast<std::uint8_t>(p[i + 8]);
      s.points.push_back(q);
    }
    const auto hg = read_doubles(file, "hourglass", 5, where);
    for (std::size_t i = 0; i < hg.size(); i += 5)
      s.hourglass.push_back({hg[i], hg[i + 1], hg[i + 2], hg[i + 3], hg[i + 4]});
    const auto st = read_doubles(file, "strain", 6, where);
    for (std::size_t i = 0; i < st.size(); i += 6)
      s.strain.push_back({st[i], st[i + 1], st[i + 2], st[i + 3], st[i + 4], st[i + 5]});
    s.element_internal_energy = read_doubles(file, "element_internal_energy", 1, where);
    const auto rot = read_doubles(file, "rotation", 7, where);  // axis point, axis, omega
    if (rot.size() != 7) throw std::runtime_error(where + ": preload dataset 'rotation' must hold 7 numbers");
    s.rotation.axis_point = Eigen::Vector3d(rot[0], rot[1], rot[2]);
    s.rotation.axis = Eigen::Vector3d(rot[3], rot[4], rot[5]);
    s.rotation.omega = rot[6];
    const auto relax = read_doubles(file, "relaxation", 2, where);  // steps, kinetic-energy ratio
    if (relax.size() != 2) throw std::runtime_error(where + ": preload dataset 'relaxation' must hold 2 numbers");
    s.relaxation.steps = static_cast<int>(relax[0]);
    s.relaxation.ke_ratio = relax[1];
    s.relaxation.converged = true;
    if (H5Lexists(file, "twist_correction", H5P_DEFAULT) > 0)
      s.twist_correction_deg = read_doubles(file, "twist_correction", 1, where);
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  H5Fclose(file);
  if (s.hourglass.size() != s.strain.size() || s.strain.size() != s.element_internal_energy.size())
    throw std::runtime_error(where + ": preload file holds element arrays of different lengths");
  return s;
}

void write_preload(const std::filesystem::path& path, const std::string& fingerprint, const shells::PreloadState& s) {
  // A name of its own per process: runs that share a preload file (started
  // together, each finding it missing) each write whole and rename.
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(getpid());
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  h5::silence_errors();
  h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw OutputFailed(tmp.string() + ": cannot create the preload file: " + h5::error_reason());
  h5::write_string_attribute(file, "fingerprint", fingerprint);
  h5::write_dataset(file, "position", H5T_NATIVE_DOUBLE, s.x.data(), s.x.size(), 3);
  std::vector<double> p;
  p.reserve(s.points.size() * kPointCols);
  for (const auto& q : s.points) {
    p.insert(p.end(), q.s, q.s + 5);
    p.insert(p.end(), {q.eps_p, q.damage, q.T, static_cast<double>(q.flags)});
  }
  h5::write_dataset(file, "point_state", H5T_NATIVE_DOUBLE, p.data(), s.points.size(), kPointCols);
  h5::write_dataset(file, "hourglass", H5T_NATIVE_DOUBLE, s.hourglass.data(), s.hourglass.size(), 5);
  h5::write_dataset(file, "strain", H5T_NATIVE_DOUBLE, s.strain.data(), s.strain.size(), 6);
  h5::write_dataset(file, "element_internal_energy", H5T_NATIVE_DOUBLE, s.element_internal_energy.data(),
                    s.element_internal_energy.size(), 1);
  const double rot[7] = {s.rotation.axis_point.x(), s.rotation.axis_point.y(), s.rotation.axis_point.z(),
                         s.rotation.axis.x(),       s.rotation.axis.y(),       s.rotation.axis.z(),
                         s.rotation.omega};
  h5::write_dataset(file, "rotation", H5T_NATIVE_DOUBLE, rot, 1, 7);
  const double relax[2] = {static_cast<double>(s.relaxation.steps), s.relaxation.ke_ratio};
  h5::write_dataset(file, "relaxation", H5T_NATIVE_DOUBLE, relax, 1, 2);
  if (!s.twist_correction_deg.empty())  // degrees per spanwise node row (manufactured - running twist)
    h5::write_dataset(file, "twist_correction", H5T_NATIVE_DOUBLE, s.twist_correction_deg.data(),
                      s.twist_correction_deg.size(), 1);
  h5::close_file(file, tmp.string());
  commit_file(tmp, path);
}

}  // namespace foisph::cases
