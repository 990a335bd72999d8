#include "sph/neighbour_list.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "sph/kernel.h"

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define FOISPH_LIST_AVX512 1
#endif

namespace foisph::sph {

namespace {
/// Cells per neighbour radius of the list's cell grid: two cut the
/// candidates each build tests from 27 r^3 to 15.6 r^3 (sph/cell_list.h);
/// profile of the C1 4 mm bird: the build's share of the step fell from
/// 21.5% to 18.6%.
constexpr int kCellSubdivisions = 2;

double max_of(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, v);
  return m;
}
}  // namespace

void NeighbourList::build(ParticleSet& particles, double skin) {
  ++n_builds_;
  skin_ = skin;
  h_max_at_build_ = max_of(particles.h);
  const double radius = Kernel3D::kSupport * h_max_at_build_ + skin;
  box_.check_width(radius);

  cells_.build(particles.x, radius, box_, kCellSubdivisions);
  particles.permute(cells_.order());
  x_at_build_ = particles.x;
  list_pairs(x_at_build_, radius);
}

void NeighbourList::restore(const ParticleSet& particles, double skin, const std::vector<Vec3>& x_at_build,
                            double h_max_at_build, std::size_t n_builds) {
  skin_ = skin;
  h_max_at_build_ = h_max_at_build;
  n_builds_ = n_builds;
  x_at_build_ = x_at_build;
  if (x_at_build.size() != particles.size()) {
    // Particles were removed since the build: the next needs_rebuild asks
    // for a build, as it did in the uninterrupted run.
    pairs_.clear();
    return;
  }
  // The pairs listed from the reference positions and radius, as the last
  // build listed them: the same pairs in the same order, so every pair sum
  // of the continued run adds in the order of the uninterrupted one.
  const double radius = Kernel3D::kSupport * h_max_at_build + skin;
  box_.check_width(radius);
  list_pairs(x_at_build_, radius);
}

