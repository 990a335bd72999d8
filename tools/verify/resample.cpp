#include "tools/verify/resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace foisph::verify {

std::vector<double> UniformSeries::times() const {
  std::vector<double> t(values.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = time(i);
  return t;
}

void check_history(std::span<const double> t, std::span<const double> f, std::size_t min_size, const char* what) {
  const std::string w(what);
  if (t.size() != f.size())
    throw std::invalid_argument(w + ": time and value arrays differ in length (" + std::to_string(t.size()) + " vs " +
                                std::to_string(f.size()) + ")");
  if (t.size() < min_size)
    throw std::invalid_argument(w + ": need at least " + std::to_string(min_size) + " samples, got " +
                                std::to_string(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(f[i]))
      throw std::invalid_argument(w + ": non-finite time or value at sample " + std::to_string(i));
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument(w + ": time must be strictly increasing (sample " + std::to_string(i) + ")");
  }
}

double median_step(std::span<const double> t) {
  if (t.size() < 2) throw std::invalid_argument("median_step: need at least 2 times");
  std::vector<double> steps(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
  const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  return *mid;
}

std::vector<double> interpolate_linear(std::span<const double> t, std::span<const double> f,
                                       std::span<const double> x) {
  std::vector<double> out(x.size());
  std::size_t j = 0;  // walks forward: x is increasing
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    if (xi <= t.front()) {
      out[i] = f.front();
      continue;
    }
    if (xi >= t.back()) {
      out[i] = f.back();
      continue;
    }
    if (t[j] > xi) j = 0;  // x not increasing after all: restart the walk
    while (t[j + 1] < xi) ++j;
    const double w = (xi - t[j]) / (t[j + 1] - t[j]);
    out[i] = (1.0 - w) * f[j] + w * f[j + 1];
  }
  return out;
}

double uniform_sample_count(double span, double dt) {
  // A small tolerance keeps the last sample when span/dt is an integer up to rounding.
  return std::floor(span / dt * (1.0 + 1e-12)) + 1.0;
}

void check_sample_count(double samples, const char* what) {
  if (!(samples <= static_cast<double>(kMaxUniformSamples)))
    throw std::invalid_argument(std::string(what) + ": the record would need " + std::to_string(samples) +
                                " uniform samples; at most " + std::to_string(kMaxUniformSamples) +
                                " (use a larger resampling step or cut-off)");
}

UniformSeries resample_uniform(std::span<const double> t, std::span<const double> f, double dt) {
  check_history(t, f, 2, "resample_uniform");
  if (!(dt > 0.0)) dt = median_step(t);
  const double samples = uniform_sample_count(t.back() - t.front(), dt);
  check_sample_count(samples, "resample_uniform");
  const auto n = static_cast<std::size_t>(samples);
  UniformSeries u{t.front(), dt, {}};
  std::vector<double> times(n);
  for (std::size_t i = 0; i < n; ++i) times[i] = u.time(i);
  u.values = interpolate_linear(t, f, times);
  return u;
}

}  // namespace foisph::verify
