#pragma once
// The state an exact solution gives at one point, and the symmetry of a
// one-dimensional flow (planar, cylindrical, spherical).
#include <string>

namespace foisph::verify {

/// Density, velocity (along x, or radial), pressure and specific internal
/// energy, in the units of the inputs.
struct FlowState {
  double rho = 0.0;
  double u = 0.0;
  double p = 0.0;
  double e = 0.0;
};

/// One-dimensional symmetry: the flow depends on x, on the distance from an
/// axis, or on the distance from a centre.
enum class Symmetry { planar = 1, cylindrical = 2, spherical = 3 };

/// 1, 2 or 3: the exponent j of r^(j-1) in the volume element.
inline int dimension(Symmetry s) { return static_cast<int>(s); }

/// "planar", "cylindrical" or "spherical" → Symmetry; throws
/// std::invalid_argument naming the allowed words otherwise.
Symmetry parse_symmetry(const std::string& word);
const char* symmetry_name(Symmetry s);

}  // namespace foisph::verify
