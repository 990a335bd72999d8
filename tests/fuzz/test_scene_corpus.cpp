// The fuzz seed corpus as a plain test (issue 7, "Input robustness"): every
// file under tests/fuzz/corpus/ -- the shipped scenes and the malformed
// ones (truncated, wrong types, huge numbers, unicode, deep nesting,
// duplicate keys, bad units, binary) -- goes through the loader exactly
// as the fuzz target feeds it. Each must either load or throw SceneError:
// no other exception, no crash, and within 1 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cases/scene_loader.h"

namespace foisph::cases {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(FOISPH_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SceneCorpus, EveryFileLoadsOrThrowsSceneErrorWithinOneSecond) {
  const auto files = corpus_files();
  ASSERT_GE(files.size(), 30u) << "the seed corpus is missing";
  std::size_t loaded = 0, refused = 0;
  for (const auto& path : files) {
    SCOPED_TRACE(path.filename().string());
    const std::string text = read_bytes(path);
    const auto start = std::chrono::steady_clock::now();
    try {
      (void)load_scene_from_string(text, "fuzz.toml", {});
      ++loaded;
    } catch (const SceneError& e) {
      ++refused;
      // A clean error names the input.
      EXPECT_EQ(std::string(e.what()).rfind("fuzz.toml", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something other than SceneError: " << e.what();
    } catch (...) {
      ADD_FAILURE() << "threw a non-standard exception";
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0) << "the loader took " << seconds << " s";
  }
  EXPECT_GT(loaded, 0u) << "the shipped scenes (scene_*) should load";
  EXPECT_GT(refused, 0u);
}

TEST(SceneCorpus, MalformedScenesAreRefused) {
  // The bad_* files each hold at least one error by construction.
  std::size_t bad = 0;
  for (const auto& path : corpus_files()) {
    const std::string name = path.filename().string();
    if (name.rfind("bad_", 0) != 0) continue;
    ++bad;
    SCOPED_TRACE(name);
    EXPECT_THROW((void)load_scene_from_string(read_bytes(path), "fuzz.toml", {}), SceneError);
  }
  EXPECT_GE(bad, 20u);
}

}  // namespace
}  // namespace foisph::cases
