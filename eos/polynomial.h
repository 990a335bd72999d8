#pragma once
#include <cmath>

#include "eos/eos_result.h"

namespace foisph::eos {

/// Linear polynomial EOS (docs/physics.md §3, source Eq. 34, LS-DYNA
/// *EOS_LINEAR_POLYNOMIAL): mu = rho/rho0 - 1, E = rho0 e,
///   p = C0 + C1 mu + C2 mu^2 + C3 mu^3 + (C4 + C5 mu + C6 mu^2) E.
/// As in LS-DYNA, the C2 mu^2 term is dropped in expansion (mu < 0).
/// Ideal gas: C4 = C5 = gamma - 1, others 0, gives p = (gamma-1) rho e.
struct Polynomial {
  double rho0;
  double C0 = 0, C1 = 0, C2 = 0, C3 = 0, C4 = 0, C5 = 0, C6 = 0;

  static Polynomial ideal_gas(double rho0, double gamma) {
    Polynomial eos{rho0};
    eos.C4 = eos.C5 = gamma - 1.0;
    return eos;
  }

  EosResult evaluate(double rho, double e) const {
    const double mu = rho / rho0 - 1.0;
    const double E = rho0 * e;
    const double c2_term = mu > 0.0 ? C2 : 0.0;
    const double thermal = C4 + C5 * mu + C6 * mu * mu;
    const double p = C0 + C1 * mu + c2_term * mu * mu + C3 * mu * mu * mu + thermal * E;
    const double dp_dmu = C1 + 2.0 * c2_term * mu + 3.0 * C3 * mu * mu + (C5 + 2.0 * C6 * mu) * E;
    const double c2 = dp_dmu / rho0 + p / (rho * rho) * thermal * rho0;
    return {p, c2};
  }
};

}  // namespace foisph::eos
