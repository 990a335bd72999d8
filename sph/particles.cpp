#include "sph/particles.h"

#include <type_traits>

namespace foisph::sph {

namespace {
template <class T>
T zero() {
  if constexpr (std::is_arithmetic_v<T>)
    return T{0};
  else
    return T::Zero();
}
}  // namespace

void ParticleSet::resize(std::size_t n, bool with_stress, bool with_eos_history) {
  // Zero-filled: Eigen types would otherwise start uninitialised.
  for_each_array([n](auto& array) { array.assign(n, zero<typename std::decay_t<decltype(array)>::value_type>()); });
  if (!with_stress) S.clear();
  if (!with_eos_history) eps_min.clear();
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
