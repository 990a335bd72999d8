#include "cases/schema/units.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace foisph::schema {

namespace {

constexpr DimensionExponents kNone{0, 0, 0, 0};

struct UnitDef {
  std::string_view name;
  double scale;
  DimensionExponents dims;
  bool prefixable;
};

constexpr double kPi = std::numbers::pi;

// Exponents: length, mass, time, angle.
constexpr UnitDef kUnits[] = {
    {"m", 1.0, {1, 0, 0, 0}, true},
    {"g", 1e-3, {0, 1, 0, 0}, true},
    {"s", 1.0, {0, 0, 1, 0}, true},
    {"min", 60.0, {0, 0, 1, 0}, false},
    {"h", 3600.0, {0, 0, 1, 0}, false},
    {"Pa", 1.0, {-1, 1, -2, 0}, true},
    {"bar", 1e5, {-1, 1, -2, 0}, true},
    {"psi", 6894.757293168361, {-1, 1, -2, 0}, false},
    {"N", 1.0, {1, 1, -2, 0}, true},
    {"J", 1.0, {2, 1, -2, 0}, true},
    {"W", 1.0, {2, 1, -3, 0}, true},
    {"Hz", 1.0, {0, 0, -1, 0}, true},
    {"rad", 1.0, {0, 0, 0, 1}, true},
    {"deg", kPi / 180.0, {0, 0, 0, 1}, false},
    {"\xC2\xB0", kPi / 180.0, {0, 0, 0, 1}, false},  // degree sign
    {"rev", 2.0 * kPi, {0, 0, 0, 1}, false},
    {"rpm", 2.0 * kPi / 60.0, {0, 0, -1, 1}, false},
    {"ft", 0.3048, {1, 0, 0, 0}, false},
    {"in", 0.0254, {1, 0, 0, 0}, false},
    {"lb", 0.45359237, {0, 1, 0, 0}, false},
    {"L", 1e-3, {3, 0, 0, 0}, true},
    {"%", 1e-2, {0, 0, 0, 0}, false},
};

struct Prefix {
  std::string_view name;
  double scale;
};

constexpr Prefix kPrefixes[] = {
    {"T", 1e12},
    {"G", 1e9},
    {"M", 1e6},
    {"k", 1e3},
    {"c", 1e-2},
    {"m", 1e-3},
    {"u", 1e-6},
    {"\xC2\xB5", 1e-6} /* micro sign */,
    {"\xCE\xBC", 1e-6} /* greek mu */,
    {"n", 1e-9},
};

const UnitDef* find_unit(std::string_view name) {
  for (const auto& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

// One unit name, possibly prefixed: "mm" -> (1e-3, length).
Quantity unit_term(std::string_view name, std::string_view whole) {
  if (const UnitDef* u = find_unit(name)) return {u->scale, u->dims};
  for (const auto& p : kPrefixes) {
    if (name.size() > p.name.size() && name.substr(0, p.name.size()) == p.name) {
      const UnitDef* u = find_unit(name.substr(p.name.size()));
      if (u && u->prefixable) return {p.scale * u->scale, u->dims};
    }
  }
  throw UnitError("unknown unit '" + std::string(name) + "' in '" + std::string(whole) +
                  "' (known: m, g, s, min, h, Pa, bar, psi, N, J, W, Hz, rad, deg, rev, rpm, "
                  "ft, in, lb, L, % with prefixes T G M k c m u/\xC2\xB5 n)");
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

DimensionExponents exponents(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return {0, 0, 0, 0};
    case Dimension::length: return {1, 0, 0, 0};
    case Dimension::area: return {2, 0, 0, 0};
    case Dimension::volume: return {3, 0, 0, 0};
    case Dimension::time: return {0, 0, 1, 0};
    case Dimension::mass: return {0, 1, 0, 0};
    case Dimension::density: return {-3, 1, 0, 0};
    case Dimension::pressure: return {-1, 1, -2, 0};
    case Dimension::speed: return {1, 0, -1, 0};
    case Dimension::acceleration: return {1, 0, -2, 0};
    case Dimension::viscosity: return {-1, 1, -1, 0};
    case Dimension::frequency: return {0, 0, -1, 0};
    case Dimension::angular_velocity: return {0, 0, -1, 1};
    case Dimension::angle: return {0, 0, 0, 1};
    case Dimension::force: return {1, 1, -2, 0};
    case Dimension::energy: return {2, 1, -2, 0};
    case Dimension::energy_per_mass: return {2, 0, -2, 0};
    case Dimension::impulse: return {1, 1, -1, 0};
  }
  return kNone;
}

std::string dimension_name(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "a dimensionless number";
    case Dimension::length: return "a length";
    case Dimension::area: return "an area";
    case Dimension::volume: return "a volume";
    case Dimension::time: return "a time";
    case Dimension::mass: return "a mass";
    case Dimension::density: return "a density";
    case Dimension::pressure: return "a pressure";
    case Dimension::speed: return "a speed";
    case Dimension::acceleration: return "an acceleration";
    case Dimension::viscosity: return "a dynamic viscosity";
    case Dimension::frequency: return "a frequency";
    case Dimension::angular_velocity: return "an angular velocity";
    case Dimension::angle: return "an angle";
    case Dimension::force: return "a force";
    case Dimension::energy: return "an energy";
    case Dimension::energy_per_mass: return "an energy per mass";
    case Dimension::impulse: return "an impulse";
  }
  return "a quantity";
}

std::string si_unit(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "";
    case Dimension::length: return "m";
    case Dimension::area: return "m^2";
    case Dimension::volume: return "m^3";
    case Dimension::time: return "s";
    case Dimension::mass: return "kg";
    case Dimension::density: return "kg/m^3";
    case Dimension::pressure: return "Pa";
    case Dimension::speed: return "m/s";
    case Dimension::acceleration: return "m/s^2";
    case Dimension::viscosity: return "Pa*s";
    case Dimension::frequency: return "Hz";
    case Dimension::angular_velocity: return "rad/s";
    case Dimension::angle: return "rad";
    case Dimension::force: return "N";
    case Dimension::energy: return "J";
    case Dimension::energy_per_mass: return "J/kg";
    case Dimension::impulse: return "N*s";
  }
  return "";
}

std::string unit_example(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "0.5";
    case Dimension::length: return "8 mm";
    case Dimension::area: return "1 cm^2";
    case Dimension::volume: return "1 L";
    case Dimension::time: return "2 ms";
    case Dimension::mass: return "2.5 kg";
    case Dimension::density: return "900 kg/m^3";
    case Dimension::pressure: return "50 MPa";
    case Dimension::speed: return "228 m/s";
    case Dimension::acceleration: return "9.81 m/s^2";
    case Dimension::viscosity: return "4e-3 Pa*s";
    case Dimension::frequency: return "10 kHz";
    case Dimension::angular_velocity: return "2166 rpm";
    case Dimension::angle: return "30 deg";
    case Dimension::force: return "1 kN";
    case Dimension::energy: return "1 kJ";
    case Dimension::energy_per_mass: return "1 kJ/kg";
    case Dimension::impulse: return "568 N*s";
  }
  return "";
}

