#pragma once
// The plies of one laminate section as arrays over its layers, so that the
// update of every ply at one in-plane point runs as one vector loop (the
// ply frame, the stress increment, the work and the Chang-Chang indices of
// four plies at a time). The arithmetic is that of update_ply_point and
// the ply-frame rotation in ShellModel::update_layer, operation for
// operation, so a ply's stress, work and failure test come out the same
// (bit for bit built without FMA contraction; with it the compiler may fuse
// the vector loop's multiply-adds differently); a ply that fails in this
// step, or failed in its fibres before, is then redone by the one-ply
// update. The redo keeps the rare branches (failure, stress release) out of
// the vector loop.
#include <cstdint>

#include "shells/ply_failure.h"
#include "shells/point_laws.h"

namespace foisph::shells {

/// Layers of a batched section are at most this many (a section with more
/// takes the one-ply update).
inline constexpr int kMaxBatchedPlies = 64;

struct PlyBatch {
  static constexpr int N = kMaxBatchedPlies;
  bool usable = false;  ///< every ply Chang-Chang and at most N of them
  int n = 0;            ///< layers, bottom to top
  double z[N], w[N];    ///< position from the mid-surface and thickness weight, m
  double c[N], s[N];    ///< cos, sin of the ply angle
  double cc[N], ss[N], cs[N];
  double Q11[2][N], Q12[2][N], Q22[2][N], Q66[2][N];  ///< [0] intact, [1] matrix failed
  double kG23[N], kG13[N];                            ///< transverse shear stiffness times the correction factor
  double beta[N], inv_Xt[N], inv_Xc[N], inv_Yt[N], inv_Yc[N], inv_Sc[N], mc_linear[N];

  /// Appends a layer at z_k of weight w_k, angle (c_k, s_k), of ply law `law`.
  void add(double z_k, double w_k, double c_k, double s_k, const PlyLaw& law) {
    const int k = n++;
    z[k] = z_k;
    w[k] = w_k;
    c[k] = c_k;
    s[k] = s_k;
    cc[k] = c_k * c_k;
    ss[k] = s_k * s_k;
    cs[k] = c_k * s_k;
    const PlyStiffness* q[2] = {&law.intact, &law.matrix_failed};
    for (int f = 0; f < 2; ++f) {
      Q11[f][k] = q[f]->Q11;
      Q12[f][k] = q[f]->Q12;
      Q22[f][k] = q[f]->Q22;
      Q66[f][k] = q[f]->Q66;
    }
    // Both states keep the transverse shear moduli (ply_stiffness).
    kG23[k] = kShearCorrection * law.intact.G23;
    kG13[k] = kShearCorrection * law.intact.G13;
    beta[k] = law.ply.beta;
    inv_Xt[k] = law.inv_Xt;
    inv_Xc[k] = law.inv_Xc;
    inv_Yt[k] = law.inv_Yt;
    inv_Yc[k] = law.inv_Yc;
    inv_Sc[k] = law.inv_Sc;
    mc_linear[k] = law.mc_linear;
  }
  int size() const { return n; }

  /// Engineering strain increment of ply k in its frame (1 along the
  /// fibre; ShellModel::update_layer) from the mid-surface membrane strain
  /// em, curvature kc and transverse shear gs (gamma_xz, gamma_yz).
  /// (Five outputs, not an array: the vector pass keeps them in registers.)
  void ply_strain(int k, const double em[3], const double kc[3], const double gs[2], double& d0, double& d1, double& d2,
                  double& d3, double& d4) const {
    const double zk = z[k], ck = c[k], sk = s[k], cck = cc[k], ssk = ss[k], csk = cs[k];
    const double de0 = em[0] + zk * kc[0], de1 = em[1] + zk * kc[1], de2 = em[2] + zk * kc[2];
    const double de3 = gs[1], de4 = gs[0];
    d0 = cck * de0 + ssk * de1 + csk * de2;
    d1 = ssk * de0 + cck * de1 - csk * de2;
    d2 = -2 * csk * de0 + 2 * csk * de1 + (cck - ssk) * de2;
    d3 = -sk * de4 + ck * de3;
    d4 = ck * de4 + sk * de3;
  }
};

/// The vector pass's work space and results per ply: the state before
/// (copied out of the point states, whose 72-byte stride the vectoriser
/// cannot load in groups), the new stress in the ply frame and in the
/// element frame, the work density and whether the one-ply update must
/// redo the ply (ints, not bytes, to keep the loop in one lane width).
struct PlyBatchResult {
  double old[5][kMaxBatchedPlies];
  int flags[kMaxBatchedPlies];
  double s[5][kMaxBatchedPlies];   ///< new ply-frame stress (s11 s22 s12 s23 s13)
  double so[5][kMaxBatchedPlies];  ///< the same in the element frame (sxx syy sxy syz sxz)
  double work[kMaxBatchedPlies];
  int redo[kMaxBatchedPlies];

