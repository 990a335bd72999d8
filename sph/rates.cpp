#include "sph/rates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <type_traits>

#include "sph/kernel.h"

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define FOISPH_RATES_AVX512 1
#endif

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

inline const double* record_of(const RateWorkspace& W, std::size_t i) { return W.record.data() + W.record_size * i; }
inline double p_over_rho2(const RateWorkspace& W, std::size_t i) {
  return record_of(W, i)[RateWorkspace::kRecordPOverRho2];
}
inline double volume_of(const RateWorkspace& W, std::size_t i) { return record_of(W, i)[RateWorkspace::kRecordVolume]; }

/// S_i/rho_i^2 as a matrix from the record's packed upper triangle.
inline Mat3 stress_over_rho2(const RateWorkspace& W, std::size_t i) {
  const double* s = record_of(W, i) + RateWorkspace::kRecordS;
  Mat3 S;
  S << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
  return S;
}

/// Neighbour sources: the candidates of particle i.
struct ListNeighbours {
  const NeighbourList& list;
  const PeriodicBox& box() const { return list.periodic_box(); }
  std::span<const std::uint32_t> walls(std::size_t i) const { return list.walls_near(i); }
  std::span<const std::uint32_t> fluid(std::size_t w) const { return list.fluid_near_wall(w); }
  std::span<const std::uint32_t> operator()(std::size_t i) const { return list.neighbours(i); }
};

struct AllNeighbours {  // brute force: every particle is a candidate (i == j has r = 0)
  std::vector<std::uint32_t> all, all_walls;
  PeriodicBox periodic;
  const PeriodicBox& box() const { return periodic; }
  std::span<const std::uint32_t> walls(std::size_t) const { return all_walls; }
  std::span<const std::uint32_t> fluid(std::size_t) const { return all; }
  std::span<const std::uint32_t> operator()(std::size_t) const { return all; }
};

/// Kernel-gradient factor F_ij = (dW/dr)/r with the symmetric smoothing
/// length h_ij = (h_i + h_j)/2, so grad_i W_ij = F_ij (x_i - x_j); 0 outside
/// the support and for coincident points.
inline double gradient_factor(double r2, double h) {
  const double support = Kernel3D::kSupport * h;
  if (!(r2 < support * support) || r2 <= 0.0) return 0.0;
  const double r = std::sqrt(r2);
  return Kernel3D::derivative(r, h) / r;
}

/// Monaghan artificial viscosity Pi_ij (Eq. 54; 0.01 h^2 regulariser, the
/// standard value the spec adopts), active only for approaching pairs; a,
/// b, c and rho are the pair's means.
inline double monaghan_viscosity(double a, double b, double c_mean, double rho_mean, const Vec3& dx, const Vec3& dv,
                                 double h) {
  const double vr = dv.dot(dx);
  if (vr >= 0.0) return 0.0;
  const double mu = h * vr / (dx.squaredNorm() + 0.01 * h * h);
  return (-a * c_mean * mu + b * mu * mu) / rho_mean;
}

inline double artificial_viscosity(const ParticleSet& P, const PairConstants& K, std::size_t i, std::size_t j,
                                   const Vec3& dx, const Vec3& dv, double h) {
  if (dv.dot(dx) >= 0.0) return 0.0;
  const double a = 0.5 * (K.av_a[P.material[i]] + K.av_a[P.material[j]]);
  const double b = 0.5 * (K.av_b[P.material[i]] + K.av_b[P.material[j]]);
  return monaghan_viscosity(a, b, 0.5 * (P.c[i] + P.c[j]), 0.5 * (P.rho[i] + P.rho[j]), dx, dv, h);
}

/// One fluid-wall pair (fluid i, wall particle w), Adami et al. 2012: the
/// wall particle enters the same-material form of Eq. 53 with its
/// extrapolated p_w and rho_w (update_wall_state),
///   T_iw g = -(max(p_i/rho_i^2 + p_w/rho_w^2, 0) + Pi_iw) grad_i W_iw,
/// Pi_iw from v_i - v_w with the no-slip velocity v_w and the fluid's
/// Monaghan coefficients; a free-slip wall has no viscous term (Pi = 0, no
/// viscous stress). The viscous stress of a no-slip pair takes the wall's
/// stress equal to the fluid particle's (S_w = S_i, no stress jump across
/// the wall surface): (S_i/rho_i^2 + S_i/rho_w^2) g.
struct WallPair {
  Vec3 grad, dv_viscous, Tg;
  double Pi = 0.0;
};

