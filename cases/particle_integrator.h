#pragma once
// The particles' time integrator, a value type chosen once at load
// (run.integrator): leapfrog as drift-kick-drift (position Verlet), or
// velocity Verlet (kick-drift-kick), the scheme shells need. It advances
// x, v, rho and e of every particle around the step's one evaluation and
// returns the work the contact forces (f_ext) did on the particles.
#include <string>
#include <vector>

#include "sph/material.h"
#include "sph/particles.h"
#include "sph/periodic_box.h"

namespace foisph::cases {

class ParticleIntegrator {
 public:
  enum class Scheme { leapfrog, velocity_verlet };

  /// Throws std::invalid_argument for a name other than "leapfrog" or "velocity_verlet".
  static Scheme parse(const std::string& name);

  /// h is kept within [h_min_ratio, h_max_ratio] x h0.
  ParticleIntegrator(Scheme scheme, double h_min_ratio, double h_max_ratio);

  Scheme scheme() const { return scheme_; }
  /// The box whose periodic faces the drifted positions are wrapped across
  /// (after every update of x; none by default).
  void set_periodic_box(const sph::PeriodicBox& box) { box_ = box; }
  /// Whether stages with degrees of freedom of their own may be stepped
  /// with it (their kick-drift-kick matches velocity Verlet only).
  bool steps_stages() const { return scheme_ == Scheme::velocity_verlet; }

  /// Before the evaluation: the first half of the step. Adds the contact
  /// work of this half to `work`, J.
  void open_step(sph::ParticleSet& P, const std::vector<sph::Material>& materials, double dt, double& work) const;
  /// After the evaluation (rates and f_ext at the new positions): the second half.
  void close_step(sph::ParticleSet& P, const std::vector<sph::Material>& materials, double dt, double& work) const;

  /// h = h0 (rho0/rho)^(1/3) within its bounds, after flooring rho at the
  /// kernel's self-contribution (docs/physics.md §2).
  void update_smoothing_lengths(sph::ParticleSet& P, const std::vector<sph::Material>& materials) const;

 private:
  Scheme scheme_;
  double h_min_ratio_, h_max_ratio_;
  sph::PeriodicBox box_;
};

}  // namespace foisph::cases
