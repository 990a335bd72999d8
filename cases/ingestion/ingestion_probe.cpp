#include "cases/ingestion/ingestion_probe.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace foisph::ingestion {

namespace {

const IngestionProbeParams& checked(const IngestionProbeParams& p) {
  const std::string where = "ingestion probe '" + p.name + "': ";
  if (!p.point.allFinite()) throw std::invalid_argument(where + "point must be finite");
  if (!p.normal.allFinite() || !(p.normal.norm() > 0.0)) throw std::invalid_argument(where + "normal must be non-zero");
  if (!(p.splitter_radius >= 0.0) || !std::isfinite(p.splitter_radius))
    throw std::invalid_argument(where + "splitter_radius must be >= 0 m");
  if (!(p.outer_radius >= p.splitter_radius) || !std::isfinite(p.outer_radius))
    throw std::invalid_argument(where + "outer_radius must be >= splitter_radius and finite");
  if (!(p.voxel_size > 0.0)) throw std::invalid_argument(where + "voxel_size must be > 0 m");
  return p;
}

}  // namespace

IngestionProbe::IngestionProbe(const IngestionProbeParams& params)
    : params_(checked(params)),
      unit_normal_(params.normal.normalized()),
      grid_(params.voxel_size, Deposit::nearest, params.name + "_crossing_mass") {}

double IngestionProbe::signed_distance(const Eigen::Vector3d& x) const { return (x - params_.point).dot(unit_normal_); }

Region IngestionProbe::region(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d d = x - params_.point;
  const double r = (d - d.dot(unit_normal_) * unit_normal_).norm();
  if (r < params_.splitter_radius) return Region::core;
  if (r < params_.outer_radius) return Region::bypass;
  return Region::outside;
}

IngestionProbe::Track& IngestionProbe::track(std::uint32_t id) { return id < dense_.size() ? dense_[id] : sparse_[id]; }

void IngestionProbe::update(double time, std::span<const std::uint32_t> ids, std::span<const Eigen::Vector3d> positions,
                            std::span<const double> masses) {
  if (ids.size() != positions.size() || ids.size() != masses.size())
    throw std::invalid_argument("IngestionProbe::update: ids, positions and masses differ in length");
  if (dense_limit_ == 0) dense_limit_ = std::max<std::size_t>(std::size_t{1} << 20, 16 * ids.size());
  if (!ids.empty()) {
    const std::size_t max_id = *std::max_element(ids.begin(), ids.end());
    if (max_id >= dense_.size() && dense_.size() < dense_limit_) dense_.resize(std::min(dense_limit_, max_id + 1));
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    Track& t = track(ids[i]);
    const Eigen::Vector3d& x = positions[i];
    const double d = signed_distance(x);
    if (t.seen && !t.counted && t.distance < 0.0 && d >= 0.0) {
      // Crossing point on the segment x_prev -> x: s = d_prev / (d_prev - d).
      const double s = t.distance / (t.distance - d);
      const Eigen::Vector3d xc = t.x + s * (x - t.x);
      const double m = masses[i];
      switch (region(xc)) {
        case Region::core:
          core_kg_ += m;
          ++n_core_;
          break;
        case Region::bypass:
          bypass_kg_ += m;
          ++n_bypass_;
          break;
        case Region::outside:
          outside_kg_ += m;
          ++n_outside_;
          break;
      }
      grid_.add(xc, m);
      t.counted = true;
    }
    t.x = x;
    t.distance = d;
    t.seen = true;
  }
  history_.push_back({time, core_kg_, bypass_kg_, outside_kg_});
}

void IngestionProbe::write_history_csv(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  auto num = [](double v) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  };
  f << "time_s,core_kg,bypass_kg,outside_kg\n";
  for (const Sample& s : history_)
    f << num(s.time) << ',' << num(s.core_kg) << ',' << num(s.bypass_kg) << ',' << num(s.outside_kg) << '\n';
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace foisph::ingestion
