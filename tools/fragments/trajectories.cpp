#include "tools/fragments/trajectories.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace foisph::fragments {

namespace {

// Shortest decimal text that reads back to the same double.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  return f;
}

Trajectory::Point point_of(const SnapshotFragments& s, const Fragment& f) {
  return {s.snapshot, s.time, f.id, f.mass, f.centroid, f.velocity};
}

}  // namespace

const char* event_name(Event e) {
  switch (e) {
    case Event::appeared: return "appeared";
    case Event::continued: return "continued";
    case Event::split: return "split";
    case Event::merged: return "merged";
    case Event::split_merged: return "split+merged";
  }
  return "?";
}

std::vector<std::vector<ParentLink>> match_parents(const FragmentSet& previous, const FragmentSet& current,
                                                   std::size_t min_shared) {
  std::unordered_map<std::uint32_t, std::uint32_t> owner;  // particle id -> previous fragment id
  for (const Fragment& f : previous.fragments)
    for (std::uint32_t pid : f.particle_ids) owner.emplace(pid, f.id);

  std::vector<std::vector<ParentLink>> out(current.fragments.size());
  for (std::size_t c = 0; c < current.fragments.size(); ++c) {
    std::map<std::uint32_t, std::size_t> shared;  // previous fragment id -> count
    for (std::uint32_t pid : current.fragments[c].particle_ids) {
      const auto it = owner.find(pid);
      if (it != owner.end()) ++shared[it->second];
    }
    std::vector<ParentLink> links;
    for (const auto& [id, count] : shared) links.push_back({id, count});
    std::stable_sort(links.begin(), links.end(),
                     [](const ParentLink& a, const ParentLink& b) { return a.n_shared > b.n_shared; });
    for (std::size_t k = 0; k < links.size(); ++k)
      if (k == 0 || links[k].n_shared >= min_shared) out[c].push_back(links[k]);
  }
  return out;
}

void FragmentHistory::add(std::size_t snapshot, double time, FragmentSet set) {
  SnapshotFragments s;
  s.snapshot = snapshot;
  s.time = time;
  s.set = std::move(set);
  const std::size_t n = s.set.fragments.size();
  s.parents.assign(n, {});
  if (!snapshots_.empty()) s.parents = match_parents(snapshots_.back().set, s.set, min_shared_);

  // Children of each primary parent, in fragment-id order; the heir is the
  // child sharing most particles with it (the first such on ties).
  std::map<std::uint32_t, std::vector<std::size_t>> children;
  for (std::size_t c = 0; c < n; ++c)
    if (!s.parents[c].empty()) children[s.parents[c].front().id].push_back(c);
  std::map<std::uint32_t, std::size_t> heir;
  for (const auto& [parent, kids] : children) {
    std::size_t best = kids.front();
    for (std::size_t c : kids)
      if (s.parents[c].front().n_shared > s.parents[best].front().n_shared) best = c;
    heir[parent] = best;
  }

  s.events.resize(n);
  s.tracks.resize(n);
  const SnapshotFragments* prev = snapshots_.empty() ? nullptr : &snapshots_.back();
  std::unordered_map<std::uint32_t, std::size_t> prev_index;
  if (prev)
    for (std::size_t k = 0; k < prev->set.fragments.size(); ++k) prev_index[prev->set.fragments[k].id] = k;

  for (std::size_t c = 0; c < n; ++c) {
    const Fragment& f = s.set.fragments[c];
    if (s.parents[c].empty()) {
      s.events[c] = Event::appeared;
    } else {
      const bool merged = s.parents[c].size() > 1;
      const bool split = children[s.parents[c].front().id].size() > 1;
      s.events[c] = merged && split ? Event::split_merged
                    : merged        ? Event::merged
                    : split         ? Event::split
                                    : Event::continued;
    }
    if (!s.parents[c].empty() && heir[s.parents[c].front().id] == c) {
      const std::size_t p = prev_index.at(s.parents[c].front().id);
      s.tracks[c] = prev->tracks[p];
      trajectories_[s.tracks[c]].points.push_back(point_of(s, f));
    } else {
      Trajectory t;
      t.id = static_cast<std::uint32_t>(trajectories_.size());
      t.first_fragment = f.id;
      if (!s.parents[c].empty())
        t.points.push_back(point_of(*prev, prev->set.fragments[prev_index.at(s.parents[c].front().id)]));
      t.points.push_back(point_of(s, f));
      s.tracks[c] = t.id;
      trajectories_.push_back(std::move(t));
    }
  }
  snapshots_.push_back(std::move(s));
  if (!keep_particle_ids_ && snapshots_.size() >= 2) {
    FragmentSet& old = snapshots_[snapshots_.size() - 2].set;
    for (Fragment& g : old.fragments) std::vector<std::uint32_t>().swap(g.particle_ids);
    std::vector<std::uint32_t>().swap(old.spray_ids);
  }
}