template <bool Viscous, bool Periodic>
inline bool wall_pair(const ParticleSet& P, const PairConstants& K, const RateWorkspace& W, const WallParticles& B,
                      const PeriodicBox& box, std::size_t i, std::size_t w, WallPair& out) {
  Vec3 dx = P.x[i] - B.x[w];
  if constexpr (Periodic) dx = box.minimum_image(dx);
  const double h = 0.5 * (P.h[i] + B.h[w]);
  const double f = gradient_factor(dx.squaredNorm(), h);
  if (f == 0.0) return false;
  out.grad = f * dx;
  out.dv_viscous = P.v[i] - B.v_viscous[w];
  double Pi = 0.0;
  if (B.no_slip[w]) {
    const std::uint16_t mat = P.material[i];
    Pi = monaghan_viscosity(K.av_a[mat], K.av_b[mat], 0.5 * (P.c[i] + B.c[w]), 0.5 * (P.rho[i] + B.rho[w]), dx,
                            out.dv_viscous, h);
  }
  out.Pi = Pi;
  // A rigid wall pushes and never pulls: a fluid in tension beside it
  // (the bird's p down to -cutoff after the hit) separates from the wall
  // instead of being drawn into its layers, as the penalty plane, which
  // only pushes. At p_i, p_w >= 0 the pair is the plain Adami form.
  const double pressure = std::max(p_over_rho2(W, i) + W.wall_p_over_rho2[w], 0.0);
  out.Tg = -(pressure + Pi) * out.grad;
  if constexpr (Viscous) {
    if (B.no_slip[w]) {
      // S_i / rho_w^2 from S_i / rho_i^2: P.S is being replaced in this pass.
      const double ratio = P.rho[i] / B.rho[w];
      out.Tg.noalias() += ((1.0 + ratio * ratio) * stress_over_rho2(W, i)) * out.grad;
    }
  }
  return true;
}

/// A fluid particle's sums over its fluid neighbours (force_pass).
struct FluidSums {
  Vec3 acc = Vec3::Zero();
  Mat3 L = Mat3::Zero();  ///< velocity gradient, or its symmetric part (viscous kernel only)
  double de = 0.0, div = 0.0, div_interface = 0.0, heating = 0.0;
};

/// A particle's neighbours inside the support and their separations x_i - x_j.
struct SupportScratch {
  std::vector<std::uint32_t> j;
  std::vector<double> dx, dy, dz, r2;
  void reserve(std::size_t n) {
    if (j.size() >= n) return;
    j.resize(n), dx.resize(n), dy.resize(n), dz.resize(n), r2.resize(n);
  }
};

#if FOISPH_RATES_AVX512
/// The support test of same_material_sums (below) eight candidates at a
/// time: each candidate's position in one masked load, the eight permuted
/// into vectors of x, y and z (hardware gathers of the three are
/// slower on Zen 4; element-by-element loads took 124 instructions per
/// eight, most of them addresses and register spills, and the C1 4 mm
/// bird's impact step 530-560 ns per particle-step against 500-525), the
/// smoothing lengths gathered (as fast as element loads here), and the
/// kept ones compressed in registers and stored whole (a compressing store
/// to memory is microcoded and slow on Zen 4). The same arithmetic as the
/// scalar test, so the same pairs and separations; the candidates past the
/// last whole eight (their first index returned in `done`) are left to it.
/// The scratch needs room for 8 entries past the last one kept.
inline std::size_t within_support_avx512(const double* X, const double* H, std::span<const std::uint32_t> candidates,
                                         double xi, double yi, double zi, double hi, SupportScratch& out,
                                         std::size_t& done) {
  const __m512d px = _mm512_set1_pd(xi), py = _mm512_set1_pd(yi), pz = _mm512_set1_pd(zi), ph = _mm512_set1_pd(hi);
  const std::uint32_t* c = candidates.data();
  std::size_t count = 0, k = 0;
  for (; k + 8 <= candidates.size(); k += 8) {
    // Two candidates per vector: x, y, z of the first in lanes 0-2, of the
    // second in lanes 4-6 (masked loads: the lanes left out are not read,
    // so nothing past the array is), then permuted into x, y, z of the eight.
    const auto two = [&](std::size_t l) {
      const double* first = X + 3 * static_cast<std::size_t>(c[k + l]);
      const double* second = X + 3 * static_cast<std::size_t>(c[k + l + 1]);
      // A load four doubles before `second` puts second[0..2] in lanes
      // 4-6; its lanes 0-3 are masked, not read (the address, taken as an
      // integer, may lie before X).
      const auto* base = reinterpret_cast<const double*>(reinterpret_cast<std::uintptr_t>(second) - 4 * sizeof(double));
      return _mm512_mask_loadu_pd(_mm512_maskz_loadu_pd(0x07, first), 0x70, base);
    };
    const __m512d q01 = two(0), q23 = two(2), q45 = two(4), q67 = two(6);
    const __m512i xy_of_four = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13),
                  z_of_four = _mm512_setr_epi64(2, 6, 10, 14, 2, 6, 10, 14);
    const __m512i low = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11),
                  high = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
    const __m512d xy03 = _mm512_permutex2var_pd(q01, xy_of_four, q23),
                  xy47 = _mm512_permutex2var_pd(q45, xy_of_four, q67);
    const __m512d z03 = _mm512_permutex2var_pd(q01, z_of_four, q23), z47 = _mm512_permutex2var_pd(q45, z_of_four, q67);
    const __m512d x = _mm512_permutex2var_pd(xy03, low, xy47), y = _mm512_permutex2var_pd(xy03, high, xy47);
    const __m512d z = _mm512_permutex2var_pd(z03, low, z47);
    const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c + k));
    const __m512d h = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, j, H, 8);
    const __m512d dx = _mm512_sub_pd(px, x), dy = _mm512_sub_pd(py, y), dz = _mm512_sub_pd(pz, z);
    const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)));
    // support = kSupport * 0.5 * (h_i + h_j) = h_i + h_j exactly.
    static_assert(Kernel3D::kSupport == 2.0);
    const __m512d support = _mm512_add_pd(ph, h);
    const __mmask8 keep = _mm512_cmp_pd_mask(r2, _mm512_mul_pd(support, support), _CMP_LT_OQ) &
                          _mm512_cmp_pd_mask(r2, _mm512_setzero_pd(), _CMP_GT_OQ);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.j.data() + count), _mm256_maskz_compress_epi32(keep, j));
    _mm512_storeu_pd(out.dx.data() + count, _mm512_maskz_compress_pd(keep, dx));
    _mm512_storeu_pd(out.dy.data() + count, _mm512_maskz_compress_pd(keep, dy));
    _mm512_storeu_pd(out.dz.data() + count, _mm512_maskz_compress_pd(keep, dz));
    _mm512_storeu_pd(out.r2.data() + count, _mm512_maskz_compress_pd(keep, r2));
    count += static_cast<std::size_t>(__builtin_popcount(keep));
  }
  done = k;
  return count;
}
#endif

