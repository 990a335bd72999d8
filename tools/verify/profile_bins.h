#pragma once
// Particles binned along one coordinate (x, or the distance from a centre or
// an axis) against an exact profile (no I/O).
#include <cstddef>
#include <functional>
#include <vector>

#include "tools/verify/flow_state.h"

namespace foisph::verify {

/// One particle: its coordinate, mass and the compared fields (u: the
/// velocity component along the coordinate).
struct ProfileSample {
  double coordinate, mass, rho, u, p;
};

/// Mass-weighted means of the particles whose coordinate falls in one bin.
struct ProfileBin {
  double centre = 0.0;
  std::size_t count = 0;
  double mass = 0.0;
  double rho = 0.0, u = 0.0, p = 0.0;
};

/// n equal bins over [lo, hi); particles outside are left out. Empty bins
/// are kept with count 0. Throws std::invalid_argument for n = 0 or hi ≤ lo.
std::vector<ProfileBin> bin_profile(const std::vector<ProfileSample>& samples, double lo, double hi, std::size_t n);

struct ProfileComparison {
  std::vector<ProfileBin> bins;                          ///< the non-empty bins
  std::vector<FlowState> exact;                          ///< the exact state at each bin centre
  double l1_rho = 0.0, l1_u = 0.0, l1_p = 0.0;           ///< mean over bins of |bin mean − exact|
  double scale_rho = 0.0, scale_u = 0.0, scale_p = 0.0;  ///< mean over bins of |exact|
};

/// L1 errors per bin, every non-empty bin weighted alike: for equal bins
/// this is (1/L) ∫ |q_SPH − q_exact| dx over the binned length with the SPH
/// field taken as the bin's mass-weighted mean and the exact one at the bin
/// centre. Throws std::invalid_argument when every bin is empty.
ProfileComparison compare_profile(const std::vector<ProfileBin>& bins,
                                  const std::function<FlowState(double coordinate)>& exact);

}  // namespace foisph::verify
