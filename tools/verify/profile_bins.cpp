#include "tools/verify/profile_bins.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace foisph::verify {

std::vector<ProfileBin> bin_profile(const std::vector<ProfileSample>& samples, double lo, double hi, std::size_t n) {
  if (n == 0) throw std::invalid_argument("binning: need at least one bin");
  if (!(hi > lo)) throw std::invalid_argument("binning: range upper end must exceed the lower end");
  const double width = (hi - lo) / static_cast<double>(n);
  std::vector<ProfileBin> bins(n);
  for (std::size_t b = 0; b < n; ++b) bins[b].centre = lo + (static_cast<double>(b) + 0.5) * width;
  for (const ProfileSample& s : samples) {
    if (!(s.coordinate >= lo && s.coordinate < hi)) continue;
    const std::size_t b = std::min(n - 1, static_cast<std::size_t>((s.coordinate - lo) / width));
    ProfileBin& bin = bins[b];
    ++bin.count;
    bin.mass += s.mass;
    bin.rho += s.mass * s.rho;
    bin.u += s.mass * s.u;
    bin.p += s.mass * s.p;
  }
  for (ProfileBin& bin : bins)
    if (bin.mass > 0.0) {
      bin.rho /= bin.mass;
      bin.u /= bin.mass;
      bin.p /= bin.mass;
    }
  return bins;
}

ProfileComparison compare_profile(const std::vector<ProfileBin>& bins,
                                  const std::function<FlowState(double coordinate)>& exact) {
  ProfileComparison c;
  for (const ProfileBin& bin : bins) {
    if (bin.count == 0 || !(bin.mass > 0.0)) continue;
    const FlowState e = exact(bin.centre);
    c.bins.push_back(bin);
    c.exact.push_back(e);
    c.l1_rho += std::abs(bin.rho - e.rho);
    c.l1_u += std::abs(bin.u - e.u);
    c.l1_p += std::abs(bin.p - e.p);
    c.scale_rho += std::abs(e.rho);
    c.scale_u += std::abs(e.u);
    c.scale_p += std::abs(e.p);
  }
  if (c.bins.empty()) throw std::invalid_argument("binning: no particle falls in the binned range");
  const double n = static_cast<double>(c.bins.size());
  for (double* q : {&c.l1_rho, &c.l1_u, &c.l1_p, &c.scale_rho, &c.scale_u, &c.scale_p}) *q /= n;
  return c;
}

}  // namespace foisph::verify
