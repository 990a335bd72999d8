#pragma once
// One Lagrangian shell part: nodes (x, v, f, m and rotational DOFs),
// 4-node quads with per-element, per-point state, an explicit
// kick-drift-kick step, the one the coupled velocity-Verlet step uses.
//
// One coupled step (dt from min(sph, shells.stable_time_step() * TSSFAC)):
//   shells.kick(dt / 2);            // v += dt/2 f/m, boundary conditions
//   shells.drift(dt);               // x += dt v, time += dt
//   shells.compute_forces(dt);      // f = -f_int(strain increment of this step) - f_hourglass
//   contact adds to shells.forces() / shells.moments()
//   shells.kick(dt / 2);
// Call compute_forces(0.0) once before the first step.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "shells/elastic_point.h"
#include "shells/materials.h"
#include "shells/ply_batch.h"
#include "shells/point_laws.h"
#include "shells/shell_part_spec.h"

namespace foisph::shells {

struct ShellEnergies {
  double internal = 0.0;         ///< strain energy of live elements (incl. plastic work)
  double kinetic = 0.0;          ///< translational + rotational, live nodes
  double hourglass = 0.0;        ///< work of the hourglass forces
  double eroded_internal = 0.0;  ///< internal energy of eroded elements
  double eroded_kinetic = 0.0;   ///< kinetic energy of the mass removed with them
  double eroded() const { return eroded_internal + eroded_kinetic; }
};

/// Failure modes of one ply (or isotropic point) of an eroded element.
struct LayerFailure {
  int layer = 0;
  std::uint8_t modes = 0;  ///< FailureBits, OR over in-plane points
};

struct ErosionEvent {
  double time = 0.0;
  int element = 0;
  std::string reason;  ///< e.g. "4/4 plies failed: 0[FT] 1[MT] 2[MT] 3[FT]"
  std::vector<LayerFailure> layers;
};

/// Text of the mode bits: "FT", "FC", "MT", "MC", "F" (isotropic point).
std::string mode_names(std::uint8_t modes);

class ShellModel {
 public:
  ShellModel() = default;

  // ---- the step ----------------------------------------------------------
  /// Zero f, then add -f_int from stresses updated with this step's strain
  /// increment (velocities at the half step, geometry at the new positions)
  /// and the hourglass forces; erode elements that failed.
  void compute_forces(double dt);
  /// v += dt_half (f/m - alpha v), omega likewise; then boundary conditions.
  void kick(double dt_half);
  /// x += dt v (rotating-hub nodes exactly on their circle); time += dt.
  void drift(double dt);
  /// Eq. 55: min over live elements of L_e / c, L_e = area / longest edge,
  /// c = sqrt(E / (rho (1 - nu^2))); no safety factor.
  double stable_time_step() const;
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }

  // ---- nodes (contact adds to forces()/moments() after compute_forces) -----
  int n_nodes() const { return static_cast<int>(x_.size()); }
  std::span<Eigen::Vector3d> positions() { return x_; }
  std::span<const Eigen::Vector3d> positions() const { return x_; }
  std::span<Eigen::Vector3d> velocities() { return v_; }
  std::span<const Eigen::Vector3d> velocities() const { return v_; }
  std::span<Eigen::Vector3d> forces() { return f_; }
  std::span<const Eigen::Vector3d> forces() const { return f_; }
  std::span<Eigen::Vector3d> angular_velocities() { return w_; }
  std::span<const Eigen::Vector3d> angular_velocities() const { return w_; }
  std::span<Eigen::Vector3d> moments() { return mom_; }
  std::span<const Eigen::Vector3d> moments() const { return mom_; }
  std::span<const double> masses() const { return m_; }
  std::span<const double> rotational_inertias() const { return inertia_; }
  /// False once all elements around a node have eroded.
  bool node_active(int i) const { return node_active_[i] != 0; }
  const std::vector<int>& node_set(const std::string& name) const;
  const std::map<std::string, std::vector<int>>& node_sets() const { return node_sets_; }
  int nearest_node(const Eigen::Vector3d& p) const;

