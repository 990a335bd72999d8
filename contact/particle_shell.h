#pragma once
// Node-to-segment penalty contact of SPH particles (slave) against the
// 4-node quads of a shell part (master), docs/physics.md §7.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "contact/penalty.h"
#include "shells/part_state.h"
#include "shells/shell_model.h"
#include "sph/cell_list.h"
#include "sph/particles.h"

namespace foisph::contact {

using sph::Vec3;

/// Penalty parameters of one particle body against one shell part.
struct ShellContactParams {
  std::uint16_t body = 0;  ///< slave body index
  PenaltyParams penalty;
  double gap = 0.0;  ///< m; particle gap added to half the shell thickness
};

/// What one shell part felt in one evaluation.
struct ShellLoad {
  Vec3 force = Vec3::Zero();          ///< total force on the part's nodes, N
  double normal_force = 0.0;          ///< N, sum of the compressive normal forces (>= 0)
  double max_penetration = 0.0;       ///< m, deepest penetration past the contact surface (offset)
  Vec3 deepest_point = Vec3::Zero();  ///< position of the particle with the deepest penetration
  double power = 0.0;                 ///< W, sum over nodes of contact force . node velocity
  double spring_energy = 0.0;         ///< J, k d^2 / 2 over the contacts (the springs' stored energy)
  double damper_power = 0.0;          ///< W, what the dampers took out (>= 0)
  double friction_power = 0.0;        ///< W, what friction took out (>= 0)
  std::size_t n_contacts = 0;
  /// Particles past the mid-surface of an intact segment, on the side
  /// opposite the one they approached from (leakage in progress).
  std::size_t n_far_side = 0;

  ShellLoad& operator+=(const ShellLoad& o);
};

/// Penalty contact of one particle body against one shell part.
///
/// Contact surface: both faces of the mid-surface, offset by half the
/// thickness plus the particle gap. Where the section changes (a metal
/// leading-edge strip beside the laminate) the offset is interpolated from
/// the nodes' thickness (the mean over the elements at a node): the surface
/// ramps over one element instead of stepping, so a particle sliding across
/// the change is not found suddenly deep inside a thicker element (a step of
/// 5 mm at SF 0.25 gives a particle SF d / dt = 860 m/s in one fan step of
/// 1.46 us). Over a uniform section it is the element's offset exactly.
///
/// The spring k = SF m / dt^2 (docs/physics.md §7; dt_ref for a fixed
/// stiffness, PenaltyParams) acts only in compression along the segment
/// normal. m is the reduced
/// mass of the particle and the segment point, m = m_i m_s / (m_i + m_s),
/// with m_s = 1 / sum_a N_a^2 / m_a the mass a point force at the projection
/// moves (fixed nodes count as infinitely heavy): m = m_i for a soft
/// projectile on a heavy or fixed structure, as docs/physics.md §7 asks, and the
/// pair's oscillation stays at omega dt = sqrt(SF) when a node is light (a
/// node left with part of its mass after erosion). Optional viscous damping
/// c = 2 zeta sqrt(k m) acts on the normal relative velocity (the force never
/// pulls), optional Coulomb friction on the tangential relative velocity,
/// limited to what stops it in one step. Each particle meets at most one
/// segment, the nearest one whose bilinear projection lies inside it; where
/// no projection does, or that face is out of contact, the nearest boundary
/// point of a segment within the offset: free edges (the outline, an eroded
/// hole's rim) are rounded with radius `offset`, pushing along the line
/// from the edge point.
///
/// Side: the face a particle is pushed towards is the side it stood on when
/// it came within reach of the part (offset + reach margin), kept while it
/// stays within reach, so that a particle driven past the mid-surface is
/// pushed back, not through.
///
/// The particle gets f (added to f_ext); the segment's nodes get -N_a(s, t) f
/// at the projection point (bilinear shape functions, Eq. 40-43), so forces
/// and moments about any point balance. Broad phase: a cell list over the
/// centroids of the live segments (eroded elements leave the search),
/// cells at least the segment radius + reach wide.
///
/// Deterministic: the per-particle search runs in parallel into
/// per-particle slots, the node forces and the load are summed serially in
/// particle order. Scratch arrays grow only outside the particle loop.
class ParticleShellContact {
 public:
  explicit ParticleShellContact(const ShellContactParams& params) : params_(params) {}

