#include "shells/shell_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "shells/element_kinematics.h"
#include "shells/mesh.h"

namespace foisph::shells {
namespace {

using Eigen::Vector3d;

/// Gauss-Lobatto points and weights on [-1, 1], n = 2..7.
void lobatto(int n, std::vector<double>& z, std::vector<double>& w) {
  const double s7 = std::sqrt(7.0), s15 = std::sqrt(15.0);
  switch (n) {
    case 2:
      z = {-1, 1};
      w = {1, 1};
      break;
    case 3:
      z = {-1, 0, 1};
      w = {1.0 / 3, 4.0 / 3, 1.0 / 3};
      break;
    case 4: {
      const double a = std::sqrt(0.2);
      z = {-1, -a, a, 1};
      w = {1.0 / 6, 5.0 / 6, 5.0 / 6, 1.0 / 6};
      break;
    }
    case 5: {
      const double a = std::sqrt(3.0 / 7.0);
      z = {-1, -a, 0, a, 1};
      w = {0.1, 49.0 / 90, 32.0 / 45, 49.0 / 90, 0.1};
      break;
    }
    case 6: {
      const double a = std::sqrt(1.0 / 3 - 2 * s7 / 21), b = std::sqrt(1.0 / 3 + 2 * s7 / 21);
      const double wa = (14 + s7) / 30, wb = (14 - s7) / 30;
      z = {-1, -b, -a, a, b, 1};
      w = {1.0 / 15, wb, wa, wa, wb, 1.0 / 15};
      break;
    }
    default: {
      const double a = std::sqrt(5.0 / 11 - 2.0 / 11 * std::sqrt(5.0 / 3)),
                   b = std::sqrt(5.0 / 11 + 2.0 / 11 * std::sqrt(5.0 / 3));
      const double wa = (124 + 7 * s15) / 350, wb = (124 - 7 * s15) / 350;
      z = {-1, -b, -a, 0, a, b, 1};
      w = {1.0 / 21, wb, wa, 256.0 / 525, wa, wb, 1.0 / 21};
      break;
    }
  }
}

double effective_strain(double exx, double eyy, double gxy) {
  return (2.0 / std::sqrt(3.0)) * std::sqrt(std::max(0.0, exx * exx + eyy * eyy + exx * eyy + 0.25 * gxy * gxy));
}

}  // namespace

std::string mode_names(std::uint8_t modes) {
  std::string s;
  auto add = [&](std::uint8_t bit, const char* n) {
    if (!(modes & bit)) return;
    if (!s.empty()) s += ",";
    s += n;
  };
  add(fibre_tension, "FT");
  add(fibre_compression, "FC");
  add(matrix_tension, "MT");
  add(matrix_compression, "MC");
  add(point_failed, "F");
  return s;
}

// ---------------------------------------------------------------------------
// Layer update: ply (rotate to the material frame) or metal (element frame).

template <class Law>
double ShellModel::update_layer(const Law& law, const Layer& L, PointState& st, const double de[5], double dt,
                                double so[5]) const {
  if constexpr (std::is_same_v<Law, LaminateLaw>) {
    const double c = L.c, s = L.s, cc = c * c, ss = s * s, cs = c * s;
    // engineering strain to the ply frame (1 = fibre at angle theta from e1)
    const double dp[5] = {cc * de[0] + ss * de[1] + cs * de[2], ss * de[0] + cc * de[1] - cs * de[2],
                          -2 * cs * de[0] + 2 * cs * de[1] + (cc - ss) * de[2], -s * de[4] + c * de[3],
                          c * de[4] + s * de[3]};
    const double w = update_ply_point(ply_laws_[L.ply_material], st, dp);
    const double* p = st.s;  // s11 s22 s12 s23 s13
    so[0] = cc * p[0] + ss * p[1] - 2 * cs * p[2];
    so[1] = ss * p[0] + cc * p[1] + 2 * cs * p[2];
    so[2] = cs * p[0] - cs * p[1] + (cc - ss) * p[2];
    so[3] = s * p[4] + c * p[3];  // syz
    so[4] = c * p[4] - s * p[3];  // sxz
    (void)law;
    (void)dt;
    return w;
  } else {
    const double w = update_metal_point(law, st, de, dt);
    std::copy(st.s, st.s + 5, so);
    return w;
  }
}

// ---------------------------------------------------------------------------
// Elements (one, or four in lanes): strain increments on the mid-step
// configuration x^{n+1/2} = x^{n+1} - dt/2 v^{n+1/2} (Hughes & Winget 1980:
// a rigid rotation increment then gives exactly zero strain), stress
// update, nodal forces from the end-of-step configuration (local, then
// global). The kinematics run in lanes (shells/element_kinematics.h); the
// material update of each in-plane point runs per element
// (point_resultants), where its branches are.

template <class Law>
double ShellModel::point_resultants(const Law& law, const Section& S, int e, int q, double dt, const double em[3],
                                    const double kc[3], const double gs[2], double Nr[3], double Mr[3], double Q[2],
                                    std::uint8_t& flags) {
  for (int c = 0; c < 3; ++c) Nr[c] = Mr[c] = 0.0;
  Q[0] = Q[1] = 0.0;
  PointState* pts = &points_[(static_cast<std::size_t>(e) * n_gp_ + q) * n_z_];
  constexpr bool kPlies = std::is_same_v<Law, LaminateLaw>;
  double wz_energy = 0.0;
  // An intact laminate point that cannot fail this step: resultants from
  // the section stiffness (shells/elastic_point.h). One that leaves the
  // bound first stores its plies' stresses, then takes the ply update.
  ElasticPoint* fast = nullptr;
  if constexpr (kPlies) {
    if (!elastic_.empty()) {
      fast = &elastic_[static_cast<std::size_t>(e) * n_gp_ + q];
      if (fast->live) {
        if (elastic_step(S.elastic, *fast, em, kc, gs, Nr, Mr, Q, wz_energy)) return wz_energy;
        elastic_store(S.batch, *fast, pts);
      }
    }
  }
  // Plies in one vector pass where the section allows (shells/ply_batch.h);
  // a ply it flags, and every layer otherwise, by the one-layer update.
  const bool batched = kPlies && S.batch.usable;
  PlyBatchResult batch;
  if (batched) update_ply_batch(S.batch, pts, em, kc, gs, batch);
  for (std::size_t k = 0; k < S.layers.size(); ++k) {
    const Layer& L = S.layers[k];
    double so[5], w;
    if (batched && !batch.redo[k]) {
      batch.store(static_cast<int>(k), pts[k]);
      w = batch.work[k];
      for (int c = 0; c < 5; ++c) so[c] = batch.so[c][k];
    } else {
      const double de[5] = {em[0] + L.z * kc[0], em[1] + L.z * kc[1], em[2] + L.z * kc[2], gs[1], gs[0]};
      w = update_layer(law, L, pts[k], de, dt, so);
    }
    wz_energy += L.w * w;
    flags |= pts[k].flags;
    for (int c = 0; c < 3; ++c) {
      Nr[c] += L.w * so[c];
      Mr[c] += L.w * L.z * so[c];
    }
    Q[1] += L.w * so[3];
    Q[0] += L.w * so[4];
  }
  if (fast) elastic_restart(S.elastic, pts, static_cast<int>(S.layers.size()), Nr, Mr, Q, *fast);
  return wz_energy;
}

template <class Law, bool kFull, class T>
void ShellModel::element_forces(const int* elements, double dt, const Law& law, const Section& S) {
  using namespace kinematics;
  constexpr int n_lanes = kLanes<T>;
  Vec3<T> X[4], V[4], Wn[4];
  for (int l = 0; l < n_lanes; ++l) {
    const auto& cn = conn_[elements[l]];
    for (int I = 0; I < 4; ++I) {
      const Vector3d &x = x_[cn[I]], &v = v_[cn[I]], &w = w_[cn[I]];
      set_lane(X[I].x, l, x.x());
      set_lane(X[I].y, l, x.y());
      set_lane(X[I].z, l, x.z());
      set_lane(V[I].x, l, v.x());
      set_lane(V[I].y, l, v.y());
      set_lane(V[I].z, l, v.z());
      set_lane(Wn[I].x, l, w.x());
      set_lane(Wn[I].y, l, w.y());
      set_lane(Wn[I].z, l, w.z());
    }
  }
  Vec3<T> Xm[4];
  for (int I = 0; I < 4; ++I) Xm[I] = X[I] - (0.5 * dt) * V[I];
  ElementOps<T> end, mid;
  element_ops<kFull>(X, end);
  if (dt > 0.0)
    element_ops<kFull>(Xm, mid);
  else
    mid = end;
  const Frame<T>& fr = end.fr;
  // Velocities in the mid frame (strain) and the end frame (hourglass).
  // The fully integrated element's Gauss points see the in-plane velocity
  // that a turn about an in-plane axis gives a warped (twisted) element's
  // nodes (proportional to their heights off the mean plane) as membrane
  // strain; so its strain rates are taken after removing that rigid turn,
  // from the slope of the normal velocity at the centre, from the nodal
  // velocities and rotations alike (a rigid motion: objective rates are
  // unchanged). The one-point element needs none: its centre derivatives
  // are orthogonal to the warp pattern.
  Vec3<T> spin_mid{}, centre_mid{};
  if constexpr (kFull) {
    T w1{}, w2{};
    for (int q = 0; q < 4; ++q)
      for (int I = 0; I < 4; ++I) {
        const T v3 = dot(V[I], mid.fr.e3);
        w1 += 0.25 * mid.gp[q].By[I] * v3;
        w2 -= 0.25 * mid.gp[q].Bx[I] * v3;
      }
    spin_mid = w1 * mid.fr.e1 + w2 * mid.fr.e2;
    centre_mid = 0.25 * (Xm[0] + Xm[1] + Xm[2] + Xm[3]);
  }
  T vm[4][3], wm[4][2], wl[4][2];
  for (int I = 0; I < 4; ++I) {
    const Vec3<T> v = V[I] - cross(spin_mid, Xm[I] - centre_mid);
    const Vec3<T> w = Wn[I] - spin_mid;
    vm[I][0] = dot(v, mid.fr.e1);
    vm[I][1] = dot(v, mid.fr.e2);
    vm[I][2] = dot(v, mid.fr.e3);
    wm[I][0] = dot(w, mid.fr.e1);
    wm[I][1] = dot(w, mid.fr.e2);
    wl[I][0] = dot(Wn[I], fr.e1);
    wl[I][1] = dot(Wn[I], fr.e2);
  }
  T fl[4][3] = {}, ml[4][2] = {};
  T dW_int{}, dW_hg{};
  T strain_inc[6] = {};
  std::uint8_t flags[n_lanes] = {};

  constexpr int n_gp = kFull ? 4 : 1;
  for (int q = 0; q < n_gp; ++q) {
    const PointOps<T>& M = mid.gp[q];
    // strain increments of the mid-surface: membrane, curvature, shear
    T em[3] = {}, kc[3] = {}, gs[2] = {};
    for (int I = 0; I < 4; ++I) {
      em[0] += M.Bx[I] * vm[I][0];
      em[1] += M.By[I] * vm[I][1];
      em[2] += M.By[I] * vm[I][0] + M.Bx[I] * vm[I][1];
      kc[0] += M.Bx[I] * wm[I][1];
      kc[1] -= M.By[I] * wm[I][0];
      kc[2] += M.By[I] * wm[I][1] - M.Bx[I] * wm[I][0];
      for (int r = 0; r < 2; ++r)
        gs[r] += M.Bs[r][I][0] * vm[I][2] + M.Bs[r][I][1] * wm[I][0] + M.Bs[r][I][2] * wm[I][1];
    }
    for (int k = 0; k < 3; ++k) {
      em[k] *= dt;
      kc[k] *= dt;
      strain_inc[k] += em[k] / static_cast<double>(n_gp);
      strain_inc[3 + k] += kc[k] / static_cast<double>(n_gp);
    }
    gs[0] *= dt;
    gs[1] *= dt;
    // through-thickness integration -> resultants, element by element
    T Nr[3], Mr[3], Q[2], wz_energy;
    for (int l = 0; l < n_lanes; ++l) {
      const double em_l[3] = {lane(em[0], l), lane(em[1], l), lane(em[2], l)};
      const double kc_l[3] = {lane(kc[0], l), lane(kc[1], l), lane(kc[2], l)};
      const double gs_l[2] = {lane(gs[0], l), lane(gs[1], l)};
      double Nr_l[3], Mr_l[3], Q_l[2];
      set_lane(wz_energy, l, point_resultants(law, S, elements[l], q, dt, em_l, kc_l, gs_l, Nr_l, Mr_l, Q_l, flags[l]));
      for (int c = 0; c < 3; ++c) {
        set_lane(Nr[c], l, Nr_l[c]);
        set_lane(Mr[c], l, Mr_l[c]);
      }
      set_lane(Q[0], l, Q_l[0]);
      set_lane(Q[1], l, Q_l[1]);
    }
    dW_int += M.W * wz_energy;
    add_point_forces(end.gp[q], Nr, Mr, Q, fl, ml);
  }

  if constexpr (!kFull) {
    // Hourglass (Flanagan & Belytschko 1981 projection; Belytschko-Tsay
    // membrane, out-of-plane and rotational modes).
    T hx{}, hy{};
    for (int I = 0; I < 4; ++I) {
      hx += kHg[I] * end.xl[I];
      hy += kHg[I] * end.yl[I];
    }
    T gam[4];
    for (int I = 0; I < 4; ++I) gam[I] = 0.25 * (kHg[I] - hx * end.gp[0].Bx[I] - hy * end.gp[0].By[I]);
    // The projection removes rigid motion of a flat element only: a warped
    // (twisted) element turning about an in-plane axis shows its warp as an
    // hourglass rate, which on a spinning fan blade would load the
    // hourglass springs steadily. So the element's rigid turn about its
    // in-plane axes, from the slope of the normal velocity at the centre
    // (w1 = dv3/dy, w2 = -dv3/dx), is taken out of the velocities first;
    // for a flat element that changes nothing (gamma is orthogonal to
    // linear fields). The nodal rotations are not used: their drilling part
    // has no stiffness.
    T w1{}, w2{};
    for (int I = 0; I < 4; ++I) {
      const T v3 = dot(V[I], fr.e3);
      w1 += end.gp[0].By[I] * v3;
      w2 -= end.gp[0].Bx[I] * v3;
    }
    const Vec3<T> spin = w1 * fr.e1 + w2 * fr.e2;
    const Vec3<T> centre = 0.25 * (X[0] + X[1] + X[2] + X[3]);
    T qd[5] = {};
    for (int I = 0; I < 4; ++I) {
      const Vec3<T> v = V[I] - cross(spin, X[I] - centre);
      qd[0] += gam[I] * dot(v, fr.e1);
      qd[1] += gam[I] * dot(v, fr.e2);
      qd[2] += gam[I] * dot(v, fr.e3);
      qd[3] += gam[I] * wl[I][0];
      qd[4] += gam[I] * wl[I][1];
    }
    const double t = S.thickness, Qc = hg_coef_;
    const T A = fr.area;
    T Qh[5];
    if (hourglass_ == HourglassControl::viscous) {
      // Qc is the fraction of critical damping of each one-element
      // hourglass mode (membrane, out-of-plane w, rotation), each with its
      // own frequency: r_m = 4 Qc rho c t sqrt(A), r_w = 4 Qc rho c t^2,
      // r_theta = Qc rho c t^2 A / 2. c is the bar wave speed of the
      // section for the membrane modes; the out-of-plane and rotation modes
      // are twist-like, so they use the twisting modulus 2 (1 + nu) G (= E
      // for a metal, much less than E1 for a ply).
      const double rho = S.areal_density / t;
      const double c = std::sqrt(S.E_hg / rho), cb = std::sqrt(S.E_hg_twist / rho);
      const T rm = 4.0 * Qc * rho * c * t * sqrt_of(A);
      const T rw = T{} + 4.0 * Qc * rho * cb * t * t;
      const T rt = 0.5 * Qc * rho * cb * t * t * A;
      const T rr[5] = {rm, rm, rw, rt, rt};
      for (int k = 0; k < 5; ++k) {
        Qh[k] = rr[k] * qd[k];
        dW_hg += Qh[k] * qd[k] * dt;
      }
    } else {
      // k = Qc x (stiffness of the matching physical mode): membrane 4 E t,
      // out-of-plane 4 E t^3 / A, rotation E t^3 / 3.
      const double km = 4.0 * Qc * S.E_hg * t;
      const double kb = Qc * S.E_hg_twist * t * t * t;
      const T kk[5] = {T{} + km, T{} + km, 4.0 * kb / A, T{} + kb / 3.0, T{} + kb / 3.0};
      for (int k = 0; k < 5; ++k) {
        T H;
        for (int l = 0; l < n_lanes; ++l) set_lane(H, l, hg_[elements[l]][k]);
        const T old = H;
        H += kk[k] * qd[k] * dt;
        Qh[k] = H;
        dW_hg += 0.5 * (old + H) * qd[k] * dt;
        for (int l = 0; l < n_lanes; ++l) hg_[elements[l]][k] = lane(H, l);
      }
    }
    for (int I = 0; I < 4; ++I) {
      fl[I][0] += gam[I] * Qh[0];
      fl[I][1] += gam[I] * Qh[1];
      fl[I][2] += gam[I] * Qh[2];
      ml[I][0] += gam[I] * Qh[3];
      ml[I][1] += gam[I] * Qh[4];
    }
  }

  Vec3<T> force[4], moment[4];
  for (int I = 0; I < 4; ++I) {
    force[I] = -(fl[I][0] * fr.e1 + fl[I][1] * fr.e2 + fl[I][2] * fr.e3);
    moment[I] = -(ml[I][0] * fr.e1 + ml[I][1] * fr.e2);
  }
  for (int l = 0; l < n_lanes; ++l) {
    const int e = elements[l];
    auto& out = fe_[e];
    for (int I = 0; I < 4; ++I) {
      out[I] = Vector3d(lane(force[I].x, l), lane(force[I].y, l), lane(force[I].z, l));
      out[4 + I] = Vector3d(lane(moment[I].x, l), lane(moment[I].y, l), lane(moment[I].z, l));
    }
    de_int_[e] = lane(dW_int, l);
    de_hg_[e] = lane(dW_hg, l);
    elem_flags_[e] = flags[l];
    for (int k = 0; k < 6; ++k) strain_[e][k] += lane(strain_inc[k], l);
  }
}

// ---------------------------------------------------------------------------

void ShellModel::compute_forces(double dt) {
  const int ne = n_elements();
  // One loop per section, so the material law is a template argument of
  // the element kernel, not a branch inside it.
  for (const Section& S : sections_) {
    auto run = [&](const auto& law) {
      using L = std::decay_t<decltype(law)>;
      using kinematics::Lanes4;
      const bool full = formulation_ == ElementFormulation::full_2x2;
      // The section's live elements, four to a batch; the remainder (and
      // every element when batches are off) one at a time.
      std::vector<int>& live = live_scratch_;
      live.clear();
      for (int e : S.elements)
        if (elem_active_[e]) live.push_back(e);
      const int n = static_cast<int>(live.size());
      const int n_batches = element_batches_ ? n / 4 : 0;
      const int n_tasks = n_batches + (n - 4 * n_batches);
      // The element loop's work is elements x layers x in-plane points: a
      // 480-element blade of 36 plies is worth the threads, a 480-element
      // single-layer plate is not.
      const long long work =
          static_cast<long long>(S.elements.size()) * static_cast<long long>(S.layers.size()) * n_gp_;
      const bool parallel = work >= 4LL * parallel_min_;
#pragma omp parallel for schedule(static) if (parallel)
      for (int task = 0; task < n_tasks; ++task) {
        const bool four = task < n_batches;
        const int* elements = four ? &live[4 * task] : &live[4 * n_batches + (task - n_batches)];
        if (four) {
          if (full)
            element_forces<L, true, Lanes4>(elements, dt, law, S);
          else
            element_forces<L, false, Lanes4>(elements, dt, law, S);
        } else {
          if (full)
            element_forces<L, true, double>(elements, dt, law, S);
          else
            element_forces<L, false, double>(elements, dt, law, S);
        }
        for (int l = 0; l < (four ? 4 : 1); ++l)
          erode_flag_[elements[l]] = should_erode(elements[l], nullptr, nullptr) ? 1 : 0;
      }
    };
    if (S.laminate)
      run(LaminateLaw{});
    else
      std::visit(run, S.metal);
  }

  // deterministic sums in element order
  for (int e = 0; e < ne; ++e) {
    if (!elem_active_[e]) continue;
    e_int_[e] += de_int_[e];
    e_hg_[e] += de_hg_[e];
    e_hg_total_ += de_hg_[e];
  }
  erode_flagged();
  gather_forces();
}

void ShellModel::gather_forces() {
  const int nn = n_nodes();
#pragma omp parallel for schedule(static) if (nn >= parallel_min_)
  for (int i = 0; i < nn; ++i) {
    Vector3d f = Vector3d::Zero(), m = Vector3d::Zero();
    for (int k = node_elem_offset_[i]; k < node_elem_offset_[i + 1]; ++k) {
      const int slot = node_elem_slot_[k], e = slot / 4, I = slot % 4;
      if (!elem_active_[e]) continue;
      f += fe_[e][I];
      m += fe_[e][4 + I];
    }
    f_[i] = f;
    mom_[i] = m;
  }
}

bool ShellModel::should_erode(int e, std::string* reason, std::vector<LayerFailure>* layers) const {
  const Section& S = sections_[elem_section_[e]];
  const int nz = static_cast<int>(S.layers.size());
  int n_failed = 0;
  const std::uint8_t fail_bits = S.laminate ? fibre_failed_bits : static_cast<std::uint8_t>(point_failed);
  // With no point failed in an eroding mode no layer has failed, and with
  // no mode at all there is nothing to log.
  const bool scan = (elem_flags_[e] & fail_bits) || (layers && elem_flags_[e]);
  for (int k = 0; scan && k < nz; ++k) {
    bool all_gp = true;
    std::uint8_t modes = 0;
    for (int q = 0; q < n_gp_; ++q) {
      const std::uint8_t f = points_[(static_cast<std::size_t>(e) * n_gp_ + q) * n_z_ + k].flags;
      modes |= f;
      all_gp = all_gp && (f & fail_bits);
    }
    if (all_gp) ++n_failed;
    if (modes && layers) layers->push_back({k, modes});
  }
  const int need = erosion_.failed_layers > 0 ? std::min(erosion_.failed_layers, nz) : nz;
  const char* what = S.laminate ? " plies failed:" : " points failed:";
  if (n_failed >= need) {
    if (reason) {
      std::string& r = *reason;  // appended piece by piece (GCC 12 warns, wrongly, on the + chain)
      r = std::to_string(n_failed);
      r += '/';
      r += std::to_string(nz);
      r += what;
      for (const auto& l : *layers) {
        r += ' ';
        r += std::to_string(l.layer);
        r += '[';
        r += mode_names(l.modes);
        r += ']';
      }
    }
    return true;
  }
  if (S.strain_limit > 0.0) {
    const double es = element_surface_strain(e);
    if (es >= S.strain_limit) {
      if (reason)
        *reason = "surface effective strain " + std::to_string(es) + " >= limit " + std::to_string(S.strain_limit);
      return true;
    }
  }
  if (erosion_.time_step_ratio > 0.0) {
    const double ratio = element_length(e) / length0_[e];  // the wave speed is fixed: dt / dt0
    if (ratio < erosion_.time_step_ratio) {
      if (reason)
        *reason = "stable step " + std::to_string(ratio) + " of its initial value < " +
                  std::to_string(erosion_.time_step_ratio);
      return true;
    }
  }
  return false;
}

void ShellModel::erode_flagged() {
  for (int e = 0; e < n_elements(); ++e) {
    if (!elem_active_[e] || !erode_flag_[e]) continue;
    ErosionEvent ev;
    ev.time = time_;
    ev.element = e;
    should_erode(e, &ev.reason, &ev.layers);
    elem_active_[e] = 0;
    erode_flag_[e] = 0;
    e_int_eroded_ += e_int_[e];
    eroded_mass_ += elem_mass_[e];
    for (int I = 0; I < 4; ++I) {
      const int n = conn_[e][I];
      const double mshare = 0.25 * elem_mass_[e];
      e_kin_eroded_ += 0.5 * mshare * v_[n].squaredNorm() + 0.5 * elem_inertia_[e] * w_[n].squaredNorm();
      m_[n] -= mshare;
      inertia_[n] -= elem_inertia_[e];
      bool any = false;
      for (int k = node_elem_offset_[n]; k < node_elem_offset_[n + 1]; ++k)
        any = any || elem_active_[node_elem_slot_[k] / 4];
      if (!any) {
        node_active_[n] = 0;
        m_[n] = 0.0;
        inertia_[n] = 0.0;
        v_[n].setZero();
        w_[n].setZero();
      }
    }
    erosion_log_.push_back(std::move(ev));
  }
}

void ShellModel::kick(double dt_half) {
  const int nn = n_nodes();
  const double a = alpha_;
#pragma omp parallel for schedule(static) if (nn >= parallel_min_)
  for (int i = 0; i < nn; ++i) {
    if (!node_active_[i]) continue;
    v_[i] += dt_half * (f_[i] / m_[i] - a * v_[i]);
    w_[i] += dt_half * (mom_[i] / inertia_[i] - a * w_[i]);
  }
  apply_boundary_conditions(dt_half);
}

void ShellModel::apply_boundary_conditions(double dt_half) {
  const int nn = n_nodes();
  // Prescribed velocities are evaluated at the half step: the value the
  // following drift uses.
  // Hub nodes get the chord velocity of the coming step, (R(Omega dt) - I) r / dt,
  // so velocities and the exact positions of drift() agree (dt = 2 dt_half).
  Eigen::Vector3d Omega = Eigen::Vector3d::Zero(), p0 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d chord = Eigen::Matrix3d::Zero();
  if (rotation_) {
    Omega = rotation_->omega * rotation_->axis.normalized();
    p0 = rotation_->axis_point;
    const double dt = 2.0 * dt_half;
    if (dt > 0.0)
      chord = (Eigen::AngleAxisd(rotation_->omega * dt, rotation_->axis.normalized()).toRotationMatrix() -
               Eigen::Matrix3d::Identity()) /
              dt;
    else
      chord << 0, -Omega.z(), Omega.y(), Omega.z(), 0, -Omega.x(), -Omega.y(), Omega.x(), 0;
  }
  for (int i = 0; i < nn; ++i) {
    if (!node_active_[i]) continue;
    if (prescribed_[i] >= 0) {
      const auto& bc = prescribed_bc_[prescribed_[i]];
      double ramp = 1.0;
      if (bc.ramp_time > 0.0 && time_ < bc.ramp_time)
        ramp = 0.5 * (1.0 - std::cos(std::numbers::pi * time_ / bc.ramp_time));
      v_[i] = ramp * bc.velocity;
      if (bc.fix_rotations) w_[i].setZero();
    }
    if (rotating_[i]) {
      if (hold_rotating_) {
        v_[i].setZero();
        w_[i].setZero();
      } else {
        v_[i] = chord * (x_[i] - p0);
        w_[i] = Omega;
      }
    }
    const std::uint8_t fm = fixed_mask_[i];
    if (fm) {
      for (int d = 0; d < 3; ++d) {
        if (fm & (1u << d)) v_[i][d] = 0.0;
        if (fm & (1u << (3 + d))) w_[i][d] = 0.0;
      }
    }
  }
}

void ShellModel::drift(double dt) {
  const int nn = n_nodes();
#pragma omp parallel for schedule(static) if (nn >= parallel_min_)
  for (int i = 0; i < nn; ++i) {
    if (!node_active_[i] || (rotating_[i] && !hold_rotating_)) continue;
    x_[i] += dt * v_[i];
  }
  time_ += dt;
  if (rotation_ && !hold_rotating_) {
    const Eigen::AngleAxisd R(rotation_->omega * (time_ - rotation_t0_), rotation_->axis.normalized());
    const Eigen::Matrix3d Rm = R.toRotationMatrix();
    for (int i = 0; i < nn; ++i)
      if (rotating_[i] && node_active_[i]) x_[i] = rotation_->axis_point + Rm * (x_ref_[i] - rotation_->axis_point);
  }
}

double ShellModel::stable_time_step() const {
  double dt = std::numeric_limits<double>::infinity();
  for (const Section& S : sections_) {
    const double rho = S.areal_density / S.thickness;
    const double c = std::sqrt(S.E_wave / (rho * (1.0 - S.nu_wave * S.nu_wave)));
    for (int e : S.elements)
      if (elem_active_[e]) dt = std::min(dt, element_length(e) / c);
  }
  return dt;
}

double ShellModel::max_thickness() const {
  double t = 0.0;
  for (const Section& S : sections_) t = std::max(t, S.thickness);
  return t;
}

// ---------------------------------------------------------------------------
// queries

const std::vector<int>& ShellModel::node_set(const std::string& name) const {
  const auto it = node_sets_.find(name);
  if (it == node_sets_.end()) throw std::invalid_argument("shell part '" + name_ + "': no node set '" + name + "'");
  return it->second;
}

int ShellModel::nearest_node(const Eigen::Vector3d& p) const {
  int best = 0;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_nodes(); ++i) {
    const double di = (x_[i] - p).squaredNorm();
    if (di < d) {
      d = di;
      best = i;
    }
  }
  return best;
}

