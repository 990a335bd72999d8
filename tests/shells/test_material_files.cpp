// The cited material files (shells/materials/*.toml) and the C++ factories
// tests use must hold the same constants (exact match of the literals).
#include <gtest/gtest.h>

#include <string>
#include <toml++/toml.h>

#include "shells/materials.h"

using namespace foisph::shells;

namespace {
void compare(const std::string& file, const JohnsonCook& jc, const char* name) {
  const toml::table tbl = toml::parse_file(std::string(FOISPH_SOURCE_DIR) + "/shells/materials/" + file);
  const auto mat = tbl["material"][0];
  ASSERT_TRUE(mat.is_table()) << file;
  EXPECT_EQ(mat["name"].value_or(std::string()), name);
  EXPECT_EQ(mat["model"].value_or(std::string()), "johnson_cook");
  const std::pair<const char*, double> fields[] = {
      {"rho", jc.rho}, {"E", jc.E},           {"nu", jc.nu},         {"cp", jc.cp}, {"A", jc.A},
      {"B", jc.B},     {"n", jc.n},           {"C", jc.C},           {"m", jc.m},   {"eps_dot0", jc.eps_dot0},
      {"T_room", jc.T_room}, {"T_melt", jc.T_melt}, {"D1", jc.D1},   {"D2", jc.D2}, {"D3", jc.D3},
      {"D4", jc.D4},   {"D5", jc.D5},         {"taylor_quinney", jc.taylor_quinney}};
  for (const auto& [key, value] : fields) {
    const auto v = mat[key].value<double>();
    ASSERT_TRUE(v.has_value()) << file << ": missing " << key;
    EXPECT_EQ(*v, value) << file << ": " << key;
  }
}
}  // namespace

TEST(MaterialFiles, Ti6Al4VMatchesFactory) { compare("ti6al4v.toml", ti6al4v_johnson_cook(), "Ti-6Al-4V"); }
TEST(MaterialFiles, Al6061MatchesFactory) { compare("al6061.toml", al6061_t6_johnson_cook(), "Al-6061-T6"); }
