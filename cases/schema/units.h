#pragma once
// Physical quantities written with a unit in scene files ("8 mm", "50 MPa",
// "900 kg/m^3"), converted to SI and checked against the dimension the
// reader expects. A unit expression is a product of unit names with an
// optional SI prefix and an integer power: "kg/m^3", "Pa*s", "N*s", "J/kg",
// "kg*m^-3", "1/s". Angle is carried as its own pseudo-dimension so that a
// frequency (Hz) and an angular velocity (rad/s, rpm) cannot be mixed up.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace foisph::schema {

/// The dimension a parameter expects.
enum class Dimension {
  dimensionless,
  length,
  area,
  volume,
  time,
  mass,
  density,
  pressure,  ///< also stress, modulus, energy per volume
  speed,
  acceleration,
  viscosity,  ///< dynamic viscosity, Pa s
  frequency,
  angular_velocity,
  angle,
  force,
  energy,
  energy_per_mass,
  impulse,
};

/// Exponents of (length, mass, time, angle).
using DimensionExponents = std::array<int, 4>;

DimensionExponents exponents(Dimension d);
/// "a length", "a pressure", ... for messages.
std::string dimension_name(Dimension d);
/// The SI unit a bare number is taken in: "m", "Pa", "kg/m^3"; "" if dimensionless.
std::string si_unit(Dimension d);
/// A typical way to write a value of this dimension, for hints: "8 mm".
std::string unit_example(Dimension d);

/// Thrown by the parsers below; the scene loader adds file, line and key.
class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Quantity {
  double value;             ///< in SI
  DimensionExponents dims;  ///< what the unit expression amounts to
};

/// Parses "<number> <unit expression>" (space optional: "8mm"). A string
/// with no unit is dimensionless. Throws UnitError on bad syntax or an
/// unknown unit.
Quantity parse_quantity(std::string_view text);

/// Scale of a unit expression to SI, and its dimension: "mm" -> 1e-3, length.
Quantity parse_unit(std::string_view unit);

/// parse_quantity + check against `expected`; throws UnitError naming the
/// unit found and the unit expected.
double parse_quantity_as(std::string_view text, Dimension expected);

}  // namespace foisph::schema
