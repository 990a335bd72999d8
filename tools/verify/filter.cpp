#include "tools/verify/filter.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace foisph::verify {
namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
template <class T>
using FftwBuffer = std::unique_ptr<T[], FftwFree>;

template <class T>
FftwBuffer<T> fftw_buffer(std::size_t n) {
  auto* p = static_cast<T*>(fftw_malloc(sizeof(T) * std::max<std::size_t>(n, 1)));
  if (!p) throw std::bad_alloc();
  return FftwBuffer<T>(p);
}

struct PlanDestroy {
  void operator()(fftw_plan_s* p) const { fftw_destroy_plan(p); }
};
using Plan = std::unique_ptr<fftw_plan_s, PlanDestroy>;

// Raised-cosine gain: 1 → 0 across [fc(1−w), fc(1+w)].
double low_pass_gain(double f, double cutoff, double taper) {
  const double lo = cutoff * (1.0 - taper), hi = cutoff * (1.0 + taper);
  if (f <= lo) return 1.0;
  if (f >= hi) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (f - lo) / (hi - lo)));
}

template <class It>
double median_of(It begin, It end) {
  std::vector<double> v(begin, end);
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Pad after n samples: at least the record itself, at least 8 cut-off
// periods (capped at 1e9 samples).
std::size_t pad_length(std::size_t n, double samples_per_period) {
  return std::max(n, static_cast<std::size_t>(std::min(8.0 * samples_per_period, 1e9)));
}

}  // namespace

double low_pass_transform_size(double span_s, double dt, double cutoff_hz) {
  const double n = uniform_sample_count(span_s, dt);
  if (!(n <= static_cast<double>(kMaxUniformSamples))) return n;  // already past the limit, and maybe past size_t
  return n + static_cast<double>(pad_length(static_cast<std::size_t>(n), 1.0 / (cutoff_hz * dt)));
}

UniformSeries low_pass_filter(std::span<const double> t, std::span<const double> f, double cutoff_hz,
                              const LowPassOptions& options) {
  check_history(t, f, 4, "low_pass_filter");
  if (!(cutoff_hz > 0.0) || !std::isfinite(cutoff_hz))
    throw std::invalid_argument("low_pass_filter: cut-off must be a positive frequency in Hz, got " +
                                std::to_string(cutoff_hz));
  if (!(options.taper >= 0.0 && options.taper < 1.0))
    throw std::invalid_argument("low_pass_filter: taper must be in [0, 1), got " + std::to_string(options.taper));
  UniformSeries u = resample_uniform(t, f, options.dt);
  const std::size_t n = u.size();
  if (n < 4) return u;

  // Pad with the end values: the record is taken to stay at its first value
  // before it and at its last value after it (zero force before contact and
  // after rebound, the plateau of a truncated run), joined by a raised
  // cosine in the middle of the pad, far from the data, so the periodic
  // signal the FFT sees has no jump. Mirroring would add an image of the
  // first-contact spike; reflecting about the end sample turns content above
  // the cut-off there into a step that rings through the record. The start
  // level is the first sample: a force history starts at rest, often only a
  // few microseconds before contact, and any window longer than that lead
  // would take the spike into the level before the record (a median over a
  // quarter period did, at C2's 25.6 kHz, whenever the nose started less
  // than about 5 us from the plate). The end level is the median over a
  // quarter cut-off period: a truncated run ends on a noisy plateau, and one
  // odd last sample cannot set the level of the pad.
  const double samples_per_period = 1.0 / (cutoff_hz * u.dt);
  const std::size_t n_end =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::min(0.25 * samples_per_period, 1e9) + 0.5), 1, n / 4);
  const double first = u.values.front();
  const double last = median_of(u.values.end() - static_cast<std::ptrdiff_t>(n_end), u.values.end());
  const std::size_t n_pad = pad_length(n, samples_per_period);
  check_sample_count(static_cast<double>(n + n_pad), "low_pass_filter");
  const std::size_t m = n + n_pad;
  auto y = fftw_buffer<double>(m);
  auto spec = fftw_buffer<fftw_complex>(m / 2 + 1);
  std::copy(u.values.begin(), u.values.end(), y.get());
  for (std::size_t k = 0; k < n_pad; ++k) {
    const double s = (static_cast<double>(k) + 0.5) / static_cast<double>(n_pad);
    const double w = s < 0.25 ? 0.0 : s > 0.75 ? 1.0 : 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * (s - 0.25)));
    y[n + k] = (1.0 - w) * last + w * first;
  }

  const int mi = static_cast<int>(m);
  Plan forward(fftw_plan_dft_r2c_1d(mi, y.get(), spec.get(), FFTW_ESTIMATE));
  Plan inverse(fftw_plan_dft_c2r_1d(mi, spec.get(), y.get(), FFTW_ESTIMATE));
  if (!forward || !inverse) throw std::runtime_error("low_pass_filter: FFTW planning failed");

  fftw_execute(forward.get());
  const double df = 1.0 / (static_cast<double>(m) * u.dt);
  for (std::size_t k = 0; k <= m / 2; ++k) {
    const double g = low_pass_gain(static_cast<double>(k) * df, cutoff_hz, options.taper) /
                     static_cast<double>(m);  // FFTW's inverse is unnormalised
    spec[k][0] *= g;
    spec[k][1] *= g;
  }
  fftw_execute(inverse.get());  // c2r overwrites its input; spec is not reused

  std::copy(y.get(), y.get() + n, u.values.begin());
  return u;
}