namespace {
/// The co-rotational frame of the element with nodes cn at positions x.
kinematics::Frame<double> frame_of(const std::vector<Vector3d>& x, const std::array<int, 4>& cn) {
  kinematics::Vec3<double> X[4];
  for (int I = 0; I < 4; ++I) X[I] = {x[cn[I]].x(), x[cn[I]].y(), x[cn[I]].z()};
  return kinematics::element_frame(X);
}
Vector3d to_eigen(const kinematics::Vec3<double>& a) { return {a.x, a.y, a.z}; }
}  // namespace

Eigen::Vector3d ShellModel::element_normal(int e) const { return to_eigen(frame_of(x_, conn_[e]).e3); }

double ShellModel::element_length(int e) const {
  const auto& cn = conn_[e];
  double lmax = 0.0;
  for (int I = 0; I < 4; ++I) lmax = std::max(lmax, (x_[cn[(I + 1) % 4]] - x_[cn[I]]).norm());
  return lmax > 0.0 ? element_area(e) / lmax : 0.0;
}

double ShellModel::element_area(int e) const {
  const auto& c = conn_[e];
  return 0.5 * (x_[c[2]] - x_[c[0]]).cross(x_[c[3]] - x_[c[1]]).norm();
}

void ShellModel::layer_stress_now(int e, int q, int k, double s[5]) const {
  const std::size_t point = static_cast<std::size_t>(e) * n_gp_ + q;
  const PointState& p = points_[point * n_z_ + k];
  std::copy(p.s, p.s + 5, s);
  if (elastic_.empty() || !elastic_[point].live) return;
  double ds[5];
  intact_ply_increment(sections_[elem_section_[e]].batch, k, elastic_[point].P, ds);
  for (int c = 0; c < 5; ++c) s[c] += ds[c];
}

