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
  // heap fragmented, about 0.2 KB per particle of resident memory by the end
  // of a bird impact (glibc's mmap threshold rises after the first free, so
  // later copies came from the heap).
  std::vector<bool> done(order.size());
  for_each_array([&](auto& array) {
    if (array.empty()) return;
    done.assign(order.size(), false);
    for (std::size_t start = 0; start < order.size(); ++start) {
      if (done[start]) continue;
      auto first = array[start];
      std::size_t k = start;
      for (;;) {
        done[k] = true;
        const std::size_t from = order[k];
        if (from == start) {
          array[k] = first;
          break;
        }
        array[k] = array[from];
        k = from;
      }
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
