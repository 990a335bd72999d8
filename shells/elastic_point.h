#pragma once
// The elastic fast path of a laminate's in-plane point. While no ply at the
// point has failed and none can fail in the strain it has taken since its
// plies' stresses were last stored, every ply is linear elastic, so the
// through-thickness sum is the section's stiffness: the resultants change by
// (N, M) += [A B; B D] (membrane strain, curvature) and Q += H (transverse
// shear), and the plies' stresses are their stored values plus the stiffness
// times that accumulated strain (Jones, Mechanics of Composite Materials,
// 2nd ed., §4.2). One step of the point then costs a 6x6 and a 2x2 product
// instead of the update of every ply.
//
// "Cannot fail" is a bound, not an estimate. Each ply's ply-frame stress
// (s11, s22, s12) is kept inside the box
//   -s Xc <= s11 <= s Xt,  -s Yc <= s22 <= s Yt,  |s12| <= s Sc,   s = 0.6,
// in which every Chang-Chang index stays below 1 (docs/physics.md §5):
// matrix compression at most s + s^2 = 0.96 (its quadratic in s22 is
// convex, 0 at s22 = 0 and 1 at -Yc), matrix tension 2 s^2, fibre
// compression s^2, fibre tension s^2 (1 + beta), which a section admits only
// while it is at most s + s^2 (beta <= 1 / s). With m_kc
// the distance of ply k's component c from its box at the last store and
// T_kcj its change per unit accumulated strain P_j, the stress stays in the
// box while sum_j lambda_j |P_j| <= 1, lambda_j = max_kc |T_kcj| / m_kc.
// A point that leaves the bound has its plies' stresses stored (the
// accumulated strain applied, failure-free by the bound) and takes the ply
// update for the step; a point with a failed ply always does.
#include <algorithm>
#include <cmath>
#include <vector>

#include "shells/ply_batch.h"

