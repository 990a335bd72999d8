#include "sph/time_step.h"

#include <algorithm>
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
    const double mu = viscosity[P.material[i]];
    if (mu > 0.0) dt_i = std::min(dt_i, 0.125 * P.rho[i] * P.h[i] * P.h[i] / mu);
    dt = std::min(dt, dt_i);
  }
  return dt;
}

}  // namespace foisph::sph
