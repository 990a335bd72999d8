#include "cases/particle_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sph/cube_root.h"
#include "sph/kernel.h"

namespace foisph::cases {

using sph::Vec3;

namespace {

/// rho(t + dt) from drho/dt = -rho div v with the rate held over the step:
/// rho exp(dt drho / rho). Second order like rho + dt drho, but a strongly
/// expanding particle (a light gas next to a heavy liquid) stays positive.
inline double advance_density(double rho, double drho, double dt) { return rho * std::exp(dt * drho / rho); }

}  // namespace

ParticleIntegrator::Scheme ParticleIntegrator::parse(const std::string& name) {
  if (name == "leapfrog") return Scheme::leapfrog;
  if (name == "velocity_verlet") return Scheme::velocity_verlet;
  throw std::invalid_argument("unknown integrator '" + name + "' (leapfrog, velocity_verlet)");
}

ParticleIntegrator::ParticleIntegrator(Scheme scheme, double h_min_ratio, double h_max_ratio)
    : scheme_(scheme), h_min_ratio_(h_min_ratio), h_max_ratio_(h_max_ratio) {}

void ParticleIntegrator::open_step(sph::ParticleSet& P, const std::vector<sph::Material>& materials, double dt,
                                   double& work) const {
  const std::size_t n = P.size();
  if (scheme_ == Scheme::leapfrog) {
    // Drift-kick-drift (symplectic position Verlet): predict the midpoint
    // state with the old rates.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      P.v_old[i] = P.v[i];
      P.rho_old[i] = P.rho[i];
      P.e_old[i] = P.e[i];
      const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
      P.x[i] += 0.5 * dt * P.v[i];
      P.v[i] += 0.5 * dt * a_total;
      P.rho[i] = advance_density(P.rho[i], P.drho[i], 0.5 * dt);
      P.e[i] += 0.5 * dt * P.de[i];
    }
  } else {
    // Velocity Verlet (kick-drift-kick); density and energy kicked like
    // velocity. v_old keeps v_{n+1/2}; the rates are evaluated with every
    // kicked quantity predicted to the end of the step (velocity too: a
    // rate taken with v_{n+1/2} lags half a step and the artificial
    // viscosity then heats more than the kinetic energy it removes).
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
      P.v_old[i] = P.v[i] + 0.5 * dt * a_total;
      P.x[i] += dt * P.v_old[i];
      P.v[i] = P.v_old[i] + 0.5 * dt * a_total;
      P.rho_old[i] = advance_density(P.rho[i], P.drho[i], 0.5 * dt);
      P.e_old[i] = P.e[i] + 0.5 * dt * P.de[i];
      P.rho[i] = advance_density(P.rho_old[i], P.drho[i] * P.rho_old[i] / P.rho[i], 0.5 * dt);
      P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
    }
    // First half of the contact work, trapezoid rule: f_n . v_{n+1/2} dt/2
    // (with the second half in close_step, exact for the kinetic energy
    // velocity Verlet gives). Serial sum: thread-count independent.
    for (std::size_t i = 0; i < n; ++i) work += P.f_ext[i].dot(P.v_old[i]) * (0.5 * dt);
  }
  if (box_.any()) sph::wrap_positions(P, box_);  // both schemes drifted x
  update_smoothing_lengths(P, materials);
}

void ParticleIntegrator::close_step(sph::ParticleSet& P, const std::vector<sph::Material>& materials, double dt,
                                    double& work) const {
  const std::size_t n = P.size();
  if (scheme_ == Scheme::leapfrog) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
      P.v[i] = P.v_old[i] + dt * a_total;
      P.rho[i] = advance_density(P.rho_old[i], P.drho[i] * P.rho_old[i] / P.rho[i], dt);
      P.e[i] = P.e_old[i] + dt * P.de[i];
      P.x[i] += 0.5 * dt * P.v[i];
    }
    // Work of the contact forces over the step, midpoint rule:
    // f_{n+1/2} . (x_{n+1} - x_n) = f . (v_n + v_{n+1})/2 dt. Serial sum: thread-count independent.
    for (std::size_t i = 0; i < n; ++i) work += P.f_ext[i].dot(0.5 * (P.v_old[i] + P.v[i])) * dt;
    if (box_.any()) sph::wrap_positions(P, box_);  // the second drift
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 a_total = P.a[i] + P.f_ext[i] / P.m[i];
      const Vec3 v_half = P.v_old[i];
      P.v[i] = v_half + 0.5 * dt * a_total;
      P.rho[i] = advance_density(P.rho_old[i], P.drho[i] * P.rho_old[i] / P.rho[i], 0.5 * dt);
      P.e[i] = P.e_old[i] + 0.5 * dt * P.de[i];
      work += P.f_ext[i].dot(v_half) * (0.5 * dt);  // second half: f_{n+1} . v_{n+1/2} dt/2
    }
  }
  update_smoothing_lengths(P, materials);
}

void ParticleIntegrator::update_smoothing_lengths(sph::ParticleSet& P,
                                                  const std::vector<sph::Material>& materials) const {
  // dh/dt = (1/3) h div v with div v = -(1/rho) drho/dt integrates exactly
  // to h = h0 (rho0/rho)^(1/3); bounded to [h_min, h_max] x h0 (docs/physics.md §2).
  // First the density floor m W(0, h_max h0): the kernel sum sum_j m_j W_ij
  // of a particle is never below its own term, and with h at its upper
  // bound that is this (rho0/43 at h0 = 1.2 pitch and h_max = 2). Where a
  // gas expands into vacuum the continuity density (Eq. 52) falls far below
  // it: the ratio f of kernel-sum to continuity density obeys
  // d ln f/dt = (f - 1) div v, so f grows while the gas expands, the volumes
  // m/rho overstate the divergence the next rates see by f, and the density
  // collapses (a 1 atm gas box in vacuum: 1e-20 kg/m^3 at its edges after
  // 44 us, then a guard trips). Liquids and solids never come near the floor.
  // The cube root's argument bounded first to a range that holds
  // [lo^3, hi^3] with room for rounding: a ratio outside is clamped to the
  // same bound, and the root needs no branch for extreme arguments (NaN
  // stays NaN).
  const double lo = h_min_ratio_, hi = h_max_ratio_;
  const double x_min = std::max(0.5 * lo * lo * lo, 0x1p-600), x_max = 2.0 * hi * hi * hi;
  const std::size_t n = P.size();
  const sph::Material* material = materials.data();
  const std::uint16_t* material_of = P.material.data();
  const double *m = P.m.data(), *h0 = P.h0.data();
  double *rho = P.rho.data(), *h = P.h.data();
#pragma omp parallel for simd schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = std::max(rho[i], m[i] * sph::Kernel3D::value(0.0, hi * h0[i]));
    const double x = std::clamp(material[material_of[i]].rho0 / rho[i], x_min, x_max);
    h[i] = h0[i] * std::clamp(sph::cube_root_in_range(x), lo, hi);
  }
}

}  // namespace foisph::cases
