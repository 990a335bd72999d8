#include "sph/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foisph::sph {

double cfl_time_step(const ParticleSet& P, const std::vector<Material>& materials, double cfl) {
  std::vector<double> viscosity;
  for (const Material& m : materials) viscosity.push_back(m.viscosity);
  double dt = std::numeric_limits<double>::infinity();
  const std::size_t n = P.size();
#pragma omp parallel for reduction(min : dt) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double dt_i = cfl * P.h[i] / (P.c[i] + P.v[i].norm());
    // Force criterion (Monaghan 1992): a particle must not move more than
    // a fraction of h under its acceleration in one step.
    const double accel = P.m[i] > 0.0 ? (P.a[i] + P.f_ext[i] / P.m[i]).norm() : P.a[i].norm();
    if (accel > 0.0) dt_i = std::min(dt_i, 0.25 * std::sqrt(P.h[i] / accel));
    const double mu = viscosity[P.material[i]];
    if (mu > 0.0) dt_i = std::min(dt_i, 0.125 * P.rho[i] * P.h[i] * P.h[i] / mu);
    dt = std::min(dt, dt_i);
  }
  return dt;
}

}  // namespace foisph::sph
