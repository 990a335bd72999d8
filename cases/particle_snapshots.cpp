#include "cases/particle_snapshots.h"

#include <cstdio>
#include <stdexcept>

#include "cases/hdf5_io.h"
#include "cases/run_directory.h"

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

std::string snapshot_group(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "snapshot_%06zu", k);
  return name;
}

}  // namespace

ParticleSnapshotWriter::ParticleSnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path,
                                               std::vector<std::string> fields, std::size_t resume_count)
    : h5_path_(std::move(h5_path)), xdmf_path_(std::move(xdmf_path)), fields_(std::move(fields)) {
  for (const std::string& f : fields_) field_info(f);  // validate early
  if (resume_count > 0) snapshots_ = read_index(h5_path_, resume_count);
}

std::vector<ParticleSnapshotWriter::Entry> ParticleSnapshotWriter::read_index(const std::filesystem::path& h5_path,
                                                                              std::size_t count) {
  h5::silence_errors();
  const std::string where = h5_path.string();
  if (!std::filesystem::exists(h5_path))
    throw std::runtime_error(where + ": the snapshot file is missing; the run cannot be continued");
  const h5::Handle file(H5Fopen(where.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw std::runtime_error(where + ": not a readable HDF5 snapshot file (truncated or damaged)");
  std::vector<Entry> entries;
  for (std::size_t k = 0; k < count; ++k) {
    const std::string name = snapshot_group(k);
    auto damaged = [&](const std::string& what) {
      return std::runtime_error(where + ": snapshot " + name + " " + what + " (the restart needs " +
                                std::to_string(count) + " snapshots)");
    };
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) throw damaged("is missing");
    const h5::Handle group(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose);
    double time = 0.0;
    const h5::Handle attr(H5Aopen(group, "time", H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Aread(attr, H5T_NATIVE_DOUBLE, &time) < 0) throw damaged("has no readable time");
    const h5::Handle set(H5Dopen2(group, "id", H5P_DEFAULT), H5Dclose);
    const h5::Handle space(set.valid() ? H5Dget_space(set) : -1, H5Sclose);
    hsize_t n = 0;
    if (!space.valid() || H5Sget_simple_extent_dims(space, &n, nullptr) < 0) throw damaged("has no readable ids");
    entries.push_back({name, time, static_cast<std::size_t>(n)});
  }
  return entries;
}

void ParticleSnapshotWriter::write(const sph::ParticleSet& P, double time, std::uint64_t step) {
  h5::silence_errors();
  const std::string name = snapshot_group(snapshots_.size());
  const std::filesystem::path tmp = h5_path_.string() + ".tmp";
  const bool first = snapshots_.empty();
  if (!first) {
    std::error_code ec;
    std::filesystem::copy_file(h5_path_, tmp, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) throw OutputFailed(tmp.string() + ": cannot copy " + h5_path_.string() + ": " + ec.message());
  }
  h5::Handle file(first ? H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                        : H5Fopen(tmp.c_str(), H5F_ACC_RDWR, H5P_DEFAULT),
                  H5Fclose);
  if (!file.valid()) throw OutputFailed(tmp.string() + ": cannot create the snapshot file: " + h5::error_reason());
  // Snapshots after a restart point are written again by the continued run.
  for (std::size_t k = snapshots_.size(); H5Lexists(file, snapshot_group(k).c_str(), H5P_DEFAULT) > 0; ++k)
    if (H5Ldelete(file, snapshot_group(k).c_str(), H5P_DEFAULT) < 0) h5::fail(file, "cannot drop " + snapshot_group(k));
  {
    const h5::Handle group(h5::create_group(file, name), H5Gclose);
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
  }
  h5::close_file(file, tmp.string());
  commit_file(tmp, h5_path_);
  snapshots_.push_back({name, time, P.size()});
  write_xdmf();
}

void ParticleSnapshotWriter::write_xdmf() const {
  const std::string h5 = h5_path_.filename().string();
  write_file_atomically(xdmf_path_, [&](std::ostream& out) {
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
  });
}

}  // namespace foisph::cases
