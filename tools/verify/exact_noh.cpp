#include "tools/verify/exact_noh.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace foisph::verify {

ExactNoh::ExactNoh(double gamma, double rho0, double u0, Symmetry symmetry)
    : gamma_(gamma), rho0_(rho0), u0_(u0), symmetry_(symmetry) {
  if (!(gamma > 1.0) || !std::isfinite(gamma))
    throw std::invalid_argument("Noh: gamma must be > 1, got " + std::to_string(gamma));
  if (!(rho0 > 0.0) || !std::isfinite(rho0))
    throw std::invalid_argument("Noh: rho0 must be > 0, got " + std::to_string(rho0));
  if (!(u0 < 0.0) || !std::isfinite(u0))
    throw std::invalid_argument("Noh: u0 must be < 0 (flow towards the origin), got " + std::to_string(u0));
}

double ExactNoh::shock_speed() const { return 0.5 * (gamma_ - 1.0) * std::abs(u0_); }

FlowState ExactNoh::post_shock() const {
  const double rho = rho0_ * std::pow((gamma_ + 1.0) / (gamma_ - 1.0), dimension(symmetry_));
  const double e = 0.5 * u0_ * u0_;
  return {rho, 0.0, (gamma_ - 1.0) * rho * e, e};
}

FlowState ExactNoh::at(double r, double t) const {
  if (t > 0.0 && r < shock_radius(t)) return post_shock();
  const double compression = r > 0.0 ? std::pow(1.0 + std::abs(u0_) * t / r, dimension(symmetry_) - 1) : 1.0;
  return {rho0_ * compression, u0_, 0.0, 0.0};
}

}  // namespace foisph::verify
