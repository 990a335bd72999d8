// `foisph compare`: a run's final snapshot binned along x or radially
// against an exact solution (Sod, Noh, Sedov, slab impact).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tools/particles_h5.h"
#include "tools/verify/args.h"
#include "tools/verify/commands.h"
#include "tools/verify/exact_noh.h"
#include "tools/verify/exact_riemann.h"
#include "tools/verify/exact_sedov.h"
#include "tools/verify/exact_slab.h"
#include "tools/verify/profile_bins.h"
#include "tools/verify/run_process.h"

namespace foisph::verify {
namespace {

namespace fs = std::filesystem;

constexpr const char* compare_usage =
    "usage: foisph compare RUNDIR --exact sod|noh|sedov|slab [options]\n"
    "  bins the last snapshot of RUNDIR/particles.h5 (needs position, mass, velocity,\n"
    "  density and pressure; [output] fields) and compares rho, u, p with the exact\n"
    "  solution at the snapshot time; writes OUT/compare.csv, OUT/compare_exact.csv and,\n"
    "  with matplotlib, OUT/compare.png.\n"
    "  common:  --bins N (100)  --range LO,HI (particle extent)  --snapshot K (last)\n"
    "           --out DIR (RUNDIR)  --no-plot\n"
    "  sod:     along x; --gamma (1.4) --left RHO,U,P (1,0,1) --right RHO,U,P (0.125,0,0.1)\n"
    "           --x0 (0.5)\n"
    "  noh:     radial; --gamma (5/3) --rho0 (1) --u0 (-1, inflow) --symmetry (spherical)\n"
    "           --centre X,Y,Z (mass-weighted centroid)\n"
    "  sedov:   radial; --gamma (1.4) --rho0 (1) --energy E (1) --symmetry (spherical)\n"
    "           --centre X,Y,Z (centroid)\n"
    "  slab:    along x; slabs at +v/2 (x < x0) and -v/2; --speed v (200) --rho0 (1000)\n"
    "           --sound-speed C (1480) --slope S (1.92) --x0 (0) --contact-time (0)\n"
    "  --symmetry planar|cylindrical|spherical: distance from the plane x = X, the axis\n"
    "  along z through the centre, or the centre. u is the velocity along the binned\n"
    "  coordinate. Each bin holds the mass-weighted mean of its particles; L1 is the\n"
    "  mean over the non-empty bins of |bin mean - exact at the bin centre|.\n"
    "  exit codes: 0 ok, 2 bad input.\n";

enum class ExactKind { sod, noh, sedov, slab };

struct CompareOptions {
  fs::path run_dir, out;
  ExactKind kind = ExactKind::sod;
  std::string kind_name;
  std::optional<std::size_t> snapshot;
  std::size_t bins = 100;
  std::optional<std::array<double, 2>> range;
  bool plot = true;
  double gamma = 1.4;
  GasState left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  double x0 = 0.5;
  double rho0 = 1.0, u0 = -1.0, energy = 1.0;
  Symmetry symmetry = Symmetry::spherical;
  std::optional<std::array<double, 3>> centre;
  SlabMaterial slab;
  double speed = 200.0, contact_time = 0.0;
};

std::vector<double> numbers(const cli::Args& a, const std::string& name, std::size_t count) {
  const auto v = cli::parse_numbers(*a.get(name), "--" + name);
  if (v.size() != count)
    throw cli::UsageError("--" + name + ": need " + std::to_string(count) + " comma-separated numbers, got '" +
                          *a.get(name) + "'");
  return v;
}

double positive(const cli::Args& a, const std::string& name) {
  const double v = cli::parse_number(*a.get(name), "--" + name);
  if (!(v > 0.0) || !std::isfinite(v)) throw cli::UsageError("--" + name + ": must be > 0, got '" + *a.get(name) + "'");
  return v;
}

// All of the command's parsing, kept in one place.
CompareOptions parse_compare_options(const std::vector<std::string>& args) {
  const std::vector<cli::OptionSpec> spec{{"exact"},          {"bins"},        {"range"},  {"snapshot"},    {"out"},
                                          {"no-plot", false}, {"gamma"},       {"left"},   {"right"},       {"x0"},
                                          {"rho0"},           {"u0"},          {"energy"}, {"symmetry"},    {"centre"},
                                          {"speed"},          {"sound-speed"}, {"slope"},  {"contact-time"}};
  const cli::Args a = cli::parse_args(args, "compare", spec);
  if (a.positional.size() != 1) throw cli::UsageError("need exactly one RUNDIR");
  if (!a.has("exact")) throw cli::UsageError("--exact is required (allowed: sod, noh, sedov, slab)");
  CompareOptions o;
  o.run_dir = a.positional[0];
  o.out = a.has("out") ? fs::path(*a.get("out")) : o.run_dir;
  o.kind_name = *a.get("exact");
  const std::map<std::string, ExactKind> kinds{
      {"sod", ExactKind::sod}, {"noh", ExactKind::noh}, {"sedov", ExactKind::sedov}, {"slab", ExactKind::slab}};
  if (!kinds.count(o.kind_name))
    throw cli::UsageError("--exact: '" + o.kind_name + "' (allowed: sod, noh, sedov, slab)");
  o.kind = kinds.at(o.kind_name);

  const std::map<ExactKind, std::set<std::string>> applies{
      {ExactKind::sod, {"gamma", "left", "right", "x0"}},
      {ExactKind::noh, {"gamma", "rho0", "u0", "symmetry", "centre"}},
      {ExactKind::sedov, {"gamma", "rho0", "energy", "symmetry", "centre"}},
      {ExactKind::slab, {"speed", "rho0", "sound-speed", "slope", "x0", "contact-time"}}};
  const std::set<std::string> common{"exact", "bins", "range", "snapshot", "out", "no-plot"};
  for (const auto& [name, values] : a.options)
    if (!common.count(name) && !applies.at(o.kind).count(name))
      throw cli::UsageError("--" + name + " does not apply to --exact " + o.kind_name);

  if (a.has("bins")) o.bins = static_cast<std::size_t>(cli::parse_count(*a.get("bins"), "--bins"));
  if (a.has("range")) {
    const auto r = numbers(a, "range", 2);
    if (!(r[1] > r[0])) throw cli::UsageError("--range: need LO < HI, got '" + *a.get("range") + "'");
    o.range = {r[0], r[1]};
  }
  if (a.has("snapshot")) {
    const double k = cli::parse_number(*a.get("snapshot"), "--snapshot");
    if (!(k >= 0.0) || k != std::floor(k))
      throw cli::UsageError("--snapshot: a snapshot index >= 0, got '" + *a.get("snapshot") + "'");
    o.snapshot = static_cast<std::size_t>(k);
  }
  o.plot = !a.has("no-plot");

  o.gamma = o.kind == ExactKind::noh ? 5.0 / 3.0 : 1.4;
  if (a.has("gamma")) {
    o.gamma = cli::parse_number(*a.get("gamma"), "--gamma");
    if (!(o.gamma > 1.0)) throw cli::UsageError("--gamma: must be > 1, got '" + *a.get("gamma") + "'");
  }
  auto gas_state = [&](const std::string& name, GasState& s) {
    if (!a.has(name)) return;
    const auto v = numbers(a, name, 3);
    if (!(v[0] > 0.0) || !(v[2] > 0.0))
      throw cli::UsageError("--" + name + ": RHO,U,P with RHO > 0 and P > 0, got '" + *a.get(name) + "'");
    s = {v[0], v[1], v[2]};
  };
  gas_state("left", o.left);
  gas_state("right", o.right);
  o.x0 = o.kind == ExactKind::slab ? 0.0 : 0.5;
  if (a.has("x0")) o.x0 = cli::parse_number(*a.get("x0"), "--x0");
  o.rho0 = o.kind == ExactKind::slab ? 1000.0 : 1.0;
  if (a.has("rho0")) o.rho0 = positive(a, "rho0");
  o.slab.rho0 = o.rho0;
  if (a.has("u0")) {
    o.u0 = cli::parse_number(*a.get("u0"), "--u0");
    if (!(o.u0 < 0.0)) throw cli::UsageError("--u0: the inflow speed must be < 0, got '" + *a.get("u0") + "'");
  }
  if (a.has("energy")) o.energy = positive(a, "energy");
  if (a.has("symmetry")) {
    try {
      o.symmetry = parse_symmetry(*a.get("symmetry"));
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(std::string("--symmetry: ") + e.what());
    }
  }
  if (a.has("centre")) {
    const auto c = numbers(a, "centre", 3);
    o.centre = {c[0], c[1], c[2]};
  }
  if (a.has("speed")) o.speed = positive(a, "speed");
  if (a.has("sound-speed")) o.slab.C = positive(a, "sound-speed");
  if (a.has("slope")) o.slab.S = cli::parse_number(*a.get("slope"), "--slope");
  if (a.has("contact-time")) o.contact_time = cli::parse_number(*a.get("contact-time"), "--contact-time");
  return o;
}

// Bad input in the run directory: exit 2, the message names the file.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

tools::ParticleSnapshot read_snapshot(const CompareOptions& o) {
  const fs::path h5 = o.run_dir / "particles.h5";
  if (!fs::exists(h5)) throw InputError(h5.string() + ": no such file");
  const tools::ParticleFile file(h5.string());
  const auto& names = file.snapshot_names();
  if (names.empty()) throw InputError(h5.string() + ": no snapshot_NNNNNN group");
  std::string name = names.back();
  if (o.snapshot) {
    char want[32];
    std::snprintf(want, sizeof want, "snapshot_%06zu", *o.snapshot);
    if (std::find(names.begin(), names.end(), want) == names.end())
      throw InputError(h5.string() + ": --snapshot " + std::to_string(*o.snapshot) + ": no group " + want +
                       " (last: " + names.back() + ")");
    name = want;
  }
  tools::ParticleSnapshot s = file.read(name);
  const std::string where = h5.string() + ":/" + name;
  auto need = [&](bool present, const char* field) {
    if (!present)
      throw InputError(where + ": dataset '" + field + "' missing (add \"" + field +
                       "\" to [output] fields of the scene)");
  };
  need(!s.velocity.empty() || s.id.empty(), "velocity");
  need(!s.density.empty() || s.id.empty(), "density");
  const bool ideal_gas = o.kind != ExactKind::slab;
  if (s.pressure.empty() && ideal_gas && !s.energy.empty()) {
    // p = (γ − 1) rho e for the ideal-gas cases when only energy was written.
    s.pressure.resize(s.id.size());
    for (std::size_t i = 0; i < s.id.size(); ++i) s.pressure[i] = (o.gamma - 1.0) * s.density[i] * s.energy[i];
  }
  need(!s.pressure.empty() || s.id.empty(), "pressure");
  if (s.id.empty()) throw InputError(where + ": no particles");
  return s;
}

bool radial(ExactKind k) { return k == ExactKind::noh || k == ExactKind::sedov; }

std::array<double, 3> centroid(const tools::ParticleSnapshot& s) {
  std::array<double, 3> c{0.0, 0.0, 0.0};
  double m = 0.0;
  for (std::size_t i = 0; i < s.id.size(); ++i) {
    for (int d = 0; d < 3; ++d) c[d] += s.mass[i] * s.position[i][d];
    m += s.mass[i];
  }
  for (double& x : c) x /= m;
  return c;
}

// Each particle's coordinate and velocity along it: x, or the distance from
// the plane x = c_x, the z axis through c, or c.
std::vector<ProfileSample> samples_of(const tools::ParticleSnapshot& s, const CompareOptions& o,
                                      const std::array<double, 3>& c) {
  std::vector<ProfileSample> out;
  out.reserve(s.id.size());
  for (std::size_t i = 0; i < s.id.size(); ++i) {
    const auto& x = s.position[i];
    const auto& v = s.velocity[i];
    ProfileSample p{x[0], s.mass[i], s.density[i], v[0], s.pressure[i]};
    if (radial(o.kind)) {
      const int dims = o.symmetry == Symmetry::planar ? 1 : o.symmetry == Symmetry::cylindrical ? 2 : 3;
      double r2 = 0.0, vr = 0.0;
      for (int d = 0; d < dims; ++d) {
        r2 += (x[d] - c[d]) * (x[d] - c[d]);
        vr += (x[d] - c[d]) * v[d];
      }
      const double r = std::sqrt(r2);
      p.coordinate = r;
      p.u = r > 0.0 ? vr / r : 0.0;
    }
    out.push_back(p);
  }
  return out;
}

// The exact profile as a function of the binned coordinate at time t, and
// a line describing it.
std::function<FlowState(double)> exact_profile(const CompareOptions& o, double t, std::string& description) {
  char line[512];
  switch (o.kind) {
    case ExactKind::sod: {
      auto riemann = std::make_shared<ExactRiemann>(o.left, o.right, o.gamma);
      std::snprintf(line, sizeof line,
                    "exact Riemann (Toro ch. 4), gamma %g, left (%g, %g, %g), right (%g, %g, %g), x0 %g: p* = %.6g, "
                    "u* = %.6g, rho*L = %.6g, rho*R = %.6g",
                    o.gamma, o.left.rho, o.left.u, o.left.p, o.right.rho, o.right.u, o.right.p, o.x0, riemann->p_star(),
                    riemann->u_star(), riemann->rho_star_left(), riemann->rho_star_right());
      description = line;
      const double x0 = o.x0;
      return [riemann, t, x0](double x) { return riemann->at(x, t, x0); };
    }
    case ExactKind::noh: {
      const ExactNoh noh(o.gamma, o.rho0, o.u0, o.symmetry);
      const FlowState post = noh.post_shock();
      std::snprintf(line, sizeof line,
                    "Noh (1987), %s, gamma %g, rho0 %g, u0 %g: shock at r = %.6g, post-shock rho = %.6g, p = %.6g",
                    symmetry_name(o.symmetry), o.gamma, o.rho0, o.u0, noh.shock_radius(t), post.rho, post.p);
      description = line;
      return [noh, t](double r) { return noh.at(r, t); };
    }
    case ExactKind::sedov: {
      auto sedov = std::make_shared<ExactSedov>(o.gamma, o.symmetry);
      std::snprintf(line, sizeof line,
                    "Sedov-Taylor, %s, gamma %g, rho0 %g, E %g: alpha = %.6g, xi0 = %.6g, shock at r = %.6g",
                    symmetry_name(o.symmetry), o.gamma, o.rho0, o.energy, sedov->alpha(), sedov->xi0(),
                    sedov->shock_radius(o.energy, o.rho0, t));
      description = line;
      const double E = o.energy, rho0 = o.rho0;
      return [sedov, t, E, rho0](double r) { return sedov->at(r, t, E, rho0); };
    }
    case ExactKind::slab: {
      const SlabImpact s = symmetric_slab_impact(o.slab, o.speed);
      std::snprintf(line, sizeof line,
                    "symmetric slab impact, rho0 %g, C %g, S %g, v %g, x0 %g, contact at t = %g: u_p = %.6g, "
                    "U_s = %.6g, p = rho0 U_s u_p = %.6g, rho = %.6g",
                    o.slab.rho0, o.slab.C, o.slab.S, o.speed, o.x0, o.contact_time, s.particle_velocity, s.shock_speed,
                    s.pressure, s.density);
      description = line;
      const SlabMaterial m = o.slab;
      const double v = o.speed, x0 = o.x0, tc = o.contact_time;
      return [m, v, x0, tc, t](double x) { return slab_impact_at(m, v, x, t, x0, tc); };
    }
  }
  throw std::logic_error("unknown exact solution");
}

void write_csvs(const CompareOptions& o, const ProfileComparison& c, const std::function<FlowState(double)>& exact,
                const std::array<double, 2>& range, const std::string& header) {
  const char* coordinate = radial(o.kind) ? "r" : "x";
  {
    std::ofstream csv(o.out / "compare.csv");
    if (!csv) throw InputError((o.out / "compare.csv").string() + ": cannot write");
    csv << header;
    csv << coordinate << ",count,mass,rho_sph,rho_exact,u_sph,u_exact,p_sph,p_exact\n";
    csv.precision(10);
    for (std::size_t b = 0; b < c.bins.size(); ++b) {
      const ProfileBin& s = c.bins[b];
      const FlowState& e = c.exact[b];
      csv << s.centre << ',' << s.count << ',' << s.mass << ',' << s.rho << ',' << e.rho << ',' << s.u << ',' << e.u
          << ',' << s.p << ',' << e.p << '\n';
    }
  }
  // The exact curve on a fine grid, for the plot.
  std::ofstream csv(o.out / "compare_exact.csv");
  if (!csv) throw InputError((o.out / "compare_exact.csv").string() + ": cannot write");
  csv << coordinate << ",rho,u,p\n";
  csv.precision(10);
  constexpr int n = 4000;
  for (int k = 0; k <= n; ++k) {
    const double x = range[0] + (range[1] - range[0]) * k / n;
    const FlowState e = exact(x);
    csv << x << ',' << e.rho << ',' << e.u << ',' << e.p << '\n';
  }
}

}  // namespace

int compare_command(const std::vector<std::string>& args) {
  CompareOptions o;
  try {
    if (std::find(args.begin(), args.end(), "--help") != args.end()) {
      std::cout << compare_usage;
      return 0;
    }
    o = parse_compare_options(args);
  } catch (const cli::UsageError& e) {
    std::cerr << "foisph compare: " << e.what() << '\n' << compare_usage;
    return 2;
  }
  try {
    const tools::ParticleSnapshot s = read_snapshot(o);
    std::array<double, 3> centre{0.0, 0.0, 0.0};
    if (radial(o.kind)) centre = o.centre ? *o.centre : centroid(s);
    const std::vector<ProfileSample> samples = samples_of(s, o, centre);
    std::array<double, 2> range{0.0, 0.0};
    if (o.range) {
      range = *o.range;
    } else {
      double lo = samples.front().coordinate, hi = lo;
      for (const ProfileSample& p : samples) {
        lo = std::min(lo, p.coordinate);
        hi = std::max(hi, p.coordinate);
      }
      if (radial(o.kind)) lo = 0.0;
      if (!(hi > lo)) throw InputError("all particles share one coordinate: give --range LO,HI");
      range = {lo, std::nextafter(hi, INFINITY)};  // the outermost particle falls in the last bin
    }
    std::string description;
    const auto exact = exact_profile(o, s.time, description);
    const ProfileComparison c = compare_profile(bin_profile(samples, range[0], range[1], o.bins), exact);

    std::ostringstream head;
    head << "snapshot " << (o.run_dir / "particles.h5").string() << ":/" << s.name << ", t = " << s.time << ", "
         << s.id.size() << " particles\n"
         << description << '\n'
         << o.bins << " bins over " << (radial(o.kind) ? "r" : "x") << " in [" << range[0] << ", " << range[1] << "]";
    if (radial(o.kind))
      head << " about (" << centre[0] << ", " << centre[1] << ", " << centre[2] << "), " << symmetry_name(o.symmetry);
    head << "; " << c.bins.size() << " hold particles; SPH = mass-weighted bin mean, exact at the bin centre\n";
    char l1[512];
    std::snprintf(l1, sizeof l1,
                  "L1 (mean over bins of |SPH - exact|): rho %.6g, u %.6g, p %.6g\n"
                  "L1 relative to the mean |exact|:      rho %.6g, u %.6g, p %.6g\n",
                  c.l1_rho, c.l1_u, c.l1_p, c.scale_rho > 0 ? c.l1_rho / c.scale_rho : NAN,
                  c.scale_u > 0 ? c.l1_u / c.scale_u : NAN, c.scale_p > 0 ? c.l1_p / c.scale_p : NAN);
    std::cout << head.str() << l1;

    fs::create_directories(o.out);
    std::string header;
    std::istringstream lines(head.str() + l1);
    for (std::string line; std::getline(lines, line);) header += "# " + line + '\n';
    header += "# exact: " + o.kind_name + '\n';
    write_csvs(o, c, exact, range, header);
    std::printf("wrote %s and %s\n", (o.out / "compare.csv").string().c_str(),
                (o.out / "compare_exact.csv").string().c_str());
    if (o.plot) {
      if (!have_matplotlib())
        std::printf("python3 with matplotlib not found: no compare.png\n");
      else if (run_plot_script(FOISPH_PLOT_COMPARE_SCRIPT, o.out) == 0)
        std::printf("wrote %s\n", (o.out / "compare.png").string().c_str());
      else
        std::fprintf(stderr, "foisph compare: plotting failed (see %s)\n", (o.out / "plot.log").string().c_str());
    }
  } catch (const std::exception& e) {  // unreadable file, missing dataset, invalid exact-solution parameters
    std::cerr << "foisph compare: " << e.what() << '\n';
    return 2;
  }
  return 0;
}

}  // namespace foisph::verify
