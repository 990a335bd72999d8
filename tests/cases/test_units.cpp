// Unit parsing for scene values: each unit against its SI definition to
// 1e-12 relative (exact SI prefixes; rpm = 2 pi / 60 rad/s).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cases/schema/units.h"

namespace foisph::schema {
namespace {

void expect_rel(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * std::abs(want)) << got << " vs " << want; }

TEST(Units, LengthTimeMass) {
  expect_rel(parse_quantity_as("8 mm", Dimension::length), 8e-3);
  expect_rel(parse_quantity_as("8mm", Dimension::length), 8e-3);
  expect_rel(parse_quantity_as("17.5 mm", Dimension::length), 17.5e-3);
  expect_rel(parse_quantity_as("1.5 cm", Dimension::length), 1.5e-2);
  expect_rel(parse_quantity_as("2 m", Dimension::length), 2.0);
  expect_rel(parse_quantity_as("3 in", Dimension::length), 3 * 0.0254);
  expect_rel(parse_quantity_as("2.0 ms", Dimension::time), 2.0e-3);
  expect_rel(parse_quantity_as("10 us", Dimension::time), 10e-6);
  expect_rel(parse_quantity_as("10 \xC2\xB5s", Dimension::time), 10e-6);  // micro sign
  expect_rel(parse_quantity_as("10 \xCE\xBCs", Dimension::time), 10e-6);  // greek mu
  expect_rel(parse_quantity_as("5 ns", Dimension::time), 5e-9);
  expect_rel(parse_quantity_as("1 min", Dimension::time), 60.0);
  expect_rel(parse_quantity_as("9.0413 g", Dimension::mass), 9.0413e-3);
  expect_rel(parse_quantity_as("2.5 kg", Dimension::mass), 2.5);
}

TEST(Units, DerivedUnits) {
  expect_rel(parse_quantity_as("50 MPa", Dimension::pressure), 50e6);
  expect_rel(parse_quantity_as("8.96 GPa", Dimension::pressure), 8.96e9);
  expect_rel(parse_quantity_as("101.325 kPa", Dimension::pressure), 101325.0);
  expect_rel(parse_quantity_as("1 N/m^2", Dimension::pressure), 1.0);
  expect_rel(parse_quantity_as("900 kg/m^3", Dimension::density), 900.0);
  expect_rel(parse_quantity_as("0.9 g/cm^3", Dimension::density), 900.0);
  expect_rel(parse_quantity_as("900 kg*m^-3", Dimension::density), 900.0);
  expect_rel(parse_quantity_as("4e-3 Pa*s", Dimension::viscosity), 4e-3);
  expect_rel(parse_quantity_as("1.746e-5 Pa s", Dimension::viscosity), 1.746e-5);
  expect_rel(parse_quantity_as("10 kHz", Dimension::frequency), 1e4);
  expect_rel(parse_quantity_as("25.6 kHz", Dimension::frequency), 25.6e3);
  expect_rel(parse_quantity_as("100 1/s", Dimension::frequency), 100.0);
  expect_rel(parse_quantity_as("228 m/s", Dimension::speed), 228.0);
  expect_rel(parse_quantity_as("700 ft/s", Dimension::speed), 213.36);
  expect_rel(parse_quantity_as("1 kJ/kg", Dimension::energy_per_mass), 1e3);
  expect_rel(parse_quantity_as("568 N*s", Dimension::impulse), 568.0);
  expect_rel(parse_quantity_as("2166 rpm", Dimension::angular_velocity), 2166 * 2 * std::numbers::pi / 60);
  expect_rel(parse_quantity_as("226.8 rad/s", Dimension::angular_velocity), 226.8);
  expect_rel(parse_quantity_as("-1e-3 m", Dimension::length), -1e-3);
  expect_rel(parse_quantity_as("+2.5E2 mm", Dimension::length), 0.25);
  expect_rel(parse_quantity_as("30 %", Dimension::dimensionless), 0.3);
}

TEST(Units, WrongDimensionNamesBothUnits) {
  try {
    parse_quantity_as("8 kg", Dimension::length);
    FAIL() << "no throw";
  } catch (const UnitError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'kg' is a mass"), std::string::npos) << what;
    EXPECT_NE(what.find("expected a length (m"), std::string::npos) << what;
  }
  // Frequency and angular velocity are kept apart (angle is a pseudo-dimension).
  EXPECT_THROW(parse_quantity_as("10 Hz", Dimension::angular_velocity), UnitError);
  EXPECT_THROW(parse_quantity_as("8", Dimension::length), UnitError);
}

TEST(Units, Malformed) {
  for (const char* s : {"mm", "", "8 furlong", "8 m/", "8 //s", "8 m^x", "1..2 m", ". m", "8 kPa**s"})
    EXPECT_THROW(parse_quantity(s), UnitError) << s;
}

}  // namespace
}  // namespace foisph::schema
