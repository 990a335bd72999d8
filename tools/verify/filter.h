#pragma once
// Zero-phase low-pass filtering of force histories and their amplitude
// spectrum (docs/physics.md §8: peaks are read from filtered histories; the
// cut-off is picked from the dominant frequencies of the raw signal).
#include <cstddef>
#include <span>
#include <vector>

#include "tools/verify/resample.h"

namespace foisph::verify {

struct LowPassOptions {
  double dt = 0.0;     ///< uniform resampling step, s; ≤ 0: median input step
  double taper = 0.3;  ///< cosine roll-off half-width as a fraction of the cut-off
};

/// FFT low-pass with a real gain (so no phase shift): resample to a uniform
/// step, pad with the end values (a constant continuation of the first
/// sample before the record and of the median of the last quarter cut-off
/// period after it, joined smoothly far from the data, so no wrap-around
/// jump), gain 1 below
/// cutoff·(1−taper), raised cosine to 0 at cutoff·(1+taper) (½ at the
/// cut-off), inverse FFT. Within ~2 cut-off periods of an end where the
/// signal is not at rest the result depends on that guess of the signal
/// beyond the record; force histories start (and, run long enough, end) at
/// zero force, where the guess is exact.
UniformSeries low_pass_filter(std::span<const double> t, std::span<const double> f, double cutoff_hz,
                              const LowPassOptions& options = {});

/// Samples low_pass_filter transforms for a record spanning span_s at step
/// dt: the uniform_sample_count resampled ones and the pad after them (as
/// many again, and at least 8 cut-off periods). low_pass_filter refuses a
/// record whose transform exceeds kMaxUniformSamples (resample.h); callers
/// that want to say why before reading anything check this size first.
double low_pass_transform_size(double span_s, double dt, double cutoff_hz);

struct Spectrum {
  std::vector<double> frequency_hz;  ///< 0 … Nyquist, step 1/(N·dt)
  std::vector<double> amplitude;     ///< one-sided: a sine of amplitude A on a bin reads A
};

struct SpectrumOptions {
  double dt = 0.0;    ///< uniform resampling step, s; ≤ 0: median input step
  bool hann = false;  ///< Hann window (amplitudes corrected by its coherent gain)
};

/// One-sided amplitude spectrum |X_k|·2/N of the uniformly resampled history.
Spectrum amplitude_spectrum(std::span<const double> t, std::span<const double> f, const SpectrumOptions& options = {});

struct SpectralPeak {
  double frequency_hz = 0.0;
  double amplitude = 0.0;
};

/// The `count` largest local maxima of the spectrum above 0 Hz, largest first.
std::vector<SpectralPeak> dominant_frequencies(const Spectrum& spectrum, std::size_t count);

/// Sample of largest magnitude (signed value): the peak force of a history.
std::size_t index_of_peak(std::span<const double> f);

}  // namespace foisph::verify
