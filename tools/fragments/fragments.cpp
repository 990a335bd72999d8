#include "tools/fragments/fragments.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "sph/cell_list.h"

namespace foisph::fragments {

namespace {

// Union-find with path halving; the root of a set is its smallest index, so
// the result does not depend on the order in which links are found.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b)
      parent_[b] = a;
    else
      parent_[a] = b;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// Links every pair closer than link through a hashed grid of cells of
// width link: memory and work follow the occupied cells, however far apart
// the debris is.
template <class Unite>
void link_sparse(std::span<const Eigen::Vector3d> x, double link, Unite&& unite) {
  struct Key {
    std::int64_t i, j, k;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& c) const {
      return static_cast<std::size_t>(c.i * 73856093LL ^ c.j * 19349663LL ^ c.k * 83492791LL);
    }
  };
  auto key_of = [&](const Eigen::Vector3d& p) {
    return Key{static_cast<std::int64_t>(std::floor(p.x() / link)), static_cast<std::int64_t>(std::floor(p.y() / link)),
               static_cast<std::int64_t>(std::floor(p.z() / link))};
  };
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> cells;
  cells.reserve(x.size());
  for (std::uint32_t i = 0; i < x.size(); ++i) cells[key_of(x[i])].push_back(i);
  const double l2 = link * link;
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    const Key c = key_of(x[i]);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells.find(Key{c.i + dx, c.j + dy, c.k + dz});
          if (it == cells.end()) continue;
          for (std::uint32_t j : it->second)
            if (j > i && (x[j] - x[i]).squaredNorm() < l2) unite(i, j);
        }
  }
}

}  // namespace

double FragmentSet::fragment_mass() const {
  double m = 0.0;
  for (const Fragment& f : fragments) m += f.mass;
  return m;
}

std::vector<std::uint32_t> linked_components(std::span<const Eigen::Vector3d> x, double link_length) {
  // The cell list caps its cell count and widens the cells when debris is
  // spread far apart (a few particles flung metres away); then most pairs
  // it offers are far apart, so such clouds go through the hashed grid.
  const std::size_t n = x.size();
  if (n == 0) return {};
  DisjointSets sets(n);
  const auto unite = [&](std::uint32_t i, std::uint32_t j) { sets.unite(i, j); };
  sph::CellList cells;
  cells.build(x, link_length);
  if (cells.cell_size() <= link_length * (1.0 + 1e-12)) {
    const double l2 = link_length * link_length;
    for (std::uint32_t i = 0; i < n; ++i) {
      const Eigen::Vector3d& xi = x[i];
      cells.for_each_candidate(xi, [&](std::uint32_t j) {
        if (j > i && (x[j] - xi).squaredNorm() < l2) unite(i, j);
      });
    }
  } else {
    link_sparse(x, link_length, unite);
  }
  std::vector<std::uint32_t> root(n);
  for (std::uint32_t i = 0; i < n; ++i) root[i] = sets.find(i);
  return root;
}

FragmentSet find_fragments(const ParticleView& p, const FragmentOptions& options) {
  const std::size_t n = p.positions.size();
  if (p.ids.size() != n || p.masses.size() != n || (!p.velocities.empty() && p.velocities.size() != n) ||
      (!p.materials.empty() && p.materials.size() != n))
    throw std::invalid_argument("find_fragments: particle fields differ in length");
  if (!(options.link_length > 0.0) || !std::isfinite(options.link_length))
    throw std::invalid_argument("find_fragments: link_length must be > 0 and finite");
  if (options.min_particles < 1) throw std::invalid_argument("find_fragments: min_particles must be >= 1");

  FragmentSet out;
  if (n == 0) return out;

  for (std::size_t i = 0; i < n; ++i)
    if (!p.positions[i].allFinite() || p.positions[i].cwiseAbs().maxCoeff() > 1e12 * options.link_length)
      throw std::invalid_argument("find_fragments: particle " + std::to_string(p.ids[i]) +
                                  " has a non-finite position, or one beyond 1e12 link lengths");

  const std::vector<std::uint32_t> root = linked_components(p.positions, options.link_length);
  std::vector<std::uint32_t> size(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) ++size[root[i]];
  // Group members by root, in index order.
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> slot(n, none);
  std::vector<std::vector<std::uint32_t>> members;
  for (std::uint32_t i = 0; i < n; ++i) {
    out.total_mass += p.masses[i];
    if (size[root[i]] < options.min_particles) {
      out.spray_mass += p.masses[i];
      out.spray_ids.push_back(p.ids[i]);
      continue;
    }
    if (slot[root[i]] == none) {
      slot[root[i]] = members.size();
      members.emplace_back();
    }
    members[slot[root[i]]].push_back(i);
  }
  std::sort(out.spray_ids.begin(), out.spray_ids.end());
  out.n_spray_particles = out.spray_ids.size();

  out.fragments.reserve(members.size());
  for (const auto& idx : members) {
    Fragment f;
    f.box_min = f.box_max = p.positions[idx.front()];
    Eigen::Vector3d mx = Eigen::Vector3d::Zero(), mv = Eigen::Vector3d::Zero();
    std::map<std::int32_t, double> material_mass;
    f.particle_ids.reserve(idx.size());
    for (std::uint32_t i : idx) {
      const double m = p.masses[i];
      f.mass += m;
      mx += m * p.positions[i];
      if (!p.velocities.empty()) mv += m * p.velocities[i];
      f.box_min = f.box_min.cwiseMin(p.positions[i]);
      f.box_max = f.box_max.cwiseMax(p.positions[i]);
      material_mass[p.materials.empty() ? 0 : p.materials[i]] += m;
      f.particle_ids.push_back(p.ids[i]);
    }
    std::sort(f.particle_ids.begin(), f.particle_ids.end());
    f.id = f.particle_ids.front();
    f.n_particles = f.particle_ids.size();
    if (f.mass > 0.0) {
      f.centroid = mx / f.mass;
      f.velocity = mv / f.mass;
    } else {  // massless markers: plain means
      for (std::uint32_t i : idx) {
        f.centroid += p.positions[i];
        if (!p.velocities.empty()) f.velocity += p.velocities[i];
      }
      f.centroid /= static_cast<double>(idx.size());
      f.velocity /= static_cast<double>(idx.size());
    }
    double best = -1.0;
    for (const auto& [material, m] : material_mass)  // ascending material: ties keep the smaller
      if (m > best) {
        best = m;
        f.material = material;
      }
    out.fragments.push_back(std::move(f));
  }
  std::sort(out.fragments.begin(), out.fragments.end(),
            [](const Fragment& a, const Fragment& b) { return a.id < b.id; });
  return out;
}

}  // namespace foisph::fragments
