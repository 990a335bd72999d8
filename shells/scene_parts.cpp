#include "shells/scene_parts.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "shells/mesh.h"
#include "shells/running_twist.h"

namespace foisph::shells {

namespace {

std::string format_fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

/// Largest |twist of a spanwise row at positions x - the twist the blade spec asks for|, degrees.
double max_twist_error(const ShellPartSpec& spec, std::span<const Eigen::Vector3d> x) {
  const auto& blade = std::get<FanBlade>(spec.geometry);
  const std::vector<double> twist = blade_row_twist_deg(blade, x);
  const std::vector<double> requested = blade_design_twist_deg(blade);
  double worst = 0.0;
  for (std::size_t j = 0; j < twist.size(); ++j) worst = std::max(worst, std::abs(twist[j] - requested[j]));
  return worst;
}

}  // namespace

std::vector<BuiltScenePart> build_scene_parts(const std::vector<ScenePart>& scene_parts, const PreloadStore& store,
                                              const std::function<void(const std::string&)>& log) {
  std::vector<BuiltScenePart> built;
  auto say = [&log](const std::string& line) {
    if (log) log(line);
  };
  const MaterialLibrary library = builtin_materials();
  struct GroupPreload {
    PreloadState state;
    Eigen::Vector3d radial;  ///< of the blade it was relaxed for (generated blades)
    double row_angle = 0.0;  ///< of the part it was relaxed for (meshed parts, ScenePart::row_angle)
    bool from_file = false;  ///< read from the preload file, not relaxed in this run
  };
  std::map<std::string, GroupPreload> group_preload;
  auto build = [&](const ScenePart& s, const ShellPartSpec& spec) {
    try {
      return build_shell_model(spec, library);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(s.where + ": [[shell]] '" + s.part.name + "': " + e.what());
    }
  };
  for (const ScenePart& s : scene_parts) {
    ShellPartSpec spec = s.part;
    const bool running_twist = s.twist_shape == TwistShape::running;
    auto twist_correction = [&spec]() -> std::vector<double>& {
      return std::get<FanBlade>(spec.geometry).twist_correction_deg;
    };
    // The blades of a row are built to the manufactured twist found for the first.
    if (const auto g = group_preload.find(s.group); running_twist && !s.group.empty() && g != group_preload.end())
      twist_correction() = g->second.state.twist_correction_deg;
    built.push_back({build(s, spec)});
    const FanBlade* blade = std::get_if<FanBlade>(&s.part.geometry);
    const double omega = s.part.rotation ? s.part.rotation->omega : 0.0;  // blades only
    ShellModel& m = built.back().model;
    BuiltScenePart& out = built.back();
    if (omega != 0.0) {
      // Rotating parts start from the steady centrifugal state (docs/physics.md §6,
      // source §4.6); without it the stress oscillates and never damps.
      if (s.preload.enabled) {
        // The blades of a row are one blade turned about the axis: relax the
        // first and turn its steady state to the others (the point states
        // are in co-rotational element frames, unchanged by a rigid turn).
        auto first = group_preload.find(s.group);
        if (s.group.empty() || first == group_preload.end()) {
          // The file's fingerprint: the table, and what the built part's
          // material constants show (mass; stable step, from E / rho).
          std::ostringstream fingerprint;
          fingerprint.precision(17);
          fingerprint << s.preload.table_text << "\nnodes " << m.n_nodes() << " elements " << m.n_elements() << " mass "
                      << m.total_mass() << " dt " << m.stable_time_step();
          std::optional<PreloadState> cached;
          if (!s.preload.file.empty()) cached = store.read(s.preload.file, fingerprint.str());
          const bool from_file = cached.has_value();
          const std::string who = "[[shell]] '" + (s.group.empty() ? s.part.name : s.group) + "'";
          if (from_file) say(who + ": preload read from " + s.preload.file);
          if (!from_file) {
            const RelaxationSettings relax = s.preload.relaxation;
            RunningTwist found;
            RunningTwistSettings search;
            if (running_twist) {
              say(who + ": finding the manufactured twist that turns into the requested one");
              search.on_relaxation = [&](int k, const std::vector<double>& error) {
                double worst = 0.0;
                for (double e : error) worst = std::max(worst, std::abs(e));
                say("  relaxation " + std::to_string(k) + ": largest row twist error " + format_fixed(worst, 2) +
                    " deg");
              };
              found = preload_to_running_twist(spec, library, relax, search);
              cached = found.state;
            } else {
              say(who + ": relaxing the centrifugal preload");
              cached = centrifugal_preload(m, relax);
            }
            if (!cached->relaxation.converged)
              throw std::invalid_argument(s.where + ": [[shell]] '" + s.part.name +
                                          "': centrifugal preload did not converge in " +
                                          std::to_string(cached->relaxation.steps) + " steps (kinetic energy ratio " +
                                          std::to_string(cached->relaxation.ke_ratio) + ")");
            if (running_twist && !found.converged)
              throw std::invalid_argument(s.where + ": [[shell]] '" + s.part.name +
                                          "': twist_shape = \"running\": after " + std::to_string(found.iterations) +
                                          " relaxations the running twist is still " +
                                          format_fixed(found.max_error_deg, 2) + " deg off (" +
                                          format_fixed(search.tolerance_deg, 2) + " deg allowed)");
            if (!s.preload.file.empty()) store.write(s.preload.file, fingerprint.str(), *cached);
          }
          if (running_twist) {
            if (cached->twist_correction_deg.empty())
              throw std::runtime_error(s.preload.file +
                                       ": preload file holds no manufactured twist for a blade with "
                                       "twist_shape = \"running\" (remove it to relax again)");
            twist_correction() = cached->twist_correction_deg;
            m = build(s, spec);
          }
          first = group_preload
                      .insert_or_assign(s.group, GroupPreload{std::move(*cached),
                                                              blade ? blade->e_radial : Eigen::Vector3d::Zero(),
                                                              s.row_angle, from_file})
                      .first;
        }
        PreloadState pre = first->second.state;
        // The hub (a generated blade's is its hub_centre and e_axis); a
        // generated copy carries its turn in its radial, a meshed one in row_angle.
        const RigidRotationBoundary& hub = *s.part.rotation;
        const Eigen::Vector3d& axis = hub.axis;
        double angle = s.row_angle - first->second.row_angle;
        if (blade) {
          const Eigen::Vector3d radial = blade->e_radial, r1 = first->second.radial;
          angle = std::atan2(r1.cross(radial).dot(axis), r1.dot(radial));
        }
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, axis).toRotationMatrix();  // axis: a unit vector (scene_keys)
        const Eigen::Vector3d& c = hub.axis_point;
        for (Eigen::Vector3d& x : pre.x) x = c + turn * (x - c);
        apply_preload(m, pre);
        if (blade) out.running_twist_error_deg = max_twist_error(spec, pre.x);
        out.preload_steps = first->second.from_file ? 0 : pre.relaxation.steps;
        out.preload_from_file = first->second.from_file;
      } else {
        m.set_rigid_rotation_velocity(s.part.rotation->axis_point, s.part.rotation->axis, omega);
      }
    }
  }
  return built;
}

}  // namespace foisph::shells
