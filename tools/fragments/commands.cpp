#include "tools/fragments/commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cases/ingestion/ingestion_probe.h"
#include "cases/ingestion/mass_grid.h"
#include "cases/run_summary.h"
#include "sph/cell_list.h"
#include "tools/command_line/command_line.h"
#include "tools/fragments/fragments.h"
#include "tools/fragments/grid_segmentation.h"
#include "tools/fragments/trajectories.h"
#include "tools/particles_h5.h"

#ifndef FOISPH_PLOT_FRAGMENTS_SCRIPT
#define FOISPH_PLOT_FRAGMENTS_SCRIPT "tools/plot_fragments.py"
#endif
#ifndef FOISPH_FRAGMENTS_PYTHON
#define FOISPH_FRAGMENTS_PYTHON "python3"
#endif

namespace foisph::fragments {

namespace fs = std::filesystem;
using tools::ParticleFile;
using tools::ParticleSnapshot;

namespace {

// Bad input: reported with exit code 2.
using InputError = cli::UsageError;

// OpenVDB's linear transform needs a voxel volume of at least 3e-15 m^3
// (ScaleMap), that is a voxel of at least 1.44e-5 m; rounded up.
constexpr double kMinVoxel = 1.5e-5;

struct Options {
  fs::path run_dir;
  std::optional<double> link_length, pitch, voxel;
  std::size_t min_particles = 5;
  std::string vdb = "last";  // last | all | comma-separated snapshot indices
  std::optional<std::string> probe_text;
  std::optional<ingestion::IngestionProbeParams> probe;
  bool no_plot = false;
};

// --probe X,Y,Z,NX,NY,NZ,R_SPLITTER,R_OUTER (m): an ingestion plane.
ingestion::IngestionProbeParams parse_probe(const std::string& text) {
  const std::string what = "--probe '" + text +
                           "': expected X,Y,Z,NX,NY,NZ,R_SPLITTER,R_OUTER (point and normal of the plane, "
                           "0 <= splitter radius <= outer radius, in m)";
  std::vector<double> v;
  try {
    v = cli::parse_numbers(text, "--probe");
  } catch (const cli::UsageError&) {
    throw InputError(what);
  }
  if (v.size() != 8) throw InputError(what);
  ingestion::IngestionProbeParams p;
  p.name = "ingestion";
  p.point = Eigen::Vector3d(v[0], v[1], v[2]);
  p.normal = Eigen::Vector3d(v[3], v[4], v[5]);
  p.splitter_radius = v[6];
  p.outer_radius = v[7];
  if (!(p.normal.norm() > 0.0) || p.splitter_radius < 0.0 || p.outer_radius < p.splitter_radius) throw InputError(what);
  return p;
}

// The checks of the words CLI11 has bound that need more than a range.
void complete_options(Options& o) {
  if (o.run_dir.empty()) throw InputError("RUNDIR missing");
  if (o.vdb != "last" && o.vdb != "all" &&
      (o.vdb.empty() || o.vdb.find_first_not_of("0123456789,") != std::string::npos))
    throw InputError("--vdb '" + o.vdb + "': expected last, all or comma-separated snapshot indices");
  if (o.probe_text) o.probe = parse_probe(*o.probe_text);
}

// Pitch from the run's summary (pitch_m, the finest body pitch) when it has
// one, else from the first non-empty snapshot: the median of (m/rho)^(1/3)
// (lattice spacing of a particle's volume) or, without density, the median
// nearest-neighbour distance.
double estimate_pitch(const fs::path& run_dir, const ParticleSnapshot& s, std::string& how) {
  if (fs::exists(run_dir / "summary.json")) {
    try {
      const cases::RunSummary summary = cases::read_run_summary(run_dir / "summary.json");
      if (summary.pitch_m > 0.0) {
        how = "summary.json pitch_m";
        return summary.pitch_m;
      }
    } catch (const std::runtime_error&) {
      // an unreadable summary does not stop post-processing
    }
  }
  std::vector<double> sample;
  if (s.density.size() == s.mass.size()) {
    for (std::size_t i = 0; i < s.mass.size(); ++i)
      if (s.density[i] > 0.0 && s.mass[i] > 0.0) sample.push_back(std::cbrt(s.mass[i] / s.density[i]));
    how = "median (m/rho)^(1/3) of snapshot " + std::to_string(s.index);
  }
  if (sample.empty() && s.position.size() >= 2) {
    Eigen::Vector3d lo = s.position[0], hi = lo;
    for (const auto& x : s.position) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    const Eigen::Vector3d e = (hi - lo).cwiseMax(1e-12);
    const double guess = std::cbrt(e.prod() / static_cast<double>(s.position.size()));
    sph::CellList cells;
    cells.build(s.position, guess);
    for (std::uint32_t i = 0; i < s.position.size(); ++i) {
      double best = INFINITY;
      cells.for_each_candidate(s.position[i], [&](std::uint32_t j) {
        if (j != i) best = std::min(best, (s.position[j] - s.position[i]).norm());
      });
      if (std::isfinite(best) && best > 0.0) sample.push_back(best);
    }
    how = "median nearest-neighbour distance of snapshot " + std::to_string(s.index);
  }
  if (sample.empty()) throw InputError("cannot estimate the particle pitch; give --link-length or --pitch");
  std::nth_element(sample.begin(), sample.begin() + sample.size() / 2, sample.end());
  return sample[sample.size() / 2];
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run(Options& o) {
  complete_options(o);
  if (!fs::is_directory(o.run_dir)) throw InputError("RUNDIR '" + o.run_dir.string() + "' is not a directory");
  const fs::path h5 = o.run_dir / "particles.h5";
  if (!fs::is_regular_file(h5)) throw InputError("'" + h5.string() + "' not found");

  std::optional<ParticleFile> file;
  try {
    file.emplace(h5.string());
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  const auto& names = file->snapshot_names();
  if (names.empty()) throw InputError("'" + h5.string() + "' holds no snapshot_NNNNNN group");
  auto read = [&](const std::string& name) {
    try {
      return file->read(name);
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
  };

  // Lengths: the pitch is needed only for defaults.
  double pitch = o.pitch.value_or(0.0);
  std::string pitch_how = o.pitch ? "--pitch" : "";
  if (!o.link_length || !o.voxel) {
    if (!o.pitch) {
      for (const std::string& n : names) {
        const ParticleSnapshot s = read(n);
        if (s.id.empty()) continue;
        pitch = estimate_pitch(o.run_dir, s, pitch_how);
        break;
      }
      if (!(pitch > 0.0)) throw InputError("every snapshot is empty; give --link-length and --voxel");
    }
  }
  FragmentOptions fopt;
  fopt.link_length = o.link_length.value_or(1.5 * pitch);
  fopt.min_particles = o.min_particles;
  const double voxel = o.voxel.value_or(pitch);
  if (voxel < kMinVoxel)
    throw InputError("the voxel defaults to the pitch, " + fmt(pitch) + " m (" + pitch_how +
                     "), below OpenVDB's smallest voxel; give --voxel V with V >= " + fmt(kMinVoxel));

  std::set<std::size_t> vdb_snapshots;
  const bool vdb_all = o.vdb == "all";
  if (o.vdb == "last") {
    vdb_snapshots.insert(std::stoull(names.back().substr(9)));
  } else if (!vdb_all) {
    std::stringstream ss(o.vdb);
    std::string item;
    while (std::getline(ss, item, ','))
      if (!item.empty()) {
        if (item.size() > 12) throw InputError("--vdb: snapshot index '" + item + "' out of range");
        vdb_snapshots.insert(std::stoull(item));
      }
    std::set<std::size_t> present;
    for (const std::string& n : names) present.insert(std::stoull(n.substr(9)));
    for (std::size_t k : vdb_snapshots)
      if (!present.count(k))
        throw InputError("--vdb: snapshot " + std::to_string(k) + " is not in " + h5.string() + " (snapshots " +
                         std::to_string(*present.begin()) + " .. " + std::to_string(*present.rbegin()) + ")");
  }

  FragmentHistory history(fopt.min_particles, /*keep_particle_ids=*/false);
  std::optional<ingestion::IngestionProbe> probe;
  if (o.probe) {
    ingestion::IngestionProbeParams p = *o.probe;
    p.voxel_size = voxel;
    probe.emplace(p);
  }
  std::vector<std::string> written;
  double first_total = -1.0, worst_balance = 0.0;
  PartitionCheck last_check;
  std::size_t n_checked = 0, n_outside_rule = 0;
  for (const std::string& name : names) {
    const ParticleSnapshot s = read(name);
    ParticleView view{s.id, s.position, s.velocity, s.mass, s.material};
    FragmentSet set;
    try {
      set = find_fragments(view, fopt);
    } catch (const std::invalid_argument& e) {
      throw InputError(h5.string() + ":/" + name + ": " + e.what());
    }
    last_check = check_partition(s.position, fopt);
    if (last_check.checked) {
      ++n_checked;
      if (!last_check.within_rule()) {
        ++n_outside_rule;
        std::cerr << "foisph fragments: warning: " << name
                  << ": the OpenVDB grid segmentation disagrees with the cell-list finder beyond its rule ("
                  << last_check.n_cell_list_split << " cell-list components split, " << last_check.n_merges_beyond_bound
                  << " grid merges not within sqrt(17) voxels)\n";
      }
    }
    if (first_total < 0.0) first_total = set.total_mass;
    if (probe) probe->update(s.time, s.id, s.position, s.mass);
    const double balance = std::abs(set.fragment_mass() + set.spray_mass - set.total_mass);
    worst_balance = std::max(worst_balance, set.total_mass > 0.0 ? balance / set.total_mass : balance);

    if (vdb_all || vdb_snapshots.count(s.index)) {
      // Fragment and spray mass density, deposited particle by particle.
      std::vector<char> is_spray(s.id.size(), 0);
      {
        std::vector<std::uint32_t> sorted = set.spray_ids;
        for (std::size_t i = 0; i < s.id.size(); ++i)
          is_spray[i] = std::binary_search(sorted.begin(), sorted.end(), s.id[i]);
      }
      ingestion::MassGrid fragment_grid(voxel, ingestion::Deposit::trilinear, "fragment_mass_density");
      ingestion::MassGrid spray_grid(voxel, ingestion::Deposit::trilinear, "spray_mass_density");
      for (std::size_t i = 0; i < s.id.size(); ++i)
        (is_spray[i] ? spray_grid : fragment_grid).add(s.position[i], s.mass[i]);
      char file_name[64];
      std::snprintf(file_name, sizeof file_name, "fragments_%06zu.vdb", s.index);
      ingestion::write_vdb((o.run_dir / file_name).string(), {&fragment_grid, &spray_grid},
                           {{"time_s", fmt(s.time)},
                            {"snapshot", std::to_string(s.index)},
                            {"link_length_m", fmt(fopt.link_length)},
                            {"min_particles", std::to_string(fopt.min_particles)},
                            {"source", "foisph fragments"}},
                           /*as_density=*/true);
      written.push_back(file_name);
    }
    history.add(s.index, s.time, std::move(set));
  }

  history.write_csv((o.run_dir / "fragments.csv").string());
  history.write_snapshot_csv((o.run_dir / "fragments_snapshots.csv").string());
  history.write_vtk((o.run_dir / "fragment_trajectories.vtk").string());
  written.insert(written.begin(), {"fragments.csv", "fragments_snapshots.csv", "fragment_trajectories.vtk"});

  const SnapshotFragments& last = history.snapshots().back();
  const Fragment* largest = nullptr;
  for (const Fragment& g : last.set.fragments)
    if (!largest || g.mass > largest->mass) largest = &g;
  const double removed = first_total - last.set.total_mass;

  nlohmann::json summary = {
      {"n_snapshots", history.snapshots().size()},
      {"link_length_m", fopt.link_length},
      {"min_particles", fopt.min_particles},
      {"voxel_m", voxel},
      {"pitch_m", pitch > 0.0 ? nlohmann::json(pitch) : nlohmann::json(nullptr)},
      {"pitch_source", pitch_how},
      {"last_snapshot", last.snapshot},
      {"last_time_s", last.time},
      {"n_fragments", last.set.fragments.size()},
      {"largest_fragment_kg", largest ? largest->mass : 0.0},
      {"largest_fragment_id", largest ? nlohmann::json(largest->id) : nlohmann::json(nullptr)},
      {"fragment_mass_kg", last.set.fragment_mass()},
      {"spray_mass_kg", last.set.spray_mass},
      {"n_spray_particles", last.set.n_spray_particles},
      {"total_mass_kg", last.set.total_mass},
      {"first_total_mass_kg", first_total},
      {"removed_mass_kg", removed},
      {"max_balance_rel_error", worst_balance},
      {"n_trajectories", history.trajectories().size()},
  };
  summary["grid_cross_check"] = {
      {"method", "particles rasterised as 2x2x2 voxel stencils, OpenVDB tools::segmentActiveVoxels"},
      {"rule",
       "voxel = link length (1 + 1e-6); every cell-list component lies in one grid component; a grid component "
       "joins cell-list components only through particles closer than sqrt(17) voxels"},
      {"voxel_m", last_check.checked ? nlohmann::json(last_check.voxel) : nlohmann::json(nullptr)},
      {"merge_bound_m",
       last_check.checked ? nlohmann::json(kGridMergeBoundVoxels * last_check.voxel) : nlohmann::json(nullptr)},
      {"snapshots_checked", n_checked},
      {"snapshots_outside_rule", n_outside_rule},
      {"last_checked", last_check.checked},
      {"last_skipped_reason", last_check.skipped_reason},
      {"n_components_cell_list", last_check.n_components_cell_list},
      {"n_components_grid", last_check.n_components_grid},
      {"n_fragments_cell_list", last_check.n_fragments_cell_list},
      {"n_fragments_grid", last_check.n_fragments_grid},
      {"n_cell_list_split", last_check.n_cell_list_split},
      {"n_grid_merging", last_check.n_grid_merging},
      {"n_merges_beyond_bound", last_check.n_merges_beyond_bound},
      {"partitions_identical", last_check.identical()},
      {"partitions_within_rule", last_check.within_rule()},
  };
  if (probe) {
    probe->write_history_csv((o.run_dir / "ingestion.csv").string());
    probe->grid().write((o.run_dir / "ingestion.vdb").string(),
                        {{"source", "foisph fragments --probe"}, {"quantity", "mass crossing the probe plane"}});
    written.insert(written.end(), {"ingestion.csv", "ingestion.vdb"});
    summary["ingested_core_kg"] = probe->core_mass();
    summary["ingested_bypass_kg"] = probe->bypass_mass();
    summary["ingested_outside_kg"] = probe->outside_mass();
    summary["ingested_core_fraction"] = first_total > 0.0 ? probe->core_mass() / first_total : 0.0;
    summary["ingestion_method"] = "crossings between snapshots, interpolated linearly";
  }
  {
    const fs::path p = o.run_dir / "fragments_summary.json";
    std::ofstream f(p);
    f << summary.dump(2) << '\n';
    if (!f) throw std::runtime_error("cannot write " + p.string());
    written.push_back("fragments_summary.json");
  }

  bool plotted = false;
  const std::string python = shell_quote(FOISPH_FRAGMENTS_PYTHON);
  if (!o.no_plot && std::system((python + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) == 0) {
    const std::string cmd = python + " " + shell_quote(FOISPH_PLOT_FRAGMENTS_SCRIPT) + " " +
                            shell_quote(o.run_dir.string()) + " >/dev/null";
    plotted = std::system(cmd.c_str()) == 0;
    if (plotted)
      written.push_back("fragments.png");
    else
      std::cerr << "foisph fragments: plot failed (" << cmd << ")\n";
  }

  std::cout << "foisph fragments " << o.run_dir.string() << "\n"
            << "  " << history.snapshots().size() << " snapshots (t = " << fmt(history.snapshots().front().time)
            << " .. " << fmt(last.time) << " s); link length " << fmt(fopt.link_length) << " m";
  if (pitch > 0.0) std::cout << " (pitch " << fmt(pitch) << " m from " << pitch_how << ")";
  std::cout << ", min particles " << fopt.min_particles << ", voxel " << fmt(voxel) << " m\n"
            << "  last snapshot " << last.snapshot << ": " << last.set.fragments.size() << " fragments, largest "
            << fmt(largest ? largest->mass : 0.0) << " kg";
  if (largest) std::cout << " (id " << largest->id << ", " << largest->n_particles << " particles)";
  std::cout << ", spray " << fmt(last.set.spray_mass) << " kg (" << last.set.n_spray_particles << " particles)\n"
            << "  mass balance: fragments + spray = " << fmt(last.set.fragment_mass() + last.set.spray_mass)
            << " kg, total " << fmt(last.set.total_mass) << " kg (worst relative error over snapshots "
            << fmt(worst_balance) << "); first snapshot " << fmt(first_total) << " kg, removed since " << fmt(removed)
            << " kg\n"
            << "  " << history.trajectories().size() << " trajectories\n";
  if (last_check.checked)
    std::cout << "  grid cross-check (OpenVDB, voxel " << fmt(last_check.voxel)
              << " m): " << last_check.n_fragments_grid << " fragments in " << last_check.n_components_grid
              << " components vs " << last_check.n_fragments_cell_list << " in " << last_check.n_components_cell_list
              << " (cell list); partitions "
              << (last_check.identical()     ? "identical"
                  : last_check.within_rule() ? "agree within the rule"
                                             : "DISAGREE")
              << "; " << n_outside_rule << " of " << n_checked << " snapshots outside the rule\n";
  else
    std::cout << "  grid cross-check skipped on the last snapshot: " << last_check.skipped_reason << '\n';
  if (probe)
    std::cout << "  ingestion (crossings between snapshots): core " << fmt(probe->core_mass()) << " kg ("
              << fmt(first_total > 0.0 ? 100.0 * probe->core_mass() / first_total : 0.0) << "% of " << fmt(first_total)
              << " kg), bypass " << fmt(probe->bypass_mass()) << " kg, outside the outer radius "
              << fmt(probe->outside_mass()) << " kg\n";
  std::cout << "  wrote";
  for (const std::string& w : written) std::cout << ' ' << w;
  std::cout << (!o.no_plot && !plotted ? " (no plot: matplotlib not available)" : "") << '\n';
  return 0;
}

}  // namespace

std::string fragments_usage() {
  return "usage: foisph fragments RUNDIR [--link-length L] [--pitch P] [--min-particles N] [--voxel V]\n"
         "                             [--vdb last|all|I,J,...] [--probe X,Y,Z,NX,NY,NZ,RS,RO] [--no-plot]\n"
         "  --link-length L   particles closer than L [m] belong to one fragment (> 0; default 1.5 x pitch)\n"
         "  --pitch P         particle spacing [m] for defaults (> 0; default from summary.json pitch_m,\n"
         "                    else median (m/rho)^(1/3) of the first snapshot)\n"
         "  --min-particles N smaller components count as spray (integer >= 1; default 5)\n"
         "  --voxel V         voxel of the fragment mass-density .vdb [m] (>= 1.5e-5; default pitch)\n"
         "  --vdb WHICH       snapshots written as fragments_NNNNNN.vdb (default last)\n"
         "  --probe ...       ingestion plane through (X,Y,Z) with normal (NX,NY,NZ); mass crossing it along\n"
         "                    the normal between snapshots counts as core inside radius RS of the axis,\n"
         "                    bypass out to RO (m; 0 <= RS <= RO): ingestion.csv, ingestion.vdb\n"
         "  --no-plot         skip fragments.png\n"
         "  Every snapshot is also segmented on an OpenVDB grid (voxel = link length) as a cross-check of the\n"
         "  cell-list finder: grid_cross_check in fragments_summary.json, a warning when they disagree.\n";
}

void add_fragments_command(cli::CommandLine& line) {
  auto o = std::make_shared<Options>();
  CLI::App& app = line.add_command("fragments", fragments_usage(), [o] {
    try {
      return run(*o);
    } catch (const cli::UsageError&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "foisph fragments: " << e.what() << '\n';
      return 1;
    }
  });
  app.add_option("RUNDIR", o->run_dir);
  cli::positive_number(app.add_option("--link-length", o->link_length), "a length in m");
  cli::positive_number(app.add_option("--pitch", o->pitch), "a length in m");
  cli::positive_number(app.add_option("--voxel", o->voxel), "a length in m", kMinVoxel,
                       "OpenVDB's smallest voxel: voxel^3 >= 3e-15 m^3");
  cli::whole_number(app.add_option("--min-particles", o->min_particles), 1);
  app.add_option("--vdb", o->vdb);
  app.add_option("--probe", o->probe_text);
  app.add_flag("--no-plot", o->no_plot);
}

int fragments_command(const std::vector<std::string>& args) {
  cli::CommandLine line;
  add_fragments_command(line);
  return line.run_command("fragments", args);
}

}  // namespace foisph::fragments
