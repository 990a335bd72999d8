// Zero-phase low-pass filter and amplitude spectrum (docs/physics.md §8: force
// histories are filtered before peaks are read; cut-off from the spectrum).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "tools/verify/filter.h"

using namespace foisph::verify;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double f_low = 2e3, f_high = 40e3, cutoff = 10e3;
constexpr double a_low = 1.0, a_high = 0.6, phase_low = 0.7, phase_high = 0.3;

double low(double t) { return a_low * std::sin(2 * pi * f_low * t + phase_low); }
double high(double t) { return a_high * std::sin(2 * pi * f_high * t + phase_high); }

struct History {
  std::vector<double> t, f;
};

// 2 kHz + 40 kHz over 2.3 ms (not a whole number of periods of either, so
// the record is not periodic), sampled at 1 µs, or unevenly around 1 µs.
History sum_of_sines(bool uneven) {
  History h;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> step(0.5e-6, 1.5e-6);
  for (double t = 0.0; t <= 2.3e-3; t += uneven ? step(rng) : 1e-6) {
    h.t.push_back(t);
    h.f.push_back(low(t) + high(t));
  }
  return h;
}

// Edge region excluded from the checks: two cut-off periods. Any filter of a
// finite record must guess the signal beyond its ends (this one continues
// each end value); force histories start and end at zero force, where the
// guess is exact (tested below).
constexpr double edge = 2.0 / cutoff;

void check_sum_of_sines(const History& h, double dt) {
  const UniformSeries out = low_pass_filter(h.t, h.f, cutoff, {.dt = dt});
  ASSERT_NEAR(out.dt, 1e-6, 1e-7);
  // Residual against the low component alone bounds both the leakage of the
  // high component (< 1% of its amplitude) and the change of the low one.
  double worst = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double t = out.time(i);
    if (t < edge || t > h.t.back() - edge) continue;
    // The linear resampling of the uneven base itself smears the 40 kHz
    // component by < 0.1% (second-order interpolation error, dt²ω²/8).
    worst = std::max(worst, std::abs(out.values[i] - low(t)));
  }
  EXPECT_LT(worst, 0.01 * a_high);
  EXPECT_LT(worst, 0.01 * a_low);

  // No phase shift: each interior maximum of the output lies within one
  // sample of the low component's maximum, t = (π/2 − φ + 2πk)/ω, and
  // keeps the amplitude within 1%.
  int n_peaks = 0;
  for (int k = 0; k < 5; ++k) {
    const double t_peak = (pi / 2 - phase_low + 2 * pi * k) / (2 * pi * f_low);
    if (t_peak < edge || t_peak > h.t.back() - edge) continue;
    std::size_t best = 0;
    double best_value = -1e300;
    for (std::size_t i = 0; i < out.size(); ++i)
      if (std::abs(out.time(i) - t_peak) < 0.25 / f_low && out.values[i] > best_value) {
        best_value = out.values[i];
        best = i;
      }
    EXPECT_LT(std::abs(out.time(best) - t_peak), out.dt) << "peak " << k;
    EXPECT_NEAR(best_value, a_low, 0.01 * a_low) << "peak " << k;
    ++n_peaks;
  }
  EXPECT_GE(n_peaks, 3);
}

}  // namespace

// Reference: the 2 kHz component alone. Tolerances: < 1% amplitude of the
// removed 40 kHz component, low amplitude within 1%, peak times within one
// sample (issue 3, "Done when").
TEST(LowPassFilter, SumOfSinesUniformBase) { check_sum_of_sines(sum_of_sines(false), 0.0); }

// Same on an uneven base (steps 0.5–1.5 µs), resampled at 1 µs.
TEST(LowPassFilter, SumOfSinesNonUniformBase) { check_sum_of_sines(sum_of_sines(true), 1e-6); }

// A force-like pulse (half-sine, 1 ms, 1 MN, zero before and after) with
// 40 kHz noise of 20% amplitude: filtered peak within 1% of 1 MN and at the
// pulse centre within one sample, over the whole record (no edge excluded).
TEST(LowPassFilter, ForcePulseKeepsPeakAndTiming) {
  std::vector<double> t, f;
  for (double x = 0.0; x <= 1.5e-3; x += 1e-6) {
    const double pulse = (x > 0.2e-3 && x < 1.2e-3) ? 1e6 * std::sin(pi * (x - 0.2e-3) / 1e-3) : 0.0;
    t.push_back(x);
    f.push_back(pulse + 0.2e6 * std::sin(2 * pi * f_high * x));
  }
  const UniformSeries out = low_pass_filter(t, f, cutoff);
  const std::size_t i = index_of_peak(out.values);
  EXPECT_NEAR(out.values[i], 1e6, 0.01e6);
  EXPECT_LT(std::abs(out.time(i) - 0.7e-3), out.dt);
}

// A constant passes unchanged (the pad continues it). Tolerance 1e-9 relative.
TEST(LowPassFilter, ConstantPassesUnchanged) {
  std::vector<double> t, f;
  for (int i = 0; i < 500; ++i) {
    t.push_back(i * 2e-6);
    f.push_back(5.2e5);
  }
  const UniformSeries out = low_pass_filter(t, f, cutoff);
  for (double v : out.values) EXPECT_NEAR(v, 5.2e5, 1e-9 * 5.2e5);
}

