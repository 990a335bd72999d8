// The ingestion probe: mass crossing the plane along its normal, inside the
// splitter radius (core) or between it and the outer radius (bypass), is
// counted exactly once per particle; particles that do not cross are not
// counted; core + bypass + outside + uncounted = total mass. Masses are
// powers of two, so the totals are exact.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "cases/ingestion/ingestion_probe.h"

using Eigen::Vector3d;
using foisph::ingestion::IngestionProbe;
using foisph::ingestion::IngestionProbeParams;
using foisph::ingestion::Region;

namespace {

IngestionProbeParams inlet() {
  IngestionProbeParams p;
  p.name = "core_inlet";
  p.point = Vector3d(0.5, 0.0, 0.0);
  p.normal = Vector3d(2.0, 0.0, 0.0);  // normalised by the probe
  p.splitter_radius = 0.1;
  p.outer_radius = 0.3;
  p.voxel_size = 0.01;
  return p;
}

}  // namespace

TEST(IngestionProbe, CountsEachCrossingOnceIntoCoreOrBypass) {
  IngestionProbe probe(inlet());
  // Paths over four calls (x positions relative to the plane at x = 0.5).
  struct Path {
    std::uint32_t id;
    double mass;
    std::vector<Vector3d> x;
  };
  const double X = 0.5;
  const std::vector<Path> paths = {
      {0, 1.0, {{X - 0.2, 0.05, 0}, {X - 0.1, 0.05, 0}, {X + 0.1, 0.05, 0}, {X + 0.2, 0.05, 0}}},  // core
      {1, 2.0, {{X - 0.2, 0, 0.2}, {X - 0.1, 0, 0.2}, {X + 0.1, 0, 0.2}, {X + 0.2, 0, 0.2}}},      // bypass
      {2, 4.0, {{X - 0.2, 0.5, 0}, {X - 0.1, 0.5, 0}, {X + 0.1, 0.5, 0}, {X + 0.2, 0.5, 0}}},      // outside
      {3, 8.0, {{X - 0.3, 0, 0}, {X - 0.2, 0, 0}, {X - 0.1, 0, 0}, {X - 0.01, 0, 0}}},             // never crosses
      {4, 16.0, {{X + 0.2, 0, 0}, {X + 0.1, 0, 0}, {X - 0.1, 0, 0}, {X - 0.2, 0, 0}}},             // crosses backwards
      {5,
       32.0,
       {{X - 0.1, 0, 0.05}, {X + 0.1, 0, 0.05}, {X - 0.1, 0, 0.05}, {X + 0.1, 0, 0.05}}},  // forth, back, forth
      // Both end points outside the splitter radius (r = 0.12, 0.04 at x = X -/+ 0.1),
      // the crossing point inside it (r = 0.08): core.
      {6, 64.0, {{X - 0.2, 0, 0.12}, {X - 0.1, 0, 0.12}, {X + 0.1, 0, 0.04}, {X + 0.2, 0, 0.04}}},
      {7, 128.0, {{X + 0.1, 0.0, 0}, {X + 0.2, 0, 0}, {X + 0.3, 0, 0}, {X + 0.4, 0, 0}}},  // starts beyond
  };
  double total = 0.0;
  for (const auto& p : paths) total += p.mass;
  for (int step = 0; step < 4; ++step) {
    std::vector<std::uint32_t> ids;
    std::vector<Vector3d> x;
    std::vector<double> m;
    for (const auto& p : paths) {
      if (p.id == 1 && step == 3) continue;  // removed after crossing: still counted once
      ids.push_back(p.id);
      x.push_back(p.x[step]);
      m.push_back(p.mass);
    }
    probe.update(1e-3 * step, ids, x, m);
  }
  EXPECT_EQ(probe.core_mass(), 1.0 + 32.0 + 64.0);
  EXPECT_EQ(probe.bypass_mass(), 2.0);
  EXPECT_EQ(probe.outside_mass(), 4.0);
  EXPECT_EQ(probe.n_core(), 3u);
  EXPECT_EQ(probe.n_bypass(), 1u);
  EXPECT_EQ(probe.n_outside(), 1u);
  const double not_counted = 8.0 + 16.0 + 128.0;
  EXPECT_EQ(probe.core_mass() + probe.bypass_mass() + probe.outside_mass() + not_counted, total);

  // History: cumulative after each call; the first call only records sides.
  const auto& h = probe.history();
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0].core_kg, 0.0);
  EXPECT_EQ(h[1].core_kg, 32.0);  // particle 5 crosses between calls 0 and 1
  EXPECT_EQ(h[2].core_kg, 32.0 + 1.0 + 64.0);
  EXPECT_EQ(h[2].bypass_kg, 2.0);
  EXPECT_EQ(h[3].core_kg, h[2].core_kg);
  EXPECT_EQ(h[3].time, 3e-3);

  // The grid holds every counted crossing at its crossing point.
  EXPECT_EQ(probe.grid().total_mass(), 1.0 + 2.0 + 4.0 + 32.0 + 64.0);
  EXPECT_EQ(probe.grid().voxel_mass(Vector3d(X, 0, 0.08)), 64.0);
  EXPECT_EQ(probe.grid().voxel_mass(Vector3d(X, 0.05, 0)), 1.0);

  const auto csv = std::filesystem::temp_directory_path() / ("foisph_probe_" + std::to_string(::getpid()) + ".csv");
  probe.write_history_csv(csv.string());
  std::ifstream f(csv);
  std::string header, row;
  std::getline(f, header);
  EXPECT_EQ(header, "time_s,core_kg,bypass_kg,outside_kg");
  for (int k = 0; k < 3; ++k) std::getline(f, row);
  EXPECT_EQ(row, "0.002,97,2,4");
  std::filesystem::remove(csv);
}