namespace {
/// Queries that share their candidates, tested together (at most).
constexpr std::size_t kMaxGroup = 8;

#if FOISPH_LIST_AVX512
/// For each of the queries xq[0..nq) (nq <= kMaxGroup), the points
/// from[begin..end) within sqrt(radius2) of it (j != skip[q]), appended in
/// increasing index to dst[q] from n[q] on, eight candidates per pass: the
/// range's positions are consecutive in memory (x, y, z interleaved), so
/// three loads and two permutes per axis give eight candidates' x, y and z
/// with no gather, once for all the queries (the points of one cell, which
/// share their candidates), and the indices within the radius are
/// compressed into one store per query. Each dst[q] needs room for 8
/// entries past the last one written. The same test as the scalar loop
/// (|from[j] - xi|^2 < radius2, the separation by minimum image when
/// kPeriodic: length and inverse_length hold the box's per axis, 0 on an
/// open axis, which leaves it unchanged); only how its sum of squares
/// rounds may differ, which moves nothing: a pair at the list radius lies
/// outside every kernel support.
template <bool kPeriodic>
void within_range_avx512(const double* from, std::uint32_t begin, std::uint32_t end, const Vec3* xq, int nq,
                         double radius2, const double* length, const double* inverse_length, const std::uint32_t* skip,
                         std::uint32_t* const* dst, std::size_t* n) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "positions are read as packed x, y, z");
  const __m512d r2max = _mm512_set1_pd(radius2);
  // d - L round(d / L), as PeriodicBox::minimum_image (rounding to nearest
  // even instead of away from zero differs only at |d| = L/2, which is
  // beyond the list radius either way: the box is two radii wide).
  const auto image = [&](__m512d d, int axis) {
    if constexpr (!kPeriodic) return d;
    // (The zero-masked form: the plain one reads an undefined register, which
    // g++ 12 warns about.)
    const __m512d shifts = _mm512_maskz_roundscale_pd(0xFF, _mm512_mul_pd(d, _mm512_set1_pd(inverse_length[axis])),
                                                      _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    return _mm512_sub_pd(d, _mm512_mul_pd(_mm512_set1_pd(length[axis]), shifts));
  };
  // Lanes of x, y, z in the first two loads (a, b: doubles 0..15), then in
  // the third (c: doubles 16..23, selected as 8..15 of the second permute).
  const __m512i ab_x = _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), c_x = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13);
  const __m512i ab_y = _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), c_y = _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14);
  const __m512i ab_z = _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), c_z = _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::uint32_t k = begin; k < end; k += 8) {
    const std::uint32_t left = std::min<std::uint32_t>(8, end - k);
    const double* p = from + 3 * static_cast<std::size_t>(k);
    // Masked loads: no read past the range's last point (3 left doubles).
    const int n_doubles = 3 * static_cast<int>(left);
    const auto lanes = [](int n) { return static_cast<__mmask8>(n >= 8 ? 0xFF : n > 0 ? (1u << n) - 1 : 0); };
    const __mmask8 ma = lanes(n_doubles), mb = lanes(n_doubles - 8), mc = lanes(n_doubles - 16);
    const __m512d a = _mm512_maskz_loadu_pd(ma, p), b = _mm512_maskz_loadu_pd(mb, p + 8),
                  c = _mm512_maskz_loadu_pd(mc, p + 16);
    const __m512d x = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, ab_x, b), c_x, c);
    const __m512d y = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, ab_y, b), c_y, c);
    const __m512d z = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, ab_z, b), c_z, c);
    const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), lane);
    const __mmask8 valid = static_cast<__mmask8>((1u << left) - 1);
    for (int q = 0; q < nq; ++q) {
      const __m512d dx = image(_mm512_sub_pd(x, _mm512_set1_pd(xq[q].x())), 0),
                    dy = image(_mm512_sub_pd(y, _mm512_set1_pd(xq[q].y())), 1),
                    dz = image(_mm512_sub_pd(z, _mm512_set1_pd(xq[q].z())), 2);
      const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
      const __mmask8 keep =
          _mm512_mask_cmp_pd_mask(valid, r2, r2max, _CMP_LT_OQ) &
          static_cast<__mmask8>(~_mm256_cmpeq_epi32_mask(idx, _mm256_set1_epi32(static_cast<int>(skip[q]))));
      // Compress in a register and store whole: a compressing store to
      // memory is microcoded and slow on Zen 4.
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst[q] + n[q]), _mm256_maskz_compress_epi32(keep, idx));
      n[q] += static_cast<std::size_t>(__builtin_popcount(keep));
    }
  }
}
#endif

