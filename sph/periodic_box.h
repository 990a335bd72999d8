#pragma once
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "sph/particles.h"

namespace foisph::sph {

/// The domain box [lo, hi) and which of its axes are periodic: a particle
/// leaving through a periodic face comes back through the opposite one, and
/// pairs interact across it through their nearest image. Separations are
/// taken by minimum image, which is exact as long as the box is at least two
/// neighbour radii wide on every periodic axis (only one image of a particle
/// can then lie within the radius); the neighbour list checks that.
/// Default-constructed: no periodic axis, and every operation is the
/// identity.
class PeriodicBox {
 public:
  PeriodicBox() = default;

  /// Throws std::invalid_argument unless hi > lo (finite) on every periodic
  /// axis.
  PeriodicBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::array<bool, 3>& periodic);

  bool any() const { return periodic_[0] || periodic_[1] || periodic_[2]; }
  bool periodic(int axis) const { return periodic_[axis]; }
  const Eigen::Vector3d& lo() const { return lo_; }
  const Eigen::Vector3d& hi() const { return hi_; }
  const Eigen::Vector3d& length() const { return length_; }

  /// The separation d (x_i - x_j, or a displacement) reduced to its nearest
  /// image on the periodic axes; unchanged on the others.
  Eigen::Vector3d minimum_image(Eigen::Vector3d d) const {
    for (int k = 0; k < 3; ++k)
      if (periodic_[k]) d[k] -= length_[k] * std::round(d[k] * inverse_length_[k]);
    return d;
  }

  /// Throws std::invalid_argument when a periodic axis is narrower than two
  /// neighbour radii (minimum image would then miss or double pairs).
  void check_width(double neighbour_radius) const;

 private:
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero(), hi_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d length_ = Eigen::Vector3d::Zero(), inverse_length_ = Eigen::Vector3d::Zero();
  std::array<bool, 3> periodic_{false, false, false};
};

/// Brings every particle that has left the box through a periodic face
/// back into [lo, hi) on that axis; particles inside are not touched (their
/// coordinates stay bit-identical). Call it after every drift (each update
/// of x), before the neighbour list's needs_rebuild and the rates; the
/// rates themselves take minimum-image separations, so a particle a little
/// outside between two wraps is still paired correctly.
void wrap_positions(ParticleSet& particles, const PeriodicBox& box);

}  // namespace foisph::sph