  /// Adds the contact forces to particles.f_ext and shell.forces(); returns
  /// the load on the shell.
  ShellLoad apply(sph::ParticleSet& particles, shells::ShellModel& shell, double dt);

  const ShellContactParams& params() const { return params_; }
  /// A fixed stiffness takes its k from a step of dt_ref (PenaltyParams).
  void set_reference_dt(double dt_ref) { params_.penalty.reference_dt = dt_ref; }
  /// Nodes held by a boundary condition (1 = fixed in translation): they
  /// count as infinitely heavy in the reduced mass. Empty: none.
  void set_fixed_nodes(std::vector<std::uint8_t> fixed) { fixed_ = std::move(fixed); }
  /// Contact-surface offset from the mid-surface of element e at its
  /// parametric point (s, t): t/2 + gap, t interpolated from the nodes'
  /// thickness (t_e itself where the element's nodes all have it).
  double offset(const shells::ShellModel& shell, int e, double s, double t) const;
  /// The largest offset over the part's sections.
  double max_offset(const shells::ShellModel& shell) const { return 0.5 * shell.max_thickness() + params_.gap; }
  /// Distance from the mid-surface within which a particle's side is held.
  double reach(const shells::ShellModel& shell) const;
  /// Side (+1 along the segment normal, -1 against, 0 not within reach) of
  /// the particle with original id `id` at the last evaluation.
  int side_of(std::uint32_t id) const { return id < side_.size() ? side_[id] : 0; }
  /// Contact force on each node of the shell at the last evaluation, N.
  const std::vector<Vec3>& node_forces() const { return node_force_; }
  std::size_t bytes() const;

  /// What the next step takes from this one (a restart keeps it): the side
  /// each particle is held on and the last node forces (the first half of
  /// the next step's contact work).
  void save_state(const std::string& prefix, shells::NamedArrays& out) const;
  /// Throws std::invalid_argument naming a missing or damaged array.
  void restore_state(const std::string& prefix, const shells::NamedArrays& saved);

 private:
  struct Hit {
    int element = -1;
    double s = 0.0, t = 0.0;    ///< parametric coordinates of the projection
    Vec3 force = Vec3::Zero();  ///< on the particle
    double normal_force = 0.0, penetration = 0.0;
    double spring_energy = 0.0, damper_power = 0.0, friction_power = 0.0;
    bool far_side = false;
  };

  ShellContactParams params_;
  std::vector<Vec3> centroid_;
  std::vector<int> segment_element_;
  sph::CellList cells_;
  std::vector<std::int8_t> side_;       ///< by particle id
  std::vector<Hit> hits_;               ///< by particle slot
  std::vector<std::uint8_t> fixed_;     ///< by node
  std::vector<Vec3> node_force_;        ///< by node, last evaluation
  std::vector<double> node_thickness_;  ///< by node: mean thickness of its elements
  /// Elements whose nodes differ in thickness (else the offset is the element's).
  std::vector<std::uint8_t> graded_;
  void set_node_thickness(const shells::ShellModel& shell);
};

/// Projection of point p onto the bilinear quad x[0..3] (Gauss-Newton on the
/// parametric coordinates, from the centre). Returns the point X(s, t), the
/// unit normal (dX/ds x dX/dt, normalised) and the coordinates.
struct QuadProjection {
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ();
  double s = 0.0, t = 0.0;
};
QuadProjection project_on_quad(const Vec3& p, const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3);

/// Bilinear shape functions N_a = (1 +- s)(1 +- t)/4, nodes in the order
/// (-1,-1), (1,-1), (1,1), (-1,1) (docs/physics.md §6, Eq. 40-43).
inline std::array<double, 4> quad_shape_functions(double s, double t) {
  return {0.25 * (1 - s) * (1 - t), 0.25 * (1 + s) * (1 - t), 0.25 * (1 + s) * (1 + t), 0.25 * (1 - s) * (1 + t)};
}

}  // namespace foisph::contact
