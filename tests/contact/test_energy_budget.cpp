// The energy budget of a penalty contact (docs/contact/README.md "Energy
// budget") and the fixed-stiffness spring (contact/penalty.h).
//
// Reference: conservation of energy. With the particles' kinetic and
// internal energy, the springs' stored energy k d^2 / 2, what the dampers
// took out, what left with removed particles and, for the time-step spring
// (k = SF m / dt^2), less the energy its k's changes with dt put in, the
// budget's total equals the initial energy; the tolerance for the impact
// cases is the 1% of the initial kinetic energy (what the SPH time
// integration, CFL 0.3, and the integration of a stiff spring allow for).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cases/scene_loader.h"
#include "cases/simulation.h"
#include "contact/rigid_wall.h"

using namespace foisph;

namespace {

struct BudgetRun {
  double initial_kinetic = 0.0, initial_energy = 0.0;
  double worst_imbalance = 0.0;  ///< J, largest |total - initial| of any step
  double spring_min = 0.0, spring_max = 0.0;
  double damper = 0.0, viscous_heat = 0.0;
  double dt_ref = 0.0, dt_max = 0.0;
  double final_imbalance = 0.0;  ///< J, total - initial at the end
  double unbooked = 0.0;         ///< J, the contact's work beyond spring, damper, friction and stiffening
  double stiffening = 0.0;       ///< J, what the time-step springs gained from their k changing
  std::string status;
};

BudgetRun run_budget(const std::string& scene_file, const std::vector<std::string>& overrides) {
  omp_set_num_threads(2);
  const cases::Scene scene = cases::load_scene(std::string(FOISPH_SOURCE_DIR) + "/" + scene_file, overrides);
  cases::Simulation sim(scene);
  BudgetRun r;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    r.initial_kinetic += 0.5 * sim.particles().m[i] * sim.particles().v[i].squaredNorm();
  sim.run(nullptr);
  const cases::History& H = sim.history();
  r.initial_energy = sim.state().initial_energy;
  for (double total : H.total) r.worst_imbalance = std::max(r.worst_imbalance, std::abs(total - r.initial_energy));
  r.spring_min = *std::min_element(H.spring.begin(), H.spring.end());
  r.spring_max = *std::max_element(H.spring.begin(), H.spring.end());
  r.damper = H.damper.back();
  r.viscous_heat = H.viscous_heat.back();
  r.dt_max = *std::max_element(H.dt.begin(), H.dt.end());
  const nlohmann::json summary = sim.summary();
  r.dt_ref = summary.value("contact_reference_dt_s", 0.0);
  r.final_imbalance = H.total.back() - r.initial_energy;
  r.unbooked = summary["energy_final_J"]["contact_unbooked"].get<double>();
  r.stiffening = H.stiffening.back();
  return r;
}

const char* kC1 = "cases/scenes/bird_plate.toml";
const char* kC2 = "cases/scenes/ice_plate_gruneisen_152.toml";
// Coarse pitches: C1 at 12 mm (10 particles across the bird), C2 at 2 mm to
// 0.5 ms (1.8 L/v after first contact).
const std::vector<std::string> kC1Coarse{"body.bird.pitch=0.012"};
const std::vector<std::string> kC2Coarse{"body.ice.pitch=0.002", "run.end_time=\"0.5 ms\""};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

void expect_undamped_budget_closes(const BudgetRun& r) {
  EXPECT_LT(r.worst_imbalance, 0.01 * r.initial_kinetic)
      << "budget imbalance " << r.worst_imbalance << " J of " << r.initial_kinetic << " J kinetic";
  EXPECT_GE(r.spring_min, 0.0);
  EXPECT_GT(r.spring_max, 0.0) << "the spring never held energy: no contact";
  EXPECT_EQ(r.damper, 0.0) << "damping 0 dissipates nothing";
  EXPECT_GT(r.viscous_heat, 0.0) << "the artificial viscosity heats the shocked layer";
}

void expect_fixed_spring_stable_and_closes(const char* scene, const std::vector<std::string>& coarse,
                                           const std::string& contact) {
  const BudgetRun r = run_budget(scene, with(coarse, {contact + ".damping=0", contact + ".stiffness=\"fixed\""}));
  ASSERT_GT(r.dt_ref, 0.0);
  EXPECT_LE(r.dt_max, r.dt_ref / std::sqrt(0.1) * (1 + 1e-12));
  EXPECT_EQ(r.stiffening, 0.0) << "a fixed k gains nothing";
  expect_undamped_budget_closes(r);
}

}  // namespace