/// Compressed-row lists, for each query point, of the points `from` within
/// radius (cells: a cell list binned over `from` for that radius);
/// exclude_self drops j == i when queries and from are one set.
/// One pass over fixed blocks of query points, each filled in a thread's
/// scratch buffer and copied to the arena's next free entries, so the rows
/// do not depend on the thread count (only where a block lies in the arena
/// does) and the list is never held twice. An arena too small for the list
/// is replaced by one twice the size the list needed, and the pass redone.
/// The cells are visited in increasing cell index and sorted points are
/// sorted by cell, so each point's neighbours come out in increasing index
/// (memory order) without a sort.
void list_within(std::span<const Vec3> queries, std::span<const Vec3> from, const CellList& cells,
                 const PeriodicBox& box, double radius, bool exclude_self, BlockedRows& rows) {
  const std::size_t n = queries.size();
  const double radius2 = radius * radius;
  constexpr std::size_t kBlock = BlockedRows::kRowsPerBlock;
  const std::size_t n_blocks = (n + kBlock - 1) / kBlock;
  rows.block_begin.resize(n_blocks);
  rows.begin.resize(n);
  rows.count.resize(n);
  // First reservation: address space for 256 neighbours per point (pages
  // take memory only when written); the pass redoes itself if that is short.
  rows.arena.reserve(std::max<std::size_t>(256 * n, 1 << 16));
  std::atomic<std::size_t> next_free{0};
  const bool periodic = box.any();
  const std::vector<std::uint32_t>& sorted = cells.order();
#if FOISPH_LIST_AVX512
  // The vector filter reads a range's points in memory order: it needs
  // `from` sorted by cell already (the fluid list after the build's
  // reordering).
  bool in_memory_order = true;
  for (std::size_t k = 0; in_memory_order && k < sorted.size(); ++k) in_memory_order = sorted[k] == k;
  double length[3], inverse_length[3];
  for (int k = 0; k < 3; ++k) {
    length[k] = box.periodic(k) ? box.length()[k] : 0.0;
    inverse_length[k] = box.periodic(k) ? 1.0 / box.length()[k] : 0.0;
  }
#endif
#pragma omp parallel
  {
    std::vector<std::uint32_t> block;  // the block being filled
    std::vector<std::uint32_t> found;  // one point's neighbours, written without a branch per candidate
#pragma omp for schedule(dynamic, 4)
    for (std::size_t b = 0; b < n_blocks; ++b) {
      block.clear();
      const std::size_t last = std::min(n, (b + 1) * kBlock);
      for (std::size_t i = b * kBlock; i < last;) {
        // A group of consecutive queries in one cell (one query without
        // the vector filter): they have the same candidates.
        std::size_t group = 1;
#if FOISPH_LIST_AVX512
        if (in_memory_order) {
          const std::size_t cell = cells.cell_index(queries[i]);
          while (group < kMaxGroup && i + group < last && cells.cell_index(queries[i + group]) == cell) ++group;
        }
#endif
        const Vec3 xi = queries[i];
        std::size_t n_candidates = 0;
        cells.for_each_candidate_range(xi,
                                       [&](std::uint32_t begin, std::uint32_t end) { n_candidates += end - begin; });
        const std::size_t room = n_candidates + 8;
        if (found.size() < group * room) found.resize(group * room);
        std::uint32_t* dst[kMaxGroup];
        std::size_t n_found[kMaxGroup] = {};
        std::uint32_t skip[kMaxGroup];
        for (std::size_t q = 0; q < group; ++q) {
          dst[q] = found.data() + q * room;
          skip[q] = exclude_self ? static_cast<std::uint32_t>(i + q) : std::numeric_limits<std::uint32_t>::max();
        }
        cells.for_each_candidate_range(xi, [&](std::uint32_t begin, std::uint32_t end) {
#if FOISPH_LIST_AVX512
          if (in_memory_order) {
            const double* from_x = from.data()->data();
            const int nq = static_cast<int>(group);
            if (periodic)
              within_range_avx512<true>(from_x, begin, end, queries.data() + i, nq, radius2, length, inverse_length,
                                        skip, dst, n_found);
            else
              within_range_avx512<false>(from_x, begin, end, queries.data() + i, nq, radius2, length, inverse_length,
                                         skip, dst, n_found);
            return;
          }
#endif
          for (std::uint32_t k = begin; k < end; ++k) {
            const std::uint32_t j = sorted[k];
            Vec3 d = from[j] - xi;
            if (periodic) d = box.minimum_image(d);
            dst[0][n_found[0]] = j;
            n_found[0] += (d.squaredNorm() < radius2) & (!exclude_self || j != i);
          }
        });
        for (std::size_t q = 0; q < group; ++q) {
          rows.begin[i + q] = static_cast<std::uint32_t>(block.size());
          rows.count[i + q] = static_cast<std::uint32_t>(n_found[q]);
          block.insert(block.end(), dst[q], dst[q] + n_found[q]);
        }
        i += group;
      }
      const std::size_t at = next_free.fetch_add(block.size());
      rows.block_begin[b] = at;
      if (at + block.size() <= rows.arena.capacity()) std::copy(block.begin(), block.end(), rows.arena.data() + at);
    }
  }
  rows.n_entries = next_free;
  if (rows.n_entries > rows.arena.capacity()) {
    rows.arena.reserve(2 * rows.n_entries);
    list_within(queries, from, cells, box, radius, exclude_self, rows);
  }
}
}  // namespace

