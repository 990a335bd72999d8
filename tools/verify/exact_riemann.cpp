#include "tools/verify/exact_riemann.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace foisph::verify {
namespace {

// The pressure function f_K(p) of one side and its derivative (Toro Eq. 4.6,
// 4.7, 4.37): shock branch for p > p_K, rarefaction branch otherwise.
struct PressureFunction {
  double f, df;
};

PressureFunction pressure_function(double p, const GasState& K, double c, double gamma) {
  if (p > K.p) {
    const double A = 2.0 / ((gamma + 1.0) * K.rho);
    const double B = (gamma - 1.0) / (gamma + 1.0) * K.p;
    const double q = std::sqrt(A / (B + p));
    return {(p - K.p) * q, (1.0 - 0.5 * (p - K.p) / (B + p)) * q};
  }
  const double ratio = p / K.p;
  const double g1 = (gamma - 1.0) / (2.0 * gamma);
  return {2.0 * c / (gamma - 1.0) * (std::pow(ratio, g1) - 1.0),
          std::pow(ratio, -(gamma + 1.0) / (2.0 * gamma)) / (K.rho * c)};
}

// Toro's adaptive first guess (§9.5.1, subroutine GUESSP): the primitive-
// variable estimate when it is safe, else the two-rarefaction or two-shock
// approximation.
double first_guess(const GasState& L, const GasState& R, double cL, double cR, double gamma) {
  const double q_user = 2.0;
  const double c_up = 0.25 * (L.rho + R.rho) * (cL + cR);
  const double p_pv = std::max(0.0, 0.5 * (L.p + R.p) + 0.5 * (L.u - R.u) * c_up);
  const double p_min = std::min(L.p, R.p), p_max = std::max(L.p, R.p);
  if (p_max / p_min <= q_user && p_min <= p_pv && p_pv <= p_max) return p_pv;
  const double g1 = (gamma - 1.0) / (2.0 * gamma);
  if (p_pv < p_min) {
    const double pq = std::pow(L.p / R.p, g1);
    const double um = (pq * L.u / cL + R.u / cR + 2.0 / (gamma - 1.0) * (pq - 1.0)) / (pq / cL + 1.0 / cR);
    const double ptL = 1.0 + 0.5 * (gamma - 1.0) * (L.u - um) / cL;
    const double ptR = 1.0 + 0.5 * (gamma - 1.0) * (um - R.u) / cR;
    return 0.5 * (L.p * std::pow(ptL, 1.0 / g1) + R.p * std::pow(ptR, 1.0 / g1));
  }
  const double g5 = 2.0 / (gamma + 1.0), g6 = (gamma - 1.0) / (gamma + 1.0);
  const double geL = std::sqrt(g5 / L.rho / (g6 * L.p + p_pv));
  const double geR = std::sqrt(g5 / R.rho / (g6 * R.p + p_pv));
  return (geL * L.p + geR * R.p - (R.u - L.u)) / (geL + geR);
}

void check_state(const GasState& s, const char* side) {
  if (!(s.rho > 0.0) || !(s.p > 0.0) || !std::isfinite(s.rho) || !std::isfinite(s.p) || !std::isfinite(s.u))
    throw std::invalid_argument(std::string("exact Riemann solver: ") + side +
                                " state needs finite rho > 0, p > 0 (got rho " + std::to_string(s.rho) + ", u " +
                                std::to_string(s.u) + ", p " + std::to_string(s.p) + ")");
}

}  // namespace

