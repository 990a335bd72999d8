#pragma once
// Figures read off a force history F(t) sampled at step midpoints with
// step lengths dt (so that sum F dt is exactly the delivered impulse).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace foisph::cases {

/// Impulse I = sum F_n dt_n (Eq. 8/62 in the midpoint rule the integrator uses).
inline double impulse(const std::vector<double>& force, const std::vector<double>& dt) {
  double I = 0.0;
  for (std::size_t n = 0; n < force.size(); ++n) I += force[n] * dt[n];
  return I;
}

/// Largest mean of F over any window of the given length (the 10 µs peak of
/// docs/cases.md C1: raw peaks at coarse pitch are lattice artefacts).
inline double peak_windowed_mean(const std::vector<double>& force, const std::vector<double>& dt, double window) {
  double best = 0.0, sum = 0.0, span = 0.0;
  std::size_t start = 0;
  for (std::size_t n = 0; n < force.size(); ++n) {
    sum += force[n] * dt[n];
    span += dt[n];
    while (start < n && span - dt[start] >= window) {
      sum -= force[start] * dt[start];
      span -= dt[start];
      ++start;
    }
    if (span >= window || n + 1 == force.size()) best = std::max(best, sum / std::max(span, window));
  }
  return best;
}

/// Time (from t0) at which the running impulse first reaches `fraction` of the total.
inline double time_to_impulse_fraction(const std::vector<double>& time, const std::vector<double>& force,
                                       const std::vector<double>& dt, double fraction, double t0) {
  const double target = fraction * impulse(force, dt);
  double I = 0.0;
  for (std::size_t n = 0; n < force.size(); ++n) {
    I += force[n] * dt[n];
    if (I >= target) return time[n] + 0.5 * dt[n] - t0;
  }
  return time.empty() ? 0.0 : time.back() - t0;
}

}  // namespace foisph::cases