void ShellModel::store_elastic_points() {
  for (std::size_t point = 0; point < elastic_.size(); ++point) {
    const int e = static_cast<int>(point / n_gp_);
    elastic_store(sections_[elem_section_[e]].batch, elastic_[point], &points_[point * n_z_]);
  }
}

void ShellModel::set_elastic_fast_path(bool on) {
  store_elastic_points();
  const bool any = std::any_of(sections_.begin(), sections_.end(), [](const Section& S) { return S.elastic.usable; });
  elastic_.assign(on && any ? conn_.size() * n_gp_ : 0, ElasticPoint{});
}

int ShellModel::n_elastic_points() const {
  return static_cast<int>(
      std::count_if(elastic_.begin(), elastic_.end(), [](const ElasticPoint& p) { return p.live; }));
}

std::array<double, 5> ShellModel::layer_stress(int e, int k) const {
  std::array<double, 5> s{};
  for (int q = 0; q < n_gp_; ++q) {
    double p[5];
    layer_stress_now(e, q, k, p);
    for (int c = 0; c < 5; ++c) s[c] += p[c] / n_gp_;
  }
  return s;
}

Eigen::Matrix3d ShellModel::element_stress_global(int e) const {
  const Section& S = sections_[elem_section_[e]];
  double avg[5] = {};
  for (int k = 0; k < n_layers(elem_section_[e]); ++k) {
    auto p = layer_stress(e, k);
    double so[5];
    const Layer& L = S.layers[k];
    if (S.laminate) {
      const double c = L.c, s = L.s, cc = c * c, ss = s * s, cs = c * s;
      so[0] = cc * p[0] + ss * p[1] - 2 * cs * p[2];
      so[1] = ss * p[0] + cc * p[1] + 2 * cs * p[2];
      so[2] = cs * p[0] - cs * p[1] + (cc - ss) * p[2];
      so[3] = s * p[4] + c * p[3];
      so[4] = c * p[4] - s * p[3];
    } else {
      std::copy(p.begin(), p.end(), so);
    }
    for (int c = 0; c < 5; ++c) avg[c] += L.w * so[c] / S.thickness;
  }
  Eigen::Matrix3d sl;
  sl << avg[0], avg[2], avg[4], avg[2], avg[1], avg[3], avg[4], avg[3], 0.0;
  const kinematics::Frame<double> fr = frame_of(x_, conn_[e]);
  Eigen::Matrix3d R;
  R.col(0) = to_eigen(fr.e1);
  R.col(1) = to_eigen(fr.e2);
  R.col(2) = to_eigen(fr.e3);
  return R * sl * R.transpose();
}

