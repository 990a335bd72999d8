#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "sph/cell_list.h"
#include "sph/entry_arena.h"
#include "sph/particles.h"
#include "sph/periodic_box.h"

namespace foisph::sph {

/// Compressed rows of neighbour indices in blocks of rows (one per share of
/// the search a thread takes), all in one arena: a build writes each block
/// once, where the arena's next free entry is when the block is done, so
/// the list is never held twice (a joined copy doubled the list's memory at
/// every build). Row i is the span
/// arena[block_begin[i / kRowsPerBlock] + begin[i] .. + count[i]).
struct BlockedRows {
  static constexpr std::size_t kRowsPerBlock = 512;
  EntryArena arena;
  std::vector<std::size_t> block_begin;
  std::vector<std::uint32_t> begin, count;
  std::size_t n_entries = 0;

  std::span<const std::uint32_t> row(std::size_t i) const {
    return {arena.data() + block_begin[i / kRowsPerBlock] + begin[i], count[i]};
  }
  std::size_t rows() const { return count.size(); }
  bool empty() const { return count.empty(); }
  std::size_t entries() const { return n_entries; }
  void clear() {  // keeps the arena's reservation for the next build
    block_begin.clear();
    begin.clear();
    count.clear();
    n_entries = 0;
  }
};

/// Verlet neighbour list in compressed-row form, built from a cell list
/// with a skin so it can be reused for several steps (architecture.md
/// "The step", stage 1). Pairs are listed from both sides, so a gather
/// loop over i writes only particle i (thread-count independent results).
class NeighbourList {
 public:
  /// The box whose periodic axes the search wraps across; takes effect at
  /// the next build or restore, which throw std::invalid_argument if a
  /// periodic axis is narrower than two neighbour radii (2 (2 h_max + skin)).
  /// With periodic axes, pairs across a periodic face are listed too, and
  /// the rate loops take their minimum-image separation from this box (the
  /// list stores indices only).
  void set_periodic_box(const PeriodicBox& box) { box_ = box; }
  const PeriodicBox& periodic_box() const { return box_; }

  /// Sorts the particles by cell (permuting every array of `particles`),
  /// then lists all pairs closer than 2 h_max + skin.
  void build(ParticleSet& particles, double skin);

  /// Takes the reference state of the last build (positions in the
  /// particles' current order, h_max) and lists the pairs from it without
  /// reordering: the list the build made, so a restarted run sums its pairs
  /// in the same order and rebuilds exactly when the uninterrupted one did.
  /// A reference of another size (particles removed since the build)
  /// leaves the list empty, so the next needs_rebuild asks for a build.
  void restore(const ParticleSet& particles, double skin, const std::vector<Vec3>& x_at_build, double h_max_at_build,
               std::size_t n_builds);

  const std::vector<Vec3>& reference_positions() const { return x_at_build_; }
  double reference_h_max() const { return h_max_at_build_; }

  /// True when some pair may have come inside the kernel support without
  /// being listed: relative displacement since the build plus the growth
  /// of h_max has used up the skin. Displacements are taken by minimum
  /// image, so a particle wrapped across a periodic face has moved by its
  /// step, not by the box length; a particle that has moved a quarter of the
  /// box along a periodic axis forces a rebuild (beyond half the box a
  /// minimum-image displacement would be ambiguous).
  bool needs_rebuild(const ParticleSet& particles) const;

  /// Fixed boundary particles (sph/wall_particles.h) to list beside the
  /// fluid pairs: each build or restore also lists, for every fluid
  /// particle, the wall particles within its radius, and for every wall
  /// particle the fluid particles within it (the radius covers
  /// 2 max(h_max, wall h_max) + skin); needs_rebuild then also watches each
  /// particle's own displacement. Takes effect at the next build.
  void set_walls(std::span<const Vec3> x, double h_max);

  /// Wall particles near fluid particle i (empty without walls).
  std::span<const std::uint32_t> walls_near(std::size_t i) const {
    if (walls_near_.empty()) return {};
    return walls_near_.row(i);
  }
  /// Fluid particles near wall particle w.
  std::span<const std::uint32_t> fluid_near_wall(std::size_t w) const {
    if (fluid_near_wall_.empty()) return {};
    return fluid_near_wall_.row(w);
  }
  std::size_t n_wall_particles() const { return wall_x_.size(); }

  std::span<const std::uint32_t> neighbours(std::size_t i) const { return pairs_.row(i); }
  std::size_t n_pairs() const { return pairs_.entries(); }
  std::size_t n_builds() const { return n_builds_; }
  bool empty() const { return pairs_.empty(); }

 private:
  void list_pairs(const std::vector<Vec3>& x, double radius);

  PeriodicBox box_;
  CellList cells_;
  BlockedRows pairs_;
  std::vector<Vec3> x_at_build_;
  std::vector<Vec3> wall_x_;
  double wall_h_max_ = 0.0;
  BlockedRows walls_near_, fluid_near_wall_;  // fluid -> walls, walls -> fluid
  double h_max_at_build_ = 0.0;
  double skin_ = 0.0;
  std::size_t n_builds_ = 0;
};

}  // namespace foisph::sph
