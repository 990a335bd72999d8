#include "tools/fragments/grid_segmentation.h"

#include <cmath>
#include <mutex>

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetUtil.h>

namespace foisph::fragments {

namespace {

// A hair above the link length, so that double rounding of x / v cannot
// put two linked particles two voxels apart.
constexpr double kVoxelMargin = 1e-6;
constexpr double kMaxIndex = 268435456.0;  // 2^28

// Components of size >= min among labels 0 .. n_labels-1.
std::size_t count_at_least(const std::vector<std::uint32_t>& label, std::size_t n_labels, std::size_t min) {
  std::vector<std::size_t> size(n_labels, 0);
  for (std::uint32_t l : label) ++size[l];
  std::size_t n = 0;
  for (std::size_t s : size) n += s >= min;
  return n;
}

}  // namespace

std::optional<GridSegmentation> segment_on_grid(std::span<const Eigen::Vector3d> x, double link_length) {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
  GridSegmentation out;
  out.voxel = link_length * (1.0 + kVoxelMargin);
  std::vector<openvdb::Coord> cell(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d q = x[i] / out.voxel;
    if (!(q.cwiseAbs().maxCoeff() < kMaxIndex)) return std::nullopt;
    cell[i] =
        openvdb::Coord(static_cast<openvdb::Int32>(std::floor(q.x())), static_cast<openvdb::Int32>(std::floor(q.y())),
                       static_cast<openvdb::Int32>(std::floor(q.z())));
  }
  out.component.assign(x.size(), 0);
  if (x.empty()) return out;

  openvdb::BoolGrid occupied(false);
  {
    auto acc = occupied.getAccessor();
    for (const openvdb::Coord& c : cell)
      for (int dz = 0; dz <= 1; ++dz)
        for (int dy = 0; dy <= 1; ++dy)
          for (int dx = 0; dx <= 1; ++dx) acc.setValueOn(c.offsetBy(dx, dy, dz), true);
  }
  out.active_voxels = occupied.activeVoxelCount();

  std::vector<openvdb::BoolGrid::Ptr> segments;
  openvdb::tools::segmentActiveVoxels(occupied, segments);
  out.n_components = segments.size();

  // Label every active voxel with its segment, then read each particle's.
  openvdb::Int32Grid label(-1);
  auto write = label.getAccessor();
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (auto it = segments[s]->cbeginValueOn(); it; ++it) write.setValue(it.getCoord(), static_cast<int>(s));
  for (std::size_t i = 0; i < x.size(); ++i) out.component[i] = static_cast<std::uint32_t>(write.getValue(cell[i]));
  return out;
}

PartitionCheck check_partition(std::span<const Eigen::Vector3d> x, const FragmentOptions& options) {
  PartitionCheck check;
  const std::optional<GridSegmentation> grid = segment_on_grid(x, options.link_length);
  if (!grid) {
    check.skipped_reason = "a particle lies beyond 2^28 voxels of the origin";
    return check;
  }
  check.checked = true;
  check.voxel = grid->voxel;
  const std::vector<std::uint32_t> root = linked_components(x, options.link_length);
  const std::size_t n = x.size();
  const std::vector<std::uint32_t>& g = grid->component;

  // Cell-list labels renumbered 0 .. m-1 in order of first member.
  constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> cell_label(n), number(n, none);
  std::uint32_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (number[root[i]] == none) number[root[i]] = m++;
    cell_label[i] = number[root[i]];
  }
  check.n_components_cell_list = m;
  check.n_components_grid = grid->n_components;
  check.n_fragments_cell_list = count_at_least(cell_label, m, options.min_particles);
  check.n_fragments_grid = count_at_least(g, grid->n_components, options.min_particles);

  // A cell-list component is split when its members carry two grid labels;
  // a grid component merges when it holds two cell-list components.
  std::vector<std::uint32_t> grid_of_cell(m, none), first_cell_of_grid(grid->n_components, none);
  std::vector<char> split(m, 0), merging(grid->n_components, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = cell_label[i];
    if (grid_of_cell[c] == none)
      grid_of_cell[c] = g[i];
    else if (grid_of_cell[c] != g[i])
      split[c] = 1;
    if (first_cell_of_grid[g[i]] == none)
      first_cell_of_grid[g[i]] = c;
    else if (first_cell_of_grid[g[i]] != c)
      merging[g[i]] = 1;
  }
  for (char s : split) check.n_cell_list_split += s;
  for (char s : merging) check.n_grid_merging += s;
  if (check.n_grid_merging == 0) return check;

  // Merging grid components must be connected by links < sqrt(17) v: the
  // chains the rule allows run through particles of the component itself,
  // so linking the merging components' particles alone suffices.
  std::vector<Eigen::Vector3d> subset;
  std::vector<std::uint32_t> subset_grid;
  for (std::size_t i = 0; i < n; ++i)
    if (merging[g[i]]) {
      subset.push_back(x[i]);
      subset_grid.push_back(g[i]);
    }
  const std::vector<std::uint32_t> coarse =
      linked_components(subset, kGridMergeBoundVoxels * grid->voxel * (1.0 + kVoxelMargin));
  std::vector<std::uint32_t> coarse_of_grid(grid->n_components, none);
  std::vector<char> beyond(grid->n_components, 0);
  for (std::size_t k = 0; k < subset.size(); ++k) {
    std::uint32_t& c = coarse_of_grid[subset_grid[k]];
    if (c == none)
      c = coarse[k];
    else if (c != coarse[k])
      beyond[subset_grid[k]] = 1;
  }
  for (char b : beyond) check.n_merges_beyond_bound += b;
  return check;
}

}  // namespace foisph::fragments