Quantity parse_unit(std::string_view unit) {
  const std::string_view whole = unit;
  Quantity q{1.0, kNone};
  bool divide = false;  // the next term is in the denominator
  bool expect_term = true;
  std::size_t i = 0;
  auto sep = [&](std::size_t k) -> int {  // length of a separator at k, 0 if none
    if (unit[k] == '*' || unit[k] == '/' || is_space(unit[k])) return 1;
    if (unit.substr(k, 2) == "\xC2\xB7") return 2;  // middle dot
    return 0;
  };
  unit = trim(unit);
  if (unit.empty()) return q;
  while (i < unit.size()) {
    if (const int n = sep(i)) {
      if (unit[i] == '/') {
        if (divide || expect_term) throw UnitError("malformed unit '" + std::string(whole) + "'");
        divide = true;
        expect_term = true;
      } else if (!is_space(unit[i]) && expect_term) {
        throw UnitError("malformed unit '" + std::string(whole) + "'");
      } else if (!is_space(unit[i])) {
        expect_term = true;
      }
      i += n;
      continue;
    }
    // A term: name up to a separator or '^'.
    const std::size_t start = i;
    while (i < unit.size() && !sep(i) && unit[i] != '^') ++i;
    const std::string_view name = unit.substr(start, i - start);
    int power = 1;
    if (i < unit.size() && unit[i] == '^') {
      ++i;
      const std::size_t ps = i;
      if (i < unit.size() && (unit[i] == '-' || unit[i] == '+')) ++i;
      while (i < unit.size() && unit[i] >= '0' && unit[i] <= '9') ++i;
      const std::string_view ptext = unit.substr(ps, i - ps);
      auto [ptr, ec] =
          std::from_chars(ptext.data() + (ptext.starts_with('+') ? 1 : 0), ptext.data() + ptext.size(), power);
      if (ec != std::errc() || ptr != ptext.data() + ptext.size())
        throw UnitError("malformed power in unit '" + std::string(whole) + "'");
      if (power < -12 || power > 12)
        throw UnitError("power " + std::string(ptext) + " in unit '" + std::string(whole) +
                        "' is out of range [-12, 12]");
    }
    if (name.empty()) throw UnitError("malformed unit '" + std::string(whole) + "'");
    Quantity t{1.0, kNone};
    if (name != "1") t = unit_term(name, whole);
    if (divide) power = -power;
    q.value *= std::pow(t.value, power);
    for (int k = 0; k < 4; ++k) q.dims[k] += power * t.dims[k];
    divide = false;
    expect_term = false;
  }
  if (expect_term) throw UnitError("malformed unit '" + std::string(whole) + "'");
  return q;
}

