#pragma once
#include "eos/eos_result.h"

namespace foisph::eos {

/// Mie-Grüneisen EOS with a cubic shock-velocity fit (docs/physics.md §3,
/// source Eq. 36-37, LS-DYNA *EOS_GRUNEISEN with the squared denominator):
///   mu = rho/rho0 - 1,  E = rho0 e (internal energy per initial volume)
///   mu > 0:  p = rho0 C^2 mu [1 + (1 - g0/2) mu - (a/2) mu^2] / D^2 + (g0 + a mu) E
///            D = 1 - (S1-1) mu - S2 mu^2/(mu+1) - S3 mu^3/(mu+1)^2
///   mu <= 0: p = rho0 C^2 mu + (g0 + a mu) E
struct MieGruneisen {
  double rho0;  ///< reference density, kg/m^3
  double C;     ///< bulk sound speed (intercept of Us-up), m/s
  double S1 = 0.0;
  double S2 = 0.0;
  double S3 = 0.0;
  double gamma0 = 0.0;  ///< Grüneisen gamma
  double a = 0.0;       ///< first-order volume correction to gamma0

  /// Smallest allowed denominator D. D -> 0 at mu = 1/(S1-1) (the Hugoniot
  /// fit's singular compression); beyond it p would change sign. Holding D
  /// at this floor keeps p monotone and finite in extreme compression.
  static constexpr double kMinDenominator = 0.05;

  EosResult evaluate(double rho, double e) const {
    const double mu = rho / rho0 - 1.0;
    const double E = rho0 * e;
    const double g = gamma0 + a * mu;
    double p, dp_dmu;  // dp/dmu at constant E
    if (mu > 0.0) {
      const double mu1 = mu + 1.0;
      const double A = rho0 * C * C * mu * (1.0 + (1.0 - 0.5 * gamma0) * mu - 0.5 * a * mu * mu);
      const double dA = rho0 * C * C * (1.0 + 2.0 * (1.0 - 0.5 * gamma0) * mu - 1.5 * a * mu * mu);
      double D = 1.0 - (S1 - 1.0) * mu - S2 * mu * mu / mu1 - S3 * mu * mu * mu / (mu1 * mu1);
      double dD = -(S1 - 1.0) - S2 * (mu * mu + 2.0 * mu) / (mu1 * mu1) -
                  S3 * (mu * mu * mu + 3.0 * mu * mu) / (mu1 * mu1 * mu1);
      if (D < kMinDenominator) {
        D = kMinDenominator;
        dD = 0.0;
      }
      p = A / (D * D) + g * E;
      dp_dmu = (dA * D - 2.0 * A * dD) / (D * D * D) + a * E;
    } else {
      p = rho0 * C * C * mu + g * E;
      dp_dmu = rho0 * C * C + a * E;
    }
    // c^2 = dp/drho|_e + (p / rho^2) dp/de|_rho ; dp/de = g rho0
    const double c2 = dp_dmu / rho0 + p / (rho * rho) * g * rho0;
    return {p, c2};
  }
};

}  // namespace foisph::eos
