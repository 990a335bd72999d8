#pragma once
// The exact Riemann solver of the one-dimensional Euler equations for one
// ideal gas (Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics,
// 3rd ed., ch. 4): p* by Newton iteration on the pressure function
// (Eq. 4.5-4.9, 4.44), the full wave pattern sampled at x/t (§4.5,
// rarefaction fans Eq. 4.56 and 4.63). Vacuum is not handled.
#include "tools/verify/flow_state.h"

namespace foisph::verify {

struct GasState {
  double rho = 0.0;  ///< > 0
  double u = 0.0;
  double p = 0.0;  ///< > 0
};

class ExactRiemann {
 public:
  /// Solves for the star region. Throws std::invalid_argument for
  /// non-positive density, pressure or gamma ≤ 1, and when the data
  /// generate vacuum (Toro Eq. 4.40: 2(cL + cR)/(γ−1) ≤ uR − uL).
  ExactRiemann(const GasState& left, const GasState& right, double gamma);

  double p_star() const { return p_star_; }
  double u_star() const { return u_star_; }
  /// Density left and right of the contact (Eq. 4.50/4.53, 4.57/4.60).
  double rho_star_left() const { return rho_star_left_; }
  double rho_star_right() const { return rho_star_right_; }
  /// Newton iterations used for p*.
  int iterations() const { return iterations_; }

  /// The solution at speed s = (x − x0)/t.
  FlowState sample(double s) const;
  /// The solution at x and time t ≥ 0 of the problem whose discontinuity
  /// was at x0 at t = 0 (at t = 0: the initial state, right at x0).
  FlowState at(double x, double t, double x0) const;

 private:
  FlowState state(double rho, double u, double p) const;

  GasState L_, R_;
  double gamma_, cL_, cR_;
  double p_star_ = 0.0, u_star_ = 0.0, rho_star_left_ = 0.0, rho_star_right_ = 0.0;
  int iterations_ = 0;
};

}  // namespace foisph::verify