// A bird-like wall force (zero until first contact at 36 µs, a 4.7 MN spike
// decaying in 30 µs to a 0.5 MN plateau, 40 kHz noise of 0.2 MN) cut off at
// 0.5 ms, mid-plateau, as a short run is. Reference: the same filter on a
// record 3 ms longer that holds the true continuation (plateau to 3 ms, then
// rest), where the ends are far away. The truncated record must agree within
// 0.5% of the peak everywhere but the last two cut-off periods, and its peak
// within 0.1%.
TEST(LowPassFilter, TruncatedBirdForceMatchesLongRecord) {
  auto force = [](double t) {
    if (t < 36e-6 || t > 3e-3) return 0.0;
    const double s = t - 36e-6;
    return std::min(1.0, s / 10e-6) * (5e5 + 4.2e6 * std::exp(-s / 30e-6)) + 2e5 * std::sin(2 * pi * f_high * t);
  };
  std::vector<double> t_short, f_short, t_long, f_long;
  for (int i = -1000; i <= 5000; ++i) {
    const double t = i * 1e-6;
    t_long.push_back(t);
    f_long.push_back(force(t));
    if (i >= 0 && i <= 500) {
      t_short.push_back(t);
      f_short.push_back(force(t));
    }
  }
  const UniformSeries s = low_pass_filter(t_short, f_short, cutoff, {.dt = 1e-6});
  const UniformSeries l = low_pass_filter(t_long, f_long, cutoff, {.dt = 1e-6});
  const double peak = l.values[index_of_peak(l.values)];
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.time(i) > 0.5e-3 - edge) break;
    EXPECT_NEAR(s.values[i], l.values[i + 1000], 0.005 * peak) << "t = " << s.time(i);
  }
  EXPECT_NEAR(s.values[index_of_peak(s.values)], peak, 1e-3 * peak);
}

// An ice-like wall force whose record starts 2.5 us before contact (the nose
// a fraction of a millimetre from the plate): a 100 kN spike falling to
// zero in 3 us, then a 5 kN flow force to the end, filtered at C2's
// 25.6 kHz (a quarter cut-off period is 9.8 us, longer than the lead).
// Reference: the same filter on the record with 1 ms of rest before it,
// where the start is far away. Before the record the force is at rest, so
// the short record must give the same filtered force: within 0.1% of the
// peak everywhere but the last two cut-off periods (the end pad is the same
// guess in both).
TEST(LowPassFilter, ContactSoonAfterTheRecordStartsMatchesLongLead) {
  constexpr double ice_cutoff = 25.6e3, contact = 2.5e-6, dt = 0.1e-6, end = 0.15e-3;
  auto force = [&](double t) {
    if (t < contact) return 0.0;
    const double s = t - contact;
    return 5e3 + std::max(0.0, 95e3 * (1.0 - s / 3e-6));
  };
  std::vector<double> t_short, f_short, t_long, f_long;
  const int lead = 10000;  // 1 ms at dt
  for (int i = -lead; dt * i <= end + 0.5 * dt; ++i) {
    const double t = i * dt;
    t_long.push_back(t);
    f_long.push_back(force(t));
    if (i >= 0) {
      t_short.push_back(t);
      f_short.push_back(force(t));
    }
  }
  const UniformSeries s = low_pass_filter(t_short, f_short, ice_cutoff, {.dt = dt});
  const UniformSeries l = low_pass_filter(t_long, f_long, ice_cutoff, {.dt = dt});
  const double peak = l.values[index_of_peak(l.values)];
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.time(i) > end - 2.0 / ice_cutoff) break;
    ASSERT_NEAR(s.values[i], l.values[i + lead], 1e-3 * peak) << "t = " << s.time(i);
  }
}

TEST(LowPassFilter, BadInputThrows) {
  const History h = sum_of_sines(false);
  EXPECT_THROW(low_pass_filter(h.t, h.f, 0.0), std::invalid_argument);
  EXPECT_THROW(low_pass_filter(h.t, h.f, -5.0), std::invalid_argument);
  EXPECT_THROW(low_pass_filter(std::vector<double>{0, 1, 1, 2}, std::vector<double>{0, 1, 2, 3}, 1.0),
               std::invalid_argument);
}

// Spectrum of 2 kHz (amplitude 1) + 40 kHz (0.6) on a record of exactly 10 ms
// (bins 100 Hz apart, both tones on a bin): the two dominant frequencies are
// the tones, amplitudes within 1% (a tone on a bin reads its amplitude).
TEST(AmplitudeSpectrum, FindsDominantFrequencies) {
  std::vector<double> t, f;
  for (int i = 0; i < 10000; ++i) {
    t.push_back(i * 1e-6);
    f.push_back(low(t.back()) + high(t.back()));
  }
  const Spectrum s = amplitude_spectrum(t, f);
  const auto peaks = dominant_frequencies(s, 5);
  ASSERT_GE(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].frequency_hz, f_low, 1.0);
  EXPECT_NEAR(peaks[0].amplitude, a_low, 0.01 * a_low);
  EXPECT_NEAR(peaks[1].frequency_hz, f_high, 1.0);
  EXPECT_NEAR(peaks[1].amplitude, a_high, 0.01 * a_high);
  EXPECT_NEAR(s.frequency_hz.back(), 0.5e6, 1.0);  // Nyquist of 1 µs
}

// With a Hann window, off-bin tones still stand out: 2.05 kHz and 40.03 kHz
// over 10 ms are found within two bins (200 Hz).
TEST(AmplitudeSpectrum, HannWindowOffBin) {
  std::vector<double> t, f;
  for (int i = 0; i < 10000; ++i) {
    t.push_back(i * 1e-6);
    f.push_back(std::sin(2 * pi * 2050 * t.back()) + 0.6 * std::sin(2 * pi * 40030 * t.back()));
  }
  const auto peaks = dominant_frequencies(amplitude_spectrum(t, f, {.hann = true}), 2);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].frequency_hz, 2050, 200);
  EXPECT_NEAR(peaks[1].frequency_hz, 40030, 200);
}
