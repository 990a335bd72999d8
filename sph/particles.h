#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace foisph::sph {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// A symmetric 3x3 matrix by its six distinct components (xx, yy, zz, xy,
/// xz, yz): 48 bytes per particle where a Matrix3d takes 72. It converts to
/// and from a Matrix3d exactly for a symmetric matrix (the lower triangle
/// mirrors the upper; a non-symmetric matrix keeps its upper triangle).
struct SymMat3 {
  std::array<double, 6> c{};

  static SymMat3 Zero() { return {}; }
  template <class Derived>
  SymMat3& operator=(const Eigen::MatrixBase<Derived>& m) {
    const Mat3 a = m;
    c = {a(0, 0), a(1, 1), a(2, 2), a(0, 1), a(0, 2), a(1, 2)};
    return *this;
  }
  Mat3 matrix() const {
    Mat3 a;
    a << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
    return a;
  }
  operator Mat3() const { return matrix(); }       // NOLINT: reads like the Mat3 it replaces
  double norm() const { return matrix().norm(); }  ///< Frobenius, as Mat3::norm
};
inline Mat3 operator-(const SymMat3& a, const SymMat3& b) { return a.matrix() - b.matrix(); }
inline bool operator==(const SymMat3& a, const Mat3& b) { return a.matrix() == b; }

/// Structure-of-arrays particle set (architecture.md "Data"). The first
/// block is what pair loops read, the second what they write, the third
/// only the integrator and output touch. Optional fields stay empty unless
/// a material in the scene needs them (no viscosity -> no stress array,
/// no tabulated EOS -> no history array).
struct ParticleSet {
  // read by pair loops
  std::vector<Vec3> x, v;
  std::vector<double> m, rho, h, p, c;
  std::vector<std::uint16_t> material;
  std::vector<SymMat3> S;  ///< deviatoric (viscous) stress, Pa; only with a viscous material

  // written by pair loops
  std::vector<Vec3> a;           ///< acceleration from SPH forces, m/s^2
  std::vector<double> drho, de;  ///< density and specific-energy rates

  // integrator, contact and output
  std::vector<Vec3> f_ext;          ///< external (contact) force, N
  std::vector<double> e;            ///< specific internal energy, J/kg
  std::vector<double> h0;           ///< initial smoothing length (bounds for h)
  std::vector<double> eps_min;      ///< tabulated-EOS peak volumetric strain; only with a tabulated EOS
  std::vector<std::uint32_t> id;    ///< original particle id (stable across reordering)
  std::vector<std::uint16_t> body;  ///< body index
  std::vector<Vec3> v_old;          ///< integrator: state at the start of the step
  std::vector<double> rho_old, e_old;

  std::size_t size() const { return x.size(); }

  /// Allocates n particles; the optional arrays only when asked for.
  void resize(std::size_t n, bool with_stress, bool with_eos_history);

  bool has_stress() const { return !S.empty(); }
  bool has_eos_history() const { return !eps_min.empty(); }

  /// Reorders every array: new slot k holds old particle order[k].
  void permute(const std::vector<std::uint32_t>& order);

  /// Keeps only particles with keep[i] != 0 (order preserved).
  void compact(const std::vector<char>& keep);

  /// Calls f on every array, so reorder/compact/append/IO cannot forget one.
  template <class F>
  void for_each_array(F&& f) {
    f(x);
    f(v);
    f(m);
    f(rho);
    f(h);
    f(p);
    f(c);
    f(material);
    f(S);
    f(a);
    f(drho);
    f(de);
    f(f_ext);
    f(e);
    f(h0);
    f(eps_min);
    f(id);
    f(body);
    f(v_old);
    f(rho_old);
    f(e_old);
  }
};

}  // namespace foisph::sph
