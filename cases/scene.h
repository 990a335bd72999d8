#pragma once
// What a scene file describes, after validation: plain data in SI units.
// The loader (scene_loader.h) fills it from TOML; the simulation reads it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "eos/eos.h"

namespace foisph::cases {

struct RunSettings {
  std::string name;                     ///< run name (default: scene file stem)
  double end_time = 0.0;                ///< s, > 0
  double cfl = 0.3;                     ///< Courant factor, (0, 1) (docs/physics.md §2, Eq. 57)
  std::string integrator = "leapfrog";  ///< "leapfrog" (kick-drift-kick) | "velocity_verlet"
  double first_step_factor = 0.5;       ///< first dt = factor * CFL estimate, (0, 1]
  double max_dt_growth = 1.2;           ///< dt_{n+1} <= growth * dt_n, (1, 2]
  double min_dt_fraction = 1e-4;        ///< abort when dt < fraction * first dt (issue 7 guard)
  double h_factor = 1.2;                ///< h0 = h_factor * pitch, [1, 2]
  double h_min_ratio = 0.2;             ///< h bounded to [h_min_ratio, h_max_ratio] * h0
  double h_max_ratio = 2.0;
  double neighbour_skin = 0.4;   ///< Verlet skin as a fraction of h0 (0, 1]
  double shell_dt_factor = 0.9;  ///< TSSFAC on the shells' stable step (docs/physics.md §2, Eq. 56), (0, 1]
  std::array<double, 3> domain_min{-1e30, -1e30, -1e30};  ///< m; particles outside are removed
  std::array<double, 3> domain_max{1e30, 1e30, 1e30};
};

struct OutputSettings {
  double snapshot_interval = 0.0;                                      ///< s; 0 = only the final state
  std::vector<std::string> fields{"velocity", "density", "pressure"};  ///< extra snapshot fields
  int history_every = 1;                                               ///< write a history.csv row every N steps, >= 1
  double filter_cutoff = 0.0;                                          ///< Hz; 0 = no filtered peak in the summary
  double peak_window = 10e-6;                                          ///< s; window for the averaged peak force
  bool plots = true;                                                   ///< write PNG plots when matplotlib is present
};

struct ArtificialViscosity {
  double a = 1.0;  ///< linear (Monaghan alpha), >= 0 (Eq. 54)
  double b = 2.0;  ///< quadratic (Monaghan beta), >= 0
};

struct MaterialSpec {
  std::string name;
  double density = 0.0;          ///< kg/m^3, reference density rho0, > 0
  double viscosity = 0.0;        ///< Pa s, Newtonian dynamic viscosity (Eq. 38-39), >= 0
  double pressure_cutoff = 0.0;  ///< Pa, tension limit: p >= -pressure_cutoff, >= 0
  double initial_energy = 0.0;   ///< J/kg, specific internal energy at t = 0
  ArtificialViscosity av;
  eos::Eos eos = eos::MieGruneisen{1000.0, 1480.0};
};

/// A particle body filled by a generator on a cubic lattice.
struct BodySpec {
  std::string name;
  std::string material;
  std::string shape;   ///< "cylinder" | "hemi_cylinder" | "sphere" | "box"
  double pitch = 0.0;  ///< m, lattice spacing, > 0
  double mass = 0.0;   ///< kg, total mass (exact after generation), > 0
  /// Dimensions: for cylinders either (diameter, length) or aspect ratio
  /// L/D with the size then following from mass and density; sphere:
  /// diameter (or from mass); box: size xyz.
  double diameter = 0.0;                      ///< m, 0 = from mass, density and aspect ratio
  double length = 0.0;                        ///< m, 0 = from mass, density and aspect ratio
  double aspect_ratio = 2.0;                  ///< L/D for cylinders
  std::array<double, 3> box_size{0, 0, 0};    ///< m
  std::array<double, 3> position{0, 0, 0};    ///< m, position of the leading point (nose) of the body
  std::array<double, 3> direction{0, 0, -1};  ///< unit axis, the way the nose points
  std::array<double, 3> velocity{0, 0, 0};    ///< m/s
};

/// A rigid plane wall (master surface for penalty contact).
struct WallSpec {
  std::string name;
  std::array<double, 3> point{0, 0, 0};   ///< m, a point on the plane
  std::array<double, 3> normal{0, 0, 1};  ///< unit normal, pointing to the side particles come from
  double pressure_disc_radius = 0.0;      ///< m; centre-pressure probe disc radius around `point`, 0 = none
};

/// A contact pair: particle body (slave) against a master part.
struct ContactSpec {
  std::string slave;           ///< body name
  std::string master;          ///< wall or [[shell]] part name
  double penalty_scale = 0.1;  ///< SF in k = SF m / dt^2 (docs/physics.md §7), (0, 1]
  double offset_factor = 0.5;  ///< contact gap = offset_factor * pitch of the slave body, [0, 2]
  double friction = 0.0;       ///< Coulomb coefficient, >= 0
  double damping = 0.25;       ///< fraction of critical damping of the penalty spring, [0, 1]
};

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
  double voxel_size = 0.0;                 ///< m, crossing-mass grid voxel, > 0
};

