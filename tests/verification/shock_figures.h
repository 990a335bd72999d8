#pragma once
// Helpers of the shock-suite tests (test_shock_suite.cpp, test_shock_long.cpp):
// run a scene of cases/scenes/verification, take mass-weighted means and
// radial profiles of its particles, locate smeared fronts.
#include <memory>
#include <string>
#include <vector>

#include "cases/simulation.h"
#include "sph/particles.h"
#include "tools/verify/profile_bins.h"

namespace foisph::shock_tests {

using foisph::verify::ProfileBin;

/// Runs cases/scenes/verification/FILE with the overrides on 2 threads.
std::unique_ptr<cases::Simulation> run_scene(const std::string& file, const std::vector<std::string>& overrides = {});

struct Means {
  double p = 0.0, u = 0.0, rho = 0.0;
  std::size_t n = 0;
};

/// Mass-weighted means of p, u_x and rho over the particles with a <= x < b.
Means means(const sph::ParticleSet& P, double a, double b);

/// Mass-weighted radial profile about the origin: n bins over [0, r_max),
/// u the radial velocity (tools/verify/profile_bins.h); empty bins left out.
std::vector<ProfileBin> radial_profile(const sph::ParticleSet& P, double r_max, std::size_t n);

/// The shock radius of a smeared front: the outermost radius where the
/// binned radial velocity passes the midpoint of the exact jump,
/// u_ahead + (u_behind - u_ahead)/2, coming in from the undisturbed gas,
/// interpolated linearly between bin centres; 0 if it never does. (From
/// outside in: a blast's hot, evacuated core may cross the midpoint again.)
double velocity_midpoint_radius(const std::vector<ProfileBin>& bins, double u_behind, double u_ahead);

/// The outermost coordinate where the binned field passes `level`, coming
/// in from the far end (behind the front the field is above level),
/// interpolated linearly between bin centres; 0 if it never does.
double outermost_crossing(const std::vector<ProfileBin>& bins, double ProfileBin::*field, double level);

bool all_finite(const sph::ParticleSet& P);

/// The overrides that run sod.toml at `pitch` as docs/verification/run_study.sh
/// does: the cross-section 15 pitches wide (periodic in y and z), the same
/// tube [0, 1] m with its two end walls and both states.
std::vector<std::string> sod_overrides(double pitch);

/// Sod (1978): gamma 1.4, (1, 0, 1) | (0.125, 0, 0.1), x0 = 0.5, at the end
/// of a sod.toml run at `pitch` (h = 2 pitch), read by the rules of
/// docs/verification/study.py: the undisturbed states left up to the fan's
/// head (0.5 - 1.18 t = 0.26) and right beyond the shock (0.85), each 3 h
/// clear of them and of the walls' kernel support; the star states as
/// mass-weighted means between the fan's tail + 2 h and the contact - 3 h
/// (left) and between the contact + 3 h and the shock - 3 h (right); the
/// shock where the binned p (0.01 m bins over [0, 1], foisph compare's)
/// passes (p* + p_R)/2, the contact where rho passes (rho*L + rho*R)/2.
struct SodFigures {
  double h = 0.0, p_star = 0.0, u_star = 0.0;  ///< exact star state (Toro ch. 4)
  Means left, right, star_left, star_right;
  /// u on the shock's Rankine-Hugoniot curve into the right state at the
  /// measured right star pressure: u_R + (p - p_R) sqrt(A_R / (p + B_R)),
  /// A_R = 2 / ((g+1) rho_R), B_R = (g-1)/(g+1) p_R (Toro Eq. 4.21).
  double u_hugoniot = 0.0;
  double shock = 0.0, shock_sph = 0.0, contact = 0.0, contact_sph = 0.0;  ///< exact and measured, m
};
SodFigures sod_figures(const cases::Simulation& sim, double pitch);

/// The Sod checks both Sod tests make (gtest expectations): the undisturbed
/// states within 1%, at least two lattice planes in each star window, u*
/// within 3% of exact on both sides of the contact, the right star state
/// on the shock's Rankine-Hugoniot curve (3%), shock and contact within
/// 2 h; records the star states' errors and the fronts' lags.
void expect_sod_figures(const SodFigures& f);

/// Noh (1987), spherical, gamma 5/3, rho0 1, u0 = -1 m/s: the figures the
/// issue sets, read as docs/verification/study.py reads them.
struct NohFigures {
  double exact_radius = 0.0;    ///< t/3, m
  double shock_radius = 0.0;    ///< where u_r passes -0.5 m/s, m
  double post_shock_rho = 0.0;  ///< mass-weighted over 0.5-0.85 R (outside the wall-heating zone and the shock's width)
  double u_behind = 0.0;        ///< mass-weighted u_r over r < 0.75 R, m/s
};
NohFigures noh_figures(const cases::Simulation& sim);

}  // namespace foisph::shock_tests
