#pragma once
#include <string>

#include "eos/eos.h"

namespace foisph::sph {

/// What the particle engine needs of a fluid material (docs/physics.md §2-3).
struct Material {
  std::string name;
  eos::Eos eos;
  double rho0 = 0.0;             ///< kg/m^3
  double viscosity = 0.0;        ///< Pa s, Newtonian (Eq. 38-39); 0 = inviscid
  double pressure_cutoff = 0.0;  ///< Pa; tension limit, p >= -pressure_cutoff
  double av_a = 1.0;             ///< Monaghan linear coefficient (Eq. 54)
  double av_b = 2.0;             ///< Monaghan quadratic coefficient
  double c_floor = 0.0;          ///< m/s, sound-speed floor (set from the reference state)

  bool viscous() const { return viscosity > 0.0; }
};

}  // namespace foisph::sph
