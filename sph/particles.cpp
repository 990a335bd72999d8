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
  // In place, cycle by cycle (new slot k takes old order[k]): a sorted copy
  // of each array allocated and freed at every neighbour build left the
  // heap fragmented, about 0.1-0.2 KB per particle of resident memory by the
  // end of a bird impact (glibc's mmap threshold rises after the first free,
  // so later copies came from the heap). The cycles are listed once, slot
  // after slot, so that moving each array along them reads addresses known
  // in advance rather than chasing order[] one load at a time per array.
  const std::size_t n = order.size();
  std::vector<std::uint32_t> chain;  // every cycle's slots in order
  std::vector<std::size_t> ends;     // where each cycle ends in chain
  chain.reserve(n);
  std::vector<std::uint8_t> listed(n, 0);
  for (std::size_t start = 0; start < n; ++start) {
    if (listed[start]) continue;
    std::size_t k = start;
    do {
      listed[k] = 1;
      chain.push_back(static_cast<std::uint32_t>(k));
      k = order[k];
    } while (k != start);
    ends.push_back(chain.size());
  }
  for_each_array([&](auto& array) {
    if (array.empty()) return;
    std::size_t begin = 0;
    for (const std::size_t end : ends) {
      const auto first = array[chain[begin]];
      for (std::size_t t = begin; t + 1 < end; ++t) array[chain[t]] = array[chain[t + 1]];
      array[chain[end - 1]] = first;
      begin = end;
    }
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