namespace {

// Splits "8.5e-3 mm" into the number (8.5e-3) and the index where the unit starts.
std::size_t split_number(std::string_view s, std::string_view text, double& number) {
  std::size_t i = 0;
  auto digit = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t mantissa = i;
  while (digit(i)) ++i;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (digit(i)) ++i;
  }
  if (i == mantissa || (i == mantissa + 1 && s[mantissa] == '.'))
    throw UnitError("'" + std::string(text) + "' does not start with a number");
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t k = i + 1;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    if (digit(k)) {
      i = k;
      while (digit(i)) ++i;
    }
  }
  const std::size_t skip = (s[0] == '+') ? 1 : 0;
  auto [ptr, ec] = std::from_chars(s.data() + skip, s.data() + i, number);
  if (ec != std::errc() || ptr != s.data() + i) throw UnitError("'" + std::string(text) + "' is not a number");
  return i;
}

}  // namespace

Quantity parse_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  double number = 0.0;
  const std::size_t i = split_number(s, text, number);
  Quantity u = parse_unit(s.substr(i));
  return {number * u.value, u.dims};
}

double parse_quantity_as(std::string_view text, Dimension expected) {
  const Quantity q = parse_quantity(text);
  if (q.dims != exponents(expected)) {
    const std::string_view t = trim(text);
    double number = 0.0;
    const std::string unit(trim(t.substr(split_number(t, text, number))));
    std::string found = "dimensionless";
    for (int d = 0; d <= static_cast<int>(Dimension::impulse); ++d)
      if (exponents(static_cast<Dimension>(d)) == q.dims) {
        found = dimension_name(static_cast<Dimension>(d));
        break;
      }
    if (found == "dimensionless" && q.dims != kNone) found = "of no known dimension";
    throw UnitError("unit '" + (unit.empty() ? std::string("(none)") : unit) + "' is " + found + ", expected " +
                    dimension_name(expected) +
                    (expected == Dimension::dimensionless
                         ? std::string(" (write a bare number)")
                         : " (" + si_unit(expected) + ", e.g. \"" + unit_example(expected) + "\")"));
  }
  return q.value;
}

}  // namespace foisph::schema
