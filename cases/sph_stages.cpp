#include "cases/sph_stages.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cases/run_guard.h"
#include "sph/time_step.h"

namespace foisph::cases {

void NeighbourSearchStage::evaluate(sph::ParticleSet& P, const RunState& state) {
  if (!list_.needs_rebuild(P)) return;
  try {
    list_.build(P, skin_);
  } catch (const std::invalid_argument& e) {
    throw RunAborted(std::string(e.what()) + " at step " + std::to_string(state.steps) +
                     ", t = " + std::to_string(state.time) + " s");
  }
}

void NeighbourSearchStage::summarise(nlohmann::json& j, const RunState&) const {
  j["neighbour_builds"] = list_.n_builds();
  j["neighbour_pairs"] = list_.n_pairs();
}

void EosStage::record(History&, RunState& state, double&) const {
  state.sound_speed_clamps = counters_.sound_speed_clamps;
  state.tension_clips = counters_.tension_clips;
}

void EosStage::summarise(nlohmann::json& j, const RunState&) const {
  j["sound_speed_clamps"] = counters_.sound_speed_clamps;
  j["tension_clips"] = counters_.tension_clips;
}

void EosStage::restore_counters(const RunState& state) {
  counters_.sound_speed_clamps = state.sound_speed_clamps;
  counters_.tension_clips = state.tension_clips;
}

double SphRatesStage::stable_dt(const sph::ParticleSet& P, const RunState& state) const {
  // A safe first step: a fraction of the CFL estimate on the initial state
  // (the source had to set it by hand, docs/physics.md §2).
  const double dt = sph::cfl_time_step(P, materials_, cfl_);
  return state.steps == 0 ? first_step_factor_ * dt : dt;
}

void SphRatesStage::summarise(nlohmann::json& j, const RunState&) const {
  j["rate_kernel"] = counters_.viscous_passes > 0 ? "viscous" : "inviscid";
}

void DomainStage::check(sph::ParticleSet& P, RunState& state) {
  keep_.clear();
  for (std::size_t i = 0; i < P.size(); ++i) {
    // A non-finite position has not left the domain: the guards report it.
    const bool outside =
        P.x[i].allFinite() && ((P.x[i].array() < lo_.array()).any() || (P.x[i].array() > hi_.array()).any());
    if (!outside) continue;
    if (keep_.empty()) keep_.assign(P.size(), 1);
    keep_[i] = 0;
    state.removed_mass += P.m[i];
    state.removed_momentum += P.m[i] * P.v[i];
    state.removed_energy += P.m[i] * (0.5 * P.v[i].squaredNorm() + P.e[i]);
    ++state.removed_particles;
  }
  if (!keep_.empty()) {
    P.compact(keep_);
    if (P.size() == 0)
      throw RunAborted("every particle has left the domain at t = " + std::to_string(state.time) + " s");
  }
}

void GuardStage::check(sph::ParticleSet& P, RunState& state) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    const char* field = nullptr;
    if (!P.x[i].allFinite())
      field = "position";
    else if (!P.v[i].allFinite())
      field = "velocity";
    else if (!std::isfinite(P.rho[i]) || P.rho[i] <= 0.0)
      field = "density";
    else if (!std::isfinite(P.e[i]))
      field = "energy";
    else if (!std::isfinite(P.p[i]))
      field = "pressure";
    if (field) {
      std::ostringstream msg;
      msg << "non-finite or invalid " << field << " at step " << state.steps << ", t = " << state.time
          << " s, particle id " << P.id[i] << " at (" << P.x[i].transpose() << ")";
      throw RunAborted(msg.str());
    }
  }
  // Smoothing lengths held at the lower bound mean compression beyond any
  // physical state (h = 0.2 h0 is rho/rho0 = 125): the run has collapsed.
  std::size_t at_lower_bound = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.h[i] <= h_min_ratio_ * P.h0[i] * (1.0 + 1e-12)) ++at_lower_bound;
  if (at_lower_bound > std::max<std::size_t>(1, P.size() / 100)) {
    std::ostringstream msg;
    msg << at_lower_bound << " of " << P.size() << " particles have their smoothing length at the lower bound "
        << h_min_ratio_ << " h0 at step " << state.steps << ", t = " << state.time << " s";
    throw RunAborted(msg.str());
  }
  if (state.dt < min_dt_fraction_ * state.first_dt) {
    std::ostringstream msg;
    msg << "time step collapsed to " << state.dt << " s (< " << min_dt_fraction_ << " x first step " << state.first_dt
        << " s) at step " << state.steps << ", t = " << state.time << " s";
    throw RunAborted(msg.str());
  }
}

}  // namespace foisph::cases