void NeighbourList::set_walls(std::span<const Vec3> x, double h_max) {
  wall_x_.assign(x.begin(), x.end());
  wall_h_max_ = h_max;
  pairs_.clear();  // the next needs_rebuild asks for a build
}

void NeighbourList::list_pairs(const std::vector<Vec3>& x, double radius) {
  cells_.build(x, radius, box_, kCellSubdivisions);  // bins the particles in their current order
  list_within(x, x, cells_, box_, radius, true, pairs_);
  walls_near_.clear();
  fluid_near_wall_.clear();
  if (wall_x_.empty()) return;
  // A fluid-wall pair has h = (h_f + h_w)/2 <= max(h_f, h_w).
  const double wall_radius = std::max(radius, Kernel3D::kSupport * wall_h_max_ + skin_);
  box_.check_width(wall_radius);
  CellList wall_cells;
  wall_cells.build(wall_x_, wall_radius, box_, kCellSubdivisions);
  list_within(x, wall_x_, wall_cells, box_, wall_radius, false, walls_near_);
  CellList wider_fluid_cells;
  if (wall_radius > radius) wider_fluid_cells.build(x, wall_radius, box_, kCellSubdivisions);
  list_within(wall_x_, x, wall_radius > radius ? wider_fluid_cells : cells_, box_, wall_radius, false,
              fluid_near_wall_);
}

bool NeighbourList::needs_rebuild(const ParticleSet& particles) const {
  if (pairs_.empty() || particles.size() != pairs_.rows()) return true;
  // |d_i - d_j| <= |d_i - d_ref| + |d_j - d_ref| for any d_ref: measuring
  // displacements against the mean keeps a body in rigid flight from
  // forcing rebuilds.
  const std::size_t n = particles.size();
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) mean += box_.minimum_image(particles.x[i] - x_at_build_[i]);
  if (n > 0) mean /= static_cast<double>(n);
  double max_rel2 = 0.0;
#pragma omp parallel for reduction(max : max_rel2) schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    max_rel2 = std::max(max_rel2, (box_.minimum_image(particles.x[i] - x_at_build_[i]) - mean).squaredNorm());
  if (box_.any()) {
    // Minimum image tells a displacement from its wrapped copy only below
    // half the box: rebuild once a particle has moved a quarter box along
    // a periodic axis (a body in rigid flight would otherwise never rebuild
    // and its displacements would turn ambiguous).
    double max_fraction = 0.0;
#pragma omp parallel for reduction(max : max_fraction) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 d = box_.minimum_image(particles.x[i] - x_at_build_[i]);
      for (int k = 0; k < 3; ++k)
        if (box_.periodic(k)) max_fraction = std::max(max_fraction, std::abs(d[k]) / box_.length()[k]);
    }
    if (max_fraction >= 0.25) return true;
  }
  const double h_growth = std::max(0.0, max_of(particles.h) - h_max_at_build_);
  if (!wall_x_.empty()) {
    // Walls never move: a fluid-wall pair closes by the fluid particle's
    // own displacement, rigid flight included.
    double max_abs2 = 0.0;
#pragma omp parallel for reduction(max : max_abs2) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      max_abs2 = std::max(max_abs2, box_.minimum_image(particles.x[i] - x_at_build_[i]).squaredNorm());
    if (std::sqrt(max_abs2) + Kernel3D::kSupport * h_growth >= skin_) return true;
  }
  return 2.0 * std::sqrt(max_rel2) + Kernel3D::kSupport * h_growth >= skin_;
}

}  // namespace foisph::sph
