#pragma once
// The Sedov-Taylor point blast (L. I. Sedov, Similarity and Dimensional
// Methods in Mechanics, 1959, ch. IV; G. I. Taylor, Proc. R. Soc. A 201
// (1950) 159): energy E released at the origin of a cold ideal gas of
// density rho0. The shock is at R(t) with E = alpha rho0 R^(j+2) / t^2,
// i.e. R = xi0 (E t^2 / rho0)^(1/(j+2)), xi0 = alpha^(-1/(j+2)); E is the
// energy in all space (spherical), per unit length (cylindrical) or per unit
// area of the plane of release, both sides together (planar).
//
// The self-similar profiles are found numerically: with xi = r/R,
// u = R' phi(xi), rho = rho0 psi(xi), p = rho0 R'^2 pi(xi), the Euler
// equations become three ODEs in xi, integrated with gsl_odeiv2 (rk8pd, in
// ln xi) from the strong-shock Rankine-Hugoniot state at xi = 1,
// psi = (γ+1)/(γ−1), phi = pi = 2/(γ+1), down to xi = 1e-6; alpha is the
// energy integral sigma_j delta^2 ∫ (psi phi²/2 + pi/(γ−1)) xi^(j−1) dxi
// (delta = 2/(j+2), sigma_j = 2, 2π, 4π), by gsl_integration_qags.
#include <memory>

#include "tools/verify/flow_state.h"

namespace foisph::verify {

class ExactSedov {
 public:
  /// Similarity profile at xi = r/R: density psi = rho/rho0, velocity
  /// phi = u/R', pressure pi = p/(rho0 R'^2).
  struct Similarity {
    double density, velocity, pressure;
  };

  /// Integrates the similarity ODEs for this gamma (> 1) and symmetry;
  /// throws std::invalid_argument for gamma ≤ 1, std::runtime_error when
  /// GSL fails.
  ExactSedov(double gamma, Symmetry symmetry);
  ~ExactSedov();
  ExactSedov(const ExactSedov&) = delete;
  ExactSedov& operator=(const ExactSedov&) = delete;

  double alpha() const { return alpha_; }
  double xi0() const;
  /// j ∫_0^1 psi xi^(j−1) dxi: 1 when the profile holds the swept-up mass.
  double mass_fraction() const { return mass_fraction_; }
  /// ∫_0^1 (psi phi²/2 + pi/(γ−1)) xi^(j−1) dxi.
  double energy_integral() const { return energy_integral_; }

  Similarity profile(double xi) const;
  double shock_radius(double E, double rho0, double t) const;
  /// The state at distance r from the origin at time t > 0 (ambient: rho0,
  /// at rest, p = 0).
  FlowState at(double r, double t, double E, double rho0) const;

 private:
  struct Tables;
  double gamma_;
  Symmetry symmetry_;
  double alpha_ = 0.0, mass_fraction_ = 0.0, energy_integral_ = 0.0;
  std::unique_ptr<Tables> tables_;
};

}  // namespace foisph::verify
