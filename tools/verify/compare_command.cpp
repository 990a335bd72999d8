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

#include "tools/command_line/command_line.h"
#include "tools/particles_h5.h"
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
  // As CLI11 binds them.
  fs::path run_dir;
  std::optional<fs::path> out_dir;
  std::optional<std::string> exact, range_text, left_text, right_text, symmetry_text, centre_text;
  std::optional<std::string> gamma_text, x0_text, u0_text, slope_text, contact_time_text;
  std::optional<double> rho0_given, energy_given, speed_given, sound_speed_given;
  std::optional<std::size_t> snapshot;
  std::size_t bins = 100;
  bool no_plot = false;
  // Resolved by complete_compare_options.
  fs::path out;
  ExactKind kind = ExactKind::sod;
  std::string kind_name;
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

std::vector<double> numbers(const std::string& text, const std::string& name, std::size_t count) {
  const auto v = cli::parse_numbers(text, name);
  if (v.size() != count)
    throw cli::UsageError(name + ": need " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
  return v;
}

// The checks of the words CLI11 has bound: one RUNDIR, a known --exact, only
// the options of that solution, and the values each solution allows.
void complete_compare_options(CompareOptions& o) {
  if (o.run_dir.empty()) throw cli::UsageError("need exactly one RUNDIR");
  if (!o.exact) throw cli::UsageError("--exact is required (allowed: sod, noh, sedov, slab)");
  o.out = o.out_dir.value_or(o.run_dir);
  o.kind_name = *o.exact;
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
  const std::vector<std::pair<std::string, bool>> given{{"gamma", o.gamma_text.has_value()},
                                                        {"left", o.left_text.has_value()},
                                                        {"right", o.right_text.has_value()},
                                                        {"x0", o.x0_text.has_value()},
                                                        {"rho0", o.rho0_given.has_value()},
                                                        {"u0", o.u0_text.has_value()},
                                                        {"energy", o.energy_given.has_value()},
                                                        {"symmetry", o.symmetry_text.has_value()},
                                                        {"centre", o.centre_text.has_value()},
                                                        {"speed", o.speed_given.has_value()},
                                                        {"sound-speed", o.sound_speed_given.has_value()},
                                                        {"slope", o.slope_text.has_value()},
                                                        {"contact-time", o.contact_time_text.has_value()}};
  for (const auto& [name, present] : given)
    if (present && !applies.at(o.kind).count(name))
      throw cli::UsageError("--" + name + " does not apply to --exact " + o.kind_name);

  if (o.range_text) {
    const auto r = numbers(*o.range_text, "--range", 2);
    if (!(r[1] > r[0])) throw cli::UsageError("--range: need LO < HI, got '" + *o.range_text + "'");
    o.range = {r[0], r[1]};
  }
  o.plot = !o.no_plot;

  o.gamma = o.kind == ExactKind::noh ? 5.0 / 3.0 : 1.4;
  if (o.gamma_text) {
    o.gamma = cli::parse_number(*o.gamma_text, "--gamma");
    if (!(o.gamma > 1.0)) throw cli::UsageError("--gamma: must be > 1, got '" + *o.gamma_text + "'");
  }
  auto gas_state = [](const std::optional<std::string>& text, const std::string& name, GasState& s) {
    if (!text) return;
    const auto v = numbers(*text, name, 3);
    if (!(v[0] > 0.0) || !(v[2] > 0.0))
      throw cli::UsageError(name + ": RHO,U,P with RHO > 0 and P > 0, got '" + *text + "'");
    s = {v[0], v[1], v[2]};
  };
  gas_state(o.left_text, "--left", o.left);
  gas_state(o.right_text, "--right", o.right);
  o.x0 = o.x0_text ? cli::parse_number(*o.x0_text, "--x0") : o.kind == ExactKind::slab ? 0.0 : 0.5;
  o.rho0 = o.rho0_given.value_or(o.kind == ExactKind::slab ? 1000.0 : 1.0);
  o.slab.rho0 = o.rho0;
  if (o.u0_text) {
    o.u0 = cli::parse_number(*o.u0_text, "--u0");
    if (!(o.u0 < 0.0)) throw cli::UsageError("--u0: the inflow speed must be < 0, got '" + *o.u0_text + "'");
  }
  o.energy = o.energy_given.value_or(o.energy);
  if (o.symmetry_text) {
    try {
      o.symmetry = parse_symmetry(*o.symmetry_text);
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(std::string("--symmetry: ") + e.what());
    }
  }
  if (o.centre_text) {
    const auto c = numbers(*o.centre_text, "--centre", 3);
    o.centre = {c[0], c[1], c[2]};
  }
  o.speed = o.speed_given.value_or(o.speed);
  o.slab.C = o.sound_speed_given.value_or(o.slab.C);
  if (o.slope_text) o.slab.S = cli::parse_number(*o.slope_text, "--slope");
  if (o.contact_time_text) o.contact_time = cli::parse_number(*o.contact_time_text, "--contact-time");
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

int run_compare(CompareOptions& o) {
  complete_compare_options(o);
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

}  // namespace

void add_compare_command(cli::CommandLine& line) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App& app = line.add_command("compare", compare_usage, [o] { return run_compare(*o); });
  app.add_option("RUNDIR", o->run_dir);
  app.add_option("--exact", o->exact);
  cli::whole_number(app.add_option("--bins", o->bins), 1, 1000000);
  app.add_option("--range", o->range_text);
  cli::whole_number(app.add_option("--snapshot", o->snapshot), 0);
  app.add_option("--out", o->out_dir);
  app.add_flag("--no-plot", o->no_plot);
  app.add_option("--gamma", o->gamma_text);
  app.add_option("--left", o->left_text);
  app.add_option("--right", o->right_text);
  app.add_option("--x0", o->x0_text);
  cli::positive_number(app.add_option("--rho0", o->rho0_given), "a density");
  app.add_option("--u0", o->u0_text);
  cli::positive_number(app.add_option("--energy", o->energy_given), "an energy");
  app.add_option("--symmetry", o->symmetry_text);
  app.add_option("--centre", o->centre_text);
  cli::positive_number(app.add_option("--speed", o->speed_given), "a speed");
  cli::positive_number(app.add_option("--sound-speed", o->sound_speed_given), "a speed");
  app.add_option("--slope", o->slope_text);
  app.add_option("--contact-time", o->contact_time_text);
}

int compare_command(const std::vector<std::string>& args) {
  cli::CommandLine line;
  add_compare_command(line);
  return line.run_command("compare", args);
}

}  // namespace foisph::verify
