#pragma once
#include "cases/scene.h"
#include "sph/generators.h"

namespace foisph::cases {

/// The generator's description of a [[body]]; `density` is its material's,
/// which sizes the body unless it gives an initial density of its own.
/// Throws std::invalid_argument for an unknown shape.
sph::BodyGeometry body_geometry(const BodySpec& body, double density);

/// The body's initial velocity at x (BodySpec::velocity_field): uniform,
/// radial v = speed (x - c)/|x - c| (zero at c), or rotation omega axis x (x - c).
sph::Vec3 initial_velocity(const BodySpec& spec, const sph::Vec3& x);

}  // namespace foisph::cases
