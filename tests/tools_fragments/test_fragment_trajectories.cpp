// Fragments matched across snapshots by shared particle ids: a blob that
// splits gives two children with the blob as parent; when they meet again
// the merged fragment records both parents. Ids, parents, events and
// trajectories are exact.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "tools/fragments/trajectories.h"

using namespace foisph::fragments;
using Eigen::Vector3d;

namespace {

constexpr double pitch = 1.0e-3;

struct Cloud {
  std::vector<std::uint32_t> id;
  std::vector<Vector3d> x, v;
  std::vector<double> m;
  void add_blob(std::uint32_t first_id, const Vector3d& corner, int n, const Vector3d& vel) {
    std::uint32_t k = first_id;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int l = 0; l < n; ++l) {
          id.push_back(k++);
          x.push_back(corner + pitch * Vector3d(i, j, l));
          v.push_back(vel);
          m.push_back(0.125);
        }
  }
  FragmentSet fragments() const {
    FragmentOptions o;
    o.link_length = 1.5 * pitch;
    o.min_particles = 5;
    return find_fragments(ParticleView{id, x, v, m, {}}, o);
  }
};

// Halves A (ids 0..63) and B (ids 64..127) at a gap g (in pitches) between
// their facing layers.
Cloud two_halves(double gap) {
  Cloud c;
  c.add_blob(0, Vector3d::Zero(), 4, Vector3d(-1, 0, 0));
  c.add_blob(64, Vector3d((3 + gap) * pitch, 0, 0), 4, Vector3d(1, 0, 0));
  return c;
}

std::vector<std::uint32_t> ids_of(const std::vector<ParentLink>& links) {
  std::vector<std::uint32_t> out;
  for (const auto& l : links) out.push_back(l.id);
  return out;
}

}  // namespace

TEST(FragmentTrajectories, SplitThenMerge) {
  FragmentHistory h(5);
  h.add(0, 0.0, two_halves(1.0).fragments());   // touching: one blob
  h.add(1, 1e-3, two_halves(4.0).fragments());  // apart: split
  h.add(2, 2e-3, two_halves(1.0).fragments());  // together again: merge
  const auto& s = h.snapshots();
  ASSERT_EQ(s.size(), 3u);

  ASSERT_EQ(s[0].set.fragments.size(), 1u);
  EXPECT_EQ(s[0].set.fragments[0].id, 0u);
  EXPECT_TRUE(s[0].parents[0].empty());
  EXPECT_EQ(s[0].events[0], Event::appeared);

  // Split: both children carry the blob (id 0) as their only parent, each
  // sharing its 64 particles.
  ASSERT_EQ(s[1].set.fragments.size(), 2u);
  EXPECT_EQ(s[1].set.fragments[0].id, 0u);
  EXPECT_EQ(s[1].set.fragments[1].id, 64u);
  for (int c = 0; c < 2; ++c) {
    ASSERT_EQ(s[1].parents[c].size(), 1u);
    EXPECT_EQ(s[1].parents[c][0].id, 0u);
    EXPECT_EQ(s[1].parents[c][0].n_shared, 64u);
    EXPECT_EQ(s[1].events[c], Event::split);
  }

  // Merge: one fragment with both parents, 0 and 64.
  ASSERT_EQ(s[2].set.fragments.size(), 1u);
  EXPECT_EQ(s[2].set.fragments[0].id, 0u);
  EXPECT_EQ(ids_of(s[2].parents[0]), (std::vector<std::uint32_t>{0, 64}));
  EXPECT_EQ(s[2].events[0], Event::merged);

  // Trajectories: the blob's line runs 0 -> child 0 -> merged fragment; child
  // 64 starts its own line at the blob's centroid of snapshot 0.
  const auto& t = h.trajectories();
  ASSERT_EQ(t.size(), 2u);
  ASSERT_EQ(t[0].points.size(), 3u);
  EXPECT_EQ(t[0].points[1].fragment, 0u);
  ASSERT_EQ(t[1].points.size(), 2u);
  EXPECT_EQ(t[1].first_fragment, 64u);
  EXPECT_EQ(t[1].points[0].snapshot, 0u);
  EXPECT_EQ(t[1].points[0].centroid, s[0].set.fragments[0].centroid);
  EXPECT_EQ(t[1].points[1].fragment, 64u);
  EXPECT_EQ(s[1].tracks[0], 0u);
  EXPECT_EQ(s[1].tracks[1], 1u);
  EXPECT_EQ(s[2].tracks[0], 0u);
}

// A secondary parent needs min_shared particles: two particles that drift
// from one fragment to another do not make a merge.
TEST(FragmentTrajectories, FewSharedParticlesAreNotAMerge) {
  FragmentSet prev, cur;
  auto frag = [](std::uint32_t first, std::uint32_t n) {
    Fragment f;
    for (std::uint32_t k = 0; k < n; ++k) f.particle_ids.push_back(first + k);
    f.id = first;
    f.n_particles = n;
    return f;
  };
  prev.fragments = {frag(0, 20), frag(100, 20)};
  Fragment grown = frag(0, 20);
  grown.particle_ids.insert(grown.particle_ids.end(), {100, 101});
  cur.fragments = {grown, frag(102, 18)};
  const auto links = match_parents(prev, cur, 5);
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(ids_of(links[0]), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(ids_of(links[1]), (std::vector<std::uint32_t>{100}));
  EXPECT_EQ(links[1][0].n_shared, 18u);
  EXPECT_EQ(ids_of(match_parents(prev, cur, 2)[0]), (std::vector<std::uint32_t>{0, 100}));
}

// fragments.csv holds one row per fragment and snapshot with the parent
// list; the VTK file declares one point per trajectory point and the line
// connectivity of the two trajectories.
TEST(FragmentTrajectories, WritesCsvAndVtk) {
  FragmentHistory h(5);
  h.add(0, 0.0, two_halves(1.0).fragments());
  h.add(1, 1e-3, two_halves(4.0).fragments());
  const auto dir = std::filesystem::temp_directory_path() / ("foisph_traj_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  h.write_csv((dir / "fragments.csv").string());
  h.write_vtk((dir / "t.vtk").string());

  std::ifstream csv(dir / "fragments.csv");
  std::vector<std::string> lines;
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].substr(0, 47), "snapshot,time_s,fragment_id,parent_ids,mass_kg,");
  EXPECT_EQ(lines[1].substr(0, 11), "0,0,0,,16,0");
  EXPECT_EQ(lines[2].substr(0, 15), "1,0.001,0,0,8,0");
  EXPECT_EQ(lines[3].substr(0, 16), "1,0.001,64,0,8,0");
  EXPECT_NE(lines[3].find(",64,0,split,1"), std::string::npos) << lines[3];

  std::ifstream vtk(dir / "t.vtk");
  std::stringstream all;
  all << vtk.rdbuf();
  const std::string text = all.str();
  EXPECT_NE(text.find("POINTS 4 double"), std::string::npos);
  EXPECT_NE(text.find("LINES 2 6\n2 0 1\n2 2 3\n"), std::string::npos);
  EXPECT_NE(text.find("CELL_DATA 2"), std::string::npos);
  std::filesystem::remove_all(dir);
}
