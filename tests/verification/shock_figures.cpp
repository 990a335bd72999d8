#include "shock_figures.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <sstream>

#include "cases/scene_loader.h"
#include "tools/verify/exact_noh.h"
#include "tools/verify/exact_riemann.h"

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

std::vector<std::string> sod_overrides(double pitch) {
  const auto num = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  const auto vec = [](double a, double b, double c) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << a << ", " << b << ", " << c << "]";
    return s.str();
  };
  const double w = 15.0 * pitch, half = 0.5 * w;
  std::vector<std::string> o = {"run.domain_max=" + vec(2.0, w, w)};
  for (const char* body : {"left", "right"}) {
    const std::string b = std::string("body.") + body;
    o.push_back(b + ".pitch=" + num(pitch));
    o.push_back(b + ".position=" + vec(0.5, half, half));
    o.push_back(b + ".box_size=" + vec(0.5, w, w));
  }
  o.push_back("body.left.mass=" + num(0.5 * w * w));
  o.push_back("body.right.mass=" + num(0.125 * 0.5 * w * w));
  o.push_back("wall.left_end.point=" + vec(0.0, half, half));
  o.push_back("wall.left_end.extent=" + vec(w, w, 0.0));
  o.push_back("wall.right_end.point=" + vec(1.0, half, half));
  o.push_back("wall.right_end.extent=" + vec(w, w, 0.0));
  return o;
}

SodFigures sod_figures(const cases::Simulation& sim, double pitch) {
  const auto& P = sim.particles();
  const double t = sim.time();
  const verify::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  SodFigures f;
  f.h = 2.0 * pitch, f.p_star = exact.p_star(), f.u_star = exact.u_star();
  const double h = f.h;
  f.left = means(P, 0.06, 0.20), f.right = means(P, 0.91, 0.94);
  f.contact = 0.5 + f.u_star * t, f.shock = 0.5 + 1.752156 * t;
  const double tail = 0.5 - 0.0703 * t;
  f.star_left = means(P, tail + 2 * h, f.contact - 3 * h);
  f.star_right = means(P, f.contact + 3 * h, f.shock - 3 * h);
  const double A_R = 2.0 / (2.4 * 0.125), B_R = 0.4 / 2.4 * 0.1;
  f.u_hugoniot = (f.star_right.p - 0.1) * std::sqrt(A_R / (f.star_right.p + B_R));
  std::vector<verify::ProfileSample> samples;
  for (std::size_t i = 0; i < P.size(); ++i) samples.push_back({P.x[i].x(), P.m[i], P.rho[i], P.v[i].x(), P.p[i]});
  std::vector<ProfileBin> bins;
  for (const ProfileBin& b : verify::bin_profile(samples, 0.0, 1.0, 100))
    if (b.count > 0) bins.push_back(b);
  f.shock_sph = outermost_crossing(bins, &ProfileBin::p, 0.5 * (f.p_star + 0.1));
  std::vector<ProfileBin> star;
  for (const ProfileBin& b : bins)
    if (b.centre > tail && b.centre < f.shock_sph - 2 * h) star.push_back(b);
  f.contact_sph = outermost_crossing(star, &ProfileBin::rho, 0.5 * (0.426319 + 0.265574));
  return f;
}

void expect_sod_figures(const SodFigures& f) {
  EXPECT_NEAR(f.left.rho, 1.0, 0.01);
  EXPECT_NEAR(f.left.p, 1.0, 0.01);
  EXPECT_NEAR(f.right.rho, 0.125, 0.00125);
  EXPECT_NEAR(f.right.p, 0.1, 0.001);
  const std::size_t plane = 15 * 15;  // particles per lattice plane of the 15-pitch cross-section
  ASSERT_GE(f.star_left.n, 2 * plane);
  ASSERT_GE(f.star_right.n, 2 * plane);
  EXPECT_NEAR(f.star_left.u, f.u_star, 0.03 * f.u_star);
  EXPECT_NEAR(f.star_right.u, f.u_star, 0.03 * f.u_star);
  EXPECT_NEAR(f.star_right.u, f.u_hugoniot, 0.03 * f.u_hugoniot) << "p behind the shock " << f.star_right.p;
  EXPECT_LT(std::abs(f.shock - f.shock_sph), 2 * f.h) << "shock at " << f.shock_sph << " m";
  EXPECT_LT(std::abs(f.contact - f.contact_sph), 2 * f.h) << "contact at " << f.contact_sph << " m";
  testing::Test::RecordProperty("p_star_left_error", std::to_string(f.star_left.p / f.p_star - 1.0));
  testing::Test::RecordProperty("p_star_right_error", std::to_string(f.star_right.p / f.p_star - 1.0));
  testing::Test::RecordProperty("u_star_left_error", std::to_string(f.star_left.u / f.u_star - 1.0));
  testing::Test::RecordProperty("u_star_right_error", std::to_string(f.star_right.u / f.u_star - 1.0));
  testing::Test::RecordProperty("shock_lag_h", std::to_string((f.shock - f.shock_sph) / f.h));
  testing::Test::RecordProperty("contact_lag_h", std::to_string((f.contact - f.contact_sph) / f.h));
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