Spectrum amplitude_spectrum(std::span<const double> t, std::span<const double> f, const SpectrumOptions& options) {
  check_history(t, f, 2, "amplitude_spectrum");
  const UniformSeries u = resample_uniform(t, f, options.dt);
  const std::size_t n = u.size();
  auto y = fftw_buffer<double>(n);
  auto spec = fftw_buffer<fftw_complex>(n / 2 + 1);
  double window_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w =
        options.hann && n > 1
            ? 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1)))
            : 1.0;
    window_sum += w;
    y[i] = w * u.values[i];
  }
  Plan forward(fftw_plan_dft_r2c_1d(static_cast<int>(n), y.get(), spec.get(), FFTW_ESTIMATE));
  if (!forward) throw std::runtime_error("amplitude_spectrum: FFTW planning failed");
  fftw_execute(forward.get());

  Spectrum s;
  const std::size_t n_bins = n / 2 + 1;
  s.frequency_hz.resize(n_bins);
  s.amplitude.resize(n_bins);
  const double df = 1.0 / (static_cast<double>(n) * u.dt);
  for (std::size_t k = 0; k < n_bins; ++k) {
    // DC and (even n) Nyquist have no mirror bin; the others carry half the power.
    const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
    s.frequency_hz[k] = static_cast<double>(k) * df;
    s.amplitude[k] = (single ? 1.0 : 2.0) * std::hypot(spec[k][0], spec[k][1]) / window_sum;
  }
  return s;
}

std::vector<SpectralPeak> dominant_frequencies(const Spectrum& spectrum, std::size_t count) {
  const auto& a = spectrum.amplitude;
  std::vector<SpectralPeak> peaks;
  for (std::size_t k = 1; k < a.size(); ++k) {
    const bool above_left = a[k] > a[k - 1];
    const bool above_right = k + 1 == a.size() || a[k] >= a[k + 1];
    if (above_left && above_right) peaks.push_back({spectrum.frequency_hz[k], a[k]});
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const SpectralPeak& x, const SpectralPeak& y) { return x.amplitude > y.amplitude; });
  if (peaks.size() > count) peaks.resize(count);
  return peaks;
}

std::size_t index_of_peak(std::span<const double> f) {
  if (f.empty()) throw std::invalid_argument("index_of_peak: empty history");
  std::size_t best = 0;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (std::abs(f[i]) > std::abs(f[best])) best = i;
  return best;
}

}  // namespace foisph::verify
