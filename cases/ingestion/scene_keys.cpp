#include "cases/ingestion/scene_keys.h"

namespace foisph::ingestion {

using schema::Range;
using D = schema::Dimension;

const schema::ParameterSchema& probe_schema() {
  static const schema::ParameterSchema s = [] {
    const ProbeSpec d;
    schema::ParameterSchema p("[[probe]]");
    p.required_string("name", {}, "probe name (summary keys and file names)")
        .string("type", d.type, {"ingestion"}, "what the probe measures")
        .vector3("point", D::length, d.point, "centre of the probe plane, on the engine axis")
        .vector3("normal", D::dimensionless, d.normal, "direction of the flow counted as ingestion (normalised)")
        .required_real("splitter_radius", D::length, Range::open(0, 1e3), "core / bypass boundary radius")
        .required_real("outer_radius", D::length, Range::open(0, 1e3), "outer edge of the bypass")
        .real("voxel_size", D::length, d.voxel_size, Range::open(0, 1), "voxel of the crossing-mass grid");
    return p;
  }();
  return s;
}

ProbeSpec read_probe(const toml::table& t, const schema::SceneSource& src, const std::string& name) {
  const schema::ParameterReader r = schema::element_reader(t, probe_schema(), src, "probe", name);
  r.check_keys();
  ProbeSpec p;
  p.name = r.string("name");
  schema::check_name(r, "name", p.name);
  p.type = r.string("type");
  p.point = r.vector3("point");
  p.normal = schema::unit_vector(r, "normal");
  p.splitter_radius = r.real("splitter_radius");
  p.outer_radius = r.real("outer_radius");
  p.voxel_size = r.real("voxel_size");
  if (p.outer_radius < p.splitter_radius)
    r.fail_at("outer_radius", "probe." + name + ".outer_radius = " + schema::format_number(p.outer_radius) +
                                  " m: must be >= splitter_radius (" + schema::format_number(p.splitter_radius) +
                                  " m)");
  return p;
}

}  // namespace foisph::ingestion
