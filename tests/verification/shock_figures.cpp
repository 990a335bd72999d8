#include "shock_figures.h"

#include <omp.h>

#include <cmath>

#include "cases/scene_loader.h"
#include "tools/verify/exact_noh.h"

namespace foisph::shock_tests {

std::unique_ptr<cases::Simulation> run_scene(const std::string& file, const std::vector<std::string>& overrides) {
  omp_set_num_threads(2);
  auto sim = std::make_unique<cases::Simulation>(
      cases::load_scene(std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/verification/" + file, overrides));
  sim->run();
  return sim;
}

Means means(const sph::ParticleSet& P, double a, double b) {
  Means m;
  double mass = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.x[i].x() >= a && P.x[i].x() < b) {
      m.p += P.m[i] * P.p[i];
      m.u += P.m[i] * P.v[i].x();
      m.rho += P.m[i] * P.rho[i];
      mass += P.m[i];
      ++m.n;
    }
  if (mass > 0.0) m.p /= mass, m.u /= mass, m.rho /= mass;
  return m;
}

std::vector<ProfileBin> radial_profile(const sph::ParticleSet& P, double r_max, std::size_t n) {
  std::vector<verify::ProfileSample> samples;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double r = P.x[i].norm();
    samples.push_back({r, P.m[i], P.rho[i], r > 0.0 ? P.v[i].dot(P.x[i]) / r : 0.0, P.p[i]});
  }
  std::vector<ProfileBin> bins;
  for (const ProfileBin& b : verify::bin_profile(samples, 0.0, r_max, n))
    if (b.count > 0) bins.push_back(b);
  return bins;
}

double velocity_midpoint_radius(const std::vector<ProfileBin>& bins, double u_behind, double u_ahead) {
  const double mid = 0.5 * (u_behind + u_ahead);
  const double sign = u_behind > u_ahead ? 1.0 : -1.0;  // behind the shock: (u - mid) sign > 0
  for (std::size_t k = bins.size(); k-- > 1;) {
    const double inner = sign * (bins[k - 1].u - mid), outer = sign * (bins[k].u - mid);
    if (inner > 0.0 && outer <= 0.0)
      return bins[k - 1].centre + (bins[k].centre - bins[k - 1].centre) * inner / (inner - outer);
  }
  return 0.0;
}

double outermost_crossing(const std::vector<ProfileBin>& bins, double ProfileBin::*field, double level) {
  for (std::size_t k = bins.size(); k-- > 1;) {
    const double inner = bins[k - 1].*field - level, outer = bins[k].*field - level;
    if (inner > 0.0 && outer <= 0.0)
      return bins[k - 1].centre + (bins[k].centre - bins[k - 1].centre) * inner / (inner - outer);
  }
  return 0.0;
}

bool all_finite(const sph::ParticleSet& P) {
  for (std::size_t i = 0; i < P.size(); ++i)
    if (!std::isfinite(P.rho[i]) || !std::isfinite(P.p[i]) || !std::isfinite(P.e[i]) || !P.v[i].allFinite() ||
        !P.x[i].allFinite())
      return false;
  return true;
}

NohFigures noh_figures(const cases::Simulation& sim) {
  const auto& P = sim.particles();
  const verify::ExactNoh exact(5.0 / 3.0, 1.0, -1.0, verify::Symmetry::spherical);
  NohFigures f;
  f.exact_radius = exact.shock_radius(sim.time());
  const double R = f.exact_radius;
  double m_behind = 0.0, m_plateau = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double r = P.x[i].norm();
    if (r < 0.75 * R) f.u_behind += P.m[i] * P.v[i].dot(P.x[i]) / r, m_behind += P.m[i];
    if (r >= 0.5 * R && r < 0.85 * R) f.post_shock_rho += P.m[i] * P.rho[i], m_plateau += P.m[i];
  }
  if (m_behind > 0.0) f.u_behind /= m_behind;
  if (m_plateau > 0.0) f.post_shock_rho /= m_plateau;
  f.shock_radius = velocity_midpoint_radius(radial_profile(P, 0.5, 50), 0.0, -1.0);
  return f;
}

}  // namespace foisph::shock_tests