double ShellModel::element_von_mises(int e) const {
  double vm = 0.0;
  for (int q = 0; q < n_gp_; ++q)
    for (int k = 0; k < n_layers(elem_section_[e]); ++k) {
      double s[5];
      layer_stress_now(e, q, k, s);
      vm = std::max(vm, von_mises_plane(s[0], s[1], s[2]));
    }
  return vm;
}

double ShellModel::element_plastic_strain(int e) const {
  double ep = 0.0;
  for (int q = 0; q < n_gp_ * n_z_; ++q)
    ep = std::max(ep, points_[static_cast<std::size_t>(e) * n_gp_ * n_z_ + q].eps_p);
  return ep;
}

double ShellModel::element_damage(int e, FailureBits mode) const {
  const int nz = n_layers(elem_section_[e]);
  int n = 0;
  for (int q = 0; q < n_gp_; ++q)
    for (int k = 0; k < nz; ++k)
      n += (points_[(static_cast<std::size_t>(e) * n_gp_ + q) * n_z_ + k].flags & mode) ? 1 : 0;
  return static_cast<double>(n) / (n_gp_ * nz);
}

std::uint8_t ShellModel::layer_failure(int e, int k) const {
  std::uint8_t f = 0;
  for (int q = 0; q < n_gp_; ++q) f |= points_[(static_cast<std::size_t>(e) * n_gp_ + q) * n_z_ + k].flags;
  return f;
}

