#pragma once
// The Noh implosion (W. F. Noh, J. Comput. Phys. 72 (1987) 78-120, §V):
// cold ideal gas (p0 = 0) of density rho0 flowing towards the origin (plane,
// axis or centre) at speed |u0|. A shock leaves the origin at
// D = (γ−1)|u0|/2; behind it the gas is at rest with
// rho = rho0 ((γ+1)/(γ−1))^j, e = u0²/2, p = (γ−1) rho e; ahead of it the
// converging flow compresses the gas to rho0 (1 + |u0| t/r)^(j−1)
// (j = 1, 2, 3). For γ = 5/3, spherical: 64, p = 64/3, shock at r = t/3.
#include "tools/verify/flow_state.h"

namespace foisph::verify {

class ExactNoh {
 public:
  /// u0 < 0 (inflow); throws std::invalid_argument otherwise, for
  /// gamma ≤ 1 or rho0 ≤ 0.
  ExactNoh(double gamma, double rho0, double u0, Symmetry symmetry);

  double shock_speed() const;
  double shock_radius(double t) const { return shock_speed() * t; }
  FlowState post_shock() const;

  /// The state at distance r ≥ 0 from the origin at time t ≥ 0; u is the
  /// radial (or x, for planar: the velocity of the side x > 0) component.
  FlowState at(double r, double t) const;

 private:
  double gamma_, rho0_, u0_;
  Symmetry symmetry_;
};

}  // namespace foisph::verify
