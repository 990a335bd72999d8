#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "cases/ingestion/mass_grid.h"

namespace foisph::ingestion {

/// Where a crossing lies on the probe plane, by its distance r from the
/// probe axis (the line through point along normal).
enum class Region : std::uint8_t {
  core,     ///< r < splitter_radius
  bypass,   ///< splitter_radius <= r < outer_radius
  outside,  ///< r >= outer_radius: recorded apart, neither core nor bypass
};

struct IngestionProbeParams {
  std::string name = "ingestion";
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< on the plane, on the axis [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< crossing direction (normalised on use)
  double splitter_radius = 0.0;                       ///< core/bypass boundary [m], >= 0
  double outer_radius = 0.0;                          ///< bypass outer edge [m], >= splitter_radius
  double voxel_size = 1.0e-3;                         ///< crossing-mass grid voxel [m], > 0
};

/// Counts the mass that crosses a plane in the direction of its normal,
/// split into core and bypass by an annulus around the probe axis (e.g. the
/// core inlet inside the splitter radius behind a fan). A particle counts
/// once, at its first crossing from the negative to the non-negative side
/// of the plane, into exactly one region; its mass is also deposited in a
/// sparse grid at the crossing point, interpolated linearly between the
/// positions of the two calls that bracket the crossing.
class IngestionProbe {
 public:
  /// One row of the history: cumulative masses after an update() [s, kg].
  struct Sample {
    double time;
    double core_kg;
    double bypass_kg;
    double outside_kg;
  };

  /// Throws std::invalid_argument for a zero normal, negative or unordered
  /// radii, or a non-positive voxel size.
  explicit IngestionProbe(const IngestionProbeParams& params);

  /// Call every step or output interval with the current particles (ids are
  /// original particle ids; particles may be absent from later calls). The
  /// first call, and the first call that sees a new id, only records sides.
  void update(double time, std::span<const std::uint32_t> ids, std::span<const Eigen::Vector3d> positions,
              std::span<const double> masses);

  /// Signed distance of x from the plane along the unit normal [m].
  double signed_distance(const Eigen::Vector3d& x) const;
  /// Region of a point on (or projected onto) the plane.
  Region region(const Eigen::Vector3d& x) const;

  double core_mass() const { return core_kg_; }
  double bypass_mass() const { return bypass_kg_; }
  double outside_mass() const { return outside_kg_; }
  std::size_t n_core() const { return n_core_; }
  std::size_t n_bypass() const { return n_bypass_; }
  std::size_t n_outside() const { return n_outside_; }
  const std::vector<Sample>& history() const { return history_; }
  /// Crossing mass per voxel (core, bypass and outside crossings alike).
  const MassGrid& grid() const { return grid_; }
  const IngestionProbeParams& params() const { return params_; }

  /// The history as CSV: time_s, core_kg, bypass_kg, outside_kg. Throws
  /// std::runtime_error when the file cannot be written.
  void write_history_csv(const std::string& path) const;

  /// (name, values) pairs, every value held exactly (ids and flags as
  /// doubles): the same type as a shell part's saved state.
  using NamedArrays = std::vector<std::pair<std::string, std::vector<double>>>;
  /// Everything update() keeps between calls, as arrays whose names start
  /// with `prefix`: each particle's last position and side, whether it was
  /// counted, the crossings in the order they were counted and the history.
  void save_state(const std::string& prefix, NamedArrays& out) const;
  /// Puts a saved state back into a probe built from the same parameters
  /// and never updated. The crossings are replayed in their order, so the
  /// masses and the grid are those of the run that saved them, bit for bit.
  /// Throws std::invalid_argument naming a missing or mis-sized array.
  void restore_state(const std::string& prefix, const NamedArrays& saved);

 private:
  // Per original id: last position and side, and whether it was counted.
  struct Track {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double distance = 0.0;
    bool seen = false;
    bool counted = false;
  };

  // A counted crossing: where it met the plane, its mass and region.
  struct Crossing {
    Eigen::Vector3d x;
    double m;
    Region region;
  };

  IngestionProbeParams params_;
  Eigen::Vector3d unit_normal_;
  Track& track(std::uint32_t id);
  void count(const Crossing& c);

  // Ids below dense_limit_ (fixed at the first update, a few times the
  // particle count) index a vector; any larger id goes to a hash map, so a
  // stray huge id cannot blow up memory.
  std::size_t dense_limit_ = 0;
  std::vector<Track> dense_;
  std::unordered_map<std::uint32_t, Track> sparse_;
  MassGrid grid_;
  double core_kg_ = 0.0, bypass_kg_ = 0.0, outside_kg_ = 0.0;
  std::size_t n_core_ = 0, n_bypass_ = 0, n_outside_ = 0;
  std::vector<Crossing> crossings_;  // kept for a restart (a few per particle at most)
  std::vector<Sample> history_;
};

}  // namespace foisph::ingestion