/// Four doubles as one value (GCC/Clang vector extension): arithmetic,
/// comparisons and selects act lane by lane, so the pair arithmetic below
/// reads as scalar code and compiles to 256-bit instructions (AVX2), or to
/// pairs of 128-bit ones where there are none.
using Lanes = double __attribute__((vector_size(4 * sizeof(double))));

inline Lanes load_lanes(const double* p) {
  Lanes v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline Lanes sqrt_lanes(Lanes x) {
  for (int l = 0; l < 4; ++l) x[l] = std::sqrt(x[l]);
  return x;
}
/// Four numbers each from four addresses, as four Lanes: out[f][l] = p[l][f]
/// (one load per address and eight shuffles, not sixteen element loads).
inline void transpose_lanes(const double* const p[4], Lanes out[4]) {
  using Index = long long __attribute__((vector_size(4 * sizeof(long long))));
  const Lanes r0 = load_lanes(p[0]), r1 = load_lanes(p[1]), r2 = load_lanes(p[2]), r3 = load_lanes(p[3]);
  const Lanes even01 = __builtin_shuffle(r0, r1, Index{0, 4, 2, 6}),
              odd01 = __builtin_shuffle(r0, r1, Index{1, 5, 3, 7});
  const Lanes even23 = __builtin_shuffle(r2, r3, Index{0, 4, 2, 6}),
              odd23 = __builtin_shuffle(r2, r3, Index{1, 5, 3, 7});
  out[0] = __builtin_shuffle(even01, even23, Index{0, 1, 4, 5});
  out[1] = __builtin_shuffle(odd01, odd23, Index{0, 1, 4, 5});
  out[2] = __builtin_shuffle(even01, even23, Index{2, 3, 6, 7});
  out[3] = __builtin_shuffle(odd01, odd23, Index{2, 3, 6, 7});
}

/// The lanes' sum in a fixed order.
inline double sum_lanes(Lanes x) { return (x[0] + x[1]) + (x[2] + x[3]); }

/// The sums of force_pass (below) for a particle whose neighbours are all
/// of its own material, written for SIMD. First the candidates inside the
/// support are compacted into `within` with their separations (eight at a
/// time with AVX-512, else one scalar pass with no branch per candidate: a
/// store and a conditional count), and padded to whole fours with a kept
/// pair's neighbour and distance but a zero separation vector; then the
/// pairs are evaluated four at a time (Lanes). The padding's lanes have a
/// finite gradient factor and a zero separation, so a zero kernel gradient,
/// and every term of the sums is a multiple of it: they add zeros. A
/// neighbour's values come from its record (RateWorkspace::record: one
/// address per neighbour, not one per array; with an index per array the
/// loop spent a third of its instructions on addresses and spills), read
/// as groups of four numbers and transposed into lanes, and its velocity.
/// Profile (C1 4 mm bird, impact phase, one core): the masked lanes of
/// candidates outside the support cost as much as the pairs themselves,
/// hence the compaction; 256-bit vectors beat 512-bit ones on the Zen 3/4
/// cores this was measured on. The sums add in a fixed order for a given
/// neighbour list (lane k mod 4, then the lanes in a fixed order), so the
/// result does not depend on the thread count; it differs from the
/// one-pair-at-a-time order of mixed_material_sums by rounding only.
template <bool Viscous, bool Periodic>
inline void same_material_sums(const ParticleSet& P, const PairConstants& K, const RateWorkspace& W,
                               const PeriodicBox& box, std::size_t i, std::span<const std::uint32_t> candidates,
                               SupportScratch& within, FluidSums& out) {
  using R = RateWorkspace;
  const double* X = P.x.front().data();
  const double* V = P.v.front().data();
  const double* H = P.h.data();
  const double* rec = W.record.data();
  const std::size_t stride = W.record_size;
  const double xi = X[3 * i], yi = X[3 * i + 1], zi = X[3 * i + 2];
  const double ui = V[3 * i], vi = V[3 * i + 1], wi = V[3 * i + 2];
  const double* rec_i = rec + stride * i;
  const double hi = H[i], ci = P.c[i], rho_i = P.rho[i], pr2_i = rec_i[R::kRecordPOverRho2];
  const std::uint16_t mat = P.material[i];
  const double av_a = K.av_a[mat], av_b = K.av_b[mat];
  // S_i/rho_i^2 (xx, yy, zz, xy, xz, yz).
  const double* Si = rec_i + R::kRecordS;
  const double sxx = Viscous ? Si[0] : 0, syy = Viscous ? Si[1] : 0, szz = Viscous ? Si[2] : 0;
  const double sxy = Viscous ? Si[3] : 0, sxz = Viscous ? Si[4] : 0, syz = Viscous ? Si[5] : 0;
  // Minimum image as d - L round(d / L), with 1/L = 0 on the axes that do
  // not wrap (round(0) = 0 leaves d exactly as it is).
  const double lx = box.length()[0], ly = box.length()[1], lz = box.length()[2];
  const double wx = box.periodic(0) ? 1.0 / lx : 0.0, wy = box.periodic(1) ? 1.0 / ly : 0.0,
               wz = box.periodic(2) ? 1.0 / lz : 0.0;
  constexpr double kNorm = Kernel3D::kNorm, kSupport = Kernel3D::kSupport;
  // The candidates inside the support and their separations, compacted
  // without a branch: the pair loop below then spends no lanes on pairs
  // that add zeros, and reads the separations in order.
  within.reserve(candidates.size() + 8);
  std::uint32_t* nb = within.j.data();
  double *DX = within.dx.data(), *DY = within.dy.data(), *DZ = within.dz.data(), *R2 = within.r2.data();
  std::size_t count = 0, k0 = 0;
#if FOISPH_RATES_AVX512
  if constexpr (!Periodic) count = within_support_avx512(X, H, candidates, xi, yi, zi, hi, within, k0);
#endif
  for (std::size_t k = k0; k < candidates.size(); ++k) {
    const std::uint32_t j = candidates[k];
    const double* xj = X + 3 * static_cast<std::size_t>(j);
    double dx = xi - xj[0], dy = yi - xj[1], dz = zi - xj[2];
    if constexpr (Periodic) {
      dx -= lx * std::nearbyint(dx * wx);
      dy -= ly * std::nearbyint(dy * wy);
      dz -= lz * std::nearbyint(dz * wz);
    }
    const double support = kSupport * 0.5 * (hi + H[j]);
    const double r2 = std::fma(dz, dz, std::fma(dx, dx, dy * dy));
    nb[count] = j;
    DX[count] = dx, DY[count] = dy, DZ[count] = dz, R2[count] = r2;
    count += (r2 < support * support) & (r2 > 0.0);
  }
  const std::size_t padded = (count + 3) & ~std::size_t{3};
  for (std::size_t k = count; k < padded; ++k) nb[k] = nb[0], DX[k] = DY[k] = DZ[k] = 0.0, R2[k] = R2[0];
  Lanes ax{}, ay{}, az{}, de{}, div{}, heating{};
  // The symmetric part D of the velocity gradient: all the stress update uses.
  Lanes Dxx{}, Dyy{}, Dzz{}, Dxy{}, Dxz{}, Dyz{};
  for (std::size_t k = 0; k < padded; k += 4) {
    const double* r[4] = {rec + stride * nb[k], rec + stride * nb[k + 1], rec + stride * nb[k + 2],
                          rec + stride * nb[k + 3]};
    const double* v[4] = {V + 3 * nb[k], V + 3 * nb[k + 1], V + 3 * nb[k + 2], V + 3 * nb[k + 3]};
    // The record's numbers in groups of four: h, c, rho, m; p/rho^2, m/rho
    // and (viscous) S/rho^2 xx, yy; S/rho^2 zz, xy, xz, yz.
    Lanes field[12];
    for (std::size_t g = 0; g < (Viscous ? 3 : 2); ++g) {
      const double* group[4] = {r[0] + 4 * g, r[1] + 4 * g, r[2] + 4 * g, r[3] + 4 * g};
      transpose_lanes(group, field + 4 * g);
    }
    const Lanes dx = load_lanes(DX + k), dy = load_lanes(DY + k), dz = load_lanes(DZ + k), r2 = load_lanes(R2 + k);
    const Lanes h = 0.5 * (hi + field[R::kRecordH]);
    // Kernel3D::derivative(r, h) / r, both pieces evaluated and one kept.
    // The four reciprocals are of numbers known at the top of the
    // iteration, so the divisions run beside the square root and the loads
    // instead of one after another on the path to the sums (dividing at the
    // point of use: 3-6% slower on the C1 4 mm impact step; all four from
    // one reciprocal: slower still, a longer chain).
    const Lanes rr = sqrt_lanes(r2);
    const Lanes inv_h = 1.0 / h;
    const Lanes inv_rr = 1.0 / rr;
    const Lanes inv_d = 1.0 / (r2 + 0.01 * h * h);
    const Lanes inv_rho = 2.0 / (rho_i + field[R::kRecordRho]);
    const Lanes q = rr * inv_h;
    const Lanes t = 2.0 - q;
    const Lanes s = kNorm * (inv_h * inv_h) * (inv_h * inv_h);
    const Lanes dwdr = q < 1.0 ? s * (-3.0 * q + 2.25 * q * q) : s * (-0.75 * t * t);
    const Lanes f = dwdr * inv_rr;
    const Lanes gx = f * dx, gy = f * dy, gz = f * dz;
    const Lanes du = ui - Lanes{v[0][0], v[1][0], v[2][0], v[3][0]};
    const Lanes dv = vi - Lanes{v[0][1], v[1][1], v[2][1], v[3][1]};
    const Lanes dw = wi - Lanes{v[0][2], v[1][2], v[2][2], v[3][2]};
    // Monaghan (Eq. 54): mu = 0, so Pi = 0, for separating pairs.
    const Lanes vr = du * dx + dv * dy + dw * dz;
    const Lanes mu = h * (vr < 0.0 ? vr : Lanes{}) * inv_d;
    const Lanes Pi = (-av_a * (0.5 * (ci + field[R::kRecordC])) * mu + av_b * mu * mu) * inv_rho;
    const Lanes vg = du * gx + dv * gy + dw * gz;
    const Lanes mj = field[R::kRecordM];
    heating += mj * Pi * vg;  // heating, de and the off-diagonal D are halved once, at the end
    const Lanes T = -(pr2_i + field[R::kRecordPOverRho2] + Pi);
    Lanes tx = T * gx, ty = T * gy, tz = T * gz;
    const Lanes vol = field[R::kRecordVolume];
    if constexpr (Viscous) {
      // S_j/rho_j^2
      const Lanes Sxy = sxy + field[R::kRecordS + 3], Sxz = sxz + field[R::kRecordS + 4],
                  Syz = syz + field[R::kRecordS + 5];
      tx += (sxx + field[R::kRecordS]) * gx + Sxy * gy + Sxz * gz;
      ty += Sxy * gx + (syy + field[R::kRecordS + 1]) * gy + Syz * gz;
      tz += Sxz * gx + Syz * gy + (szz + field[R::kRecordS + 2]) * gz;
      // D -= vol sym(dv grad^T) (off-diagonal: twice it until the end): only
      // the symmetric part enters S and drho.
      Dxx -= vol * du * gx, Dyy -= vol * dv * gy, Dzz -= vol * dw * gz;
      Dxy -= vol * (du * gy + dv * gx);
      Dxz -= vol * (du * gz + dw * gx);
      Dyz -= vol * (dv * gz + dw * gy);
    } else {
      div += vol * vg;
    }
    ax += mj * tx, ay += mj * ty, az += mj * tz;
    de -= mj * (du * tx + dv * ty + dw * tz);
  }
  // Halving is exact: these are the sums of the halved terms, bit for bit.
  out.acc = Vec3(sum_lanes(ax), sum_lanes(ay), sum_lanes(az));
  out.de = 0.5 * sum_lanes(de), out.div = sum_lanes(div), out.heating = 0.5 * sum_lanes(heating);
  if constexpr (Viscous) {
    const double xy = 0.5 * sum_lanes(Dxy), xz = 0.5 * sum_lanes(Dxz), yz = 0.5 * sum_lanes(Dyz);
    out.L << sum_lanes(Dxx), xy, xz, xy, sum_lanes(Dyy), yz, xz, yz, sum_lanes(Dzz);
  }
}

/// The same sums one pair at a time for a particle with neighbours of
/// another material: same-material pairs as in same_material_sums,
/// interface pairs in the multiphase form (force_pass).
template <bool Viscous, bool Periodic>
inline void mixed_material_sums(const ParticleSet& P, const PairConstants& K, const RateWorkspace& W,
                                const PeriodicBox& box, std::size_t i, std::span<const std::uint32_t> candidates,
                                FluidSums& out) {
  const double hi = P.h[i], rho_i = P.rho[i], z_i = rho_i * P.c[i];
  const std::uint16_t mat_i = P.material[i];
  const Vec3 xi = P.x[i], vi = P.v[i];
  Vec3 acc = Vec3::Zero();
  Mat3 L = Mat3::Zero();
  double de = 0.0, div = 0.0, div_interface = 0.0, heating = 0.0;
  for (const std::uint32_t j : candidates) {
    Vec3 dx = xi - P.x[j];
    if constexpr (Periodic) dx = box.minimum_image(dx);
    const double h = 0.5 * (hi + P.h[j]);
    const double f = gradient_factor(dx.squaredNorm(), h);
    if (f == 0.0) continue;
    const Vec3 grad = f * dx;
    const Vec3 dv = vi - P.v[j];
    const double Pi = artificial_viscosity(P, K, i, j, dx, dv, h);
    if (Pi != 0.0) heating += 0.5 * P.m[j] * Pi * dv.dot(grad);
    if constexpr (Viscous) {
      L.noalias() -= (volume_of(W, j) * dv) * grad.transpose();
    } else {
      div += volume_of(W, j) * dv.dot(grad);
    }
    if (P.material[j] == mat_i) [[likely]] {
      Vec3 Tg = -(p_over_rho2(W, i) + p_over_rho2(W, j) + Pi) * grad;
      if constexpr (Viscous) Tg.noalias() += (stress_over_rho2(W, i) + stress_over_rho2(W, j)) * grad;
      acc += P.m[j] * Tg;
      de -= 0.5 * P.m[j] * dv.dot(Tg);
    } else {
      const double rho_j = P.rho[j], z_j = rho_j * P.c[j];
      const double z_sum = z_i + z_j;
      // Interface pair (see above); equal shares if neither side has an
      // impedance (no sound-speed floor and c = 0 on both).
      const double share = z_sum > 0.0 ? z_j / z_sum : 0.5;  // s_ij
      const double p_star = z_sum > 0.0 ? (z_j * P.p[i] + z_i * P.p[j]) / z_sum : 0.5 * (P.p[i] + P.p[j]);
      const double rr = 1.0 / (rho_i * rho_j);
      Vec3 Tg = -(2.0 * p_star * rr + Pi) * grad;
      Vec3 Sg_i = Vec3::Zero();  // S_i/(rho_i rho_j) g
      if constexpr (Viscous) {
        // S/(rho_i rho_j) from the S/rho^2 of each side (P.S is being replaced in this pass).
        Sg_i.noalias() = (rho_i / rho_j) * (stress_over_rho2(W, i) * grad);
        Tg.noalias() += Sg_i + (rho_j / rho_i) * (stress_over_rho2(W, j) * grad);
      }
      const double vg = dv.dot(grad);
      acc += P.m[j] * Tg;
      de += P.m[j] * ((2.0 * share * P.p[i] * rr + 0.5 * Pi) * vg - dv.dot(Sg_i));
      div_interface += (2.0 * share - 1.0) * volume_of(W, j) * vg;
    }
  }
  out.acc = acc;
  out.L = L;
  out.de = de, out.div = div, out.div_interface = div_interface, out.heating = heating;
}

/// Momentum, energy and continuity in one pass (Eq. 52, Eq. 53 and its
/// energy companion) with T_ij = sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I,
/// sigma = -p I + S, for pairs of one material:
///   dv_i   = sum_j m_j T_ij grad_i W_ij,
///   de_i   = -1/2 sum_j m_j (v_i - v_j) . T_ij grad_i W_ij,
///   drho_i = rho_i sum_j (m_j/rho_j) (v_i - v_j) . grad_i W_ij.
/// Interface pairs (i and j of different materials: a gas beside a liquid)
/// take a multiphase, volume-based form instead (Colagrossi & Landrini 2003,
/// Hu & Adams 2006), with the acoustic interface pressure p* and volume
/// shares s, Z = rho c:
///   p*_ij = (Z_j p_i + Z_i p_j)/(Z_i + Z_j),  s_ij = Z_j/(Z_i + Z_j),
///   dv_i   = -sum_j m_j (2 p*_ij/(rho_i rho_j) + Pi_ij) grad_i W_ij,
///   de_i   = sum_j m_j (2 s_ij p_i/(rho_i rho_j) + Pi_ij/2) v_ij . grad_i W_ij,
///   drho_i = rho_i sum_j 2 s_ij (m_j/rho_j) v_ij . grad_i W_ij,
/// v_ij = v_i - v_j; a viscous stress adds (S_i + S_j)/(rho_i rho_j) to dv_i
/// and -v_ij . S_i/(rho_i rho_j) grad_i W_ij to de_i. At equal impedances
/// s = 1/2 and 2 p* = p_i + p_j: the plain volume form
/// m_j (p_i + p_j)/(rho_i rho_j) with the continuity of Eq. 52.
/// Why the volume form: at uniform p, Eq. 53 leaves p sum_j m_j (1/rho_i^2 +
/// 1/rho_j^2) grad_i W_ij on a particle beside the interface, which does not
/// vanish when m_j jumps 1000:1 across it (gas beside water is pushed at
/// km/s); the volume form leaves (2p/rho_i) sum_j (m_j/rho_j) grad_i W_ij,
/// zero on a uniform lattice whatever the densities.
/// Why the shares: with Eq. 52 each particle of a pair takes half of the
/// pair's volume change, so water compresses against an approaching gas
/// particle as against a wall, and its pressure on the gas particle's small
/// mass is a spring of frequency sqrt(K_water/rho_gas)/h (47 km/s over h for
/// water and air) that a step set by the water's sound speed does not
/// resolve (gas flung at km/s, energy error 30%). With the shares the pair's
/// volume change (s_ij + s_ji = 1: the same total as Eq. 52) goes to the
/// compliant particle, and the pair pushes with p*, about the gas pressure,
/// as in the acoustic Riemann problem.
/// Conservation. The pair coefficient C_ij = 2 p*_ij/(rho_i rho_j) + Pi_ij is
/// symmetric in i and j and grad_j W_ji = -grad_i W_ij =: -g, so the pair
/// adds -m_i m_j C_ij g to m_i dv_i and +m_i m_j C_ij g to m_j dv_j
/// (momentum), and -m_i m_j C_ij v_ij . g to sum_i m_i v_i . dv_i; to
/// sum_i m_i de_i it adds m_i m_j (2 s_ij p_i + 2 s_ji p_j)/(rho_i rho_j)
/// v_ij . g + m_i m_j Pi_ij v_ij . g (v_ji . grad_j W_ji = v_ij . g), which is
/// +m_i m_j C_ij v_ij . g because s_ij p_i + s_ji p_j = p*_ij. So
/// sum_i m_i (de_i + v_i . dv_i) = 0 pair by pair, exactly in the
/// semi-discrete sense (the stress terms likewise), and the pressure part of
/// de_i is (p_i/rho_i^2) drho_i pair by pair (first law). Same-material
/// pairs are untouched: one-material scenes give the same results as before.
/// Viscous == true also accumulates the velocity gradient
/// L_i = sum_j (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij and from it the
/// Newtonian deviatoric stress S_i = 2 mu dev(sym L_i) (Eq. 38-39) that the
/// next evaluation uses: the viscous stress lags one step, which keeps
/// viscous scenes to a single pair pass (the bird's viscous stress,
/// 2 mu |L| < 1 kPa, is below 1e-4 of its pressure). Viscous == false is a separate instantiation without
/// any stress term, not a branch per pair. Periodic == true takes x_i - x_j
/// by minimum image across the periodic faces of the neighbours' box (a
/// separate instantiation too, so a scene without periodic axes runs the
/// plain difference).
///
/// Wall pairs (wall_pair above) add m_w T_iw g to dv_i; to drho_i
/// rho_i (m_w/rho_w) (v_i - v_wall) . g, the wall's prescribed velocity: the
/// surface moves with the wall (Adami et al. 2012 use the no-slip velocity
/// in the viscous terms only); and to de_i -m_w (v_i - v_wall) . T_iw g, so
/// that the fluid's energy changes by exactly the work of the wall's force
/// at the wall's velocity (zero for a fixed wall), and a no-slip pair adds
/// -(m_w/rho_w) (v_i - v_w) (x) g to the velocity gradient of S_i only.
template <bool Viscous, bool Periodic, class Neighbours>
void force_pass(ParticleSet& P, const PairConstants& K, RateWorkspace& W, const Neighbours& neighbours,
                const WallParticles* walls, bool single_material) {
  const std::size_t n = P.size();
  const PeriodicBox& box = neighbours.box();
#pragma omp parallel
  {
    SupportScratch within;  // per thread: a particle's neighbours inside the support
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 vi = P.v[i];
      const auto candidates = neighbours(i);
      const std::uint16_t mat_i = P.material[i];
      // The brute-force reference sums one pair at a time (the scalar form),
      // so that the tests compare the SIMD loop against an independent one.
      constexpr bool kReference = std::is_same_v<Neighbours, AllNeighbours>;
      const bool one_material = single_material || std::all_of(candidates.begin(), candidates.end(),
                                                               [&](std::uint32_t j) { return P.material[j] == mat_i; });
      FluidSums sums;
      if (one_material && !kReference)
        same_material_sums<Viscous, Periodic>(P, K, W, box, i, candidates, within, sums);
      else
        mixed_material_sums<Viscous, Periodic>(P, K, W, box, i, candidates, sums);
      Vec3 acc = sums.acc;
      Mat3 L = sums.L;
      double de = sums.de, heating = sums.heating;
      const double div = sums.div, div_interface = sums.div_interface;
      double div_wall = 0.0;
      Mat3 L_wall = Mat3::Zero();
      if (walls) {
        const WallParticles& B = *walls;
        for (const std::uint32_t w : neighbours.walls(i)) {
          WallPair q;
          if (!wall_pair<Viscous, Periodic>(P, K, W, B, box, i, w, q)) continue;
          const Vec3 dv_wall = vi - B.v_wall[w];
          acc += B.m[w] * q.Tg;
          de -= B.m[w] * dv_wall.dot(q.Tg);
          if (q.Pi != 0.0) heating += B.m[w] * q.Pi * dv_wall.dot(q.grad);
          div_wall += W.wall_volume[w] * dv_wall.dot(q.grad);
          if constexpr (Viscous) {
            if (B.no_slip[w]) L_wall.noalias() -= (W.wall_volume[w] * q.dv_viscous) * q.grad.transpose();
          }
        }
      }
      P.a[i] = acc;
      P.de[i] = de;
      W.viscous_heating[i] = heating;
      if constexpr (Viscous) {
        P.drho[i] = P.rho[i] * (div_interface - L.trace());
        if (walls) {
          P.drho[i] += P.rho[i] * div_wall;
          L += L_wall;
        }
        const double mu = K.viscosity[P.material[i]];
        const Mat3 D = 0.5 * (L + L.transpose());
        P.S[i] = mu > 0.0 ? Mat3(2.0 * mu * (D - (D.trace() / 3.0) * Mat3::Identity())) : Mat3::Zero();
      } else {
        P.drho[i] = P.rho[i] * (div + div_interface);
        if (walls) P.drho[i] += P.rho[i] * div_wall;
      }
    }
  }
}

