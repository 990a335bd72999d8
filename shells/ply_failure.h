#pragma once
// Ply failure criteria and the stiffness a failed ply keeps (docs/physics.md §5).
#include <cmath>
#include <cstdint>

#include "shells/materials.h"

namespace foisph::shells {

/// Failure-mode bits of one integration point. The four ply modes are
/// irreversible; `point_failed` marks an isotropic point that reached its
/// failure strain (it then carries no stress).
enum FailureBits : std::uint8_t {
  fibre_tension = 1,
  fibre_compression = 2,
  matrix_tension = 4,
  matrix_compression = 8,
  point_failed = 16,
};
inline constexpr std::uint8_t fibre_failed_bits = fibre_tension | fibre_compression;
inline constexpr std::uint8_t matrix_failed_bits = matrix_tension | matrix_compression;

/// Stress of one ply point in its material frame: s11, s22, s12, s23, s13 (Pa).
struct PlyStress {
  double s11 = 0.0, s22 = 0.0, s12 = 0.0, s23 = 0.0, s13 = 0.0;
};

/// Reduced plane-stress stiffness of a ply in its material frame
/// (s11 = Q11 e11 + Q12 e22, s22 = Q12 e11 + Q22 e22, s12 = Q66 g12) and its
/// transverse shear moduli. docs/physics.md §5: fibre failure sets E1, E2, G12,
/// nu to 0; matrix failure sets E2, G12, nu21 to 0. Transverse shear is lost
/// with the fibres only.
struct PlyStiffness {
  double Q11 = 0.0, Q22 = 0.0, Q12 = 0.0, Q66 = 0.0, G13 = 0.0, G23 = 0.0;
};

inline PlyStiffness ply_stiffness(const OrthotropicPly& p, std::uint8_t flags) {
  PlyStiffness q;
  if (flags & fibre_failed_bits) return q;
  q.G13 = p.g13();
  q.G23 = p.G23;
  if (flags & matrix_failed_bits) {
    q.Q11 = p.E1;  // nu21 = 0 so 1 - nu12 nu21 = 1
    return q;
  }
  const double d = 1.0 - p.nu12 * p.nu21();
  q.Q11 = p.E1 / d;
  q.Q22 = p.E2 / d;
  q.Q12 = p.nu12 * p.E2 / d;
  q.Q66 = p.G12;
  return q;
}

/// A ply material with what the element loop asks of it at every ply
/// point of every step, computed once: its stiffness in each failure state
/// (ply_stiffness divides four times) and the reciprocals of its strengths
/// (the criteria below would otherwise divide four to five times per
/// point). A fibre-failed ply carries nothing and is not updated, so the
/// intact and matrix-failed states are all it needs.
struct PlyLaw {
  OrthotropicPly ply;
  PlyStiffness intact, matrix_failed;
  double inv_Xt, inv_Xc, inv_Yt, inv_Yc, inv_Sc;
  double mc_linear;                ///< ((Yc / 2Sc)^2 - 1) / Yc, the linear term of the matrix-compression index
  PlyLaw(const OrthotropicPly& p)  // NOLINT(google-explicit-constructor): a ply is its law
      : ply(p),
        intact(ply_stiffness(p, 0)),
        matrix_failed(ply_stiffness(p, matrix_tension)),
        inv_Xt(1.0 / p.Xt),
        inv_Xc(1.0 / p.Xc),
        inv_Yt(1.0 / p.Yt),
        inv_Yc(1.0 / p.Yc),
        inv_Sc(1.0 / p.Sc),
        mc_linear(((p.Yc / (2.0 * p.Sc)) * (p.Yc / (2.0 * p.Sc)) - 1.0) / p.Yc) {}
  const PlyStiffness& stiffness(std::uint8_t flags) const {
    return (flags & matrix_failed_bits) ? matrix_failed : intact;
  }
};

/// Chang-Chang (Eq. 24-27, matrix compression with the linear middle term of
/// the original criterion and LS-DYNA MAT_054): the modes whose index e^2
/// reaches 1 for this stress. Returns mode bits (possibly several).
inline std::uint8_t chang_chang_modes(const PlyLaw& law, const PlyStress& s) {
  std::uint8_t modes = 0;
  const double t12 = s.s12 * law.inv_Sc;
  if (s.s11 >= 0.0) {
    const double f = s.s11 * law.inv_Xt;
    if (f * f + law.ply.beta * t12 * t12 >= 1.0) modes |= fibre_tension;
  } else {
    const double f = s.s11 * law.inv_Xc;
    if (f * f >= 1.0) modes |= fibre_compression;
  }
  if (s.s22 >= 0.0) {
    const double m = s.s22 * law.inv_Yt;
    if (m * m + t12 * t12 >= 1.0) modes |= matrix_tension;
  } else {
    const double m = 0.5 * s.s22 * law.inv_Sc;  // s22 / (2 Sc)
    if (m * m + law.mc_linear * s.s22 + t12 * t12 >= 1.0) modes |= matrix_compression;
  }
  return modes;
}

/// Tsai-Wu index (Eq. 28): F1 s1 + F2 s2 + F11 s1^2 + F22 s2^2 + F66 t12^2
/// - sqrt(F11 F22) s1 s2.
inline double tsai_wu_index(const PlyLaw& law, const PlyStress& s) {
  const double F1 = law.inv_Xt - law.inv_Xc, F11 = law.inv_Xt * law.inv_Xc;
  const double F2 = law.inv_Yt - law.inv_Yc, F22 = law.inv_Yt * law.inv_Yc;
  const double F66 = law.inv_Sc * law.inv_Sc;
  return F1 * s.s11 + F2 * s.s22 + F11 * s.s11 * s.s11 + F22 * s.s22 * s.s22 + F66 * s.s12 * s.s12 -
         std::sqrt(F11 * F22) * s.s11 * s.s22;
}

/// Tsai-Wu failure with the mode named by the larger normalised stress: the
/// fibre mode when |s11|/X >= max(|s22|/Y, |s12|/Sc), else the matrix mode
/// (tension or compression by the sign of s22).
inline std::uint8_t tsai_wu_modes(const PlyLaw& law, const PlyStress& s) {
  if (tsai_wu_index(law, s) < 1.0) return 0;
  const double f = std::abs(s.s11) * (s.s11 >= 0.0 ? law.inv_Xt : law.inv_Xc);
  const double mt = std::abs(s.s22) * (s.s22 >= 0.0 ? law.inv_Yt : law.inv_Yc);
  const double sh = std::abs(s.s12) * law.inv_Sc;
  if (f >= mt && f >= sh) return s.s11 >= 0.0 ? fibre_tension : fibre_compression;
  return s.s22 >= 0.0 ? matrix_tension : matrix_compression;
}

inline std::uint8_t ply_failure_modes(const PlyLaw& law, const PlyStress& s) {
  return law.ply.criterion == PlyCriterion::chang_chang ? chang_chang_modes(law, s) : tsai_wu_modes(law, s);
}

inline void release_failed_stress(std::uint8_t new_modes, PlyStress& s) {
  if (new_modes & fibre_failed_bits) {
    s = PlyStress{};
  } else if (new_modes & matrix_failed_bits) {
    s.s22 = 0.0;
    s.s12 = 0.0;
  }
}

}  // namespace foisph::shells