TEST(IngestionProbe, Regions) {
  IngestionProbe probe(inlet());
  EXPECT_EQ(probe.region(Vector3d(0.5, 0.099, 0)), Region::core);
  EXPECT_EQ(probe.region(Vector3d(0.7, 0, 0.1)), Region::bypass);  // distance from the axis, not the point
  EXPECT_EQ(probe.region(Vector3d(0.5, 0, -0.299)), Region::bypass);
  EXPECT_EQ(probe.region(Vector3d(0.5, 0.3, 0)), Region::outside);
  EXPECT_DOUBLE_EQ(probe.signed_distance(Vector3d(0.25, 3, 4)), -0.25);
}

// 2,000 particles on straight lines through a tilted plane, sampled at 20
// calls: the counted mass equals the mass of the particles whose line
// crosses the plane forwards, classified by where it crosses (computed
// here from the line, independently of the probe).
TEST(IngestionProbe, RandomStraightPathsMatchGeometry) {
  IngestionProbeParams p;
  p.point = Vector3d(0.1, 0.2, -0.1);
  p.normal = Vector3d(1, 1, 0.5).normalized();
  p.splitter_radius = 0.15;
  p.outer_radius = 0.4;
  p.voxel_size = 0.02;
  IngestionProbe probe(p);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 2000, n_calls = 20;
  std::vector<Vector3d> x0(n), v(n);
  std::vector<double> m(n);
  std::vector<std::uint32_t> ids(n);
  double core = 0, bypass = 0, outside = 0, total = 0;
  const Vector3d nn = p.normal.normalized();
  for (int i = 0; i < n; ++i) {
    ids[i] = 5 * i;
    x0[i] = p.point + 0.6 * Vector3d(u(rng), u(rng), u(rng));
    v[i] = Vector3d(u(rng), u(rng), u(rng));
    m[i] = std::ldexp(1.0, i % 7 - 3);
    total += m[i];
    const double d0 = (x0[i] - p.point).dot(nn), d1 = (x0[i] + v[i] - p.point).dot(nn);
    if (d0 < 0 && d1 >= 0) {
      const Vector3d xc = x0[i] + (d0 / (d0 - d1)) * v[i];
      const Vector3d r = (xc - p.point) - (xc - p.point).dot(nn) * nn;
      (r.norm() < p.splitter_radius ? core : r.norm() < p.outer_radius ? bypass : outside) += m[i];
    }
  }
  for (int c = 0; c < n_calls; ++c) {
    std::vector<Vector3d> x(n);
    for (int i = 0; i < n; ++i) x[i] = x0[i] + (static_cast<double>(c) / (n_calls - 1)) * v[i];
    probe.update(c, ids, x, m);
  }
  ASSERT_GT(core, 0.0);
  ASSERT_GT(bypass, 0.0);
  EXPECT_EQ(probe.core_mass(), core);
  EXPECT_EQ(probe.bypass_mass(), bypass);
  EXPECT_EQ(probe.outside_mass(), outside);
  EXPECT_LE(probe.core_mass() + probe.bypass_mass() + probe.outside_mass(), total);
}

// Ids far beyond the particle count (here up to 4e9) are tracked too,
// without a table sized by the largest id.
TEST(IngestionProbe, HugeIds) {
  IngestionProbe probe(inlet());
  const std::vector<std::uint32_t> ids{3, 4000000000u};
  const std::vector<double> m{1.0, 2.0};
  probe.update(0, ids, std::vector<Vector3d>{{0.4, 0, 0}, {0.4, 0.2, 0}}, m);
  probe.update(1, ids, std::vector<Vector3d>{{0.6, 0, 0}, {0.6, 0.2, 0}}, m);
  EXPECT_EQ(probe.core_mass(), 1.0);
  EXPECT_EQ(probe.bypass_mass(), 2.0);
}

