#pragma once
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

#include "eos/eos.h"

namespace foisph::eos {

/// The density at which `eos` gives pressure p at specific internal energy
/// e: the root of p(rho, e) = p, bracketed outward from rho_guess by
/// factors of 2 (at most 2^6 either way) and refined by regula falsi with
/// the Illinois modification to 1e-14 relative. Every foisph EOS raises p
/// with rho at fixed e: the ideal gas and the Mie-Grüneisen expansion branch
/// are linear in rho (one secant step is exact), the Mie-Grüneisen
/// compression branch is monotone up to its denominator floor, and the
/// tabulated EOS is taken on its loading curve without history (on a flat
/// plateau any root is returned). A pressure beyond what the bracket's ends
/// give returns that end: rho stays within 2^6 of the guess.
/// p(rho, e) of any foisph EOS; the tabulated EOS on its loading curve
/// without history.
inline double eos_pressure(const Eos& eos, double rho, double e) {
  return std::visit(
      [&](const auto& law) {
        if constexpr (std::is_same_v<std::decay_t<decltype(law)>, Tabulated>) {
          double eps_min = 0.0;
          return law.evaluate(rho, e, eps_min).p;
        } else {
          return law.evaluate(rho, e).p;
        }
      },
      eos);
}

/// The specific internal energy at which `eos` gives pressure p at density
/// rho. Every foisph EOS is linear in e at fixed rho (ideal gas
/// p = (gamma - 1) rho e, Mie-Grüneisen p = p_c(rho) + Gamma rho e, the
/// polynomial's (C4 + C5 mu + C6 mu^2) rho0 e), so two evaluations give it
/// exactly; returns NaN when p does not depend on e (the tabulated EOS).
inline double inverse_energy(const Eos& eos, double p, double rho) {
  const double p0 = eos_pressure(eos, rho, 0.0);
  const double slope = eos_pressure(eos, rho, 1.0) - p0;  // dp/de, Pa per J/kg
  if (!(slope > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return (p - p0) / slope;
}

inline double inverse_density(const Eos& eos, double p, double e, double rho_guess) {
  auto pressure = [&](double rho) { return eos_pressure(eos, rho, e); };
  double lo = rho_guess, hi = rho_guess;
  double f_lo = pressure(lo) - p, f_hi = f_lo;
  if (f_lo == 0.0) return rho_guess;
  constexpr int kMaxDoublings = 6;
  if (f_lo < 0.0) {  // too little pressure: denser
    for (int k = 0; k < kMaxDoublings && f_hi < 0.0; ++k) {
      lo = hi, f_lo = f_hi;
      hi *= 2.0;
      f_hi = pressure(hi) - p;
    }
    if (f_hi < 0.0) return hi;
  } else {
    for (int k = 0; k < kMaxDoublings && f_lo > 0.0; ++k) {
      hi = lo, f_hi = f_lo;
      lo *= 0.5;
      f_lo = pressure(lo) - p;
    }
    if (f_lo > 0.0) return lo;
  }
  // f_lo <= 0 <= f_hi.
  int side = 0;
  double rho = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 200; ++iteration) {
    rho = f_hi == f_lo ? 0.5 * (lo + hi) : (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const double f = pressure(rho) - p;
    if (std::abs(f) <= 1e-14 * std::abs(p) || hi - lo <= 1e-14 * hi) break;
    if (f < 0.0) {
      lo = rho, f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = rho, f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  return rho;
}

}  // namespace foisph::eos
