#pragma once
// Structured quad meshes for the shell part generators.
#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "shells/shell_part_spec.h"

namespace foisph::shells {

struct QuadMesh {
  std::vector<Eigen::Vector3d> x;
  std::vector<std::array<int, 4>> conn;  ///< counter-clockwise about the normal
  std::map<std::string, std::vector<int>> node_sets;
  /// Grid parameters (u along direction 1, v along 2, each in [0, 1]) of
  /// each element's centre; on a blade u runs from the leading edge.
  std::vector<std::array<double, 2>> element_uv;
};

/// Rectangular plate or fan blade at the requested element size (the count
/// along each side is rounded up, so elements are at most element_size).
QuadMesh generate_mesh(const Geometry& geometry);

}  // namespace foisph::shells
