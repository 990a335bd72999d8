#include "cases/scene_keys.h"

#include <cmath>
#include <filesystem>

namespace foisph::cases {

namespace {

using schema::Range;
using D = schema::Dimension;

// What the run is: its name and length.
const schema::ParameterSchema& run_identity_schema() {
  static const schema::ParameterSchema s = [] {
    schema::ParameterSchema p("[run]");
    p.optional_string("name", {}, "run name, used for the output folder (default: the scene file's stem)")
        .required_real("end_time", D::time, Range::positive(), "simulated time");
    return p;
  }();
  return s;
}

// How the loop steps: the integrator, the step's growth and guard, the domain.
const schema::ParameterSchema& time_loop_schema() {
  static const schema::ParameterSchema s = [] {
    const RunSettings d;
    schema::ParameterSchema p("[run]");
    p.string("integrator", d.integrator, {"leapfrog", "velocity_verlet"},
             "time integrator (leapfrog = drift-kick-drift; scenes with [[shell]] parts use velocity_verlet)")
        .real("first_step_factor", D::dimensionless, d.first_step_factor, Range::open_closed(0, 1),
              "first dt = factor * CFL estimate (safe first step)")
        .real("max_dt_growth", D::dimensionless, d.max_dt_growth, Range::open_closed(1, 2), "dt_{n+1} <= growth * dt_n")
        .real("min_dt_fraction", D::dimensionless, d.min_dt_fraction, Range::open(0, 1),
              "abort when dt < fraction * first dt")
        .vector3("domain_min", D::length, d.domain_min, "lower corner of the domain; particles outside are removed")
        .vector3("domain_max", D::length, d.domain_max, "upper corner of the domain")
        .string_list("periodic", d.periodic, {"x", "y", "z"},
                     "axes on which the domain box is periodic (domain_min/max finite on them); none by default");
    return p;
  }();
  return s;
}

const std::vector<std::string> kSnapshotFields{"velocity",         "density",     "pressure",    "energy",
                                               "smoothing_length", "sound_speed", "acceleration"};

}  // namespace

const schema::ParameterSchema& run_schema() {
  static const schema::ParameterSchema s = [] {
    schema::ParameterSchema p("[run]");
    p.include(run_identity_schema())
        .include(sph::run_schema())
        .include(shells::run_schema())
        .include(time_loop_schema());
    return p;
  }();
  return s;
}

const schema::ParameterSchema& output_schema() {
  static const schema::ParameterSchema s = [] {
    const OutputSettings d;
    schema::ParameterSchema p("[output]");
    p.real("snapshot_interval", D::time, d.snapshot_interval, Range::non_negative(),
           "time between particle snapshots; 0 = only the final state")
        .string_list("fields", d.fields, kSnapshotFields, "particle fields written to snapshots")
        .integer("history_every", d.history_every, Range::closed(1, 1e9), "write a history.csv row every N steps")
        .real("filter_cutoff", D::frequency, d.filter_cutoff, Range::non_negative(),
              "low-pass cutoff for the filtered peak force; 0 = none")
        .real("peak_window", D::time, d.peak_window, Range::positive(), "window for the averaged peak force")
        .boolean("plots", d.plots, "write PNG plots when matplotlib is present")
        .integer("restart_every", d.restart_every, Range::closed(1, 1e9),
                 "write restart.h5 at every N-th snapshot (and at the end and at an interrupt)");
    return p;
  }();
  return s;
}

RunSettings read_run(const toml::table& t, const schema::SceneSource& src, const std::string& path) {
  const schema::ParameterReader r(t, run_schema(), src, "run", "[run]");
  r.check_keys();
  RunSettings s;
  const auto name = r.optional_string("name");
  s.name = name ? *name : std::filesystem::path(path).stem().string();
  if (name) {
    schema::check_name(r, "name", s.name, /*allow_dot=*/true);
    // The run directory is runs/<name>: "." and ".." would write the run into runs/ or the working directory.
    if (s.name == "." || s.name == "..")
      r.fail_value("name", "must not be \".\" or \"..\" (it names the run directory runs/<name>)");
    if (s.name.size() > kMaxNameLength)
      r.fail_value("name", "is " + std::to_string(s.name.size()) + " characters long; at most " +
                               std::to_string(kMaxNameLength) + " are allowed");
  }
  s.end_time = r.real("end_time");
  static_cast<sph::SphRunSettings&>(s) = sph::read_run_settings(r);
  static_cast<shells::ShellRunSettings&>(s) = shells::read_run_settings(r);
  s.integrator = r.string("integrator");
  s.first_step_factor = r.real("first_step_factor");
  s.max_dt_growth = r.real("max_dt_growth");
  s.min_dt_fraction = r.real("min_dt_fraction");
  s.domain_min = r.vector3("domain_min");
  s.domain_max = r.vector3("domain_max");
  for (int k = 0; k < 3; ++k)
    if (!(s.domain_min[k] < s.domain_max[k]))
      r.fail_value("domain_max", "every component must exceed domain_min's (" + schema::format_number(s.domain_min[k]) +
                                     " m in " + "xyz"[k] + ")");
  s.periodic = r.string_list("periodic");
  for (std::size_t i = 0; i < s.periodic.size(); ++i) {
    const int k = s.periodic[i][0] - 'x';
    for (std::size_t j = 0; j < i; ++j)
      if (s.periodic[j] == s.periodic[i]) r.fail_value("periodic", "names axis \"" + s.periodic[i] + "\" twice");
    // The defaults (+-1e30 m) mean "unbounded": a periodic axis needs the box's faces.
    if (!(std::abs(s.domain_min[k]) < 1e30 && std::abs(s.domain_max[k]) < 1e30))
      r.fail_value("periodic", std::string("periodic axis ") + "xyz"[k] +
                                   " needs a finite domain: set run.domain_min and run.domain_max on it");
  }
  return s;
}

OutputSettings read_output(const toml::table& t, const schema::SceneSource& src) {
  const schema::ParameterReader r(t, output_schema(), src, "output", "[output]");
  r.check_keys();
  OutputSettings s;
  s.snapshot_interval = r.real("snapshot_interval");
  s.fields = r.string_list("fields");
  s.history_every = static_cast<int>(r.integer("history_every"));
  s.filter_cutoff = r.real("filter_cutoff");
  s.peak_window = r.real("peak_window");
  s.plots = r.boolean("plots");
  s.restart_every = static_cast<int>(r.integer("restart_every"));
  return s;
}

}  // namespace foisph::cases
