// Shock problems with exact solutions, run from their scenes under
// cases/scenes/verification through cases::Simulation at the coarse
// resolution the scenes give (issue: verified against exact solutions).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cases/scene_loader.h"
#include "cases/simulation.h"
#include "tools/verify/exact_sedov.h"
#include "tools/verify/exact_slab.h"

#include "shock_figures.h"

namespace {

using namespace foisph::shock_tests;
using foisph::cases::Simulation;

// Sod (1978): gamma 1.4, (1, 0, 1) | (0.125, 0, 0.1), x0 = 0.5, t = 0.2 s;
// exact: Toro ch. 4 (p* = 0.30313, u* = 0.92745, rho*L = 0.42632,
// rho*R = 0.26557, shock speed 1.75216). The scene's pitch 0.01 m with its
// rule h = 2 pitch (sod.toml: the gas expanded along the tube keeps two
// neighbour planes per side), read by the rules of docs/verification/study.py
// (sod_figures). Asserted, the issue's criteria that hold at this pitch: u*
// on both sides of the contact within 3%, shock and contact within 2 h;
// the undisturbed states within 1%; the right star state on the shock's
// Rankine-Hugoniot curve (Toro Eq. 4.21, 3%). Measured here (particles in
// the windows): u* +2.1% / +0.9%; p* +2.9% right of the contact and -5.0%
// left of it (-2.7% from the study's 0.01 m bins: the left star pressure
// is not flat, 0.276 at 0.535 m rising to 0.32 at 0.625 m, so its mean
// depends on where the window's first plane falls): p* within 3% is met
// from 0.0035 m on (ShockSuiteLong.SodAtTheStudysFinestPitch) and is
// reported, not asserted, here.
TEST(ShockSuite, SodAtTheSceneResolution) {
  const auto sim = run_scene("sod.toml");
  expect_sod_figures(sod_figures(*sim, 0.01));
}

// Symmetric slab impact of the bird's water (inviscid): behind the shocks
// the Hugoniot pressure rho0 Us up, up = v/2, Us = C + S up
// (docs/physics.md Eq. 32; tools/verify/exact_slab.h), the water at rest.
// The plateau is taken between the contact layer (3 pitch, excluded) and
// the shocks less their width; pressure within the issue's 3%.
void expect_hugoniot_plateau(const std::string& scene, double v, double x_in, double x_out) {
  const auto sim = run_scene(scene);
  const foisph::verify::SlabImpact exact =
      foisph::verify::symmetric_slab_impact({.rho0 = 900.0, .C = 1480.0, .S = 1.92}, v);
  const auto& P = sim->particles();
  const Means a = means(P, -x_out, -x_in), b = means(P, x_in, x_out);
  ASSERT_GT(a.n, 100u);
  ASSERT_GT(b.n, 100u);
  const double plateau = 0.5 * (a.p + b.p);
  EXPECT_NEAR(plateau, exact.pressure, 0.03 * exact.pressure) << "plateau " << plateau << " Pa";
  EXPECT_NEAR(a.u, 0.0, 0.03 * 0.5 * v);  // at rest behind the shocks
  EXPECT_NEAR(b.u, 0.0, 0.03 * 0.5 * v);
  EXPECT_NEAR(0.5 * (a.rho + b.rho), exact.density, 0.03 * (exact.density - 900.0));
  testing::Test::RecordProperty("plateau_Pa", std::to_string(plateau));
  testing::Test::RecordProperty("plateau_error", std::to_string(plateau / exact.pressure - 1.0));
}

// v = 200 m/s: 150.5 MPa; the plateau |x| in [6, 25] mm at t = 30 us (the
// shocks at 47 mm); 0.6% measured at pitch 2 mm.
TEST(ShockSuite, SlabImpactPlateauIsTheHugoniotPressure) {
  expect_hugoniot_plateau("slab_200.toml", 200.0, 0.006, 0.025);
}

// v = 2000 m/s, a strong shock (p = 1.55 rho0 C^2): 3.06 GPa, rho 1275
// kg/m^3; the plateau |x| in [6, 22] mm at t = 12 us (the shocks at
// 28.8 mm).
TEST(ShockSuite, SlabImpactPlateauIsTheHugoniotPressureAt2000) {
  expect_hugoniot_plateau("slab_2000.toml", 2000.0, 0.006, 0.022);
}

// Noh (1987), spherical, gamma 5/3, rho0 1, u0 = -1 m/s, t = 0.6 s
// (tools/verify/exact_noh.h): behind the shock (r < t/3 = 0.2 m) the gas is
// at rest at rho = 64, p = 64/3. At the scene's pitch (0.04 m, 25 particles
// across the initial radius; the default artificial viscosity a = 1,
// b = 2, noh.toml): the density (mass-weighted over 0.5-0.85 R, outside the
// wall-heating zone at the centre and the shock's width) within the issue's
// 15% of 64 (56.7, -11%, measured), and the gas there at rest
// (mass-weighted u_r over r < 0.75 R within 5% of |u0|). The shock radius
// (where u_r passes -0.5 m/s) is +13% at this pitch, outside the issue's
// 10%: recorded here; test_shock_long.cpp asserts both at 0.03 m.
TEST(ShockSuite, NohImplosionAtTheCoarseResolution) {
  const auto sim = run_scene("noh.toml");
  ASSERT_TRUE(all_finite(sim->particles()));
  const NohFigures f = noh_figures(*sim);
  EXPECT_LT(std::abs(f.u_behind), 0.05);
  EXPECT_NEAR(f.post_shock_rho, 64.0, 0.15 * 64.0);
  RecordProperty("shock_radius_m", std::to_string(f.shock_radius));
  RecordProperty("shock_radius_error", std::to_string(f.shock_radius / f.exact_radius - 1.0));
  RecordProperty("post_shock_density", std::to_string(f.post_shock_rho));
}

// Sedov-Taylor, spherical, gamma 1.4, rho0 1, E = 1 J in the central cube
// of 0.12 m (sedov.toml): the shock at R = xi0 (E t^2/rho0)^(1/5),
// xi0 = 1.0328 (tools/verify/exact_sedov.h, the similarity ODEs and energy
// integral), 0.395 m at t = 0.09 s, within the issue's 5%. The SPH front is
// smeared over a few h: its radius is taken where u_r passes half the exact
// post-shock velocity 2/(gamma+1) R' (R' = 2R/(5t)); -4.3% measured at pitch
// 0.06 m. (The density peak, 1.65 instead of 6, lies 10% inside R: recorded.)
TEST(ShockSuite, SedovBlastShockRadius) {
  const auto sim = run_scene("sedov.toml");
  const auto& P = sim->particles();
  ASSERT_TRUE(all_finite(P));
  const foisph::verify::ExactSedov exact(1.4, foisph::verify::Symmetry::spherical);
  const double t = sim->time(), R = exact.shock_radius(1.0, 1.0, t);
  const double u_shock = 2.0 / 2.4 * 0.4 * R / t;
  const auto bins = radial_profile(P, 0.54, 54);
  const double shock = velocity_midpoint_radius(bins, u_shock, 0.0);
  EXPECT_NEAR(shock, R, 0.05 * R);
  double peak = 0.0, r_peak = 0.0;
  for (const ProfileBin& b : bins)
    if (b.rho > peak) peak = b.rho, r_peak = b.centre;
  RecordProperty("shock_radius_error", std::to_string(shock / R - 1.0));
  RecordProperty("density_peak_radius_error", std::to_string(r_peak / R - 1.0));
  RecordProperty("density_peak", std::to_string(peak));
}

// A gas at rest in a closed box of boundary-particle walls (Adami, Hu &
// Adams 2012, Sec. 2.3: wall pressure and density extrapolated from the
// gas): after ten sound crossings (0.85 s) pressure and density stay uniform
// within 1% (the issue's tolerance; 2.4e-7 measured at pitch 0.01, the gas
// a 10^3 lattice), the gas at rest, and the net force of the gas on the
// closed box vanishes (its wall pushes cancel pairwise).
TEST(ShockSuite, GasAtRestInAClosedBoxOfBoundaryParticles) {
  const auto sim = run_scene("gas_at_rest_box.toml");
  const auto& P = sim->particles();
  ASSERT_EQ(P.size(), 1000u);
  ASSERT_GE(sim->time(), 0.845);
  double dp = 0.0, drho = 0.0, v = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    dp = std::max(dp, std::abs(P.p[i] - 1.0));
    drho = std::max(drho, std::abs(P.rho[i] - 1.0));
    v = std::max(v, P.v[i].norm());
  }
  EXPECT_LT(dp, 0.01);
  EXPECT_LT(drho, 0.01);
  EXPECT_LT(v, 0.01 * 1.183);  // 1% of the sound speed
  const auto& H = sim->history();
  ASSERT_EQ(H.wall_force.size(), 1u);
  // 1 Pa on each 0.01 m^2 face would be 0.01 N: the net is below 1e-6 of it.
  EXPECT_LT(H.wall_force[0].back(), 1e-8);
  RecordProperty("max_dp_Pa", std::to_string(dp));
}