int ShellModel::first_failed_element() const {
  const auto it = std::find_if(elem_flags_.begin(), elem_flags_.end(), [](std::uint8_t f) { return f != 0; });
  return it == elem_flags_.end() ? -1 : static_cast<int>(it - elem_flags_.begin());
}

void ShellModel::refresh_element_flags() {
  elem_flags_.assign(conn_.size(), 0);
  for (int e = 0; e < n_elements(); ++e)
    for (int k = 0; k < n_layers(elem_section_[e]); ++k) elem_flags_[e] |= layer_failure(e, k);
}

double ShellModel::element_surface_strain(int e) const {
  const auto& s = strain_[e];
  const double h = 0.5 * element_thickness(e);
  return std::max(effective_strain(s[0] + h * s[3], s[1] + h * s[4], s[2] + h * s[5]),
                  effective_strain(s[0] - h * s[3], s[1] - h * s[4], s[2] - h * s[5]));
}

ShellEnergies ShellModel::energies() const {
  ShellEnergies en;
  for (int e = 0; e < n_elements(); ++e)
    if (elem_active_[e]) en.internal += e_int_[e];
  for (int i = 0; i < n_nodes(); ++i)
    if (node_active_[i]) en.kinetic += 0.5 * m_[i] * v_[i].squaredNorm() + 0.5 * inertia_[i] * w_[i].squaredNorm();
  en.hourglass = e_hg_total_;
  en.eroded_internal = e_int_eroded_;
  en.eroded_kinetic = e_kin_eroded_;
  return en;
}

