// Bad scenes: each file under tests/cases/bad_scenes/ holds one error and
// states, in "# expect: <fragment>" lines, what the SceneError message must
// contain (file name, line number or "command line", key, allowed range).
// "# set: key=value" lines are passed to the loader as --set overrides.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cases/scene_loader.h"

namespace foisph::cases {
namespace {

namespace fs = std::filesystem;

struct BadScene {
  fs::path path;
  std::vector<std::string> expect;
  std::vector<std::string> overrides;
};

std::vector<BadScene> bad_scenes() {
  std::vector<BadScene> out;
  const fs::path dir = fs::path(FOISPH_SOURCE_DIR) / "tests" / "cases" / "bad_scenes";
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    BadScene b{e.path(), {}, {}};
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("# expect: ", 0) == 0) b.expect.push_back(line.substr(10));
      if (line.rfind("# set: ", 0) == 0) b.overrides.push_back(line.substr(7));
    }
    out.push_back(b);
  }
  std::sort(out.begin(), out.end(), [](const BadScene& a, const BadScene& b) { return a.path < b.path; });
  return out;
}

TEST(BadScenes, EachThrowsTheDocumentedMessage) {
  const auto scenes = bad_scenes();
  ASSERT_GE(scenes.size(), 8u);
  for (const auto& b : scenes) {
    SCOPED_TRACE(b.path.filename().string());
    ASSERT_FALSE(b.expect.empty()) << "no '# expect:' line";
    try {
      load_scene(b.path.string(), b.overrides);
      ADD_FAILURE() << "loaded without error";
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(b.path.string(), 0), 0u) << "message must start with the file name: " << what;
      for (const auto& frag : b.expect)
        EXPECT_NE(what.find(frag), std::string::npos) << "missing '" << frag << "' in: " << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something other than SceneError: " << e.what();
    }
  }
}

TEST(BadScenes, MissingFile) { EXPECT_THROW(load_scene("no/such/scene.toml"), SceneError); }

}  // namespace
}  // namespace foisph::cases