  // ---- elements ------------------------------------------------------------
  int n_elements() const { return static_cast<int>(conn_.size()); }
  std::span<const std::array<int, 4>> connectivity() const { return conn_; }
  bool element_active(int e) const { return elem_active_[e] != 0; }
  /// A part has one section, or two on a blade with a leading-edge strip;
  /// element_section(e) indexes them (0: the part's own section).
  int n_sections() const { return static_cast<int>(sections_.size()); }
  int element_section(int e) const { return elem_section_[e]; }
  double thickness(int section = 0) const { return sections_[section].thickness; }
  double element_thickness(int e) const { return sections_[elem_section_[e]].thickness; }
  double max_thickness() const;
  bool is_laminate(int section = 0) const { return sections_[section].laminate; }
  /// Plies or isotropic thickness points of a section; n_layers() is the
  /// largest over the sections, the stride of point_states().
  int n_layers(int section) const { return static_cast<int>(sections_[section].layers.size()); }
  int n_layers() const { return n_z_; }
  int n_inplane_points() const { return n_gp_; }
  /// Characteristic length of Eq. 55: area / longest edge, m.
  double element_length(int e) const;
  /// Element unit normal (e3 of its co-rotational frame) and area.
  Eigen::Vector3d element_normal(int e) const;
  double element_area(int e) const;
  /// Stress averaged over in-plane and thickness points, global frame (Pa).
  Eigen::Matrix3d element_stress_global(int e) const;
  /// Largest in-plane von Mises stress over the element's points.
  double element_von_mises(int e) const;
  /// Largest effective plastic strain over the element's points.
  double element_plastic_strain(int e) const;
  /// Fraction of the element's (layer, in-plane point) pairs failed in `mode`.
  double element_damage(int e, FailureBits mode) const;
  /// Modes failed in one layer (OR over in-plane points).
  std::uint8_t layer_failure(int e, int layer) const;
  /// Ply-frame (plies) or element-frame (metal) stress of one layer,
  /// averaged over in-plane points: s11/xx, s22/yy, s12/xy, s23/yz, s13/xz.
  std::array<double, 5> layer_stress(int e, int layer) const;
  /// The lowest-numbered element with a failed point (any mode), -1 if none.
  int first_failed_element() const;
  /// Effective strain at the more strained surface (used by the strain limit).
  double element_surface_strain(int e) const;
  /// Raw point state, index (e * n_inplane_points() + gp) * n_layers() + layer.
  std::span<const PointState> point_states() const { return points_; }

  // ---- bookkeeping ---------------------------------------------------------
  ShellEnergies energies() const;
  double eroded_mass() const { return eroded_mass_; }
  double total_mass() const;
  const std::vector<ErosionEvent>& erosion_log() const { return erosion_log_; }

  // ---- state setters used by preload and initial conditions ---------------
  /// v = Omega x (x - axis_point), omega = Omega for every node.
  void set_rigid_rotation_velocity(const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis, double omega);
  /// Restart the hub rotation from the current positions at the current time.
  void reset_rotation_reference();
  /// Treat the rotating-hub nodes as fixed (the rotating frame of a preload).
  void hold_rotating_nodes(bool hold) { hold_rotating_ = hold; }
  const std::optional<RigidRotationBoundary>& rotation() const { return rotation_; }
  void set_mass_damping(double alpha) { alpha_ = alpha; }
  /// Loops over fewer elements (nodes) than this run on one thread: for
  /// small parts the OpenMP fork costs more than the work. Results do not
  /// depend on it (per-element forces, gathered per node in a fixed order).
  void set_parallel_min_items(int n) { parallel_min_ = n; }
  /// Laminate points whose plies are intact and cannot fail in a step take
  /// the elastic fast path (shells/elastic_point.h; on by default). Off, or
  /// on, the results are the same up to rounding; the switch is for checking
  /// that and for timing it.
  void set_elastic_fast_path(bool on);
  /// Element kinematics four elements at a time (default) or one at a
  /// time; both give the same forces (tests/shells/test_element_batches.cpp).
  void set_element_batches(bool on) { element_batches_ = on; }
  /// In-plane points on the fast path for the next step.
  int n_elastic_points() const;
  /// Memory of the fast path's point state.
  std::size_t elastic_state_bytes() const { return elastic_.size() * sizeof(ElasticPoint); }
  double mass_damping() const { return alpha_; }

 private:
  friend ShellModel build_shell_model(const ShellPartSpec&, const MaterialLibrary&);
  friend struct PreloadAccess;
  friend struct PartStateAccess;  // restart (shells/part_state.h)

  struct Layer {
    double z = 0.0, w = 0.0;  ///< position from mid-surface and weight (m)
    double c = 1.0, s = 0.0;  ///< cos, sin of the ply angle
    int ply_material = -1;    ///< index into ply_laws_ (laminates)
  };
  struct LaminateLaw {};
  using MetalLaw = std::variant<ElasticLinearHardening, JohnsonCook>;
  /// Through-thickness description shared by the elements of one section.
  struct Section {
    bool laminate = false;
    std::vector<Layer> layers;  ///< bottom to top
    MetalLaw metal = ElasticLinearHardening{};
    double thickness = 0.0, areal_density = 0.0;
    double E_wave = 0.0, nu_wave = 0.0;   ///< wave speed of Eq. 55: sqrt(E / (rho (1 - nu^2)))
    double E_hg = 0.0, E_hg_twist = 0.0;  ///< hourglass moduli (membrane, twist-like modes)
    double strain_limit = 0.0;            ///< erosion at this surface strain (0: off)
    std::vector<int> elements;            ///< elements of this section, ascending
    PlyBatch batch;                       ///< the plies as arrays, for the vector pass (laminates)
    ElasticSection elastic;               ///< the intact section's stiffness, for the elastic fast path
  };

