#include "shells/materials.h"

#include <algorithm>

namespace foisph::shells {

// Constants and their sources are stated once, in shells/materials/ti6al4v.toml;
// these values must stay identical to that file (a test compares them).
JohnsonCook ti6al4v_johnson_cook() {
  JohnsonCook jc;
  jc.A = 1098e6;  // Lesuer 2000 (DOT/FAA/AR-00/25), also Kay 2003 (DOT/FAA/AR-03/57)
  jc.B = 1092e6;
  jc.n = 0.93;
  jc.C = 0.014;
  jc.m = 1.1;
  jc.eps_dot0 = 1.0;
  jc.T_room = 294.0;
  jc.T_melt = 1878.0;
  jc.D1 = -0.09;  // Lesuer 2000 failure fit
  jc.D2 = 0.25;
  jc.D3 = -0.5;
  jc.D4 = 0.014;
  jc.D5 = 3.87;
  jc.rho = 4430.0;  // docs/cases.md C4
  jc.E = 113.8e9;   // MMPDS annealed Ti-6Al-4V
  jc.nu = 0.342;
  jc.cp = 0.0;  // isothermal by default; 580 J/(kg K) for adiabatic runs
  return jc;
}

// Constants and sources: shells/materials/al6061.toml.
JohnsonCook al6061_t6_johnson_cook() {
  JohnsonCook jc;
  jc.A = 324e6;  // Johnson & Cook 1983, Table 1 (6061-T6 aluminium)
  jc.B = 114e6;
  jc.n = 0.42;
  jc.C = 0.002;
  jc.m = 1.34;
  jc.eps_dot0 = 1.0;
  jc.T_room = 294.0;
  jc.T_melt = 925.0;
  jc.D1 = -0.77;  // Lesuer, Kay & LeBlanc 2001 (UCRL-JC-134118), as tabulated by Corbett 2006
  jc.D2 = 1.45;
  jc.D3 = -0.47;
  jc.D4 = 0.0;
  jc.D5 = 1.6;
  jc.rho = 2703.0;  // Johnson & Cook 1983
  jc.E = 68.9e9;    // MMPDS 6061-T6
  jc.nu = 0.33;
  jc.cp = 0.0;  // 885 J/(kg K) for adiabatic runs
  return jc;
}

OrthotropicPly c3_graphite_epoxy() {
  OrthotropicPly p;  // docs/cases.md C3, textbook graphite/epoxy
  p.E1 = 155.0e9;
  p.E2 = 12.10e9;
  p.G12 = 4.40e9;
  p.nu12 = 0.248;
  p.G23 = 3.20e9;
  p.G13 = 4.40e9;  // transversely isotropic: G13 = G12
  p.rho = 1600.0;  // not given in C3: typical carbon/epoxy at 60% fibre volume
  p.Xt = 1500e6;
  p.Xc = 1250e6;
  p.Yt = 50e6;
  p.Yc = 200e6;
  p.Sc = 100e6;
  p.beta = 0.0;  // MAT_054 default shear weight in fibre tension
  return p;
}

// Constants and sources: shells/materials/im7_8551_7.toml.
OrthotropicPly im7_8551_7_ply() {
  OrthotropicPly p;
  p.E1 = 165.0e9;
  p.E2 = 8.6e9;
  p.G12 = 5.0e9;
  p.nu12 = 0.34;
  p.G23 = 3.0e9;
  p.G13 = 5.0e9;
  p.rho = 1570.0;
  p.Xt = 2550.0e6;
  p.Xc = 1600.0e6;
  p.Yt = 60.0e6;
  p.Yc = 200.0e6;
  p.Sc = 100.0e6;
  p.beta = 0.0;
  return p;
}

MaterialLibrary builtin_materials() {
  MaterialLibrary lib;
  lib["Ti-6Al-4V"] = ti6al4v_johnson_cook();
  lib["Al-6061-T6"] = al6061_t6_johnson_cook();
  lib["graphite-epoxy-C3"] = c3_graphite_epoxy();
  lib["IM7/8551-7"] = im7_8551_7_ply();
  return lib;
}

double density(const Material& m) {
  return std::visit([](const auto& x) { return x.rho; }, m);
}

double wave_modulus(const Material& m) {
  if (const auto* p = std::get_if<OrthotropicPly>(&m)) return std::max(p->E1, p->E2);
  return std::visit(
      [](const auto& x) -> double {
        if constexpr (requires { x.E; }) return x.E;
        return 0.0;
      },
      m);
}

double poisson(const Material& m) {
  if (const auto* p = std::get_if<OrthotropicPly>(&m)) return p->nu12;
  return std::visit(
      [](const auto& x) -> double {
        if constexpr (requires { x.nu; }) return x.nu;
        return 0.0;
      },
      m);
}

}  // namespace foisph::shells
