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
};

/// Rectangular plate or fan blade at the requested element size (the count
/// along each side is rounded up, so elements are at most element_size).
QuadMesh generate_mesh(const Geometry& geometry);

}  // namespace foisph::shells
