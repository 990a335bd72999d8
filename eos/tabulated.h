#pragma once
#include <string>
#include <vector>

#include "eos/eos_result.h"

namespace foisph::eos {

/// One row of a tabulated (compaction) EOS: volumetric strain
/// eps_v = ln(V/V0) (negative in compression), pressure and bulk
/// unloading modulus at that strain.
struct TableRow {
  double eps_v;
  double p;  ///< Pa
  double K;  ///< Pa
};

/// Tabulated EOS with compaction (docs/physics.md §3, source Eq. 33, LS-DYNA
/// *EOS_TABULATED_COMPACTION):  p = C(eps_v) + gamma T(eps_v) E.
/// Loading follows the piecewise-linear C(eps_v); once a particle has
/// reached a peak compression eps_min, unloading and reloading above it
/// follow the bulk modulus K(eps_min):
///   p = C(eps_min) - K(eps_min) (eps_v - eps_min)     for eps_v > eps_min.
/// The thermal term uses T = 1 (gamma constant), which is what the ice
/// table needs (gamma = 0). Sound speed c^2 = K(eps_min)/rho: the unloading
/// modulus stays positive on the table's flat plateau, where the loading
/// slope is zero.
class Tabulated {
 public:
  /// Rows in any order; they are sorted from least to most compressed.
  /// Throws std::invalid_argument on fewer than two rows, repeated strains,
  /// positive strains or a non-positive modulus.
  Tabulated(double rho0, std::vector<TableRow> rows, double gamma = 0.0);

  /// eps_min: the particle's most negative eps_v so far (history,
  /// initialise to 0); updated in place.
  EosResult evaluate(double rho, double e, double& eps_min) const;

  double rho0() const { return rho0_; }
  const std::vector<TableRow>& rows() const { return rows_; }

  /// The source's ice table (Table A-2).
  static Tabulated ice(double rho0 = 900.0);

 private:
  double loading_pressure(double eps_v) const;
  double unloading_modulus(double eps_v) const;

  double rho0_;
  std::vector<TableRow> rows_;  // eps_v decreasing: rows_[0].eps_v is the least compressed
  double gamma_;
};

}  // namespace foisph::eos
