#pragma once
// Linear resampling of histories: a common time base for the filter and L2.
#include <cstddef>
#include <span>
#include <vector>

namespace foisph::verify {

/// Samples on a uniform base t_i = t0 + i·dt.
struct UniformSeries {
  double t0 = 0.0;
  double dt = 0.0;
  std::vector<double> values;

  double time(std::size_t i) const { return t0 + dt * static_cast<double>(i); }
  std::size_t size() const { return values.size(); }
  std::vector<double> times() const;
};

/// Throws std::invalid_argument unless t and f have equal length ≥ min_size
/// and t is strictly increasing and finite. `what` names the caller.
void check_history(std::span<const double> t, std::span<const double> f, std::size_t min_size, const char* what);

/// Median of the time steps: the default uniform step, robust to a few
/// irregular output times.
double median_step(std::span<const double> t);

/// Piecewise-linear interpolant of (t, f) at increasing times x (each inside
/// [t.front(), t.back()]; values outside are clamped to the end values).
std::vector<double> interpolate_linear(std::span<const double> t, std::span<const double> f, std::span<const double> x);

/// Samples of a uniform base of step dt over a span: floor(span/dt) + 1,
/// as a double so that an absurdly small step gives a large count, not an
/// overflow.
double uniform_sample_count(double span, double dt);

/// Linear resampling onto t0 = t.front(), step dt (dt ≤ 0: median step),
/// covering [t.front(), t.back()].
UniformSeries resample_uniform(std::span<const double> t, std::span<const double> f, double dt = 0.0);

/// Most samples a resampled or FFT-padded record may hold: 2^22 (32 MB a
/// buffer). A 2 ms impact resampled at 1 ns is 2e6 samples; a record that
/// would need more (a collapsed time step, `--dt 1e-12`) is refused with
/// std::invalid_argument instead of filling the memory.
inline constexpr std::size_t kMaxUniformSamples = std::size_t{1} << 22;

/// Throws std::invalid_argument, naming `what`, when `samples` exceeds kMaxUniformSamples.
void check_sample_count(double samples, const char* what);

}  // namespace foisph::verify