  static Section make_section(const SectionSpec& spec, const MaterialLibrary& lib, std::vector<PlyLaw>& plies);
  /// Forces of the elements elements[0 .. n), n = 1 (T = double) or 4
  /// (T = kinematics::Lanes4, one element per lane).
  template <class Law, bool kFull, class T>
  void element_forces(const int* elements, double dt, const Law& law, const Section& S);
  /// Resultants of in-plane point q of element e for its strain increments
  /// (membrane em, curvature kc, transverse shear gs); returns the work per
  /// unit area, ORs the point's failure flags into `flags`.
  template <class Law>
  double point_resultants(const Law& law, const Section& S, int e, int q, double dt, const double em[3],
                          const double kc[3], const double gs[2], double Nr[3], double Mr[3], double Q[2],
                          std::uint8_t& flags);
  template <class Law>
  [[gnu::always_inline]] inline double update_layer(const Law& law, const Layer& L, PointState& st, const double de[5],
                                                    double dt, double s_out[5]) const;
  void gather_forces();
  /// elem_flags_ from the point states (after they were set from outside the element loop).
  void refresh_element_flags();
  /// Stores every fast-path point's accumulated strain into its plies.
  void store_elastic_points();
  /// Current stress of ply or layer k at in-plane point q of element e
  /// (the stored stress plus a fast-path point's accumulated strain).
  void layer_stress_now(int e, int q, int k, double s[5]) const;
  void erode_flagged();
  void apply_boundary_conditions(double dt_half);
  bool should_erode(int e, std::string* reason, std::vector<LayerFailure>* layers) const;

  // nodes
  std::vector<Eigen::Vector3d> x_, v_, f_, w_, mom_, x_ref_;
  std::vector<double> m_, inertia_;
  std::vector<std::uint8_t> node_active_, fixed_mask_, rotating_;
  std::vector<int> prescribed_;  ///< index into prescribed_bc_, -1 none
  std::vector<PrescribedVelocityBoundary> prescribed_bc_;
  std::optional<RigidRotationBoundary> rotation_;
  double rotation_t0_ = 0.0;
  bool hold_rotating_ = false;
  std::vector<int> node_elem_offset_, node_elem_slot_;  ///< CSR: e * 4 + local node
  std::map<std::string, std::vector<int>> node_sets_;

  // elements
  std::vector<std::array<int, 4>> conn_;
  std::vector<std::uint8_t> elem_active_, erode_flag_;
  std::vector<PointState> points_;
  /// OR of the failure flags of each element's points, kept by the element
  /// loop: the erosion check and the first-failure record read one byte per
  /// element instead of every point.
  std::vector<std::uint8_t> elem_flags_;
  /// Fast-path state per in-plane point, index e * n_gp_ + q; empty when
  /// no section can use it or the fast path is off.
  std::vector<ElasticPoint> elastic_;
  std::vector<std::array<double, 5>> hg_;      ///< stiffness hourglass resultants (local)
  std::vector<std::array<double, 6>> strain_;  ///< membrane strain, curvature (local)
  std::vector<double> e_int_, e_hg_, de_int_, de_hg_, elem_mass_, elem_inertia_;
  std::vector<double> length0_;                     ///< initial characteristic length area / longest edge (Eq. 55)
  std::vector<std::array<Eigen::Vector3d, 8>> fe_;  ///< 4 forces then 4 moments, global
  std::vector<int> live_scratch_;                   ///< a section's live elements, refilled each step
  bool element_batches_ = true;                     ///< four elements per instruction (else one at a time)

  // section and formulation
  ElementFormulation formulation_ = ElementFormulation::reduced_bt;
  HourglassControl hourglass_ = HourglassControl::viscous;
  double hg_coef_ = 0.1;
  std::vector<Section> sections_;
  std::vector<int> elem_section_;
  std::vector<PlyLaw> ply_laws_;  ///< ply materials of all laminate sections, with their stiffness per state
  int n_z_ = 1, n_gp_ = 1;        ///< point stride: largest layer count, in-plane points
  ErosionSpec erosion_;
  double alpha_ = 0.0;
  int parallel_min_ = 1024;

  double time_ = 0.0;
  double e_int_eroded_ = 0.0, e_kin_eroded_ = 0.0, e_hg_total_ = 0.0, eroded_mass_ = 0.0;
  std::vector<ErosionEvent> erosion_log_;
  std::string name_;
};

/// Validate the spec (see validate()), generate the mesh and build the part.
ShellModel build_shell_model(const ShellPartSpec& spec, const MaterialLibrary& materials);

}  // namespace foisph::shells
