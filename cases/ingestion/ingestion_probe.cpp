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
      count({xc, masses[i], region(xc)});
      t.counted = true;
    }
    t.x = x;
    t.distance = d;
    t.seen = true;
  }
  history_.push_back({time, core_kg_, bypass_kg_, outside_kg_});
}

void IngestionProbe::count(const Crossing& c) {
  switch (c.region) {
    case Region::core:
      core_kg_ += c.m;
      ++n_core_;
      break;
    case Region::bypass:
      bypass_kg_ += c.m;
      ++n_bypass_;
      break;
    case Region::outside:
      outside_kg_ += c.m;
      ++n_outside_;
      break;
  }
  grid_.add(c.x, c.m);
  crossings_.push_back(c);
}

void IngestionProbe::save_state(const std::string& prefix, NamedArrays& out) const {
  std::vector<double> ids, x, distance, counted;
  auto save_track = [&](std::uint32_t id, const Track& t) {
    if (!t.seen) return;
    ids.push_back(id);
    x.insert(x.end(), {t.x.x(), t.x.y(), t.x.z()});
    distance.push_back(t.distance);
    counted.push_back(t.counted ? 1.0 : 0.0);
  };
  for (std::size_t id = 0; id < dense_.size(); ++id) save_track(static_cast<std::uint32_t>(id), dense_[id]);
  for (const auto& [id, t] : sparse_) save_track(id, t);
  out.emplace_back(prefix + "dense_limit", std::vector<double>{static_cast<double>(dense_limit_)});
  out.emplace_back(prefix + "track_id", std::move(ids));
  out.emplace_back(prefix + "track_x", std::move(x));
  out.emplace_back(prefix + "track_distance", std::move(distance));
  out.emplace_back(prefix + "track_counted", std::move(counted));

  std::vector<double> cx, cm, cregion;
  for (const Crossing& c : crossings_) {
    cx.insert(cx.end(), {c.x.x(), c.x.y(), c.x.z()});
    cm.push_back(c.m);
    cregion.push_back(static_cast<double>(c.region));
  }
  out.emplace_back(prefix + "crossing_x", std::move(cx));
  out.emplace_back(prefix + "crossing_mass", std::move(cm));
  out.emplace_back(prefix + "crossing_region", std::move(cregion));

  std::vector<double> time, core, bypass, outside;
  for (const Sample& s : history_) {
    time.push_back(s.time);
    core.push_back(s.core_kg);
    bypass.push_back(s.bypass_kg);
    outside.push_back(s.outside_kg);
  }
  out.emplace_back(prefix + "history_time", std::move(time));
  out.emplace_back(prefix + "history_core", std::move(core));
  out.emplace_back(prefix + "history_bypass", std::move(bypass));
  out.emplace_back(prefix + "history_outside", std::move(outside));
}

void IngestionProbe::restore_state(const std::string& prefix, const NamedArrays& saved) {
  if (!history_.empty() || !crossings_.empty())
    throw std::invalid_argument("ingestion probe '" + params_.name + "': restore_state on a probe already updated");
  auto find = [&](const std::string& name, std::size_t per_row, std::size_t rows) -> const std::vector<double>& {
    for (const auto& [n, values] : saved)
      if (n == prefix + name) {
        if (rows != std::size_t(-1) && values.size() != per_row * rows)
          throw std::invalid_argument("saved ingestion probe array '" + n + "' holds " + std::to_string(values.size()) +
                                      " values, expected " + std::to_string(per_row * rows));
        return values;
      }
    throw std::invalid_argument("saved ingestion probe array '" + prefix + name + "' is missing");
  };
  const std::size_t any = std::size_t(-1);
  dense_limit_ = static_cast<std::size_t>(find("dense_limit", 1, 1)[0]);
  const std::vector<double>& ids = find("track_id", 1, any);
  const std::size_t n = ids.size();
  const std::vector<double>& x = find("track_x", 3, n);
  const std::vector<double>& distance = find("track_distance", 1, n);
  const std::vector<double>& counted = find("track_counted", 1, n);
  const double max_id = n == 0 ? -1.0 : *std::max_element(ids.begin(), ids.end());
  if (max_id >= 0.0) dense_.resize(std::min(dense_limit_, static_cast<std::size_t>(max_id) + 1));
  for (std::size_t k = 0; k < n; ++k) {
    Track& t = track(static_cast<std::uint32_t>(ids[k]));
    t.x = Eigen::Vector3d(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
    t.distance = distance[k];
    t.seen = true;
    t.counted = counted[k] != 0.0;
  }

  const std::vector<double>& cm = find("crossing_mass", 1, any);
  const std::vector<double>& cx = find("crossing_x", 3, cm.size());
  const std::vector<double>& cregion = find("crossing_region", 1, cm.size());
  for (std::size_t k = 0; k < cm.size(); ++k) {
    const double r = cregion[k];
    if (r != 0.0 && r != 1.0 && r != 2.0)
      throw std::invalid_argument("saved ingestion probe array '" + prefix + "crossing_region' holds " +
                                  std::to_string(r) + " (allowed: 0 core, 1 bypass, 2 outside)");
    count({Eigen::Vector3d(cx[3 * k], cx[3 * k + 1], cx[3 * k + 2]), cm[k], static_cast<Region>(r)});
  }

  const std::vector<double>& time = find("history_time", 1, any);
  const std::vector<double>& core = find("history_core", 1, time.size());
  const std::vector<double>& bypass = find("history_bypass", 1, time.size());
  const std::vector<double>& outside = find("history_outside", 1, time.size());
  for (std::size_t k = 0; k < time.size(); ++k) history_.push_back({time[k], core[k], bypass[k], outside[k]});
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