/// The fluid's force on each wall particle, -sum_f m_f m_w T_fw g (the
/// pair forces of force_pass with the opposite sign), and its sum per wall
/// in wall-particle order. Runs before S is replaced, with the stress the
/// force pass used.
template <bool Viscous, bool Periodic, class Neighbours>
void wall_force_pass(const ParticleSet& P, const PairConstants& K, const RateWorkspace& W, const Neighbours& neighbours,
                     WallParticles& B) {
  const std::size_t n = B.size();
  const PeriodicBox& box = neighbours.box();
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < n; ++w) {
    Vec3 force = Vec3::Zero();
    for (const std::uint32_t f : neighbours.fluid(w)) {
      WallPair q;
      if (wall_pair<Viscous, Periodic>(P, K, W, B, box, f, w, q)) force -= P.m[f] * q.Tg;
    }
    B.force[w] = B.m[w] * force;
  }
  B.wall_force.assign(B.walls.size(), Vec3::Zero());
  for (std::size_t w = 0; w < n; ++w) B.wall_force[B.wall[w]] += B.force[w];
}

template <bool Viscous, bool Periodic, class Neighbours>
void pair_passes(ParticleSet& P, const PairConstants& K, RateWorkspace& W, const Neighbours& neighbours,
                 WallParticles* walls) {
  const bool single_material =
      std::all_of(P.material.begin(), P.material.end(), [&](std::uint16_t m) { return m == P.material.front(); });
  force_pass<Viscous, Periodic>(P, K, W, neighbours, walls, single_material);
  if (walls) wall_force_pass<Viscous, Periodic>(P, K, W, neighbours, *walls);
}