double ShellModel::total_mass() const {
  double m = 0.0;
  for (double mi : m_) m += mi;
  return m;
}

void ShellModel::set_rigid_rotation_velocity(const Eigen::Vector3d& p, const Eigen::Vector3d& axis, double omega) {
  const Vector3d Om = omega * axis.normalized();
  for (int i = 0; i < n_nodes(); ++i) {
    v_[i] = Om.cross(x_[i] - p);
    w_[i] = Om;
  }
}

void ShellModel::reset_rotation_reference() {
  x_ref_ = x_;
  rotation_t0_ = time_;
}

// ---------------------------------------------------------------------------

namespace {
std::vector<int> select_nodes(const NodeSelection& s, const QuadMesh& mesh, const std::string& part) {
  std::vector<std::uint8_t> in(mesh.x.size(), 0);
  if (!s.set.empty()) {
    const auto it = mesh.node_sets.find(s.set);
    if (it == mesh.node_sets.end())
      throw std::invalid_argument("shell part '" + part + "': no node set '" + s.set + "'");
    for (int i : it->second) in[i] = 1;
  }
  if (s.box) {
    for (std::size_t i = 0; i < mesh.x.size(); ++i) {
      const Vector3d& x = mesh.x[i];
      if ((x.array() >= (*s.box)[0].array()).all() && (x.array() <= (*s.box)[1].array()).all()) in[i] = 1;
    }
  }
  for (int id : s.ids) {
    if (id < 0 || id >= static_cast<int>(mesh.x.size()))
      throw std::invalid_argument("shell part '" + part + "': node id " + std::to_string(id) +
                                  " is out of range (allowed 0.." + std::to_string(mesh.x.size() - 1) + ")");
    in[id] = 1;
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (in[i]) out.push_back(static_cast<int>(i));
  return out;
}
}  // namespace

/// Layers (bottom to top), law and wave/hourglass moduli of one section;
/// ply materials are added to `plies` (shared by the part's sections).
ShellModel::Section ShellModel::make_section(const SectionSpec& spec, const MaterialLibrary& lib,
                                             std::vector<PlyLaw>& plies) {
  Section S;
  if (const auto* iso = std::get_if<IsotropicSection>(&spec)) {
    const Material& mat = lib.find(iso->material)->second;
    if (const auto* a = std::get_if<ElasticLinearHardening>(&mat))
      S.metal = *a;
    else
      S.metal = std::get<JohnsonCook>(mat);
    std::vector<double> z, w;
    lobatto(iso->n_points, z, w);
    S.thickness = iso->thickness_m;
    for (std::size_t k = 0; k < z.size(); ++k)
      S.layers.push_back({0.5 * iso->thickness_m * z[k], 0.5 * iso->thickness_m * w[k], 1.0, 0.0, -1});
    S.areal_density = density(mat) * iso->thickness_m;
    S.E_wave = wave_modulus(mat);
    S.nu_wave = poisson(mat);
    S.E_hg = S.E_wave;
    S.E_hg_twist = S.E_wave;
  } else {
    const auto& lay = std::get<LayupSection>(spec);
    S.laminate = true;
    double t = 0.0;
    for (const auto& p : lay.plies) t += p.thickness_m;
    S.thickness = t;
    double zb = -0.5 * t, c_max = 0.0, e_avg = 0.0, g_avg = 0.0;
    std::map<std::string, int> index;
    for (const auto& p : lay.plies) {
      auto [it, added] = index.try_emplace(p.material, static_cast<int>(plies.size()));
      const auto& ply = std::get<OrthotropicPly>(lib.find(p.material)->second);
      if (added) plies.push_back(ply);
      const double th = p.angle_deg * std::numbers::pi / 180.0;
      S.layers.push_back({zb + 0.5 * p.thickness_m, p.thickness_m, std::cos(th), std::sin(th), it->second});
      zb += p.thickness_m;
      S.areal_density += ply.rho * p.thickness_m;
      const double c2 = ply.E1 / (ply.rho * (1.0 - ply.nu12 * ply.nu21()));
      if (c2 > c_max) {
        c_max = c2;
        S.E_wave = ply.E1 / (1.0 - ply.nu12 * ply.nu21());
      }
      e_avg += 0.5 * (ply.E1 + ply.E2) * p.thickness_m / t;
      g_avg += 2.0 * (1.0 + ply.nu12) * ply.G12 * p.thickness_m / t;
    }
    // E_wave / (rho_avg (1 - nu^2)) must give the fastest ply's wave speed
    const double rho_avg = S.areal_density / t;
    S.E_wave = c_max * rho_avg;
    S.nu_wave = 0.0;
    S.E_hg = e_avg;
    S.E_hg_twist = g_avg;
  }
  return S;
}

ShellModel build_shell_model(const ShellPartSpec& spec, const MaterialLibrary& lib) {
  validate(spec, lib);
  QuadMesh mesh = generate_mesh(spec.geometry);
  ShellModel m;
  m.name_ = spec.name;
  m.formulation_ = spec.formulation.kind;
  m.hourglass_ = spec.formulation.hourglass;
  m.hg_coef_ = spec.formulation.hourglass_coefficient;
  m.n_gp_ = spec.formulation.kind == ElementFormulation::full_2x2 ? 4 : 1;
  m.erosion_ = spec.erosion;
  m.alpha_ = spec.mass_damping;

  // sections: the part's own, and a blade's leading-edge strip
  const int ne = static_cast<int>(mesh.conn.size());
  m.sections_.push_back(ShellModel::make_section(spec.section, lib, m.ply_laws_));
  m.sections_[0].strain_limit = spec.erosion.strain_limit;
  m.elem_section_.assign(ne, 0);
  if (spec.leading_edge) {
    m.sections_.push_back(ShellModel::make_section(spec.leading_edge->section, lib, m.ply_laws_));
    m.sections_[1].strain_limit = spec.leading_edge->strain_limit;
    for (int e : leading_edge_elements(spec, mesh)) m.elem_section_[e] = 1;
  }
  m.n_z_ = 0;
  for (int e = 0; e < ne; ++e) m.sections_[m.elem_section_[e]].elements.push_back(e);
  for (auto& S : m.sections_) {
    m.n_z_ = std::max(m.n_z_, static_cast<int>(S.layers.size()));
    if (!S.laminate || S.layers.size() > static_cast<std::size_t>(kMaxBatchedPlies)) continue;
    S.batch.usable = true;
    for (const ShellModel::Layer& L : S.layers) {
      const PlyLaw& law = m.ply_laws_[L.ply_material];
      S.batch.usable = S.batch.usable && law.ply.criterion == PlyCriterion::chang_chang;
      S.batch.add(L.z, L.w, L.c, L.s, law);
    }
    S.elastic = make_elastic_section(S.batch);
  }

  // nodes and elements
  const int nn = static_cast<int>(mesh.x.size());
  m.x_ = mesh.x;
  m.x_ref_ = mesh.x;
  m.v_.assign(nn, Vector3d::Zero());
  m.f_.assign(nn, Vector3d::Zero());
  m.w_.assign(nn, Vector3d::Zero());
  m.mom_.assign(nn, Vector3d::Zero());
  m.m_.assign(nn, 0.0);
  m.inertia_.assign(nn, 0.0);
  m.node_active_.assign(nn, 1);
  m.fixed_mask_.assign(nn, 0);
  m.rotating_.assign(nn, 0);
  m.prescribed_.assign(nn, -1);
  m.conn_ = mesh.conn;
  m.node_sets_ = mesh.node_sets;
  m.elem_active_.assign(ne, 1);
  m.erode_flag_.assign(ne, 0);
  m.points_.assign(static_cast<std::size_t>(ne) * m.n_gp_ * m.n_z_, PointState{});
  m.set_elastic_fast_path(spec.elastic_fast_path);
  m.elem_flags_.assign(ne, 0);
  m.hg_.assign(ne, {});
  m.strain_.assign(ne, {});
  m.e_int_.assign(ne, 0.0);
  m.e_hg_.assign(ne, 0.0);
  m.de_int_.assign(ne, 0.0);
  m.de_hg_.assign(ne, 0.0);
  m.elem_mass_.assign(ne, 0.0);
  m.elem_inertia_.assign(ne, 0.0);
  m.fe_.assign(ne, {});
  m.length0_.resize(ne);
  for (int e = 0; e < ne; ++e) {
    m.length0_[e] = m.element_length(e);
    const double A = m.element_area(e);
    const ShellModel::Section& S = m.sections_[m.elem_section_[e]];
    m.elem_mass_[e] = S.areal_density * A;
    // Rotary inertia m (t^2/12 + A/6). The stiffest rotational mode is all
    // nodes turning together against the transverse shear,
    // omega^2 = kappa G t A / I; the stable step of Eq. 55 needs
    // I >= m L^2 kappa (G/E)(1 - nu^2) / 4, at most 0.104 m L^2 (isotropic,
    // nu = 0), so A/6 >= L^2/6 leaves a margin.
    m.elem_inertia_[e] = 0.25 * m.elem_mass_[e] * (S.thickness * S.thickness / 12.0 + A / 6.0);
    for (int I = 0; I < 4; ++I) {
      m.m_[m.conn_[e][I]] += 0.25 * m.elem_mass_[e];
      m.inertia_[m.conn_[e][I]] += m.elem_inertia_[e];
    }
  }
  // node -> element slots (CSR), in element order so the gather is deterministic
  m.node_elem_offset_.assign(nn + 1, 0);
  for (const auto& c : m.conn_)
    for (int n : c) ++m.node_elem_offset_[n + 1];
  for (int i = 0; i < nn; ++i) m.node_elem_offset_[i + 1] += m.node_elem_offset_[i];
  m.node_elem_slot_.assign(m.node_elem_offset_[nn], 0);
  std::vector<int> fill(m.node_elem_offset_.begin(), m.node_elem_offset_.end() - 1);
  for (int e = 0; e < ne; ++e)
    for (int I = 0; I < 4; ++I) m.node_elem_slot_[fill[m.conn_[e][I]]++] = 4 * e + I;

  // boundary conditions
  for (const auto& bc : spec.fixed) {
    std::uint8_t mask = 0;
    for (int d = 0; d < 6; ++d)
      if (bc.dofs[d]) mask |= static_cast<std::uint8_t>(1u << d);
    for (int n : select_nodes(bc.nodes, mesh, spec.name)) m.fixed_mask_[n] |= mask;
  }
  for (const auto& bc : spec.prescribed) {
    const int k = static_cast<int>(m.prescribed_bc_.size());
    m.prescribed_bc_.push_back(bc);
    for (int n : select_nodes(bc.nodes, mesh, spec.name)) m.prescribed_[n] = k;
  }
  if (spec.rotation) {
    m.rotation_ = spec.rotation;
    m.rotation_->axis = spec.rotation->axis.normalized();
    for (int n : select_nodes(spec.rotation->nodes, mesh, spec.name)) m.rotating_[n] = 1;
  }
  return m;
}

}  // namespace foisph::shells
