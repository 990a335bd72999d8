#pragma once
// Structural materials for shells (docs/physics.md §5) as small value types,
// chosen once per part through a std::variant, never inside the element loop.
#include <limits>
#include <map>
#include <string>
#include <variant>

namespace foisph::shells {

enum class PlyCriterion { chang_chang, tsai_wu };

/// Orthotropic linear-elastic ply (1 = fibre, 2 = transverse, 3 = normal)
/// with Chang-Chang (Eq. 24-27) or Tsai-Wu (Eq. 28) failure. SI units.
struct OrthotropicPly {
  double E1 = 0.0, E2 = 0.0;  ///< Pa
  double G12 = 0.0;           ///< Pa
  double nu12 = 0.0;          ///< major Poisson ratio
  double G23 = 0.0;           ///< Pa, transverse shear in the 2-3 plane
  double G13 = 0.0;           ///< Pa, transverse shear in the 1-3 plane (0: take G12)
  double rho = 0.0;           ///< kg/m^3
  double Xt = 0.0, Xc = 0.0;  ///< fibre tensile / compressive strength, Pa (both > 0)
  double Yt = 0.0, Yc = 0.0;  ///< transverse tensile / compressive strength, Pa
  double Sc = 0.0;            ///< in-plane shear strength, Pa
  double beta = 0.0;          ///< shear weight in the fibre-tension criterion (Eq. 26)
  PlyCriterion criterion = PlyCriterion::chang_chang;

  double nu21() const { return nu12 * E2 / E1; }
  double g13() const { return G13 > 0.0 ? G13 : G12; }
};

/// Isotropic elastic - linear hardening plasticity (Eq. 23): sigma = E eps_e
/// below sigma0, sigma = sigma0 + Etan_p eps_p above, with the plastic
/// hardening modulus Etan_p = E Etan / (E - Etan) from the tangent modulus
/// Etan of the sigma-eps curve. The point fails when eps_p >= eps_fail.
struct ElasticLinearHardening {
  double E = 0.0;  ///< Pa
  double nu = 0.0;
  double rho = 0.0;                                           ///< kg/m^3
  double sigma0 = std::numeric_limits<double>::infinity();    ///< initial yield, Pa
  double Etan = 0.0;                                          ///< tangent modulus of the elastic-plastic branch, Pa
  double eps_fail = std::numeric_limits<double>::infinity();  ///< effective plastic strain at failure

  double hardening_modulus() const { return Etan >= E ? 0.0 : E * Etan / (E - Etan); }
};

/// Johnson-Cook flow stress and damage (Eq. 64-65):
///   sigma_y = [A + B eps_p^n][1 + C ln(max(eps_dot/eps_dot0, 1))][1 - T*^m]
///   eps_f   = [D1 + D2 exp(D3 s*)][1 + D4 ln(max(eps_dot/eps_dot0, 1))][1 + D5 T*],
///   s* = mean stress / von Mises (positive in tension), D = sum d eps_p / eps_f.
/// T = T_room + adiabatic heating (taylor_quinney sigma d eps_p / (rho cp)) when cp > 0.
struct JohnsonCook {
  double A = 0.0, B = 0.0, n = 1.0, C = 0.0, m = 1.0;  ///< A, B in Pa
  double eps_dot0 = 1.0;                               ///< 1/s
  double T_room = 293.0, T_melt = 1000.0;              ///< K
  double D1 = 0.0, D2 = 0.0, D3 = 0.0, D4 = 0.0, D5 = 0.0;
  double rho = 0.0, E = 0.0, nu = 0.0;  ///< kg/m^3, Pa, -
  double cp = 0.0;                      ///< J/(kg K); 0: isothermal
  double taylor_quinney = 0.9;

  double homologous(double T) const {
    const double t = (T - T_room) / (T_melt - T_room);
    return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  }
};

using Material = std::variant<OrthotropicPly, ElasticLinearHardening, JohnsonCook>;

/// Materials by name, as a scene's [[material]] tables define them.
using MaterialLibrary = std::map<std::string, Material, std::less<>>;

/// Ti-6Al-4V, Johnson-Cook: same constants as shells/materials/ti6al4v.toml.
JohnsonCook ti6al4v_johnson_cook();
/// Al-6061-T6, Johnson-Cook: same constants as shells/materials/al6061.toml.
JohnsonCook al6061_t6_johnson_cook();
/// Graphite/epoxy ply of case C3 (docs/cases.md C3; rho and beta chosen, see .cpp).
OrthotropicPly c3_graphite_epoxy();
/// IM7/8551-7 fan-blade ply (docs/physics.md §5), constants in shells/materials/im7_8551_7.toml.
OrthotropicPly im7_8551_7_ply();

/// The built-in materials under their names: "Ti-6Al-4V", "Al-6061-T6",
/// "graphite-epoxy-C3".
MaterialLibrary builtin_materials();

/// Density, a representative in-plane modulus and Poisson ratio (used for
/// the time step, Eq. 55, and the hourglass scales).
double density(const Material& m);
double wave_modulus(const Material& m);  ///< largest in-plane Young's modulus
double poisson(const Material& m);

}  // namespace foisph::shells
