#include "shells/shell_fields.h"

namespace foisph::shells {

ShellFields element_fields(const ShellModel& m, bool per_layer) {
  ShellFields f;
  const int ne = m.n_elements(), nz = m.n_layers();
  f.active.resize(ne);
  f.stress.resize(ne);
  f.von_mises.resize(ne);
  f.plastic_strain.resize(ne);
  f.surface_strain.resize(ne);
  for (auto& d : f.damage) d.resize(ne);
  if (per_layer) {
    f.layer_modes.resize(static_cast<std::size_t>(ne) * nz);
    f.layer_stress.resize(static_cast<std::size_t>(ne) * nz);
  }
  constexpr FailureBits modes[4] = {fibre_tension, fibre_compression, matrix_tension, matrix_compression};
  for (int e = 0; e < ne; ++e) {
    f.active[e] = m.element_active(e) ? 1 : 0;
    const Eigen::Matrix3d s = m.element_stress_global(e);
    f.stress[e] = {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(1, 2), s(0, 2)};
    f.von_mises[e] = m.element_von_mises(e);
    f.plastic_strain[e] = m.element_plastic_strain(e);
    f.surface_strain[e] = m.element_surface_strain(e);
    for (int k = 0; k < 4; ++k) f.damage[k][e] = m.element_damage(e, modes[k]);
    if (per_layer)
      for (int k = 0; k < nz; ++k) {
        f.layer_modes[static_cast<std::size_t>(e) * nz + k] = m.layer_failure(e, k);
        f.layer_stress[static_cast<std::size_t>(e) * nz + k] = m.layer_stress(e, k);
      }
  }
  return f;
}

}  // namespace foisph::shells
