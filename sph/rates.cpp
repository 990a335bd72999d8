#include "sph/rates.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sph/kernel.h"

namespace foisph::sph {

namespace {

/// Per-material constants the pair loop reads, in flat arrays.
struct PairConstants {
  std::vector<double> av_a, av_b, viscosity;
  explicit PairConstants(const std::vector<Material>& materials) {
    for (const Material& mat : materials) {
      av_a.push_back(mat.av_a);
      av_b.push_back(mat.av_b);
      viscosity.push_back(mat.viscosity);
    }
  }
};

/// Geometry of one pair: separation, distance and kernel gradient with the
/// symmetric smoothing length h_ij = (h_i + h_j)/2.
struct PairGeometry {
  Vec3 dx;      ///< x_i - x_j
  double h;     ///< h_ij
  Vec3 grad;    ///< grad_i W_ij
  bool inside;  ///< within the kernel support
};

inline PairGeometry pair_geometry(const ParticleSet& P, std::size_t i, std::size_t j) {
  PairGeometry g;
  g.dx = P.x[i] - P.x[j];
  g.h = 0.5 * (P.h[i] + P.h[j]);
  const double r2 = g.dx.squaredNorm();
  const double support = Kernel3D::kSupport * g.h;
  g.inside = r2 < support * support && r2 > 0.0;
  if (g.inside) {
    const double r = std::sqrt(r2);
    g.grad = (Kernel3D::derivative(r, g.h) / r) * g.dx;
  }
  return g;
}

/// Monaghan artificial viscosity Pi_ij (Eq. 54; 0.01 h^2 regulariser, the
/// standard value the spec adopts), active only for approaching pairs.
inline double artificial_viscosity(const ParticleSet& P, const PairConstants& K, std::size_t i,
                                   std::size_t j, const Vec3& dx, const Vec3& dv, double h) {
  const double vr = dv.dot(dx);
  if (vr >= 0.0) return 0.0;
  const double mu = h * vr / (dx.squaredNorm() + 0.01 * h * h);
  const double a = 0.5 * (K.av_a[P.material[i]] + K.av_a[P.material[j]]);
  const double b = 0.5 * (K.av_b[P.material[i]] + K.av_b[P.material[j]]);
  const double c_mean = 0.5 * (P.c[i] + P.c[j]);
  const double rho_mean = 0.5 * (P.rho[i] + P.rho[j]);
  return (-a * c_mean * mu + b * mu * mu) / rho_mean;
}

/// Pass 1 of the viscous kernel: velocity gradient L_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij,
/// hence drho_i = -rho_i tr(L_i) (Eq. 52) and the Newtonian deviatoric
/// stress S_i = 2 mu dev(sym L_i) (Eq. 38-39).
template <class Neighbours>
void velocity_gradient_pass(ParticleSet& P, const PairConstants& K, Neighbours&& neighbours_of) {
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Mat3 L = Mat3::Zero();
    for (const std::uint32_t j : neighbours_of(i)) {
      const PairGeometry g = pair_geometry(P, i, j);
      if (!g.inside) continue;
      L.noalias() += (P.m[j] / P.rho[j]) * (P.v[j] - P.v[i]) * g.grad.transpose();
    }
    P.drho[i] = -P.rho[i] * L.trace();
    const double mu = K.viscosity[P.material[i]];
    const Mat3 D = 0.5 * (L + L.transpose());
    P.S[i] = mu > 0.0 ? Mat3(2.0 * mu * (D - (D.trace() / 3.0) * Mat3::Identity())) : Mat3::Zero();
  }
}

/// Momentum and energy (Eq. 53 and its energy companion) with
/// T_ij = sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I, sigma = -p I + S:
///   dv_i = sum_j m_j T_ij grad_i W_ij,   de_i = -1/2 sum_j m_j (v_i - v_j) . T_ij grad_i W_ij.
/// Viscous == false drops S (a separate instantiation, no branch per pair)
/// and computes the continuity density in the same pass.
template <bool Viscous, class Neighbours>
void force_pass(ParticleSet& P, const PairConstants& K, Neighbours&& neighbours_of) {
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double pi_rho2 = P.p[i] / (P.rho[i] * P.rho[i]);
    Vec3 acc = Vec3::Zero();
    double de = 0.0, drho = 0.0;
    for (const std::uint32_t j : neighbours_of(i)) {
      const PairGeometry g = pair_geometry(P, i, j);
      if (!g.inside) continue;
      const Vec3 dv = P.v[i] - P.v[j];
      const double Pi = artificial_viscosity(P, K, i, j, g.dx, dv, g.h);
      const double isotropic = pi_rho2 + P.p[j] / (P.rho[j] * P.rho[j]) + Pi;
      Vec3 Tg = -isotropic * g.grad;
      if constexpr (Viscous) {
        Tg.noalias() += (P.S[i] / (P.rho[i] * P.rho[i]) + P.S[j] / (P.rho[j] * P.rho[j])) * g.grad;
      } else {
        drho += (P.m[j] / P.rho[j]) * dv.dot(g.grad);
      }
      acc += P.m[j] * Tg;
      de -= 0.5 * P.m[j] * dv.dot(Tg);
    }
    P.a[i] = acc;
    P.de[i] = de;
    if constexpr (!Viscous) P.drho[i] = P.rho[i] * drho;
  }
}

template <class Neighbours>
void run_kernels(ParticleSet& P, const std::vector<Material>& materials, RateCounters& counters,
                 Neighbours&& neighbours_of) {
  const PairConstants K(materials);
  const bool viscous = std::any_of(materials.begin(), materials.end(),
                                   [](const Material& m) { return m.viscous(); });
  if (viscous) {
    velocity_gradient_pass(P, K, neighbours_of);
    force_pass<true>(P, K, neighbours_of);
    ++counters.viscous_passes;
  } else {
    force_pass<false>(P, K, neighbours_of);
    ++counters.inviscid_passes;
  }
}

}  // namespace

void compute_rates(ParticleSet& particles, const NeighbourList& neighbours,
                   const std::vector<Material>& materials, RateCounters& counters) {
  run_kernels(particles, materials, counters,
              [&neighbours](std::size_t i) { return neighbours.neighbours(i); });
}

void compute_rates_brute_force(ParticleSet& particles, const std::vector<Material>& materials) {
  std::vector<std::uint32_t> all(particles.size());
  std::iota(all.begin(), all.end(), 0u);
  RateCounters counters;
  // Every particle is a candidate of every other; pair_geometry rejects i == j (r = 0).
  run_kernels(particles, materials, counters,
              [&all](std::size_t) { return std::span<const std::uint32_t>(all); });
}

}  // namespace foisph::sph
