#include "sph/particles.h"

namespace foisph::sph {

void ParticleSet::resize(std::size_t n, bool with_stress, bool with_eos_history) {
  for_each_array([n](auto& array) { array.resize(n); });
  if (!with_stress) S.clear();
  if (!with_eos_history) eps_min.clear();
  if (with_stress) S.assign(n, Mat3::Zero());
  if (with_eos_history) eps_min.assign(n, 0.0);
}

void ParticleSet::permute(const std::vector<std::uint32_t>& order) {
  for_each_array([&order](auto& array) {
    if (array.empty()) return;
    std::remove_reference_t<decltype(array)> sorted(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = array[order[k]];
    array.swap(sorted);
  });
}

void ParticleSet::compact(const std::vector<char>& keep) {
  for_each_array([&keep](auto& array) {
    if (array.empty()) return;
    std::size_t out = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) array[out++] = array[i];
    array.resize(out);
  });
}

}  // namespace foisph::sph