  /// Stores ply k's new stress into its point state (a ply not to redo).
  void store(int k, PointState& st) const {
    for (int c = 0; c < 5; ++c) st.s[c] = s[c][k];
  }
};

/// The vector pass at one in-plane point: membrane strain increment em,
/// curvature increment kc, transverse shear gs (gamma_xz, gamma_yz) as in
/// ShellModel::element_forces, on the plies' states pts (not changed).
inline void update_ply_batch(const PlyBatch& B, const PointState* pts, const double em[3], const double kc[3],
                             const double gs[2], PlyBatchResult& r) {
  const int n = B.size();
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < 5; ++c) r.old[c][k] = pts[k].s[c];
    r.flags[k] = pts[k].flags;
  }
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    const double c = B.c[k], s = B.s[k], cc = B.cc[k], ss = B.ss[k], cs = B.cs[k];
    double d0, d1, d2, d3, d4;
    B.ply_strain(k, em, kc, gs, d0, d1, d2, d3, d4);
    const int flags = r.flags[k];
    const bool mf = (flags & int{matrix_failed_bits}) != 0;
    const double Q11 = mf ? B.Q11[1][k] : B.Q11[0][k], Q12 = mf ? B.Q12[1][k] : B.Q12[0][k];
    const double Q22 = mf ? B.Q22[1][k] : B.Q22[0][k], Q66 = mf ? B.Q66[1][k] : B.Q66[0][k];
    // stress and work (update_ply_point)
    const double o0 = r.old[0][k], o1 = r.old[1][k], o2 = r.old[2][k], o3 = r.old[3][k], o4 = r.old[4][k];
    const double n0 = o0 + (Q11 * d0 + Q12 * d1), n1 = o1 + (Q12 * d0 + Q22 * d1), n2 = o2 + Q66 * d2;
    const double n3 = o3 + B.kG23[k] * d3, n4 = o4 + B.kG13[k] * d4;
    double w = 0.0;
    w += 0.5 * (o0 + n0) * d0;
    w += 0.5 * (o1 + n1) * d1;
    w += 0.5 * (o2 + n2) * d2;
    w += 0.5 * (o3 + n3) * d3;
    w += 0.5 * (o4 + n4) * d4;
    // Chang-Chang indices (chang_chang_modes), both signs computed, one kept
    const double t12 = n2 * B.inv_Sc[k];
    const double ft = n0 * B.inv_Xt[k], fc = n0 * B.inv_Xc[k];
    const double mt = n1 * B.inv_Yt[k], mc = 0.5 * n1 * B.inv_Sc[k];
    const double e_ft = ft * ft + B.beta[k] * t12 * t12, e_fc = fc * fc;
    const double e_mt = mt * mt + t12 * t12, e_mc = mc * mc + B.mc_linear[k] * n1 + t12 * t12;
    const double e_f = n0 >= 0.0 ? e_ft : e_fc, e_m = n1 >= 0.0 ? e_mt : e_mc;
    constexpr int kFT = fibre_tension, kFC = fibre_compression, kMT = matrix_tension, kMC = matrix_compression;
    const int fibre = e_f >= 1.0 ? (n0 >= 0.0 ? kFT : kFC) : 0;
    const int matrix = e_m >= 1.0 ? (n1 >= 0.0 ? kMT : kMC) : 0;
    r.redo[k] = ((flags & int{fibre_failed_bits}) | ((fibre | matrix) & ~flags)) != 0 ? 1 : 0;
    r.work[k] = w;
    r.s[0][k] = n0;
    r.s[1][k] = n1;
    r.s[2][k] = n2;
    r.s[3][k] = n3;
    r.s[4][k] = n4;
    // back to the element frame (update_layer)
    r.so[0][k] = cc * n0 + ss * n1 - 2 * cs * n2;
    r.so[1][k] = ss * n0 + cc * n1 + 2 * cs * n2;
    r.so[2][k] = cs * n0 - cs * n1 + (cc - ss) * n2;
    r.so[3][k] = s * n4 + c * n3;
    r.so[4][k] = c * n4 - s * n3;
  }
}

}  // namespace foisph::shells