ExactRiemann::ExactRiemann(const GasState& left, const GasState& right, double gamma)
    : L_(left), R_(right), gamma_(gamma) {
  check_state(left, "left");
  check_state(right, "right");
  if (!(gamma > 1.0) || !std::isfinite(gamma))
    throw std::invalid_argument("exact Riemann solver: gamma must be > 1, got " + std::to_string(gamma));
  cL_ = std::sqrt(gamma * L_.p / L_.rho);
  cR_ = std::sqrt(gamma * R_.p / R_.rho);
  const double du = R_.u - L_.u;
  if (2.0 * (cL_ + cR_) / (gamma - 1.0) <= du)
    throw std::invalid_argument("exact Riemann solver: the data generate vacuum (2(cL + cR)/(gamma - 1) = " +
                                std::to_string(2.0 * (cL_ + cR_) / (gamma - 1.0)) +
                                " <= uR - uL = " + std::to_string(du) + ", Toro Eq. 4.40); vacuum is not handled");

  // Newton iteration on f(p) = fL(p) + fR(p) + du = 0 (Toro §4.3.1); f is
  // monotone and concave, a negative iterate is reset to a small pressure.
  constexpr double tolerance = 1e-14;
  constexpr double p_floor = 1e-300;
  double p = std::max(first_guess(L_, R_, cL_, cR_, gamma), p_floor);
  for (iterations_ = 1; iterations_ <= 100; ++iterations_) {
    const PressureFunction fL = pressure_function(p, L_, cL_, gamma);
    const PressureFunction fR = pressure_function(p, R_, cR_, gamma);
    double next = p - (fL.f + fR.f + du) / (fL.df + fR.df);
    if (next < 0.0) next = p_floor;
    const double change = 2.0 * std::abs(next - p) / (next + p);
    p = next;
    if (change < tolerance) break;
  }
  if (iterations_ > 100) throw std::runtime_error("exact Riemann solver: Newton iteration for p* did not converge");
  p_star_ = p;
  const PressureFunction fL = pressure_function(p, L_, cL_, gamma);
  const PressureFunction fR = pressure_function(p, R_, cR_, gamma);
  u_star_ = 0.5 * (L_.u + R_.u) + 0.5 * (fR.f - fL.f);

  const double g6 = (gamma - 1.0) / (gamma + 1.0);
  auto star_density = [&](const GasState& K) {
    const double ratio = p_star_ / K.p;
    return ratio > 1.0 ? K.rho * (ratio + g6) / (ratio * g6 + 1.0)  // shock, Eq. 4.50/4.57
                       : K.rho * std::pow(ratio, 1.0 / gamma);      // rarefaction, Eq. 4.53/4.60
  };
  rho_star_left_ = star_density(L_);
  rho_star_right_ = star_density(R_);
}

FlowState ExactRiemann::state(double rho, double u, double p) const { return {rho, u, p, p / ((gamma_ - 1.0) * rho)}; }

FlowState ExactRiemann::sample(double s) const {
  const double g = gamma_;
  const double g1 = (g - 1.0) / (2.0 * g), g2 = (g + 1.0) / (2.0 * g);
  const double g5 = 2.0 / (g + 1.0), g7 = 0.5 * (g - 1.0);
  const double g3 = 2.0 * g / (g - 1.0), g4 = 2.0 / (g - 1.0);
  if (s <= u_star_) {  // left of the contact
    const GasState& K = L_;
    const double c = cL_;
    if (p_star_ > K.p) {  // left shock, speed Eq. 4.52
      const double shock = K.u - c * std::sqrt(g2 * p_star_ / K.p + g1);
      return s <= shock ? state(K.rho, K.u, K.p) : state(rho_star_left_, u_star_, p_star_);
    }
    const double head = K.u - c;                                    // Eq. 4.55
    const double tail = u_star_ - c * std::pow(p_star_ / K.p, g1);  // Eq. 4.55
    if (s <= head) return state(K.rho, K.u, K.p);
    if (s >= tail) return state(rho_star_left_, u_star_, p_star_);
    const double cf = g5 * (c + g7 * (K.u - s));  // inside the fan, Eq. 4.56
    return state(K.rho * std::pow(cf / c, g4), g5 * (c + g7 * K.u + s), K.p * std::pow(cf / c, g3));
  }
  const GasState& K = R_;
  const double c = cR_;
  if (p_star_ > K.p) {  // right shock, Eq. 4.59
    const double shock = K.u + c * std::sqrt(g2 * p_star_ / K.p + g1);
    return s >= shock ? state(K.rho, K.u, K.p) : state(rho_star_right_, u_star_, p_star_);
  }
  const double head = K.u + c;                                    // Eq. 4.62
  const double tail = u_star_ + c * std::pow(p_star_ / K.p, g1);  // Eq. 4.62
  if (s >= head) return state(K.rho, K.u, K.p);
  if (s <= tail) return state(rho_star_right_, u_star_, p_star_);
  const double cf = g5 * (c - g7 * (K.u - s));  // Eq. 4.63
  return state(K.rho * std::pow(cf / c, g4), g5 * (-c + g7 * K.u + s), K.p * std::pow(cf / c, g3));
}

FlowState ExactRiemann::at(double x, double t, double x0) const {
  if (!(t > 0.0)) return x < x0 ? state(L_.rho, L_.u, L_.p) : state(R_.rho, R_.u, R_.p);
  return sample((x - x0) / t);
}

}  // namespace foisph::verify
