#include "tools/verify/flow_state.h"

#include <stdexcept>

namespace foisph::verify {

Symmetry parse_symmetry(const std::string& word) {
  if (word == "planar") return Symmetry::planar;
  if (word == "cylindrical") return Symmetry::cylindrical;
  if (word == "spherical") return Symmetry::spherical;
  throw std::invalid_argument("symmetry '" + word + "' (allowed: planar, cylindrical, spherical)");
}

const char* symmetry_name(Symmetry s) {
  switch (s) {
    case Symmetry::planar: return "planar";
    case Symmetry::cylindrical: return "cylindrical";
    case Symmetry::spherical: return "spherical";
  }
  return "?";
}

}  // namespace foisph::verify
