#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tools/fragments/fragments.h"

namespace foisph::fragments {

/// A fragment of the previous snapshot that shares particles with a
/// fragment of the current one.
struct ParentLink {
  std::uint32_t id = 0;      ///< the previous fragment's id
  std::size_t n_shared = 0;  ///< particles the two have in common
};

/// For each fragment of current, its parents in previous, primary first:
/// the primary parent is the previous fragment holding most of its
/// particles (always listed when any is shared); further parents (a merge)
/// are listed when they share at least min_shared particles. Order: shared
/// count descending, then id ascending.
std::vector<std::vector<ParentLink>> match_parents(const FragmentSet& previous, const FragmentSet& current,
                                                   std::size_t min_shared);

/// How a fragment relates to the previous snapshot.
enum class Event : std::uint8_t {
  appeared,      ///< no parent (first snapshot, or formed from spray)
  continued,     ///< one parent, which has no other child
  split,         ///< its primary parent is the primary parent of other fragments too
  merged,        ///< more than one parent
  split_merged,  ///< both of the above
};
const char* event_name(Event e);

/// Fragments of one snapshot with their links to the previous one.
struct SnapshotFragments {
  std::size_t snapshot = 0;  ///< index in the run (snapshot_NNNNNN)
  double time = 0.0;         ///< [s]
  FragmentSet set;
  std::vector<std::vector<ParentLink>> parents;  ///< per fragment, see match_parents
  std::vector<Event> events;                     ///< per fragment
  std::vector<std::uint32_t> tracks;             ///< per fragment: trajectory it belongs to
};

/// A trajectory: one fragment followed through the snapshots. A split
/// child (or a fragment that is not its primary parent's largest heir)
/// starts a new trajectory whose first point is the parent's centroid, so
/// the polylines branch where the fragment broke.
struct Trajectory {
  std::uint32_t id = 0;
  std::uint32_t first_fragment = 0;  ///< fragment id where it starts
  struct Point {
    std::size_t snapshot;
    double time;
    std::uint32_t fragment;
    double mass;
    Eigen::Vector3d centroid;
    Eigen::Vector3d velocity;
  };
  std::vector<Point> points;
};

/// Fragments of a run, snapshot after snapshot, matched by particle id.
class FragmentHistory {
 public:
  /// min_shared: particles a secondary parent must share to count (the
  /// fragment command uses min_particles).
  /// keep_particle_ids = false frees the particle and spray id lists of
  /// every snapshot but the last once the next one is matched, so a long
  /// run holds ids of two snapshots only.
  explicit FragmentHistory(std::size_t min_shared = 1, bool keep_particle_ids = true)
      : min_shared_(min_shared), keep_particle_ids_(keep_particle_ids) {}

  /// Appends a snapshot (in time order) and links it to the previous one.
  void add(std::size_t snapshot, double time, FragmentSet set);

  const std::vector<SnapshotFragments>& snapshots() const { return snapshots_; }
  const std::vector<Trajectory>& trajectories() const { return trajectories_; }

  /// fragments.csv: one row per fragment per snapshot.
  void write_csv(const std::string& path) const;
  /// Per-snapshot totals: fragment count, fragment and spray mass, balance.
  void write_snapshot_csv(const std::string& path) const;
  /// Legacy VTK POLYDATA: one polyline per trajectory (a vertex for a
  /// one-point trajectory), point data time, mass, fragment id, velocity.
  void write_vtk(const std::string& path) const;

 private:
  std::size_t min_shared_;
  bool keep_particle_ids_;
  std::vector<SnapshotFragments> snapshots_;
  std::vector<Trajectory> trajectories_;
};

}  // namespace foisph::fragments
