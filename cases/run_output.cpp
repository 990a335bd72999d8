#include "cases/run_output.h"

#include <cerrno>
#include <stdexcept>

#include "cases/output_error.h"
#include "cases/particle_snapshots.h"
#include "cases/restart_file.h"
#include "cases/run_directory.h"
#include "cases/shell_stage.h"
#include "cases/simulation.h"

namespace foisph::cases {

void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& json) {
  write_file_atomically(path, [&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

RunOutput::RunOutput(std::filesystem::path directory, std::size_t resume_snapshots)
    : dir_(std::move(directory)), resume_snapshots_(resume_snapshots) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create output directory " + dir_.string() + ": " + ec.message());
  if (resume_snapshots_ > 0) ParticleSnapshotWriter::read_index(dir_ / "particles.h5", resume_snapshots_);
}

void RunOutput::flush_history() {
  errno = 0;
  if (std::fflush(history_) != 0 || std::ferror(history_)) throw_output_failed(dir_ / "history.csv", "write failed");
}

RunOutput::~RunOutput() {
  if (history_) std::fclose(history_);
}

void RunOutput::begin(const Simulation& sim) {
  const OutputSettings& out = sim.scene().output;
  snapshots_ = std::make_unique<ParticleSnapshotWriter>(dir_ / "particles.h5", dir_ / "particles.xdmf", out.fields,
                                                        resume_snapshots_);
  // The new history (with the restored rows when continuing) replaces the
  // old file only once written: the stream stays open on the renamed file.
  const std::filesystem::path tmp = dir_ / "history.csv.tmp";
  errno = 0;
  history_ = std::fopen(tmp.c_str(), "w");
  if (!history_) throw_output_failed(tmp, "cannot create");
  write_history_header(sim);
  write_history_rows(sim);
  flush_history();
  commit_file(tmp, dir_ / "history.csv");
  if (resume_snapshots_ > 0) {  // continuing: next snapshot after the restart time
    if (const ShellStage* shells = sim.shells()) shells->resume_snapshots(dir_, resume_snapshots_);
    last_snapshot_time_ = sim.time();
    restart_step_ = sim.steps();  // restart.h5 holds this state
    // The sum after_step makes, interval by interval (not interval times a
    // count, which may round the other way), so snapshots fall on the steps
    // of the uninterrupted run.
    next_snapshot_time_ = out.snapshot_interval;
    if (out.snapshot_interval > 0.0) schedule_snapshot_after(sim.time(), out.snapshot_interval);
    return;
  }
  if (out.snapshot_interval > 0.0) {
    write_snapshot(sim);
    next_snapshot_time_ = out.snapshot_interval;
  }
}

void RunOutput::write_history_header(const Simulation& sim) {
  std::fprintf(history_, "# foisph history: forces at step midpoints (N), energies at step ends (J)\n");
  std::fprintf(history_, "time_s,dt_s,force_N");
  for (const auto& w : sim.walls()) std::fprintf(history_, ",force_%s_N", w.name.c_str());
  for (const auto& w : sim.walls())
    if (w.pressure_disc_radius > 0.0) std::fprintf(history_, ",disc_pressure_%s_Pa", w.name.c_str());
  if (const ShellStage* shells = sim.shells()) {
    for (std::size_t k = 0; k < shells->n_parts(); ++k)
      std::fprintf(history_, ",force_%s_N", shells->part_name(k).c_str());
    for (std::size_t k = 0; k < shells->n_parts(); ++k)
      if (shells->spinning(k)) std::fprintf(history_, ",torque_%s_N_m", shells->part_name(k).c_str());
  }
  // The energy budget (docs/contact/README.md "Energy budget"): total_J =
  // kinetic + internal + contact_spring + contact_damper + contact_friction
  // + removed (+ the shells' energies) - contact_stiffening (what time-step
  // springs gained from their k changing with dt); viscous_heat_J is a part
  // of internal_J, contact_J minus the work of every contact force.
  std::fprintf(history_, ",kinetic_J,internal_J,contact_J,total_J");
  std::fprintf(history_,
               ",contact_spring_J,contact_damper_J,contact_friction_J,viscous_heat_J,removed_J,contact_stiffening_J");
  // Shell energies after the particle columns (shell-less files are unchanged).
  if (sim.shells()) std::fprintf(history_, ",shell_kinetic_J,shell_internal_J,hourglass_J,eroded_J");
  if (const ShellStage* shells = sim.shells())
    for (const std::string& name : shells->monitors().column_names()) std::fprintf(history_, ",%s", name.c_str());
  std::fprintf(history_, "\n");
}

void RunOutput::write_history_rows(const Simulation& sim) {
  const History& H = sim.history();
  const std::size_t every = static_cast<std::size_t>(std::max(1, sim.scene().output.history_every));
  for (; history_rows_written_ < H.time.size(); ++history_rows_written_) {
    const std::size_t n = history_rows_written_;
    if (n % every != 0 && n + 1 != H.time.size()) continue;
    std::fprintf(history_, "%.17g,%.17g,%.17g", H.time[n], H.dt[n], H.force[n]);
    for (const auto& series : H.wall_force) std::fprintf(history_, ",%.17g", series[n]);
    for (std::size_t w = 0; w < sim.walls().size(); ++w)
      if (sim.walls()[w].pressure_disc_radius > 0.0) std::fprintf(history_, ",%.17g", H.wall_disc_pressure[w][n]);
    for (const auto& series : H.shell_force) std::fprintf(history_, ",%.17g", series[n]);
    for (const auto& series : H.shell_torque)  // empty for parts that do not spin
      if (!series.empty()) std::fprintf(history_, ",%.17g", series[n]);
    std::fprintf(history_, ",%.17g,%.17g,%.17g,%.17g", H.kinetic[n], H.internal[n], H.contact[n], H.total[n]);
    std::fprintf(history_, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", H.spring[n], H.damper[n], H.friction[n],
                 H.viscous_heat[n], H.removed[n], H.stiffening[n]);
    if (sim.shells())
      std::fprintf(history_, ",%.17g,%.17g,%.17g,%.17g", H.shell_kinetic[n], H.shell_internal[n], H.hourglass[n],
                   H.eroded[n]);
    for (const auto& series : H.shell_monitors) std::fprintf(history_, ",%.17g", series[n]);
    std::fprintf(history_, "\n");
  }
}

void RunOutput::write_snapshot(const Simulation& sim) {
  snapshots_->write(sim.particles(), sim.time(), sim.steps());
  if (const ShellStage* shells = sim.shells()) shells->write_snapshot(dir_, sim.time(), sim.steps());
  last_snapshot_time_ = sim.time();
}

void RunOutput::schedule_snapshot_after(double time, double interval) {
  while (next_snapshot_time_ <= time * (1.0 + 1e-9)) next_snapshot_time_ += interval;
}

void RunOutput::after_step(const Simulation& sim) {
  if (on_step) on_step(sim);
  write_history_rows(sim);
  if (sim.steps() % 200 == 0) flush_history();
  if (write_snapshot_if_due(sim)) {
    flush_history();
    if (++snapshots_since_restart_ >= static_cast<std::size_t>(sim.scene().output.restart_every)) write_restart(sim);
  }
}

bool RunOutput::write_snapshot_if_due(const Simulation& sim) {
  const double interval = sim.scene().output.snapshot_interval;
  if (!(interval > 0.0 && sim.time() >= next_snapshot_time_ * (1.0 - 1e-9))) return false;
  write_snapshot(sim);
  schedule_snapshot_after(sim.time(), interval);
  return true;
}

void RunOutput::write_restart(const Simulation& sim) {
  cases::write_restart(dir_ / "restart.h5", sim, scene_path, scene_overrides, scene_identity, snapshots_->count());
  snapshots_since_restart_ = 0;
  restart_step_ = sim.steps();
}

void RunOutput::finish(const Simulation& sim, const std::string& status, const std::string& reason) {
  if (history_) {
    write_history_rows(sim);
    flush_history();
  }
  // A sound state (the end, or an interrupt between steps; not a tripped
  // guard's) is written as a restart, so a stop loses nothing and a finished
  // run can be continued to a later end_time. An interrupt can come on a
  // step that reached a snapshot time before after_step saw it: that
  // snapshot is written first, as the uninterrupted run writes it. The
  // restart counts the snapshots before the final one below, which is off
  // the schedule and is dropped when the run is continued.
  if (snapshots_ && status != "aborted") {
    write_snapshot_if_due(sim);
    if (sim.steps() != restart_step_) write_restart(sim);
  }
  if (snapshots_ && sim.time() != last_snapshot_time_) write_snapshot(sim);
  for (std::size_t k = 0; k < sim.probes().size(); ++k) {
    const std::string name = sim.scene().probes[k].name;
    const ingestion::IngestionProbe& probe = sim.probes()[k];
    // Through a temporary file and a rename, like every other output; any
    // failure (the CSV stream, OpenVDB's IoError) is an output failure.
    auto write_through_tmp = [](const std::filesystem::path& path, const auto& write) {
      const std::filesystem::path tmp = path.string() + ".tmp";
      try {
        write(tmp.string());
      } catch (const std::exception& e) {
        throw OutputFailed(path.string() + ": " + e.what());
      }
      commit_file(tmp, path);
    };
    write_through_tmp(dir_ / (name + "_ingestion.csv"), [&](const std::string& p) { probe.write_history_csv(p); });
    write_through_tmp(dir_ / (name + "_ingestion.vdb"), [&](const std::string& p) {
      probe.grid().write(p, {{"units", "kg"}, {"probe", name}});
    });
  }
  RunSummary summary = sim.run_summary();
  summary.status = status;
  if (!reason.empty()) summary.reason = reason;
  summary.snapshots = snapshots_ ? snapshots_->count() : 0;
  if (summary_hook) summary_hook(summary, sim);
  write_json_atomically(dir_ / "summary.json", to_json(summary));
}

}  // namespace foisph::cases
