#pragma once
#include "cases/scene.h"
#include "sph/generators.h"

namespace foisph::cases {

/// The generator's description of a [[body]]; `density` is its material's.
/// Throws std::invalid_argument for an unknown shape.
sph::BodyGeometry body_geometry(const BodySpec& body, double density);

}  // namespace foisph::cases
