// C1, bird on a rigid plate (docs/cases.md C1; issue "SPH projectile engine",
// done-when list). 2.5 kg water-like bird (Grüneisen C 1480 m/s, S1 1.92,
// rho 900), 228 m/s, 8 mm pitch, times from first contact.
#include <gtest/gtest.h>

#include <cmath>

#include "impact_run.h"

using namespace foisph::verification;

namespace {
const ImpactFigures& flat() {
  static const ImpactFigures f = run_impact("cases/scenes/bird_plate.toml", {});
  return f;
}
double P_H() { return rigid_wall_hugoniot(900.0, 1480.0, 1.92, 228.0); }  // 393.5 MPa
}  // namespace

// Eq. 8/62: the wall receives the projectile's momentum, within 1%.
TEST(C1BirdPlate, ImpulseEqualsMomentum) {
  EXPECT_NEAR(flat().impulse / flat().momentum, 1.0, 0.01);
  EXPECT_NEAR(flat().momentum, 2.5 * 228.0, 1e-9);
}

// Eq. 19 (rigid target, U_s = C + S1 u): the highest particle pressure in
// the first contact layer, while the Hugoniot state holds (until the
// lateral release reaches the axis, t < (D/2)/C), is within 15% of P_H.
TEST(C1BirdPlate, FirstLayerReachesHugoniotPressure) {
  EXPECT_NEAR(flat().first_layer_p_max / P_H(), 1.0, 0.15)
      << "first layer p_max " << flat().first_layer_p_max << " Pa at " << flat().first_layer_p_max_time
      << " s after contact";
}

// The 10 µs-averaged wall force peaks between 0.6 and 1.1 P_H A (docs/cases.md:
// raw peaks at coarse pitch are lattice artefacts).
TEST(C1BirdPlate, InitialPeakNearHugoniotForce) {
  const double ratio = flat().peak_windowed / (P_H() * flat().area);
  EXPECT_GE(ratio, 0.6);
  EXPECT_LE(ratio, 1.1);
}

// Quasi-steady phase, 0.3-0.8 L/v: mean force within 10% of the momentum
// flux rho A v^2; centre-disc pressure within 25% of the stagnation
// pressure rho v^2 / 2 (Eq. 20, k = 0.5).
TEST(C1BirdPlate, QuasiSteadyForceAndStagnationPressure) {
  const ImpactFigures& f = flat();
  const double flux = f.rho0 * f.area * f.speed * f.speed;
  EXPECT_NEAR(f.mean_force_window / flux, 1.0, 0.10) << "mean force " << f.mean_force_window;
  const double stagnation = 0.5 * f.rho0 * f.speed * f.speed;
  EXPECT_NEAR(f.mean_disc_pressure_window / stagnation, 1.0, 0.25) << "centre pressure " << f.mean_disc_pressure_window;
}

// Impact duration t_D ~ L/v (soft-body theory): 95% of the final impulse
// within 1.15 L/v of first contact.
TEST(C1BirdPlate, DurationNearLengthOverSpeed) {
  EXPECT_LE(flat().t95, 1.15 * flat().length / flat().speed);
  EXPECT_GT(flat().t95, 0.5 * flat().length / flat().speed);
}

// Total energy (kinetic + internal + contact) conserved within 2%.
TEST(C1BirdPlate, EnergyConserved) { EXPECT_LT(flat().energy_error, 0.02); }

// Hemispherical nose: a softer start, lower 10 µs-averaged peak than the flat cylinder
// (docs/cases.md C1, "the flat cylinder gives a sharper, several times higher initial peak").
TEST(C1BirdPlate, HemiCylinderPeakLowerThanFlat) {
  const ImpactFigures hemi = run_impact("cases/scenes/bird_plate_hemi.toml", {});
  EXPECT_LT(hemi.peak_windowed, flat().peak_windowed);
  EXPECT_NEAR(hemi.impulse / hemi.momentum, 1.0, 0.01);
}
