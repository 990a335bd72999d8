#pragma once
// The scene keys of an ingestion probe: the [[probe]] table.
#include <array>
#include <string>

#include <toml++/toml.h>

#include "cases/schema/parameters.h"

namespace foisph::ingestion {

/// An ingestion probe (issue: fragments and ingestion accounting): a plane
/// that counts the mass crossing it along its normal, split into the core
/// (within splitter_radius of the probe axis through `point`) and the bypass
/// (out to outer_radius), with a sparse OpenVDB grid of crossing mass.
struct ProbeSpec {
  std::string name;
  std::string type = "ingestion";
  std::array<double, 3> point{0, 0, 0};    ///< m, centre of the plane (on the engine axis)
  std::array<double, 3> normal{0, 0, -1};  ///< unit, direction of the flow counted as ingestion
  double splitter_radius = 0.0;            ///< m, core / bypass boundary, > 0
  double outer_radius = 0.0;               ///< m, outer edge of the bypass, >= splitter_radius
  double voxel_size = 5e-3;                ///< m, crossing-mass grid voxel, > 0
};

const schema::ParameterSchema& probe_schema();

/// A [[probe]] named `name`. Throws schema::SceneError.
ProbeSpec read_probe(const toml::table& table, const schema::SceneSource& source, const std::string& name);

}  // namespace foisph::ingestion