namespace foisph::shells {

/// Fraction of each strength the bound lets a ply reach (see above). Any s
/// with s + s^2 < 1 (s < 0.618) is a valid bound; 0.6 keeps the largest
/// index 0.04 below failure. The fraction decides only how many points take
/// the fast path (a smaller box sends more to the ply update), not results.
inline constexpr double kElasticBoxFraction = 0.6;

/// State of one in-plane point on the fast path.
struct ElasticPoint {
  double R[8] = {};       ///< resultants now: N xx yy xy, M xx yy xy, Q xz yz
  double P[8] = {};       ///< strain since the plies were stored: membrane, curvature, gamma xz, yz
  double lambda[6] = {};  ///< bound weights of P[0..5] (transverse shear cannot fail a ply)
  bool live = false;      ///< the next step may take the fast path
};

/// What the fast path needs of a section, built once from its plies.
struct ElasticSection {
  bool usable = false;
  double K[6][6] = {};         ///< (N, M) per unit (membrane strain, curvature): A B; B D
  double H[2][2] = {};         ///< (Q xz, Q yz) per unit (gamma xz, gamma yz)
  std::vector<double> T;       ///< |T_kcj|, index (k * 3 + c) * 6 + j
  std::vector<double> lo, hi;  ///< the box per ply and component, index k * 3 + c
};

/// Ply-frame stress increment (s11 s22 s12 s23 s13) of intact ply k for the
/// strain P: the arithmetic of update_ply_batch without the old stress.
inline void intact_ply_increment(const PlyBatch& B, int k, const double P[8], double ds[5]) {
  double d[5];
  B.ply_strain(k, P, P + 3, P + 6, d[0], d[1], d[2], d[3], d[4]);
  ds[0] = B.Q11[0][k] * d[0] + B.Q12[0][k] * d[1];
  ds[1] = B.Q12[0][k] * d[0] + B.Q22[0][k] * d[1];
  ds[2] = B.Q66[0][k] * d[2];
  ds[3] = B.kG23[k] * d[3];
  ds[4] = B.kG13[k] * d[4];
}

/// The section's stiffness and bound data, from its intact plies; usable
/// only for a batched (Chang-Chang) section whose plies all admit the bound.
inline ElasticSection make_elastic_section(const PlyBatch& B) {
  ElasticSection S;
  constexpr double f = kElasticBoxFraction;
  S.usable = B.usable;
  const int n = B.size();
  for (int k = 0; k < n; ++k) S.usable = S.usable && f * f * (1.0 + B.beta[k]) <= f + f * f;
  if (!S.usable) return S;
  S.T.assign(static_cast<std::size_t>(n) * 18, 0.0);
  S.lo.resize(static_cast<std::size_t>(n) * 3);
  S.hi.resize(static_cast<std::size_t>(n) * 3);
  for (int k = 0; k < n; ++k) {
    S.hi[k * 3 + 0] = f / B.inv_Xt[k];
    S.lo[k * 3 + 0] = -f / B.inv_Xc[k];
    S.hi[k * 3 + 1] = f / B.inv_Yt[k];
    S.lo[k * 3 + 1] = -f / B.inv_Yc[k];
    S.hi[k * 3 + 2] = f / B.inv_Sc[k];
    S.lo[k * 3 + 2] = -f / B.inv_Sc[k];
  }
  for (int j = 0; j < 8; ++j) {
    double P[8] = {};
    P[j] = 1.0;
    double R[8] = {};
    for (int k = 0; k < n; ++k) {
      double ds[5];
      intact_ply_increment(B, k, P, ds);
      const double c = B.c[k], s = B.s[k], cc = B.cc[k], ss = B.ss[k], cs = B.cs[k];
      const double so[5] = {cc * ds[0] + ss * ds[1] - 2 * cs * ds[2], ss * ds[0] + cc * ds[1] + 2 * cs * ds[2],
                            cs * ds[0] - cs * ds[1] + (cc - ss) * ds[2], s * ds[4] + c * ds[3], c * ds[4] - s * ds[3]};
      for (int i = 0; i < 3; ++i) {
        R[i] += B.w[k] * so[i];
        R[3 + i] += B.w[k] * B.z[k] * so[i];
      }
      R[6] += B.w[k] * so[4];  // Q xz from s xz
      R[7] += B.w[k] * so[3];  // Q yz from s yz
      if (j < 6)
        for (int c3 = 0; c3 < 3; ++c3) S.T[(k * 3 + c3) * 6 + j] = std::abs(ds[c3]);
    }
    if (j < 6)
      for (int i = 0; i < 6; ++i) S.K[i][j] = R[i];
    else
      for (int i = 0; i < 2; ++i) S.H[i][j - 6] = R[6 + i];
  }
  return S;
}

/// One step of a live point: with X this step's strain (em, kc, gs as in
/// the element loop), true and the new resultants and the mid-step work
/// density (J/m^2, the plies' sum) when the bound holds; false, leaving p
/// as it was, when it does not.
inline bool elastic_step(const ElasticSection& S, ElasticPoint& p, const double em[3], const double kc[3],
                         const double gs[2], double Nr[3], double Mr[3], double Q[2], double& work) {
  const double X[8] = {em[0], em[1], em[2], kc[0], kc[1], kc[2], gs[0], gs[1]};
  double P[8], bound = 0.0;
  for (int j = 0; j < 8; ++j) P[j] = p.P[j] + X[j];
  for (int j = 0; j < 6; ++j) bound += p.lambda[j] * std::abs(P[j]);
  if (!(bound <= 1.0)) return false;
  double R[8];
  for (int i = 0; i < 6; ++i) {
    double r = p.R[i];
    for (int j = 0; j < 6; ++j) r += S.K[i][j] * X[j];
    R[i] = r;
  }
  R[6] = p.R[6] + S.H[0][0] * X[6] + S.H[0][1] * X[7];
  R[7] = p.R[7] + S.H[1][0] * X[6] + S.H[1][1] * X[7];
  double w = 0.0;
  for (int i = 0; i < 8; ++i) w += 0.5 * (p.R[i] + R[i]) * X[i];
  work = w;
  for (int i = 0; i < 3; ++i) {
    Nr[i] = R[i];
    Mr[i] = R[3 + i];
  }
  Q[0] = R[6];
  Q[1] = R[7];
  std::copy(R, R + 8, p.R);
  std::copy(P, P + 8, p.P);
  return true;
}

/// Stores the accumulated strain into the plies' stresses (n plies of the
/// point, pts) and takes the point off the fast path.
inline void elastic_store(const PlyBatch& B, ElasticPoint& p, PointState* pts) {
  if (!p.live) return;
  for (int k = 0; k < B.size(); ++k) {
    double ds[5];
    intact_ply_increment(B, k, p.P, ds);
    for (int c = 0; c < 5; ++c) pts[k].s[c] += ds[c];
  }
  p = ElasticPoint{};
}

/// After the ply update of a step: the point goes on the fast path when
/// every ply is intact and inside its box, with its resultants (Nr, Mr, Q).
inline void elastic_restart(const ElasticSection& S, const PointState* pts, int n, const double Nr[3],
                            const double Mr[3], const double Q[2], ElasticPoint& p) {
  p = ElasticPoint{};
  if (!S.usable) return;
  for (int k = 0; k < n; ++k)
    if (pts[k].flags) return;
  for (int k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c) {
      const double s = pts[k].s[c];
      const double m = std::min(S.hi[k * 3 + c] - s, s - S.lo[k * 3 + c]);
      if (!(m > 0.0)) {
        p = ElasticPoint{};
        return;
      }
      const double inv = 1.0 / m;
      const double* T = &S.T[(k * 3 + c) * 6];
      for (int j = 0; j < 6; ++j) p.lambda[j] = std::max(p.lambda[j], T[j] * inv);
    }
  for (int i = 0; i < 3; ++i) {
    p.R[i] = Nr[i];
    p.R[3 + i] = Mr[i];
  }
  p.R[6] = Q[0];
  p.R[7] = Q[1];
  p.live = true;
}

}  // namespace foisph::shells
