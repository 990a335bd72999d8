// Stress case of the particle-shell contact (issue 5, stability suite of
// issue 7): a 1 kg bird at 400 m/s through a 2 mm Al-6061-T6 blade that
// erodes (cases/scenes/stability/bird_blade_400.toml).
//
// Stable means: the run completes without a guard tripping and without
// NaN; elements erode (Johnson-Cook damage, docs/physics.md §5 Eq. 64-65) and
// their segments leave the contact search, so particles pass through the
// hole; every particle that does stays in the mass balance (on the
// particles or in the domain-removed mass, to 1e-12 of the bird's mass);
// no particle ends on the far side of an intact element; and the energy
// balance - particles, shells (with hourglass and eroded), contact work and
// the energy carried out of the domain - holds to the 3% of issue 5's
// contact scenes throughout (measured 0.09%).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "cases/run_guard.h"
#include "cases/scene_loader.h"
#include "cases/simulation.h"

using namespace foisph;

TEST(Stability, BirdAt400ThroughAnErodingBlade) {
  omp_set_num_threads(2);
  cases::Simulation sim(
      cases::load_scene(std::string(FOISPH_SOURCE_DIR) + "/cases/scenes/stability/bird_blade_400.toml"));
  const double mass = sim.summary()["mass_kg"].get<double>();
  const std::size_t n0 = sim.particles().size();
  try {
    sim.run();
  } catch (const cases::RunAborted& e) {
    FAIL() << "run aborted at step " << sim.steps() << ", t = " << sim.time() << " s: " << e.what();
  }
  const nlohmann::json s = sim.summary();
  std::cout << "[stability] bird_blade_400: " << s["steps"] << " steps, eroded " << s["eroded_elements"]
            << " elements, removed " << s["removed_particles"] << " particles (" << s["removed_mass_kg"]
            << " kg), energy error max " << s["energy_error_max"] << "\n";

  const sph::ParticleSet& P = sim.particles();
  double on_particles = 0.0;
  std::size_t below = 0;  // through the blade plane z = 0
  for (std::size_t i = 0; i < P.size(); ++i) {
    ASSERT_TRUE(P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]) && std::isfinite(P.e[i]) &&
                std::isfinite(P.p[i]))
        << "particle id " << P.id[i] << " has a non-finite state";
    on_particles += P.m[i];
    if (P.x[i].z() < 0.0) ++below;
  }
  EXPECT_GT(s["eroded_elements"].get<std::size_t>(), 0u) << "the blade did not erode";
  // At least half the bird went through the hole (left below, or out of the
  // domain through its lower face z = -0.2 m).
  EXPECT_GT(below + s["removed_particles"].get<std::size_t>(), n0 / 2);
  EXPECT_NEAR(on_particles + s["removed_mass_kg"].get<double>(), mass, 1e-12 * mass) << "mass balance";
  EXPECT_EQ(s["max_far_side_particles"].get<std::size_t>(), 0u) << "a particle went through an intact element";
  EXPECT_LT(s["energy_error_max"].get<double>(), 0.03);
}
