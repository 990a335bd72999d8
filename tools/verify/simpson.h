#pragma once
// Impulse of a force history: integral of sampled data on an uneven time base.
#include <span>

namespace foisph::verify {

/// Composite Simpson's rule on a non-uniform base (docs/physics.md §8, impulse):
/// the non-uniform three-point formula on interval pairs, plus a
/// third-divided-difference correction so cubics integrate exactly on
/// uneven steps (the plain rule is exact for cubics only on even steps).
/// An odd interval count ends with a cubic-exact rule on the last interval.
/// 2 points: trapezoid; 3 points: plain Simpson (exact to quadratics, and
/// to cubics when the two steps are equal). t must be strictly increasing.
double integrate_simpson(std::span<const double> t, std::span<const double> f);

}  // namespace foisph::verify