template <class Neighbours>
void run_kernels(ParticleSet& P, const std::vector<Material>& materials, RateWorkspace& W, RateCounters& counters,
                 const Neighbours& neighbours, WallParticles* walls) {
  const PairConstants K(materials);
  const std::size_t n = P.size();
  const bool viscous = std::any_of(materials.begin(), materials.end(), [](const Material& m) { return m.viscous(); });
  W.record_size = viscous ? RateWorkspace::kRecordS + 6 : RateWorkspace::kRecordS + 2;  // whole fours
  W.record.resize(W.record_size * n);
  W.viscous_heating.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double* r = W.record.data() + W.record_size * i;
    r[RateWorkspace::kRecordH] = P.h[i], r[RateWorkspace::kRecordC] = P.c[i], r[RateWorkspace::kRecordRho] = P.rho[i];
    r[RateWorkspace::kRecordM] = P.m[i];
    r[RateWorkspace::kRecordPOverRho2] = P.p[i] / (P.rho[i] * P.rho[i]);
    r[RateWorkspace::kRecordVolume] = P.m[i] / P.rho[i];
    if (viscous) {
      const Mat3 S = P.S[i].matrix() / (P.rho[i] * P.rho[i]);
      const double packed[6] = {S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(0, 2), S(1, 2)};
      std::copy(packed, packed + 6, r + RateWorkspace::kRecordS);
    }
  }
  if (walls && walls->empty()) walls = nullptr;
  if (walls) {
    const WallParticles& B = *walls;
    W.wall_p_over_rho2.resize(B.size());
    W.wall_volume.resize(B.size());
    for (std::size_t w = 0; w < B.size(); ++w) {
      W.wall_p_over_rho2[w] = B.p[w] / (B.rho[w] * B.rho[w]);
      W.wall_volume[w] = B.m[w] / B.rho[w];
    }
  }
  const bool periodic = neighbours.box().any();
  if (viscous) {
    if (periodic)
      pair_passes<true, true>(P, K, W, neighbours, walls);
    else
      pair_passes<true, false>(P, K, W, neighbours, walls);
    ++counters.viscous_passes;
  } else {
    if (periodic)
      pair_passes<false, true>(P, K, W, neighbours, walls);
    else
      pair_passes<false, false>(P, K, W, neighbours, walls);
    ++counters.inviscid_passes;
  }
}

}  // namespace

