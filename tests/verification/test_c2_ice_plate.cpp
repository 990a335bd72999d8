// C2, ice on a rigid plate at 213.36 m/s, 1 mm pitch (docs/cases.md C2): 9.0413 g
// cylinder 17.5 x 42.2 mm, inviscid fluidic ice with the Grüneisen EOS
// (Table A-3) or the tabulated EOS (Table A-2).
#include <gtest/gtest.h>

#include "impact_run.h"

using namespace foisph::verification;

// Momentum 1.929 N s is delivered to the wall within 2% (Eq. 8/62).
// Grüneisen ice reaches > 300 MPa at first contact (Eq. 19 gives ~400 MPa on steel).
TEST(C2IcePlate, GruneisenImpulseAndShockPressure) {
  const ImpactFigures f = run_impact("cases/scenes/ice_plate_gruneisen_213.toml", {});
  EXPECT_NEAR(f.momentum, 9.0413e-3 * 213.36, 1e-9);
  EXPECT_NEAR(f.impulse / f.momentum, 1.0, 0.02);
  EXPECT_GT(f.p_max_early, 300e6);
}

// The tabulated EOS clips the shock at its 68.95 MPa plateau: no particle
// ever exceeds 69 MPa (Table A-2), and the impulse is still within 2%.
TEST(C2IcePlate, TabulatedNeverExceeds69MPa) {
  const ImpactFigures f = run_impact("cases/scenes/ice_plate_tabulated_213.toml", {});
  EXPECT_LT(f.p_max, 69e6);
  EXPECT_NEAR(f.impulse / f.momentum, 1.0, 0.02);
}
