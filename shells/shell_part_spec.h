#pragma once
// Plain description of one shell part, filled by the scene loader (cases/)
// or a test, and turned into a ShellModel by build_shell_model(). All SI.
#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "shells/materials.h"

namespace foisph::shells {

/// Flat rectangle: nodes origin + a e_length + b e_width, a in [0, length],
/// b in [0, width]. Element edge 1->2 (and ply angle 0) lies along e_length.
/// Node sets: "all", "x_min", "x_max" (ends of the length), "y_min", "y_max".
struct RectangularPlate {
  double length = 0.0, width = 0.0;  ///< m
  double element_size = 0.0;         ///< target edge length, m
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_length = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e_width = Eigen::Vector3d::UnitY();
};

/// The twist of a fan blade set by its design inflow instead of by two end
/// values. At radius r the air meets the turning blade at the relative
/// angle beta(r) = atan(Omega r / V_axial) from the axis; a fan blade's
/// chord lies along that inflow, turned towards the axis by the design
/// incidence (the flow meets the pressure face at that angle):
///   phi(r) = -sign(Omega) (atan(|Omega| r / V_axial) - incidence).
/// (docs/fan, "Blade setting"; the sign follows the chord direction of
/// FanBlade: a blade turning about +e_axis has its leading edge ahead.)
struct InflowTwistRule {
  double axial_speed = 0.0;    ///< m/s, design axial inflow at the fan face
  double omega = 0.0;          ///< rad/s, the design rotor speed (the blade's own omega)
  double incidence_deg = 0.0;  ///< degrees
};

/// Twisted, tapered strip between r_root and r_tip along e_radial from the
/// hub centre. At radius r the chord c(r) varies linearly, the twist phi(r)
/// linearly or by the inflow rule;
/// the chord direction is cos(phi) e_axis + sin(phi) (e_axis x e_radial).
/// Element edge 1->2 (ply angle 0) lies along the chord, so 90 deg = radial.
/// Node sets: "all", "root", "tip", "leading_edge", "trailing_edge".
struct FanBlade {
  double r_root = 0.0, r_tip = 0.0;          ///< m
  double chord_root = 0.0, chord_tip = 0.0;  ///< m
  double twist_root_deg = 0.0, twist_tip_deg = 0.0;
  /// Added to the linear twist, one value per spanwise node row from root to
  /// tip (empty: none): the manufactured shape of a blade whose twist is
  /// given turning (shells/running_twist.h).
  std::vector<double> twist_correction_deg{};
  double element_size = 0.0;  ///< m
  Eigen::Vector3d hub_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_axis = Eigen::Vector3d::UnitZ();    ///< rotation axis
  Eigen::Vector3d e_radial = Eigen::Vector3d::UnitX();  ///< blade stacking line
  /// Set: the twist follows this rule and twist_root/twist_tip are unused.
  std::optional<InflowTwistRule> inflow_twist{};
};

/// A surface mesh read from a file (shells/gmsh/msh_file.h), nodes in m,
/// quads only (the reader splits a triangle into three).
/// Node sets: "all" and one per named physical group of the file.
struct MeshedSurface {
  std::string file;  ///< where it was read from, for messages
  std::vector<Eigen::Vector3d> x;
  std::vector<std::array<int, 4>> conn;  ///< counter-clockwise about the normal
  std::map<std::string, std::vector<int>> node_sets;
  /// The elements (indices into conn) of each named physical surface group.
  std::map<std::string, std::vector<int>> element_sets;
};

/// The names of a read mesh's node sets, comma separated (for messages).
std::string node_set_names(const MeshedSurface& mesh);

using Geometry = std::variant<RectangularPlate, FanBlade, MeshedSurface>;

enum class ElementFormulation { reduced_bt, full_2x2 };
enum class HourglassControl { viscous, stiffness };

/// reduced_bt: Belytschko-Tsay, one in-plane point, hourglass control of the
/// given kind (viscous for impact, stiffness for slow loading);
/// full_2x2: 2x2 Gauss with assumed (MITC4) transverse shear, no hourglass.
struct FormulationSpec {
  ElementFormulation kind = ElementFormulation::reduced_bt;
  HourglassControl hourglass = HourglassControl::viscous;
  /// viscous: fraction of critical damping of each one-element hourglass mode;
  /// stiffness: fraction of the mode stiffness. Allowed (0, 0.5].
  double hourglass_coefficient = 0.05;
};

/// One ply: angle from element edge 1->2 about the element normal.
struct PlySpec {
  double angle_deg = 0.0;
  double thickness_m = 0.0;
  std::string material;  ///< an OrthotropicPly in the material library
};
/// Lay-up from the bottom (-z) to the top (+z) surface; one point per ply.
struct LayupSection {
  std::vector<PlySpec> plies;
};
/// Homogeneous metal section with n_points Gauss-Lobatto points (2..9).
struct IsotropicSection {
  double thickness_m = 0.0;
  std::string material;  ///< an ElasticLinearHardening or JohnsonCook
  int n_points = 5;
};
using SectionSpec = std::variant<IsotropicSection, LayupSection>;

/// Nodes of a boundary condition: a generator node set by name, and/or the
/// nodes inside an axis-aligned box, and/or explicit node ids (union).
struct NodeSelection {
  std::string set;
  std::optional<std::array<Eigen::Vector3d, 2>> box;  ///< {min corner, max corner}
  std::vector<int> ids;
};

/// Fixed degrees of freedom: x, y, z translations then rotations (global axes).
struct FixedBoundary {
  NodeSelection nodes;
  std::array<bool, 6> dofs = {true, true, true, true, true, true};
};

/// Prescribed velocity v(t) = velocity * ramp(t), ramp a half-cosine from
/// 0 to 1 over ramp_time (0: constant); rotations held at 0 if fix_rotations.
struct PrescribedVelocityBoundary {
  NodeSelection nodes;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double ramp_time = 0.0;
  bool fix_rotations = true;
};

/// Nodes carried by a rigid hub turning at omega (rad/s) about the axis
/// through axis_point along axis: x(t) = R(omega t) x(0), v = Omega x r.
struct RigidRotationBoundary {
  NodeSelection nodes;
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double omega = 0.0;
};

/// Element erosion: when failed_layers plies (or isotropic points) have
/// failed (0: all of them), when the effective strain at a surface exceeds
/// strain_limit (0: off), or when the element's stable step (Eq. 55) has
/// fallen below time_step_ratio of its initial value (0: off) - a crushed
/// element that would otherwise set the step of the whole run (the
/// time-step erosion of commercial explicit codes).
struct ErosionSpec {
  int failed_layers = 0;
  double strain_limit = 0.0;
  double time_step_ratio = 0.0;
};

/// A blade's strip along its leading edge with a section of its own (a
/// metal sheath on a composite blade): on a generated blade the elements
/// whose centre lies within `width` of the leading edge, measured along the
/// chord; on a part read from a mesh the elements of its physical surface
/// group `element_group`. Its elements erode by their own rules (failed
/// points of the metal, its own surface strain limit) and by the part's
/// time-step ratio.
struct LeadingEdgeStrip {
  double width = 0.0;  ///< m along the chord (a generated blade)
  SectionSpec section = IsotropicSection{};
  double strain_limit = 0.0;       ///< erosion surface strain of the strip (0: off)
  std::string element_group = {};  ///< physical surface group of the mesh (a meshed part)
};

struct ShellPartSpec {
  std::string name = "shell";
  Geometry geometry = RectangularPlate{};
  FormulationSpec formulation;
  SectionSpec section = IsotropicSection{};
  std::optional<LeadingEdgeStrip> leading_edge;  ///< fan blades only
  std::vector<FixedBoundary> fixed;
  std::vector<PrescribedVelocityBoundary> prescribed;
  std::optional<RigidRotationBoundary> rotation;
  ErosionSpec erosion;
  double mass_damping = 0.0;      ///< alpha of a -alpha m v damping force, 1/s (>= 0)
  bool elastic_fast_path = true;  ///< laminates: the elastic fast path (shells/elastic_point.h)
};

/// The frame of a part turning on a hub: its centre and axis, the part's
/// own radial direction (the turning frame's first axis, for the records
/// in that frame) and its largest radius. A generated blade gives its
/// stacking line and tip radius; a meshed part the direction from the axis
/// to its nodes' centroid and its farthest node.
struct RotorFrame {
  Eigen::Vector3d hub_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();    ///< unit
  Eigen::Vector3d radial = Eigen::Vector3d::UnitX();  ///< unit, perpendicular to axis
  double omega = 0.0;                                 ///< rad/s
  double r_tip = 0.0;                                 ///< m
};
/// The frame of a part with a turning hub (rotation with omega != 0), else none.
std::optional<RotorFrame> rotor_frame(const ShellPartSpec& spec);

/// Check a spec against the library: throws std::invalid_argument naming
/// the field, its value and the allowed range (the scene loader prefixes
/// file and line).
void validate(const ShellPartSpec& spec, const MaterialLibrary& materials);

}  // namespace foisph::shells