// The pressure disc on a plane of boundary particles (issue: the force on
// the wall and the pressure disc work with both treatments): a gas block
// at p = 1 Pa resting on a particle plane centred on the disc's point,
// after its first step. The disc, r = 19.5 mm around the block's centre,
// holds 12 columns of the 10 mm wall lattice (1.2e-3 m^2, pi r^2 =
// 1.195e-3 m^2); its pressure, force / (pi r^2), is p times that area
// ratio, to 2% (the wall pairs' force is p A to 2%:
// Walls.BlockAtRestPressesOnTheWallWithPressureTimesArea). A disc centred
// off the block (the rectangle laid from point as a corner) reads a
// quarter of it.
TEST(ShockSuite, PressureDiscOnAPlaneOfBoundaryParticles) {
  omp_set_num_threads(2);
  const std::string text = R"(
[run]
end_time = 0.001
[output]
plots = false
[[material]]
name = "gas"
density = 1.0
[material.eos]
type = "ideal_gas"
gamma = 1.4
[[body]]
name = "gas"
material = "gas"
shape = "box"
box_size = [0.1, 0.1, 0.05]
mass = 0.0005
pitch = 0.01
position = [0.05, 0.05, 0.05]
direction = [0, 0, 1]
velocity = [0, 0, 0]
density = 1.0
pressure = 1.0
[[wall]]
name = "floor"
treatment = "particles"
slip = "free_slip"
point = [0.05, 0.05, 0.0]
normal = [0.0, 0.0, 1.0]
u = [1.0, 0.0, 0.0]
extent = [0.1, 0.1, 0.0]
pressure_disc_radius = 0.0195
)";
  Simulation sim(foisph::cases::load_scene_from_string(text, "disc.toml"));
  sim.run();
  const auto& H = sim.history();
  ASSERT_EQ(H.wall_disc_pressure.size(), 1u);
  ASSERT_FALSE(H.wall_disc_pressure[0].empty());
  const double r = 0.0195, columns_area = 12 * 0.01 * 0.01;
  const double expected = 1.0 * columns_area / (std::numbers::pi * r * r);
  EXPECT_NEAR(H.wall_disc_pressure[0].front(), expected, 0.02 * expected);
  RecordProperty("disc_pressure_Pa", std::to_string(H.wall_disc_pressure[0].front()));
}

}  // namespace
