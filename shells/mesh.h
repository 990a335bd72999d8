#pragma once
// Structured quad meshes for the shell part generators.
#include <Eigen/Core>
#include <array>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "shells/shell_part_spec.h"

namespace foisph::shells {

struct QuadMesh {
  std::vector<Eigen::Vector3d> x;
  std::vector<std::array<int, 4>> conn;  ///< counter-clockwise about the normal
  std::map<std::string, std::vector<int>> node_sets;
  /// Elements of each named group (a read mesh's physical surface groups;
  /// written to a .msh as such).
  std::map<std::string, std::vector<int>> element_sets;
  /// Grid parameters (u along direction 1, v along 2, each in [0, 1]) of
  /// each element's centre; on a blade u runs from the leading edge. Empty
  /// for a mesh read from a file.
  std::vector<std::array<double, 2>> element_uv;
};

/// Rectangular plate or fan blade at the requested element size (the count
/// along each side is rounded up, so elements are at most element_size), or
/// the nodes and elements of a mesh read from a file.
QuadMesh generate_mesh(const Geometry& geometry);

/// The elements of `mesh` (generate_mesh of the part's geometry) in the
/// part's leading-edge strip, ascending: on a generated blade those whose
/// centre lies within the strip's width of the leading edge along the
/// chord, on a meshed part those of its physical surface group. Empty
/// without a strip.
std::vector<int> leading_edge_elements(const ShellPartSpec& spec, const QuadMesh& mesh);

/// Node rows of a blade mesh: chordwise divisions (nodes per row - 1) and
/// spanwise divisions (rows - 1); node (i, j) is j * (n_chord + 1) + i,
/// i = 0 on the leading edge, j = 0 at the root.
struct BladeGrid {
  int n_chord = 0, n_span = 0;
};
BladeGrid blade_grid(const FanBlade& blade);

/// The twist the blade asks for (degrees) at the span fraction v in [0, 1]
/// from the root: linear twist_root -> twist_tip, or the inflow rule
/// (without twist_correction_deg).
double blade_design_twist_deg(const FanBlade& blade, double v);

/// blade_design_twist_deg at each spanwise node row, root to tip.
std::vector<double> blade_design_twist_deg(const FanBlade& blade);

/// Twist (degrees, as FanBlade::twist_*_deg) of each spanwise node row of a
/// blade with nodes at `x`: the angle from the axis of the line from the
/// leading-edge node to the trailing-edge node, in the plane normal to the
/// row's own radial direction.
std::vector<double> blade_row_twist_deg(const FanBlade& blade, std::span<const Eigen::Vector3d> x);

}  // namespace foisph::shells
