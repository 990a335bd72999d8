#include "tools/verify/exact_sedov.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_spline.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace foisph::verify {
namespace {

constexpr double xi_min = 1e-6;  // inner end of the integration

// GSL's default handler aborts; errors are return codes here.
class GslErrorsAsCodes {
 public:
  GslErrorsAsCodes() : previous_(gsl_set_error_handler_off()) {}
  ~GslErrorsAsCodes() { gsl_set_error_handler(previous_); }

 private:
  gsl_error_handler_t* previous_;
};

struct OdeParameters {
  double gamma;
  int j;
  double a;  // (delta − 1)/delta, R'' = a R'^2 / R
};

// y = (ln psi, phi, ln pi) as functions of s = ln xi. With w = phi − xi and
// theta = pi/psi the similarity form of continuity, momentum and entropy,
//   w psi' + psi (phi' + (j−1) phi/xi) = 0,
//   a phi + w phi' + pi'/psi = 0,
//   2a + w (pi'/pi − γ psi'/psi) = 0,
// solved for the xi-derivatives (the determinant w² − γ theta stays < 0:
// the flow is subsonic relative to the similarity lines behind the shock).
int similarity_rhs(double s, const double y[], double dyds[], void* params) {
  const auto& P = *static_cast<const OdeParameters*>(params);
  const double xi = std::exp(s);
  const double phi = y[1];
  const double theta = std::exp(y[2] - y[0]);
  const double w = phi - xi;
  const double curvature = (P.j - 1) * phi / xi;
  const double det = w * w - P.gamma * theta;
  if (!(det < 0.0) || w == 0.0) return GSL_EBADFUNC;
  const double dphi = (-P.a * phi * w + theta * (2.0 * P.a + P.gamma * curvature)) / det;
  dyds[0] = -xi * (dphi + curvature) / w;
  dyds[1] = xi * dphi;
  dyds[2] = -xi * (2.0 * P.a + P.gamma * (dphi + curvature)) / w;
  return GSL_SUCCESS;
}

struct Spline {
  gsl_spline* spline = nullptr;
  gsl_interp_accel* accel = nullptr;
  Spline(const std::vector<double>& x, const std::vector<double>& y) {
    spline = gsl_spline_alloc(gsl_interp_steffen, x.size());
    accel = gsl_interp_accel_alloc();
    if (!spline || !accel || gsl_spline_init(spline, x.data(), y.data(), x.size()) != GSL_SUCCESS)
      throw std::runtime_error("Sedov: cannot build the profile interpolant");
  }
  ~Spline() {
    gsl_spline_free(spline);
    gsl_interp_accel_free(accel);
  }
  Spline(const Spline&) = delete;
  Spline& operator=(const Spline&) = delete;
  double operator()(double x) const { return gsl_spline_eval(spline, x, accel); }
};

double sigma(Symmetry s) {
  switch (s) {
    case Symmetry::planar: return 2.0;
    case Symmetry::cylindrical: return 2.0 * std::numbers::pi;
    case Symmetry::spherical: return 4.0 * std::numbers::pi;
  }
  return 0.0;
}

// ∫ f over [lo, hi] with gsl_integration_qags (relative tolerance 1e-10).
template <class F>
double integrate(F f, double lo, double hi) {
  gsl_function g;
  g.function = [](double x, void* p) { return (*static_cast<F*>(p))(x); };
  g.params = &f;
  constexpr std::size_t limit = 1000;
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(limit);
  double result = 0.0, error = 0.0;
  const int status = gsl_integration_qags(&g, lo, hi, 0.0, 1e-10, limit, w, &result, &error);
  gsl_integration_workspace_free(w);
  if (status != GSL_SUCCESS)
    throw std::runtime_error(std::string("Sedov: energy/mass integral failed: ") + gsl_strerror(status));
  return result;
}

}  // namespace

struct ExactSedov::Tables {
  Spline density, velocity, pressure;
  Tables(const std::vector<double>& xi, const std::vector<double>& psi, const std::vector<double>& phi,
         const std::vector<double>& pi)
      : density(xi, psi), velocity(xi, phi), pressure(xi, pi) {}
};

