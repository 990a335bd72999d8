#pragma once
// Ingestion probes (architecture.md "The step", stage 7): planes that count
// the particle mass crossing them, core and bypass.
#include <vector>

#include "cases/ingestion/ingestion_probe.h"
#include "cases/stage.h"

namespace foisph::cases {

class ProbeStage : public Stage {
 public:
  /// `names`: the [[probe]] tables' names, for summary.json.
  ProbeStage(std::vector<ingestion::IngestionProbe> probes, std::vector<std::string> names)
      : Stage("probes"), probes_(std::move(probes)), names_(std::move(names)) {}
  void end_step(sph::ParticleSet& P, RunState& state) override {
    for (ingestion::IngestionProbe& probe : probes_) probe.update(state.time, P.id, P.x, P.m);
  }
  void summarise(nlohmann::json& j, const RunState&) const override {
    double core = 0.0, bypass = 0.0;
    nlohmann::json probes = nlohmann::json::object();
    for (std::size_t k = 0; k < probes_.size(); ++k) {
      core += probes_[k].core_mass();
      bypass += probes_[k].bypass_mass();
      probes[names_[k]] = {{"core_kg", probes_[k].core_mass()},
                           {"bypass_kg", probes_[k].bypass_mass()},
                           {"outside_kg", probes_[k].outside_mass()}};
    }
    j["ingested_core_kg"] = core;
    j["ingested_bypass_kg"] = bypass;
    j["ingestion_probes"] = probes;
  }
  const std::vector<ingestion::IngestionProbe>& probes() const { return probes_; }

  /// Each probe's tracks, crossings and history, its arrays named
  /// "probe.NAME." (restart files).
  void save_state(ingestion::IngestionProbe::NamedArrays& out) const {
    for (std::size_t k = 0; k < probes_.size(); ++k) probes_[k].save_state("probe." + names_[k] + ".", out);
  }
  /// Throws std::invalid_argument naming an array that is missing or does not fit.
  void restore_state(const ingestion::IngestionProbe::NamedArrays& saved) {
    for (std::size_t k = 0; k < probes_.size(); ++k) probes_[k].restore_state("probe." + names_[k] + ".", saved);
  }

 private:
  std::vector<ingestion::IngestionProbe> probes_;
  std::vector<std::string> names_;
};

}  // namespace foisph::cases
