#pragma once
// Distance between two force histories (docs/physics.md §8, Eq. 58).
#include <cstddef>
#include <span>

namespace foisph::verify {

/// Eq. 58: L2 = sqrt(Σ_n (F_coarse,n − F_fine,n)² / N), both histories
/// linearly resampled onto N uniform times spanning the overlap of their
/// time ranges. n_samples = 0: N = the larger count of input samples inside
/// the overlap (at least 2). Throws if the ranges do not overlap.
double l2_norm(std::span<const double> t_coarse, std::span<const double> f_coarse, std::span<const double> t_fine,
               std::span<const double> f_fine, std::size_t n_samples = 0);

}  // namespace foisph::verify