// A single particle against a wall, k = SF m / dt^2: with a fixed stiffness
// the force at one penetration is the same for any dt (k from dt_ref); with
// the time-step stiffness it scales with 1/dt^2 (docs/physics.md §7).
TEST(ContactStiffness, FixedKeepsKTimeStepFollowsDt) {
  sph::ParticleSet P;
  P.resize(1, false, false);
  P.m[0] = 2.0;
  P.x[0] = sph::Vec3(0, 0, 0.5e-3);  // 0.5 mm into a 1 mm gap
  P.v[0] = sph::Vec3::Zero();
  P.body[0] = 0;
  const contact::RigidWall wall{"plate", sph::Vec3::Zero(), sph::Vec3::UnitZ(), 0.0};
  contact::WallContact c{.body = 0,
                         .penalty = {.penalty_scale = 0.1, .damping = 0.0, .stiffness = contact::Stiffness::time_step},
                         .gap = 1e-3};
  auto force = [&](double dt) {
    P.f_ext[0] = sph::Vec3::Zero();
    return contact::apply_wall_contact(P, wall, c, dt).normal_force;
  };
  const double k_1us = 0.1 * 2.0 / 1e-12;
  EXPECT_NEAR(force(1e-6), k_1us * 0.5e-3, 1e-9 * k_1us * 0.5e-3);
  EXPECT_NEAR(force(2e-6), 0.25 * k_1us * 0.5e-3, 1e-9 * k_1us * 0.5e-3);
  c.penalty.stiffness = contact::Stiffness::fixed;
  c.penalty.reference_dt = 1e-6;
  EXPECT_NEAR(force(2e-6), k_1us * 0.5e-3, 1e-9 * k_1us * 0.5e-3);
  EXPECT_NEAR(force(0.5e-6), k_1us * 0.5e-3, 1e-9 * k_1us * 0.5e-3);
  // The fixed spring's own limit: omega dt <= 1, dt <= dt_ref / sqrt(SF).
  EXPECT_NEAR(c.penalty.spring_time_step(), 1e-6 / std::sqrt(0.1), 1e-18);
  EXPECT_NEAR(contact::wall_spring_energy(P, wall, c, 3e-6), 0.5 * k_1us * 0.5e-3 * 0.5e-3, 1e-9);
}

// The damper's booked loss is the work its force does: zero at damping 0,
// c vn^2 while it only damps, and never negative (the clip to fn = 0 when
// the particle leaves faster than the spring pushes).
TEST(ContactStiffness, DamperPowerIsItsWork) {
  const contact::PenaltyParams undamped{.damping = 0.0}, damped{.damping = 0.25};
  const double kpm = 0.1 / 1e-12, d = 1e-4;
  EXPECT_EQ(contact::normal_penalty(undamped, 1.0, kpm, d, -3.0).damper_power, 0.0);
  const double c = 2.0 * 0.25 * std::sqrt(kpm);
  EXPECT_NEAR(contact::normal_penalty(damped, 1.0, kpm, d, -3.0).damper_power, c * 9.0, 1e-9 * c * 9.0);
  const contact::NormalPenalty clipped = contact::normal_penalty(damped, 1.0, kpm, d, 1e3);
  EXPECT_EQ(clipped.force, 0.0);
  EXPECT_NEAR(clipped.damper_power, kpm * d * 1e3, 1e-9 * kpm * d * 1e3);  // the damper cancels the spring
}

// C1 (docs/cases.md C1) undamped with the fixed spring: the budget
// closes to 1% of the initial kinetic energy at every step, the spring's
// stored energy stays >= 0, k stays that of dt_ref and dt within the
// spring's limit.
TEST(ContactEnergyBudget, C1UndampedCloses) {
  expect_fixed_spring_stable_and_closes(kC1, kC1Coarse, "contact.bird-plate");
}

// C2 (docs/cases.md C2, Grüneisen ice at 152.4 m/s), the same.
TEST(ContactEnergyBudget, C2UndampedCloses) {
  expect_fixed_spring_stable_and_closes(kC2, kC2Coarse, "contact.ice-plate");
}

// Damped (fixed spring): the damper's loss is booked (positive) and the
// budget still closes.
TEST(ContactEnergyBudget, C1DampedBooksTheDamper) {
  const BudgetRun r =
      run_budget(kC1, with(kC1Coarse, {"contact.bird-plate.damping=0.25", "contact.bird-plate.stiffness=\"fixed\""}));
  EXPECT_GT(r.damper, 0.0);
  EXPECT_LT(r.worst_imbalance, 0.01 * r.initial_kinetic);
}

// The time-step spring (k = SF m / dt^2 each step, the default) is not
// conservative: loaded while the shock cuts dt, its k rises and it gains
// energy. Booked as its own line, the gain is what the contact's work adds
// beyond the stored energy: undamped, the budget closes to 1% of the
// initial kinetic energy at every step, the spring's energy stays >= 0,
// and the gain is more than the 1% the budget allows (without the line it
// would not close: the code before it missed by 2.4-3.0% at 8 and 6 mm).
void expect_time_step_spring_books_its_gain(const char* scene, const std::vector<std::string>& coarse,
                                            const std::string& contact, double least_gain) {
  const BudgetRun r = run_budget(scene, with(coarse, {contact + ".damping=0", contact + ".stiffness=\"time_step\""}));
  expect_undamped_budget_closes(r);
  EXPECT_GT(r.stiffening, least_gain * r.initial_kinetic) << "gain " << r.stiffening << " J";
  EXPECT_LT(std::abs(r.unbooked), 0.01 * r.initial_kinetic) << "unbooked contact work " << r.unbooked << " J";
}

TEST(ContactEnergyBudget, C1TimeStepSpringBooksItsGain) {
  expect_time_step_spring_books_its_gain(kC1, kC1Coarse, "contact.bird-plate", 0.01);
}

// C2: its dt changes little during the contact, so the gain is small (but
// not zero).
TEST(ContactEnergyBudget, C2TimeStepSpringBooksItsGain) {
  expect_time_step_spring_books_its_gain(kC2, kC2Coarse, "contact.ice-plate", 1e-5);
}