ExactSedov::ExactSedov(double gamma, Symmetry symmetry) : gamma_(gamma), symmetry_(symmetry) {
  if (!(gamma > 1.0) || !std::isfinite(gamma))
    throw std::invalid_argument("Sedov: gamma must be > 1, got " + std::to_string(gamma));
  GslErrorsAsCodes quiet;
  const int j = dimension(symmetry);
  const double delta = 2.0 / (j + 2.0);
  OdeParameters params{gamma, j, (delta - 1.0) / delta};
  gsl_odeiv2_system sys{similarity_rhs, nullptr, 3, &params};
  gsl_odeiv2_driver* driver = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, -1e-6, 1e-12, 1e-12);
  if (!driver) throw std::runtime_error("Sedov: cannot allocate the ODE driver");

  // Output points: uniform in xi near the shock, where the profile is
  // steep, uniform in ln xi towards the centre.
  std::vector<double> targets;
  constexpr int n_outer = 4000, n_inner = 400;
  constexpr double xi_join = 1e-2;
  for (int k = 0; k <= n_outer; ++k) targets.push_back(1.0 - (1.0 - xi_join) * k / n_outer);
  for (int k = 1; k <= n_inner; ++k) targets.push_back(xi_join * std::pow(xi_min / xi_join, double(k) / n_inner));

  // Strong-shock jump (Rankine-Hugoniot with p0 = 0).
  double y[3] = {std::log((gamma + 1.0) / (gamma - 1.0)), 2.0 / (gamma + 1.0), std::log(2.0 / (gamma + 1.0))};
  std::vector<double> xi, psi, phi, pi;
  double s = 0.0;
  for (double target : targets) {
    const double s_target = std::log(target);
    if (s_target < s) {
      const int status = gsl_odeiv2_driver_apply(driver, &s, s_target, y);
      if (status != GSL_SUCCESS) {
        gsl_odeiv2_driver_free(driver);
        throw std::runtime_error("Sedov: similarity ODEs failed at xi = " + std::to_string(std::exp(s)) + " (" +
                                 gsl_strerror(status) + ")");
      }
    }
    xi.push_back(target);
    psi.push_back(std::exp(y[0]));
    phi.push_back(y[1]);
    pi.push_back(std::exp(y[2]));
  }
  gsl_odeiv2_driver_free(driver);
  std::reverse(xi.begin(), xi.end());
  std::reverse(psi.begin(), psi.end());
  std::reverse(phi.begin(), phi.end());
  std::reverse(pi.begin(), pi.end());
  tables_ = std::make_unique<Tables>(xi, psi, phi, pi);

  // Below xi_min the pressure is flat and the density and velocity vanish:
  // the remaining energy is pi(xi_min) xi_min^j / (j (γ−1)).
  const Tables& T = *tables_;
  energy_integral_ = integrate(
      [&](double x) {
        const double f = 0.5 * T.density(x) * T.velocity(x) * T.velocity(x) + T.pressure(x) / (gamma - 1.0);
        return f * std::pow(x, j - 1);
      },
      xi_min, 1.0);
  energy_integral_ += pi.front() * std::pow(xi_min, j) / (j * (gamma - 1.0));
  mass_fraction_ = j * integrate([&](double x) { return T.density(x) * std::pow(x, j - 1); }, xi_min, 1.0);
  alpha_ = sigma(symmetry) * delta * delta * energy_integral_;
}

ExactSedov::~ExactSedov() = default;

double ExactSedov::xi0() const { return std::pow(alpha_, -1.0 / (dimension(symmetry_) + 2.0)); }

ExactSedov::Similarity ExactSedov::profile(double xi) const {
  const double x = std::clamp(xi, xi_min, 1.0);
  return {tables_->density(x), tables_->velocity(x), tables_->pressure(x)};
}

double ExactSedov::shock_radius(double E, double rho0, double t) const {
  return std::pow(E * t * t / (alpha_ * rho0), 1.0 / (dimension(symmetry_) + 2.0));
}

FlowState ExactSedov::at(double r, double t, double E, double rho0) const {
  if (!(t > 0.0) || !(E > 0.0) || !(rho0 > 0.0)) throw std::invalid_argument("Sedov: need t > 0, E > 0 and rho0 > 0");
  const double R = shock_radius(E, rho0, t);
  if (r >= R) return {rho0, 0.0, 0.0, 0.0};
  const double shock_speed = 2.0 / (dimension(symmetry_) + 2.0) * R / t;
  const Similarity f = profile(r / R);
  const double rho = rho0 * f.density;
  const double p = rho0 * shock_speed * shock_speed * f.pressure;
  return {rho, shock_speed * f.velocity, p, p / ((gamma_ - 1.0) * rho)};
}

}  // namespace foisph::verify