/// A Lagrangian shell part (docs/physics.md §6) from a generator: a flat plate
/// or a twisted, tapered fan blade. Plain data; cases/shell_stage turns it
/// into a shells::ShellPartSpec.
struct ShellSpec {
  std::string name;
  std::string where;                ///< file:line of the table, for messages
  std::string generator = "plate";  ///< "plate" | "blade"
  double element_size = 0.0;        ///< m, target edge length, > 0
  // plate: origin + a e_length + b e_width, a in [0, length], b in [0, width]
  double length = 0.0, width = 0.0;  ///< m
  std::array<double, 3> origin{0, 0, 0};
  std::array<double, 3> e_length{1, 0, 0}, e_width{0, 1, 0};
  // blade
  double r_root = 0.0, r_tip = 0.0, chord_root = 0.0, chord_tip = 0.0;  ///< m
  double twist_root_deg = 0.0, twist_tip_deg = 0.0;
  /// "manufactured": the twist keys give the mesh as built; "running": they
  /// give the twist when the preloaded blade turns, and the preload finds the
  /// manufactured twist (shells/running_twist.h).
  std::string twist_shape = "manufactured";
  std::array<double, 3> hub_centre{0, 0, 0}, axis{0, 0, 1}, radial{1, 0, 0};
  double omega = 0.0;               ///< rad/s, hub rotation of the blade root (0 = clamped root)
  bool preload = true;              ///< rotating blade: centrifugal preload by dynamic relaxation (docs/physics.md §6)
  double preload_damping = 0.0;     ///< 1/s, mass damping of the relaxation (0: kinetic damping)
  double preload_tolerance = 1e-6;  ///< relaxation stops when kinetic energy / its peak < tolerance
  /// Preload state file (resolved against the scene file's folder; empty:
  /// none): read when it was written for this table, else relaxed and written.
  std::string preload_file;
  std::string table_text;  ///< the [[shell]] table as read (less preload_file): the file's fingerprint
  /// A [[shell]] blade with count = N > 1 becomes N parts at equal angles
  /// about the axis, named <group>_1 .. <group>_N (radial turned by
  /// 2 pi (k - 1) / N); a [[contact]] whose master is the group applies to each.
  std::string group;  ///< the table's name for such a part, else empty
  // section: a metal of the shells' material library with a thickness, or plies
  std::string material;           ///< shells material name (e.g. "Al-6061-T6", "Ti-6Al-4V", "IM7/8551-7")
  double thickness = 0.0;         ///< m, metal section
  int thickness_points = 5;       ///< Gauss-Lobatto points through a metal section
  std::vector<double> layup_deg;  ///< ply angles from the bottom surface; non-empty = laminate
  double ply_thickness = 0.0;     ///< m, per ply
  // blade: metal leading-edge strip (a sheath), elements within the width of the leading edge
  double leading_edge_width = 0.0;  ///< m along the chord (0 = none)
  std::string leading_edge_material = "Ti-6Al-4V";
  double leading_edge_thickness = 0.0;  ///< m
  int leading_edge_thickness_points = 5;
  double leading_edge_strain_limit = 0.0;  ///< erosion surface strain of the strip (0 = off)
  std::string formulation = "reduced_bt";  ///< "reduced_bt" | "full_2x2"
  std::string hourglass = "viscous";       ///< "viscous" | "stiffness"
  double hourglass_coefficient = 0.05;
  std::vector<std::string> clamp;        ///< node sets fixed in all six dofs ("all", "x_min", "root", ...)
  int erosion_failed_layers = 0;         ///< erode when this many layers failed (0 = all)
  double erosion_strain_limit = 0.0;     ///< erode at this surface strain (0 = off)
  double erosion_time_step_ratio = 0.0;  ///< erode when an element's stable step < ratio x its initial one (0 = off)
  double mass_damping = 0.0;             ///< 1/s
};

struct Scene {
  std::string path;  ///< the file it came from
  RunSettings run;
  OutputSettings output;
  std::vector<MaterialSpec> materials;
  std::vector<BodySpec> bodies;
  std::vector<WallSpec> walls;
  std::vector<ContactSpec> contacts;
  std::vector<ShellSpec> shells;
  std::vector<ProbeSpec> probes;
};

}  // namespace foisph::cases
