#include "sph/eos_update.h"

#include <cmath>
#include <type_traits>

namespace foisph::sph {

void update_pressure(ParticleSet& P, const std::vector<Material>& materials, EosCounters& counters) {
  const std::size_t n = P.size();
  for (std::size_t mi = 0; mi < materials.size(); ++mi) {
    const Material& mat = materials[mi];
    const double p_min = -mat.pressure_cutoff;
    const double c2_floor = mat.c_floor * mat.c_floor;
    std::size_t clamps = 0, clips = 0;
    std::visit(
        [&](const auto& eos) {
          using E = std::decay_t<decltype(eos)>;
#pragma omp parallel for reduction(+ : clamps, clips) schedule(static)
          for (std::size_t i = 0; i < n; ++i) {
            if (P.material[i] != mi) continue;
            eos::EosResult r;
            if constexpr (std::is_same_v<E, eos::Tabulated>)
              r = eos.evaluate(P.rho[i], P.e[i], P.eps_min[i]);
            else
              r = eos.evaluate(P.rho[i], P.e[i]);
            if (r.p < p_min) {
              r.p = p_min;
              ++clips;
            }
            if (!(r.c2 >= c2_floor)) {  // also catches NaN
              r.c2 = c2_floor;
              ++clamps;
            }
            P.p[i] = r.p;
            P.c[i] = std::sqrt(r.c2);
          }
        },
        mat.eos);
    counters.sound_speed_clamps += clamps;
    counters.tension_clips += clips;
  }
}

double reference_sound_speed(const Material& material, double e) {
  return std::visit(
      [&](const auto& eos) {
        using E = std::decay_t<decltype(eos)>;
        eos::EosResult r;
        if constexpr (std::is_same_v<E, eos::Tabulated>) {
          double eps_min = 0.0;
          r = eos.evaluate(material.rho0, e, eps_min);
        } else {
          r = eos.evaluate(material.rho0, e);
        }
        return std::sqrt(std::max(r.c2, 0.0));
      },
      material.eos);
}

}  // namespace foisph::sph
