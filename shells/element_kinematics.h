#pragma once
// The four-node shell element's kinematics, written once for one element
// (T = double) and for four elements at a time, one per lane (T = Lanes4):
// the co-rotational frame, the local coordinates, per in-plane point the
// membrane/bending derivatives Bx, By, the transverse-shear operator Bs and
// the weight W, and the nodal forces of a point's resultants. The element
// loop runs a section's elements four per instruction and its remainder
// (and the element queries) one at a time through the same arithmetic, so
// an element's result does not depend on which way it was computed.
// Internal to shells/shell_model.cpp.
#include <cmath>

namespace foisph::shells::kinematics {

/// Four doubles as one value (GCC/Clang vector extension): arithmetic acts
/// lane by lane and compiles to 256-bit instructions.
using Lanes4 = double __attribute__((vector_size(4 * sizeof(double))));

template <class T>
inline constexpr int kLanes = 1;
template <>
inline constexpr int kLanes<Lanes4> = 4;

inline double lane(double x, int) { return x; }
inline double lane(const Lanes4& x, int l) { return x[l]; }
inline void set_lane(double& x, int, double v) { x = v; }
inline void set_lane(Lanes4& x, int l, double v) { x[l] = v; }
inline double sqrt_of(double x) { return std::sqrt(x); }
/// One vsqrtpd where the file is built without errno for maths.
inline Lanes4 sqrt_of(Lanes4 x) {
  for (int l = 0; l < 4; ++l) x[l] = std::sqrt(x[l]);
  return x;
}

template <class T>
struct Vec3 {
  T x, y, z;
};
template <class T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
/// s a, for s a double or a T.
template <class S, class T>
Vec3<T> operator*(const S& s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
Vec3<T> divide(const Vec3<T>& a, const T& s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline constexpr double kXi[4] = {-1.0, 1.0, 1.0, -1.0};
inline constexpr double kEta[4] = {-1.0, -1.0, 1.0, 1.0};
inline constexpr double kHg[4] = {1.0, -1.0, 1.0, -1.0};

/// Co-rotational element frame (Belytschko-Lin-Tsay 1984): e3 normal to the
/// diagonals, e1 along the mean of edges 1-2 and 4-3 projected on the plane.
template <class T>
struct Frame {
  Vec3<T> e1, e2, e3, centre;
  T area;
};

template <class T>
Frame<T> element_frame(const Vec3<T> X[4]) {
  Frame<T> fr;
  const Vec3<T> n = cross(X[2] - X[0], X[3] - X[1]);
  const T nn = sqrt_of(dot(n, n));
  fr.area = 0.5 * nn;
  fr.e3 = divide(n, nn);
  const Vec3<T> a = X[1] + X[2] - X[0] - X[3];
  const Vec3<T> a_in_plane = a - dot(a, fr.e3) * fr.e3;
  fr.e1 = divide(a_in_plane, sqrt_of(dot(a_in_plane, a_in_plane)));
  fr.e2 = cross(fr.e3, fr.e1);
  fr.centre = 0.25 * (X[0] + X[1] + X[2] + X[3]);
  return fr;
}

template <class T>
struct PointOps {
  T Bx[4], By[4];
  T Bs[2][4][3];  ///< gamma_xz (row 0), gamma_yz (row 1) from (w, theta_x, theta_y) of node I
  T W;
};
template <class T>
struct ElementOps {
  Frame<T> fr;
  T xl[4], yl[4];
  PointOps<T> gp[4];
};

/// kFull: 2x2 Gauss with MITC4 transverse shear (Dvorkin & Bathe 1984);
/// else one point with the Belytschko-Tsay shear at the centre.
template <bool kFull, class T>
void element_ops(const Vec3<T> X[4], ElementOps<T>& op) {
  op.fr = element_frame(X);
  for (int I = 0; I < 4; ++I) {
    const Vec3<T> d = X[I] - op.fr.centre;
    op.xl[I] = dot(d, op.fr.e1);
    op.yl[I] = dot(d, op.fr.e2);
  }
  const T* xl = op.xl;
  const T* yl = op.yl;
  constexpr int n_gp = kFull ? 4 : 1;
  const double g = 1.0 / std::sqrt(3.0);
  for (int q = 0; q < n_gp; ++q) {
    PointOps<T>& P = op.gp[q];
    const double r = kFull ? g * kXi[q] : 0.0, s = kFull ? g * kEta[q] : 0.0;
    double dNr[4], dNs[4], N[4];
    for (int I = 0; I < 4; ++I) {
      dNr[I] = 0.25 * kXi[I] * (1 + kEta[I] * s);
      dNs[I] = 0.25 * kEta[I] * (1 + kXi[I] * r);
      N[I] = 0.25 * (1 + kXi[I] * r) * (1 + kEta[I] * s);
    }
    T J[2][2] = {};
    for (int I = 0; I < 4; ++I) {
      J[0][0] += dNr[I] * xl[I];
      J[0][1] += dNr[I] * yl[I];
      J[1][0] += dNs[I] * xl[I];
      J[1][1] += dNs[I] * yl[I];
    }
    const T det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    const T iJ[2][2] = {{J[1][1] / det, -J[0][1] / det}, {-J[1][0] / det, J[0][0] / det}};
    P.W = (kFull ? 1.0 : 4.0) * det;
    for (int I = 0; I < 4; ++I) {
      P.Bx[I] = iJ[0][0] * dNr[I] + iJ[0][1] * dNs[I];
      P.By[I] = iJ[1][0] * dNr[I] + iJ[1][1] * dNs[I];
    }
    for (auto& row : P.Bs)
      for (auto& node : row) node[0] = node[1] = node[2] = T{};
    if constexpr (kFull) {
      // covariant shear at the edge midpoints A (s=-1, nodes 0-1), C (s=+1, 3-2),
      // D (r=-1, 0-3), B (r=+1, 1-2): g = (w_b - w_a)/2 + (psi_a + psi_b)/2 . (x_b - x_a)/2,
      // psi = (ty, -tx); interpolated linearly and mapped by J^-1.
      T Gr[4][3] = {}, Gs[4][3] = {};
      auto edge = [&](T G[4][3], int a, int b, double wgt) {
        const T dx = 0.5 * (xl[b] - xl[a]), dy = 0.5 * (yl[b] - yl[a]);
        G[a][0] += -0.5 * wgt;
        G[b][0] += 0.5 * wgt;
        for (int n : {a, b}) {
          G[n][2] += 0.5 * dx * wgt;   // ty * dx
          G[n][1] += -0.5 * dy * wgt;  // -tx * dy
        }
      };
      edge(Gr, 0, 1, 0.5 * (1 - s));
      edge(Gr, 3, 2, 0.5 * (1 + s));
      edge(Gs, 0, 3, 0.5 * (1 - r));
      edge(Gs, 1, 2, 0.5 * (1 + r));
      for (int I = 0; I < 4; ++I)
        for (int k = 0; k < 3; ++k) {
          P.Bs[0][I][k] = iJ[0][0] * Gr[I][k] + iJ[0][1] * Gs[I][k];
          P.Bs[1][I][k] = iJ[1][0] * Gr[I][k] + iJ[1][1] * Gs[I][k];
        }
    } else {
      for (int I = 0; I < 4; ++I) {
        P.Bs[0][I][0] = P.Bx[I];
        P.Bs[0][I][2] = T{} + N[I];
        P.Bs[1][I][0] = P.By[I];
        P.Bs[1][I][1] = -(T{} + N[I]);
      }
    }
  }
}

/// Nodal forces and moments (local frame) of one in-plane point's resultants.
template <class T>
void add_point_forces(const PointOps<T>& P, const T Nr[3], const T Mr[3], const T Q[2], T fl[4][3], T ml[4][2]) {
  const T W = P.W;
  for (int I = 0; I < 4; ++I) {
    fl[I][0] += W * (Nr[0] * P.Bx[I] + Nr[2] * P.By[I]);
    fl[I][1] += W * (Nr[1] * P.By[I] + Nr[2] * P.Bx[I]);
    fl[I][2] += W * (Q[0] * P.Bs[0][I][0] + Q[1] * P.Bs[1][I][0]);
    ml[I][0] += W * (-Mr[1] * P.By[I] - Mr[2] * P.Bx[I] + Q[0] * P.Bs[0][I][1] + Q[1] * P.Bs[1][I][1]);
    ml[I][1] += W * (Mr[0] * P.Bx[I] + Mr[2] * P.By[I] + Q[0] * P.Bs[0][I][2] + Q[1] * P.Bs[1][I][2]);
  }
}

}  // namespace foisph::shells::kinematics
