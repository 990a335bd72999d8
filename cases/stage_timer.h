#pragma once
#include <array>
#include <chrono>
#include <string_view>

namespace foisph::cases {

/// The stages of one step (architecture.md "The step"); each run reports
/// the wall time spent in each, so a user sees what every effect costs.
enum class Stage { NeighbourSearch, Eos, SphRates, Shells, Contact, Integration, Output, Count };

inline constexpr std::array<std::string_view, static_cast<int>(Stage::Count)> kStageNames{
    "neighbour_search", "eos", "sph_rates", "shells", "contact", "integration", "output"};

class StageTimer {
 public:
  /// Adds the time until the returned guard is destroyed to `stage`.
  class Scope {
   public:
    Scope(StageTimer& timer, Stage stage) : timer_(timer), stage_(stage), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      timer_.seconds_[static_cast<int>(stage_)] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StageTimer& timer_;
    Stage stage_;
    std::chrono::steady_clock::time_point start_;
  };

  Scope time(Stage stage) { return Scope(*this, stage); }
  double seconds(Stage stage) const { return seconds_[static_cast<int>(stage)]; }

 private:
  std::array<double, static_cast<int>(Stage::Count)> seconds_{};
};

}  // namespace foisph::cases
