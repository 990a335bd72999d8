#pragma once
// What every equation of state returns for one particle.

namespace foisph::eos {

/// Pressure and squared isentropic sound speed of one state. c2 may come
/// out <= 0 (e.g. deep in tension); the caller clamps it to a floor and
/// counts the clamps (docs/physics.md §3: c must stay real and positive).
struct EosResult {
  double p;   ///< pressure, Pa
  double c2;  ///< squared sound speed, m^2/s^2
};

}  // namespace foisph::eos