double viscous_heating_power(const ParticleSet& P, const RateWorkspace& W) {
  double power = 0.0;
  for (std::size_t i = 0; i < P.size() && i < W.viscous_heating.size(); ++i) power += P.m[i] * W.viscous_heating[i];
  return power;
}

void compute_rates(ParticleSet& particles, const NeighbourList& neighbours, const std::vector<Material>& materials,
                   RateWorkspace& workspace, RateCounters& counters) {
  run_kernels(particles, materials, workspace, counters, ListNeighbours{neighbours}, nullptr);
}

void compute_rates(ParticleSet& particles, const NeighbourList& neighbours, const std::vector<Material>& materials,
                   RateWorkspace& workspace, RateCounters& counters, WallParticles& walls) {
  if (neighbours.n_wall_particles() != walls.size())
    throw std::invalid_argument("compute_rates: the neighbour list was given other walls (set_walls)");
  run_kernels(particles, materials, workspace, counters, ListNeighbours{neighbours}, &walls);
}

void compute_rates_brute_force(ParticleSet& particles, const std::vector<Material>& materials, const PeriodicBox& box,
                               WallParticles* walls) {
  AllNeighbours all{std::vector<std::uint32_t>(particles.size()), std::vector<std::uint32_t>(walls ? walls->size() : 0),
                    box};
  std::iota(all.all.begin(), all.all.end(), 0u);
  std::iota(all.all_walls.begin(), all.all_walls.end(), 0u);
  RateWorkspace workspace;
  RateCounters counters;
  run_kernels(particles, materials, workspace, counters, all, walls);
}

}  // namespace foisph::sph