TEST(IngestionProbe, RejectsBadParameters) {
  IngestionProbeParams p = inlet();
  p.normal = Vector3d::Zero();
  EXPECT_THROW(IngestionProbe{p}, std::invalid_argument);
  p = inlet();
  p.outer_radius = 0.05;  // below the splitter radius
  EXPECT_THROW(IngestionProbe{p}, std::invalid_argument);
  p = inlet();
  p.splitter_radius = -1;
  EXPECT_THROW(IngestionProbe{p}, std::invalid_argument);
  p = inlet();
  p.voxel_size = 0;
  EXPECT_THROW(IngestionProbe{p}, std::invalid_argument);
  IngestionProbe probe(inlet());
  const std::vector<std::uint32_t> ids{0, 1};
  const std::vector<Vector3d> x{Vector3d::Zero()};
  const std::vector<double> m{1.0, 1.0};
  EXPECT_THROW(probe.update(0, ids, x, m), std::invalid_argument);
}

// Restart files (cases/restart_file.cpp) keep a probe's state: a probe
// saved after 8 of 20 calls and restored into a new one continues as the
// probe that was never stopped, bit for bit. Masses that are not powers of
// two, so the sums depend on their order; ids beyond the dense table; a
// particle that is gone from the later calls; one that is still in flight.
TEST(IngestionProbe, RestoredStateContinuesBitForBit) {
  IngestionProbeParams p = inlet();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 500, n_calls = 20, cut = 8;
  std::vector<Vector3d> x0(n), v(n);
  std::vector<double> m(n);
  std::vector<std::uint32_t> ids(n);
  for (int i = 0; i < n; ++i) {
    ids[i] = i % 50 == 0 ? 4000000000u + i : 3 * i;
    x0[i] = p.point + Vector3d(-0.3 + 0.1 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
    v[i] = Vector3d(0.5 + 0.2 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
    m[i] = 1e-3 * (1.0 + 0.37 * u(rng));
  }
  auto call = [&](IngestionProbe& probe, int c) {
    // Particle 7 leaves the run after the cut (as one that left the domain).
    std::vector<std::uint32_t> id;
    std::vector<Vector3d> x;
    std::vector<double> mass;
    for (int i = 0; i < n; ++i) {
      if (i == 7 && c > cut) continue;
      id.push_back(ids[i]);
      x.push_back(x0[i] + (static_cast<double>(c) / (n_calls - 1)) * v[i]);
      mass.push_back(m[i]);
    }
    probe.update(1e-4 * c, id, x, mass);
  };
  IngestionProbe whole(p), first(p), continued(p);
  for (int c = 0; c < n_calls; ++c) call(whole, c);
  for (int c = 0; c < cut; ++c) call(first, c);
  IngestionProbe::NamedArrays saved;
  first.save_state("probe.core_inlet.", saved);
  continued.restore_state("probe.core_inlet.", saved);
  for (int c = cut; c < n_calls; ++c) call(continued, c);

  ASSERT_GT(first.core_mass(), 0.0);
  ASSERT_GT(whole.core_mass(), first.core_mass());
  EXPECT_EQ(continued.core_mass(), whole.core_mass());
  EXPECT_EQ(continued.bypass_mass(), whole.bypass_mass());
  EXPECT_EQ(continued.outside_mass(), whole.outside_mass());
  EXPECT_EQ(continued.n_core(), whole.n_core());
  EXPECT_EQ(continued.n_bypass(), whole.n_bypass());
  EXPECT_EQ(continued.n_outside(), whole.n_outside());
  ASSERT_EQ(continued.history().size(), whole.history().size());
  for (std::size_t k = 0; k < whole.history().size(); ++k) {
    EXPECT_EQ(continued.history()[k].time, whole.history()[k].time);
    EXPECT_EQ(continued.history()[k].core_kg, whole.history()[k].core_kg);
    EXPECT_EQ(continued.history()[k].bypass_kg, whole.history()[k].bypass_kg);
  }
  EXPECT_EQ(continued.grid().total_mass(), whole.grid().total_mass());
  EXPECT_EQ(continued.grid().grid_mass(), whole.grid().grid_mass());
  EXPECT_EQ(continued.grid().active_voxels(), whole.grid().active_voxels());
  for (int i = 0; i < n; ++i) {
    const Vector3d y = x0[i] + 0.5 * v[i];
    EXPECT_EQ(continued.grid().voxel_mass(y), whole.grid().voxel_mass(y));
  }

  // A saved state that lacks an array, or holds one of the wrong size, is refused by name.
  IngestionProbe::NamedArrays short_of_one(saved.begin(), saved.end() - 1);
  IngestionProbe fresh(p);
  try {
    fresh.restore_state("probe.core_inlet.", short_of_one);
    ADD_FAILURE() << "a missing array was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("probe.core_inlet.history_outside"), std::string::npos) << e.what();
  }
  IngestionProbe::NamedArrays wrong = saved;
  for (auto& [name, values] : wrong)
    if (name == "probe.core_inlet.track_x") values.pop_back();
  IngestionProbe other(p);
  EXPECT_THROW(other.restore_state("probe.core_inlet.", wrong), std::invalid_argument);
}
