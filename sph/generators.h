#pragma once
#include <string>
#include <vector>

#include "sph/particles.h"

namespace foisph::sph {

enum class Shape { Cylinder, HemiCylinder, Sphere, Box };

/// A body to fill on a cubic lattice. Dimensions left at 0 follow from
/// mass, density and aspect ratio (docs/physics.md §1: flat cylinder V = pi D^2 L/4,
/// hemispherical-ended cylinder V = pi D^3/6 + pi D^2 (L - D)/4, sphere pi D^3/6).
struct BodyGeometry {
  Shape shape = Shape::Cylinder;
  double pitch = 0.0;         ///< m
  double mass = 0.0;          ///< kg, the exact total mass of the particles
  double density = 0.0;       ///< kg/m^3, used to size the body when dimensions are 0
  double diameter = 0.0;      ///< m
  double length = 0.0;        ///< m (cylinders: total length including end caps)
  double aspect_ratio = 2.0;  ///< L/D
  Vec3 box_size = Vec3::Zero();
  Vec3 nose = Vec3::Zero();        ///< leading point of the body
  Vec3 direction{0.0, 0.0, -1.0};  ///< unit vector the nose points along
};

struct GeneratedBody {
  std::vector<Vec3> x;         ///< particle positions
  double particle_mass = 0.0;  ///< kg, mass / count
  double diameter = 0.0;       ///< m, as built (box: 0)
  double length = 0.0;         ///< m, along the direction
  double volume = 0.0;         ///< m^3 of the analytic shape
  std::size_t count() const { return x.size(); }
};

/// Fills the shape with lattice points at pitch spacing (cell-centred, a
/// half pitch in from the nose and symmetric about the axis; a box on the
/// world axes with its edges divided into whole cells of about one pitch,
/// its leading face centred on the nose) and gives
/// each the same mass so the total is exact. Throws std::invalid_argument
/// for non-positive pitch, mass or size, or when no point fits.
GeneratedBody generate_body(const BodyGeometry& geometry);

const char* shape_name(Shape shape);

/// The analytic shape's diameter, length and volume as generate_body
/// sizes it, without filling it (GeneratedBody with no points).
GeneratedBody size_body(const BodyGeometry& geometry);

/// Particles generate_body would make: volume / pitch^3, known before any
/// memory is allocated (a 1 um pitch on a 2 kg bird is 1e15 particles).
double estimate_particle_count(const BodyGeometry& geometry);

/// The smallest value of n . x over the analytic shape (its extreme point
/// against the direction n); a body lies wholly on the positive side of a
/// plane through p with normal n when this is >= n . p.
double lowest_point_along(const BodyGeometry& geometry, const Vec3& n);

}  // namespace foisph::sph
