#pragma once
// Stress update of one through-thickness integration point: orthotropic
// plies with failure, and plane-stress J2 plasticity (linear hardening,
// Johnson-Cook) by the Simo-Taylor plane-stress return map.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "shells/materials.h"
#include "shells/ply_failure.h"

namespace foisph::shells {

/// Transverse shear correction factor of a first-order shear shell.
inline constexpr double kShearCorrection = 5.0 / 6.0;

/// State of one integration point. `s` holds, for a ply, its material-frame
/// stress (s11, s22, s12, s23, s13); for an isotropic point the
/// element-frame stress (sxx, syy, sxy, syz, sxz). Shear strains are engineering.
struct PointState {
  double s[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  double eps_p = 0.0;   ///< effective plastic strain
  double damage = 0.0;  ///< Johnson-Cook D, or eps_p / eps_fail for linear hardening
  double T = 0.0;       ///< temperature, K (Johnson-Cook only)
  std::uint8_t flags = 0;
};

/// Ply update in the ply frame: s += Q(flags) de, then failure check; newly
/// failed modes release their stress. Returns the mid-step work density
/// 0.5 (s_old + s_new) . de (J/m^3).
inline double update_ply_point(const PlyLaw& law, PointState& st, const double de[5]) {
  if (st.flags & fibre_failed_bits) return 0.0;
  const PlyStiffness& q = law.stiffness(st.flags);
  // The update runs on locals and stores the state once: the work sum read
  // back the stress just stored, one component at a time, as one vector,
  // which the processor cannot forward from the stores (a stall of the
  // length of the rest of the update).
  const double o0 = st.s[0], o1 = st.s[1], o2 = st.s[2], o3 = st.s[3], o4 = st.s[4];
  PlyStress ps{o0 + (q.Q11 * de[0] + q.Q12 * de[1]), o1 + (q.Q12 * de[0] + q.Q22 * de[1]), o2 + q.Q66 * de[2],
               o3 + kShearCorrection * q.G23 * de[3], o4 + kShearCorrection * q.G13 * de[4]};
  double w = 0.0;
  w += 0.5 * (o0 + ps.s11) * de[0];
  w += 0.5 * (o1 + ps.s22) * de[1];
  w += 0.5 * (o2 + ps.s12) * de[2];
  w += 0.5 * (o3 + ps.s23) * de[3];
  w += 0.5 * (o4 + ps.s13) * de[4];
  const std::uint8_t modes = ply_failure_modes(law, ps) & static_cast<std::uint8_t>(~st.flags);
  if (modes) {
    st.flags |= modes;
    release_failed_stress(modes, ps);
    if (st.flags & fibre_failed_bits) ps = PlyStress{};
  }
  st.s[0] = ps.s11;
  st.s[1] = ps.s22;
  st.s[2] = ps.s12;
  st.s[3] = ps.s23;
  st.s[4] = ps.s13;
  return w;
}

/// Von Mises stress of a plane stress state (sxx, syy, sxy).
inline double von_mises_plane(double sxx, double syy, double sxy) {
  return std::sqrt(std::max(0.0, sxx * sxx - sxx * syy + syy * syy + 3.0 * sxy * sxy));
}

/// Equivalent (incompressible) strain rate of an in-plane strain increment.
inline double equivalent_strain_rate(const double de[5], double dt) {
  if (dt <= 0.0) return 0.0;
  const double e = (2.0 / std::sqrt(3.0)) *
                   std::sqrt(std::max(0.0, de[0] * de[0] + de[1] * de[1] + de[0] * de[1] + 0.25 * de[2] * de[2]));
  return e / dt;
}

/// Yield stress of the linear-hardening law at plastic strain eps_p.
struct LinearHardeningYield {
  double sigma0, H;
  double operator()(double eps_p) const { return sigma0 + H * eps_p; }
};

/// Johnson-Cook yield at a fixed strain rate and temperature (Eq. 64).
struct JohnsonCookYield {
  const JohnsonCook* jc;
  double rate_factor, thermal_factor;
  double operator()(double eps_p) const {
    return (jc->A + jc->B * std::pow(std::max(eps_p, 0.0), jc->n)) * rate_factor * thermal_factor;
  }
};

/// Plane-stress J2 return map (Simo & Taylor 1986; Simo & Hughes 1998,
/// §3.4). With a1 = (sxx+syy)/sqrt2, a2 = (syy-sxx)/sqrt2, a3 = sxy the
/// return is diagonal: a1 = a1t/(1 + E dg/(3(1-nu))), a2,3 = a2t,3t/(1 + 2G dg),
/// and dg solves vm(dg) = sigma_y(eps_p + 2/3 dg vm(dg)) (bracketed secant).
/// Updates s[0..2] and returns the plastic strain increment.
template <class Yield>
double plane_stress_return(double E, double nu, const Yield& yield, double eps_p, double s[3]) {
  const double G = E / (2.0 * (1.0 + nu));
  const double sy0 = yield(eps_p);
  const double vm_t = von_mises_plane(s[0], s[1], s[2]);
  if (vm_t <= sy0) return 0.0;
  const double r2 = std::sqrt(2.0);
  const double a1 = (s[0] + s[1]) / r2, a2 = (s[1] - s[0]) / r2, a3 = s[2];
  auto vm_of = [&](double dg) {
    const double f1 = 1.0 + E * dg / (3.0 * (1.0 - nu)), f2 = 1.0 + 2.0 * G * dg;
    return std::sqrt(0.5 * a1 * a1 / (f1 * f1) + 1.5 * a2 * a2 / (f2 * f2) + 3.0 * a3 * a3 / (f2 * f2));
  };
  auto g = [&](double dg) {
    const double vm = vm_of(dg);
    return vm - yield(eps_p + 2.0 / 3.0 * dg * vm);
  };
  double lo = 0.0, glo = vm_t - sy0;
  double hi = 3.0 * (vm_t - sy0) / (2.0 * sy0 * std::min(E, 3.0 * G));
  double ghi = g(hi);
  for (int i = 0; i < 200 && ghi > 0.0; ++i) {
    lo = hi;
    glo = ghi;
    hi *= 2.0;
    ghi = g(hi);
  }
  // Illinois regula falsi: superlinear and never leaves the bracket.
  double dg = hi;
  int side = 0;
  for (int it = 0; it < 100; ++it) {
    dg = (lo * ghi - hi * glo) / (ghi - glo);
    const double gd = g(dg);
    if (std::abs(gd) <= 1e-12 * sy0 || (hi - lo) <= 1e-15 * hi) break;
    if (gd > 0.0) {
      lo = dg;
      glo = gd;
      if (side == 1) ghi *= 0.5;
      side = 1;
    } else {
      hi = dg;
      ghi = gd;
      if (side == -1) glo *= 0.5;
      side = -1;
    }
  }
  const double f1 = 1.0 + E * dg / (3.0 * (1.0 - nu)), f2 = 1.0 + 2.0 * G * dg;
  const double b1 = a1 / f1, b2 = a2 / f2;
  s[0] = (b1 - b2) / r2;
  s[1] = (b1 + b2) / r2;
  s[2] = a3 / f2;
  return 2.0 / 3.0 * dg * von_mises_plane(s[0], s[1], s[2]);
}

/// Elastic plane-stress trial increment, shared by the metal laws.
inline void elastic_trial(double E, double nu, const double de[5], double s[5]) {
  const double G = E / (2.0 * (1.0 + nu));
  const double c = E / (1.0 - nu * nu);
  s[0] += c * (de[0] + nu * de[1]);
  s[1] += c * (de[1] + nu * de[0]);
  s[2] += G * de[2];
  s[3] += kShearCorrection * G * de[3];
  s[4] += kShearCorrection * G * de[4];
}

inline double work_density(const double s_old[5], const double s_new[5], const double de[5]) {
  double w = 0.0;
  for (int i = 0; i < 5; ++i) w += 0.5 * (s_old[i] + s_new[i]) * de[i];
  return w;
}

/// Linear hardening point (Eq. 23); fails (stress released) at eps_p >= eps_fail.
inline double update_metal_point(const ElasticLinearHardening& m, PointState& st, const double de[5], double /*dt*/) {
  if (st.flags & point_failed) return 0.0;
  double s_old[5];
  std::copy(st.s, st.s + 5, s_old);
  elastic_trial(m.E, m.nu, de, st.s);
  if (std::isfinite(m.sigma0)) {
    const LinearHardeningYield y{m.sigma0, m.hardening_modulus()};
    st.eps_p += plane_stress_return(m.E, m.nu, y, st.eps_p, st.s);
    if (std::isfinite(m.eps_fail)) st.damage = st.eps_p / m.eps_fail;
  }
  const double w = work_density(s_old, st.s, de);
  if (st.damage >= 1.0) {
    st.flags |= point_failed;
    std::fill(st.s, st.s + 5, 0.0);
  }
  return w;
}

/// Johnson-Cook failure strain (Eq. 65) at triaxiality s* = sigma_m / sigma_vm.
inline double johnson_cook_failure_strain(const JohnsonCook& jc, double triaxiality, double rate, double T) {
  const double r = std::max(rate / jc.eps_dot0, 1.0);
  const double ef =
      (jc.D1 + jc.D2 * std::exp(jc.D3 * triaxiality)) * (1.0 + jc.D4 * std::log(r)) * (1.0 + jc.D5 * jc.homologous(T));
  // A negative fit value (high triaxiality with D1 < 0) would mean failure
  // without strain; the floor keeps the damage increment finite.
  return std::max(ef, 1e-3);
}

/// Johnson-Cook point (Eq. 64-65): rate from the equivalent total strain
/// rate, damage D += d eps_p / eps_f, stress released at D >= 1.
inline double update_metal_point(const JohnsonCook& jc, PointState& st, const double de[5], double dt) {
  if (st.flags & point_failed) return 0.0;
  if (st.T <= 0.0) st.T = jc.T_room;
  double s_old[5];
  std::copy(st.s, st.s + 5, s_old);
  elastic_trial(jc.E, jc.nu, de, st.s);
  const double rate = equivalent_strain_rate(de, dt);
  const double rf = 1.0 + jc.C * std::log(std::max(rate / jc.eps_dot0, 1.0));
  const double Ts = jc.homologous(st.T);
  const double tf = Ts > 0.0 ? 1.0 - std::pow(Ts, jc.m) : 1.0;
  const JohnsonCookYield y{&jc, rf, std::max(tf, 0.0)};
  double deps = 0.0;
  if (tf > 0.0) {
    deps = plane_stress_return(jc.E, jc.nu, y, st.eps_p, st.s);
  } else {  // melted: no deviatoric strength left
    st.s[0] = st.s[1] = st.s[2] = 0.0;
  }
  if (deps > 0.0) {
    const double vm = von_mises_plane(st.s[0], st.s[1], st.s[2]);
    const double triax = vm > 0.0 ? (st.s[0] + st.s[1]) / (3.0 * vm) : 0.0;
    st.damage += deps / johnson_cook_failure_strain(jc, triax, rate, st.T);
    st.eps_p += deps;
    if (jc.cp > 0.0) st.T += jc.taylor_quinney * vm * deps / (jc.rho * jc.cp);
  }
  const double w = work_density(s_old, st.s, de);
  if (st.damage >= 1.0) {
    st.flags |= point_failed;
    std::fill(st.s, st.s + 5, 0.0);
  }
  return w;
}

}  // namespace foisph::shells
