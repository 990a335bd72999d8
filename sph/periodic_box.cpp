#include "sph/periodic_box.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace foisph::sph {

namespace {
constexpr const char* kAxisName[3] = {"x", "y", "z"};
}

PeriodicBox::PeriodicBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::array<bool, 3>& periodic)
    : lo_(lo), hi_(hi), length_(hi - lo), periodic_(periodic) {
  for (int k = 0; k < 3; ++k) {
    if (!periodic_[k]) continue;
    if (!(std::isfinite(lo[k]) && std::isfinite(hi[k]) && hi[k] > lo[k]))
      throw std::invalid_argument(std::string("periodic box: axis ") + kAxisName[k] +
                                  " needs a finite range with hi > lo");
    inverse_length_[k] = 1.0 / length_[k];
  }
}

void PeriodicBox::check_width(double neighbour_radius) const {
  for (int k = 0; k < 3; ++k) {
    if (!periodic_[k] || length_[k] >= 2.0 * neighbour_radius) continue;
    char message[256];
    std::snprintf(message, sizeof message,
                  "periodic box: axis %s is %.6g m wide, less than two neighbour radii (2 x %.6g m = 2 x (2 h_max + "
                  "skin)); widen the box or refine the particles",
                  kAxisName[k], length_[k], neighbour_radius);
    throw std::invalid_argument(message);
  }
}

void wrap_positions(ParticleSet& particles, const PeriodicBox& box) {
  if (!box.any()) return;
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3& x = particles.x[i];
    for (int k = 0; k < 3; ++k) {
      if (!box.periodic(k) || (x[k] >= box.lo()[k] && x[k] < box.hi()[k])) continue;
      x[k] -= box.length()[k] * std::floor((x[k] - box.lo()[k]) / box.length()[k]);
      // Rounding can leave x a hair outside on either side.
      if (x[k] >= box.hi()[k]) x[k] -= box.length()[k];
      if (x[k] < box.lo()[k]) x[k] = box.lo()[k];
    }
  }
}

}  // namespace foisph::sph