void FragmentHistory::write_csv(const std::string& path) const {
  std::ofstream f = open_for_writing(path);
  f << "snapshot,time_s,fragment_id,parent_ids,mass_kg,centroid_x_m,centroid_y_m,centroid_z_m,"
       "velocity_x_m_s,velocity_y_m_s,velocity_z_m_s,n_particles,material,event,track_id\n";
  for (const SnapshotFragments& s : snapshots_) {
    for (std::size_t c = 0; c < s.set.fragments.size(); ++c) {
      const Fragment& g = s.set.fragments[c];
      std::string parents;
      for (const ParentLink& l : s.parents[c]) {
        if (!parents.empty()) parents += ';';
        parents += std::to_string(l.id);
      }
      f << s.snapshot << ',' << num(s.time) << ',' << g.id << ',' << parents << ',' << num(g.mass) << ','
        << num(g.centroid.x()) << ',' << num(g.centroid.y()) << ',' << num(g.centroid.z()) << ',' << num(g.velocity.x())
        << ',' << num(g.velocity.y()) << ',' << num(g.velocity.z()) << ',' << g.n_particles << ',' << g.material << ','
        << event_name(s.events[c]) << ',' << s.tracks[c] << '\n';
    }
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void FragmentHistory::write_snapshot_csv(const std::string& path) const {
  std::ofstream f = open_for_writing(path);
  f << "snapshot,time_s,n_fragments,fragment_mass_kg,spray_mass_kg,n_spray_particles,total_mass_kg,"
       "largest_fragment_kg\n";
  for (const SnapshotFragments& s : snapshots_) {
    double largest = 0.0;
    for (const Fragment& g : s.set.fragments) largest = std::max(largest, g.mass);
    f << s.snapshot << ',' << num(s.time) << ',' << s.set.fragments.size() << ',' << num(s.set.fragment_mass()) << ','
      << num(s.set.spray_mass) << ',' << s.set.n_spray_particles << ',' << num(s.set.total_mass) << ',' << num(largest)
      << '\n';
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void FragmentHistory::write_vtk(const std::string& path) const {
  std::ofstream f = open_for_writing(path);
  std::size_t n_points = 0, n_verts = 0, n_lines = 0, line_size = 0;
  for (const Trajectory& t : trajectories_) {
    n_points += t.points.size();
    if (t.points.size() == 1)
      ++n_verts;
    else {
      ++n_lines;
      line_size += t.points.size() + 1;
    }
  }
  f << "# vtk DataFile Version 3.0\n"
    << "foisph fragment trajectories (one polyline per fragment; units m, s, kg, m/s)\n"
    << "ASCII\nDATASET POLYDATA\n";
  f << "POINTS " << n_points << " double\n";
  for (const Trajectory& t : trajectories_)
    for (const auto& p : t.points)
      f << num(p.centroid.x()) << ' ' << num(p.centroid.y()) << ' ' << num(p.centroid.z()) << '\n';
  // VTK orders cells verts first, then lines; cell data follows that order.
  std::vector<const Trajectory*> cell_order;
  std::vector<std::size_t> first_point(trajectories_.size());
  for (std::size_t k = 0, offset = 0; k < trajectories_.size(); ++k) {
    first_point[k] = offset;
    offset += trajectories_[k].points.size();
  }
  if (n_verts > 0) {
    f << "VERTICES " << n_verts << ' ' << 2 * n_verts << '\n';
    for (std::size_t k = 0; k < trajectories_.size(); ++k)
      if (trajectories_[k].points.size() == 1) {
        f << "1 " << first_point[k] << '\n';
        cell_order.push_back(&trajectories_[k]);
      }
  }
  if (n_lines > 0) {
    f << "LINES " << n_lines << ' ' << line_size << '\n';
    for (std::size_t k = 0; k < trajectories_.size(); ++k) {
      const std::size_t m = trajectories_[k].points.size();
      if (m < 2) continue;
      f << m;
      for (std::size_t j = 0; j < m; ++j) f << ' ' << first_point[k] + j;
      f << '\n';
      cell_order.push_back(&trajectories_[k]);
    }
  }
  if (n_points > 0) {
    f << "POINT_DATA " << n_points << '\n';
    f << "SCALARS time_s double 1\nLOOKUP_TABLE default\n";
    for (const Trajectory& t : trajectories_)
      for (const auto& p : t.points) f << num(p.time) << '\n';
    f << "SCALARS mass_kg double 1\nLOOKUP_TABLE default\n";
    for (const Trajectory& t : trajectories_)
      for (const auto& p : t.points) f << num(p.mass) << '\n';
    f << "SCALARS fragment_id unsigned_int 1\nLOOKUP_TABLE default\n";
    for (const Trajectory& t : trajectories_)
      for (const auto& p : t.points) f << p.fragment << '\n';
    f << "VECTORS velocity_m_s double\n";
    for (const Trajectory& t : trajectories_)
      for (const auto& p : t.points)
        f << num(p.velocity.x()) << ' ' << num(p.velocity.y()) << ' ' << num(p.velocity.z()) << '\n';
  }
  if (!cell_order.empty()) {
    f << "CELL_DATA " << cell_order.size() << '\n';
    f << "SCALARS track_id unsigned_int 1\nLOOKUP_TABLE default\n";
    for (const Trajectory* t : cell_order) f << t->id << '\n';
    f << "SCALARS first_fragment_id unsigned_int 1\nLOOKUP_TABLE default\n";
    for (const Trajectory* t : cell_order) f << t->first_fragment << '\n';
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace foisph::fragments
