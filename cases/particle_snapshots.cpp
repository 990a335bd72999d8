#include "cases/particle_snapshots.h"

#include "cases/hdf5_io.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace foisph::cases {

namespace {

using h5::write_attribute;
using h5::write_dataset;

void write_vectors(hid_t group, const char* name, const std::vector<sph::Vec3>& v) {
  // Eigen::Vector3d is three packed doubles.
  write_dataset(group, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 3);
}

void write_scalars(hid_t group, const char* name, const std::vector<double>& s) {
  write_dataset(group, name, H5T_NATIVE_DOUBLE, s.data(), s.size(), 1);
}

struct FieldInfo {
  const char* name;  // dataset name
  bool vector;
};

FieldInfo field_info(const std::string& field) {
  if (field == "velocity") return {"velocity", true};
  if (field == "acceleration") return {"acceleration", true};
  if (field == "density") return {"density", false};
  if (field == "pressure") return {"pressure", false};
  if (field == "energy") return {"energy", false};
  if (field == "smoothing_length") return {"smoothing_length", false};
  if (field == "sound_speed") return {"sound_speed", false};
  throw std::invalid_argument("unknown snapshot field '" + field + "'");
}

}  // namespace

ParticleSnapshotWriter::ParticleSnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path,
                                               std::vector<std::string> fields, std::size_t resume_count)
    : h5_path_(std::move(h5_path)), xdmf_path_(std::move(xdmf_path)), fields_(std::move(fields)) {
  for (const std::string& f : fields_) field_info(f);  // validate early
  if (resume_count == 0) {
    file_ = H5Fcreate(h5_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error("cannot create " + h5_path_.string());
    return;
  }
  file_ = H5Fopen(h5_path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot reopen " + h5_path_.string() + " to continue the run");
  for (std::size_t k = 0;; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "snapshot_%06zu", k);
    if (H5Lexists(file_, name, H5P_DEFAULT) <= 0) break;
    if (k >= resume_count) {  // written after the restart point: the continued run writes it again
      H5Ldelete(file_, name, H5P_DEFAULT);
      continue;
    }
    const hid_t group = H5Gopen2(file_, name, H5P_DEFAULT);
    double time = 0.0;
    const hid_t attr = H5Aopen(group, "time", H5P_DEFAULT);
    H5Aread(attr, H5T_NATIVE_DOUBLE, &time);
    H5Aclose(attr);
    const hid_t set = H5Dopen2(group, "id", H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    H5Sclose(space);
    H5Dclose(set);
    H5Gclose(group);
    snapshots_.push_back({name, time, static_cast<std::size_t>(n)});
  }
}

ParticleSnapshotWriter::~ParticleSnapshotWriter() {
  if (file_ >= 0) H5Fclose(file_);
}

void ParticleSnapshotWriter::write(const sph::ParticleSet& P, double time, std::uint64_t step) {
  char name[32];
  std::snprintf(name, sizeof name, "snapshot_%06zu", snapshots_.size());
  const hid_t group = H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (group < 0) throw std::runtime_error("HDF5: cannot create group " + std::string(name));
  write_attribute(group, "time", H5T_NATIVE_DOUBLE, time);
  write_attribute(group, "step", H5T_NATIVE_INT64, static_cast<std::int64_t>(step));
  const hsize_t n = P.size();
  write_dataset(group, "id", H5T_NATIVE_UINT32, P.id.data(), n, 1);
  write_vectors(group, "position", P.x);
  write_scalars(group, "mass", P.m);
  std::vector<std::int32_t> material(P.material.begin(), P.material.end());
  write_dataset(group, "material", H5T_NATIVE_INT32, material.data(), n, 1);
  for (const std::string& f : fields_) {
    if (f == "velocity")
      write_vectors(group, "velocity", P.v);
    else if (f == "acceleration")
      write_vectors(group, "acceleration", P.a);
    else if (f == "density")
      write_scalars(group, "density", P.rho);
    else if (f == "pressure")
      write_scalars(group, "pressure", P.p);
    else if (f == "energy")
      write_scalars(group, "energy", P.e);
    else if (f == "smoothing_length")
      write_scalars(group, "smoothing_length", P.h);
    else if (f == "sound_speed")
      write_scalars(group, "sound_speed", P.c);
  }
  H5Gclose(group);
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  snapshots_.push_back({name, time, P.size()});
  write_xdmf();
}

void ParticleSnapshotWriter::write_xdmf() const {
  const std::string h5 = h5_path_.filename().string();
  const std::filesystem::path tmp = xdmf_path_.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
        << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Entry& s : snapshots_) {
      const std::string at = h5 + ":/" + s.group + "/";
      out << "<Grid Name=\"" << s.group << "\" GridType=\"Uniform\">\n"
          << "  <Time Value=\"" << s.time << "\"/>\n"
          << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << s.n << "\"/>\n"
          << "  <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << s.n
          << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << at << "position</DataItem></Geometry>\n";
      auto attribute = [&](const char* name, bool vector, const char* type, int precision) {
        out << "  <Attribute Name=\"" << name << "\" AttributeType=\"" << (vector ? "Vector" : "Scalar")
            << "\" Center=\"Node\"><DataItem Dimensions=\"" << s.n << (vector ? " 3" : "") << "\" NumberType=\"" << type
            << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << at << name << "</DataItem></Attribute>\n";
      };
      attribute("id", false, "UInt", 4);
      attribute("mass", false, "Float", 8);
      attribute("material", false, "Int", 4);
      for (const std::string& f : fields_) {
        const FieldInfo info = field_info(f);
        attribute(info.name, info.vector, "Float", 8);
      }
      out << "</Grid>\n";
    }
    out << "</Grid>\n</Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(tmp, xdmf_path_);
}

}  // namespace foisph::cases
