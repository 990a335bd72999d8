// The vector pass over a section's plies (shells/ply_batch.h) against the
// one-ply update it stands in for: the strain increment taken to each
// ply's frame (engineering shear, fibre at theta from e1), update_ply_point
// (docs/physics.md §5: stress increment, work, Chang-Chang Eq. 24-27) and
// the stress taken back to the element frame. Plies at 0, 30, 45, 90 and
// -60 degrees, intact, matrix-failed and fibre-failed, with increments
// that keep some intact and take others well past a strength. Every ply
// the pass does not flag for the one-ply redo must have the one-ply
// update's stress and work, and it must flag exactly the plies that fail
// in the step or had failed in their fibres. The two compute the same
// expressions; the compiler may fuse multiply-adds differently in the
// vector loop, so the tolerance is 1e-12 of the values' scale.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "shells/ply_batch.h"

using namespace foisph::shells;

namespace {

struct OnePly {
  PointState state;
  double work = 0.0;
  double so[5] = {};
};

/// The one-ply update of ShellModel::update_layer for a laminate.
OnePly one_ply(const PlyLaw& law, double c, double s, PointState st, const double de[5]) {
  const double cc = c * c, ss = s * s, cs = c * s;
  const double dp[5] = {cc * de[0] + ss * de[1] + cs * de[2], ss * de[0] + cc * de[1] - cs * de[2],
                        -2 * cs * de[0] + 2 * cs * de[1] + (cc - ss) * de[2], -s * de[4] + c * de[3],
                        c * de[4] + s * de[3]};
  OnePly r;
  r.work = update_ply_point(law, st, dp);
  const double* p = st.s;
  r.so[0] = cc * p[0] + ss * p[1] - 2 * cs * p[2];
  r.so[1] = ss * p[0] + cc * p[1] + 2 * cs * p[2];
  r.so[2] = cs * p[0] - cs * p[1] + (cc - ss) * p[2];
  r.so[3] = s * p[4] + c * p[3];
  r.so[4] = c * p[4] - s * p[3];
  r.state = st;
  return r;
}

}  // namespace

TEST(PlyBatch, MatchesTheOnePlyUpdate) {
  const PlyLaw law(c3_graphite_epoxy());
  const double angles[] = {0.0, 30.0, 45.0, 90.0, -60.0};
  const std::uint8_t start_flags[] = {0, matrix_tension, fibre_compression | matrix_tension};
  // Strain increments of the mid-surface: small (every intact ply stays
  // intact), and one that takes the fibre and matrix indices of some plies
  // far past 1 (a strain of 1% against failure strains of ~0.5-1.5%).
  const double em_small[3] = {2e-5, -1e-5, 3e-5}, kc_small[3] = {1e-3, 2e-3, -1e-3}, gs_small[2] = {1e-5, -2e-5};
  const double em_large[3] = {1e-2, -8e-3, 6e-3}, kc_large[3] = {0.5, -0.3, 0.2}, gs_large[2] = {2e-3, 1e-3};
  int n_kept = 0, n_redone = 0;
  for (int large = 0; large < 2; ++large) {
    const double* em = large ? em_large : em_small;
    const double* kc = large ? kc_large : kc_small;
    const double* gs = large ? gs_large : gs_small;
    PlyBatch batch;
    PointState pts[kMaxBatchedPlies];
    int k = 0;
    for (double a : angles)
      for (std::uint8_t f : start_flags) {
        const double th = a * std::numbers::pi / 180.0;
        batch.add(-4e-3 + 0.5e-3 * k, 0.5e-3, std::cos(th), std::sin(th), law);
        // a stressed ply, in its frame: fibre 300 MPa, transverse -20 MPa, shear 15 MPa
        pts[k] = PointState{};
        if (!(f & fibre_failed_bits)) {
          pts[k].s[0] = 300e6;
          pts[k].s[1] = (f & matrix_failed_bits) ? 0.0 : -20e6;
          pts[k].s[2] = (f & matrix_failed_bits) ? 0.0 : 15e6;
          pts[k].s[3] = 2e6;
          pts[k].s[4] = -1e6;
        }
        pts[k].flags = f;
        ++k;
      }
    PlyBatchResult r;
    update_ply_batch(batch, pts, em, kc, gs, r);
    for (int j = 0; j < batch.size(); ++j) {
      const double z = batch.z[j];
      const double de[5] = {em[0] + z * kc[0], em[1] + z * kc[1], em[2] + z * kc[2], gs[1], gs[0]};
      const OnePly ref = one_ply(law, batch.c[j], batch.s[j], pts[j], de);
      const bool must_redo = (pts[j].flags & fibre_failed_bits) || ref.state.flags != pts[j].flags;
      EXPECT_EQ(r.redo[j] != 0, must_redo) << "ply " << j << " flags " << int(pts[j].flags);
      if (r.redo[j]) {
        ++n_redone;
        continue;
      }
      ++n_kept;
      for (int c = 0; c < 5; ++c) {
        EXPECT_NEAR(r.s[c][j], ref.state.s[c], 1e-12 * 1e9) << "ply " << j << " component " << c;
        EXPECT_NEAR(r.so[c][j], ref.so[c], 1e-12 * 1e9) << "ply " << j << " component " << c;
      }
      EXPECT_NEAR(r.work[j], ref.work, 1e-12 * std::max(1.0, std::abs(ref.work))) << "ply " << j;
    }
  }
  // Both branches were taken: plies kept from the vector pass and plies redone.
  EXPECT_GT(n_kept, 10);
  EXPECT_GT(n_redone, 10);
}
