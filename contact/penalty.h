#pragma once
// The penalty law of a particle body against a master surface (docs/physics.md
// §7), shared by the rigid-wall and the particle-shell contact: the one
// place its defaults live (the [[contact]] keys take them from here).

namespace foisph::contact {

struct PenaltyParams {
  double penalty_scale = 0.1;  ///< SF in k = SF m / dt^2 (docs/physics.md §7), (0, 1]
  double friction = 0.0;       ///< Coulomb coefficient, >= 0
  double damping = 0.25;       ///< fraction of critical damping of the normal spring, [0, 1]
};

}  // namespace foisph::contact
