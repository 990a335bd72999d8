#pragma once
// Per-element output fields of a shell part, in flat arrays ready for the
// HDF5/XDMF writer in cases/ (which owns files; this header does not).
#include <array>
#include <cstdint>
#include <vector>

#include "shells/shell_model.h"

namespace foisph::shells {

struct ShellFields {
  std::vector<std::uint8_t> active;           ///< 0 once eroded
  std::vector<std::array<double, 6>> stress;  ///< thickness-averaged, global: xx yy zz xy yz xz (Pa)
  std::vector<double> von_mises;              ///< largest over points (Pa)
  std::vector<double> plastic_strain;         ///< largest over points
  std::vector<double> surface_strain;         ///< effective strain, more strained surface
  /// Damage per mode averaged over plies and in-plane points (0..1):
  /// fibre tension, fibre compression, matrix tension, matrix compression.
  std::array<std::vector<double>, 4> damage;
  /// Per ply on request: layer_modes[e * n_layers + k] = FailureBits,
  /// layer_stress likewise (ply frame s11 s22 s12 s23 s13).
  std::vector<std::uint8_t> layer_modes;
  std::vector<std::array<double, 5>> layer_stress;
};

ShellFields element_fields(const ShellModel& model, bool per_layer = false);

}  // namespace foisph::shells
