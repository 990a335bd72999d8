// Chang-Chang (docs/physics.md §5, Eq. 24-27 with the linear matrix-compression
// middle term) and Tsai-Wu (Eq. 28) at the four uniaxial failure boundaries:
// 0.1% below each strength the ply is intact, 0.1% above the named mode is
// flagged and the stiffness drops as §5 prescribes. Exact arithmetic, so
// the tolerance is the 0.1% margin itself.
#include <gtest/gtest.h>

#include "shells/point_laws.h"

using namespace foisph::shells;

namespace {
OrthotropicPly ply(PlyCriterion c) {
  OrthotropicPly p = c3_graphite_epoxy();
  p.criterion = c;
  return p;
}

struct Boundary {
  const char* name;
  int component;    // 0: s11, 1: s22
  double strength;  // signed
  std::uint8_t mode;
};

std::vector<Boundary> boundaries(const OrthotropicPly& p) {
  return {{"fibre tension", 0, p.Xt, fibre_tension},
          {"fibre compression", 0, -p.Xc, fibre_compression},
          {"matrix tension", 1, p.Yt, matrix_tension},
          {"matrix compression", 1, -p.Yc, matrix_compression}};
}

PlyStress uniaxial(int comp, double s) {
  PlyStress ps;
  (comp == 0 ? ps.s11 : ps.s22) = s;
  return ps;
}

void check_criterion(PlyCriterion c) {
  const OrthotropicPly p = ply(c);
  for (const Boundary& b : boundaries(p)) {
    EXPECT_EQ(ply_failure_modes(p, uniaxial(b.component, 0.999 * b.strength)), 0) << b.name;
    EXPECT_EQ(ply_failure_modes(p, uniaxial(b.component, 1.001 * b.strength)), b.mode) << b.name;
  }
}

// Drive a ply point in its material frame by uniaxial strain up to
// `factor` x the failure strain of the boundary and return its state.
PointState strain_point(const OrthotropicPly& p, const Boundary& b, double factor) {
  PointState st;
  const PlyStiffness q = ply_stiffness(p, 0);
  // strain that gives s = strength in the loaded component with the other
  // in-plane stress zero: invert the 2x2 reduced stiffness
  const double det = q.Q11 * q.Q22 - q.Q12 * q.Q12;
  double e[2];
  if (b.component == 0) {
    e[0] = b.strength * q.Q22 / det;
    e[1] = -b.strength * q.Q12 / det;
  } else {
    e[0] = -b.strength * q.Q12 / det;
    e[1] = b.strength * q.Q11 / det;
  }
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    const double de[5] = {factor * e[0] / n, factor * e[1] / n, 0, 0, 0};
    update_ply_point(p, st, de);
  }
  return st;
}

void check_point_update(PlyCriterion c) {
  const OrthotropicPly p = ply(c);
  for (const Boundary& b : boundaries(p)) {
    const PointState below = strain_point(p, b, 0.999);
    EXPECT_EQ(below.flags, 0) << b.name;
    EXPECT_NEAR(below.s[b.component], 0.999 * b.strength, 1e-9 * std::abs(b.strength)) << b.name;
    const PointState above = strain_point(p, b, 1.001);
    EXPECT_EQ(above.flags, b.mode) << b.name;
    const PlyStiffness q = ply_stiffness(p, above.flags);
    if (b.mode & fibre_failed_bits) {
      // fibre failure: E1, E2, G12, nu -> 0, and the ply carries nothing
      EXPECT_EQ(q.Q11, 0.0);
      EXPECT_EQ(q.Q22, 0.0);
      EXPECT_EQ(q.Q12, 0.0);
      EXPECT_EQ(q.Q66, 0.0);
      for (double s : above.s) EXPECT_EQ(s, 0.0) << b.name;
    } else {
      // matrix failure: E2, G12, nu21 -> 0, E1 kept
      EXPECT_EQ(q.Q11, p.E1);
      EXPECT_EQ(q.Q22, 0.0);
      EXPECT_EQ(q.Q12, 0.0);
      EXPECT_EQ(q.Q66, 0.0);
      EXPECT_EQ(above.s[1], 0.0);
      EXPECT_EQ(above.s[2], 0.0);
    }
    // irreversible: unloading to zero strain keeps the flag
    PointState st = above;
    const double de[5] = {-1e-3, -1e-3, 0, 0, 0};
    update_ply_point(p, st, de);
    EXPECT_EQ(st.flags & b.mode, b.mode) << b.name;
  }
}
}  // namespace

TEST(ChangChang, FourBoundaries) { check_criterion(PlyCriterion::chang_chang); }
TEST(TsaiWu, FourBoundaries) { check_criterion(PlyCriterion::tsai_wu); }
TEST(ChangChang, PointUpdateFlagsModeAndDropsStiffness) { check_point_update(PlyCriterion::chang_chang); }
TEST(TsaiWu, PointUpdateFlagsModeAndDropsStiffness) { check_point_update(PlyCriterion::tsai_wu); }

// Eq. 27 with the linear middle term: at s22 = -Yc/2 (Yc = 200, Sc = 100 MPa)
// e^2 = 0.25 + (1 - 1)(-0.5) = 0.25, and pure shear fails at Sc in the
// matrix mode (Eq. 24/27 share the (s12/Sc)^2 term).
TEST(ChangChang, LinearCompressionTermAndShear) {
  const OrthotropicPly p = ply(PlyCriterion::chang_chang);
  PlyStress s;
  s.s22 = -0.5 * p.Yc;
  s.s12 = 0.999 * std::sqrt(0.75) * p.Sc;
  EXPECT_EQ(chang_chang_modes(p, s), 0);
  s.s12 = 1.001 * std::sqrt(0.75) * p.Sc;
  EXPECT_EQ(chang_chang_modes(p, s), matrix_compression);
  PlyStress t;
  t.s12 = 1.001 * p.Sc;
  EXPECT_EQ(chang_chang_modes(p, t), matrix_tension);
  // Tsai-Wu index of a hand-computed biaxial state
  PlyStress b;
  b.s11 = 500e6;
  b.s22 = 20e6;
  const double F1 = 1 / 1500e6 - 1 / 1250e6, F11 = 1 / (1500e6 * 1250e6), F2 = 1 / 50e6 - 1 / 200e6,
               F22 = 1 / (50e6 * 200e6);
  const double hand = F1 * 500e6 + F2 * 20e6 + F11 * 500e6 * 500e6 + F22 * 400e12 - std::sqrt(F11 * F22) * 500e6 * 20e6;
  EXPECT_NEAR(tsai_wu_index(p, b), hand, 1e-12);
}
