#include "eos/tabulated.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace foisph::eos {

Tabulated::Tabulated(double rho0, std::vector<TableRow> rows, double gamma)
    : rho0_(rho0), rows_(std::move(rows)), gamma_(gamma) {
  if (rows_.size() < 2) throw std::invalid_argument("tabulated EOS needs at least two rows");
  std::sort(rows_.begin(), rows_.end(), [](const TableRow& a, const TableRow& b) { return a.eps_v > b.eps_v; });
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (rows_[i].eps_v > 0.0)
      throw std::invalid_argument("tabulated EOS: volumetric strain must be <= 0 (compression)");
    if (!(rows_[i].K > 0.0)) throw std::invalid_argument("tabulated EOS: bulk unloading modulus must be > 0");
    if (i > 0 && rows_[i].eps_v == rows_[i - 1].eps_v)
      throw std::invalid_argument("tabulated EOS: repeated volumetric strain");
  }
}

// Piecewise-linear interpolation of column `field` in eps_v; beyond the
// table the last segment's slope continues (pressure) or the end value
// holds (modulus).
namespace {
template <class Field>
double interpolate(const std::vector<TableRow>& rows, double eps, Field field, bool extrapolate) {
  if (eps >= rows.front().eps_v) {
    if (!extrapolate) return field(rows.front());
    const TableRow& a = rows[0];
    const TableRow& b = rows[1];
    return field(a) + (field(b) - field(a)) * (eps - a.eps_v) / (b.eps_v - a.eps_v);
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (eps >= rows[i].eps_v) {
      const TableRow& a = rows[i - 1];
      const TableRow& b = rows[i];
      return field(a) + (field(b) - field(a)) * (eps - a.eps_v) / (b.eps_v - a.eps_v);
    }
  }
  if (!extrapolate) return field(rows.back());
  const TableRow& a = rows[rows.size() - 2];
  const TableRow& b = rows.back();
  return field(a) + (field(b) - field(a)) * (eps - a.eps_v) / (b.eps_v - a.eps_v);
}
}  // namespace

double Tabulated::loading_pressure(double eps_v) const {
  return interpolate(
      rows_, eps_v, [](const TableRow& r) { return r.p; }, true);
}

double Tabulated::unloading_modulus(double eps_v) const {
  return interpolate(
      rows_, eps_v, [](const TableRow& r) { return r.K; }, false);
}

EosResult Tabulated::evaluate(double rho, double e, double& eps_min) const {
  const double eps_v = std::log(rho0_ / rho);  // ln(V/V0)
  const double E = rho0_ * e;
  eps_min = std::min(eps_min, eps_v);
  const double K = unloading_modulus(eps_min);
  double p;
  if (eps_v <= eps_min) {
    p = loading_pressure(eps_v);  // on the loading curve
  } else {
    // Unloading from the peak. Above the table's first row (tension) the
    // line continues with the modulus K(0) from p(0) = rows_[0].p.
    p = loading_pressure(eps_min) - K * (eps_v - eps_min);
  }
  p += gamma_ * E;
  return {p, K / rho};
}

Tabulated Tabulated::ice(double rho0) {
  // Source Table A-2 (docs/physics.md §3): eps_v, p (MPa), K (GPa).
  return Tabulated(rho0,
                   {{0.0, 0.0, 8.960e9},
                    {-0.0076920, 68.95e6, 8.960e9},
                    {-0.0312500, 68.95e6, 2.210e9},
                    {-2.3025999, 68.95e6, 6.890e9}},
                   0.0);
}

}  // namespace foisph::eos
