// The cited material files (shells/materials/*.toml) and the C++ factories
// tests use must hold the same constants (exact match of the literals).
#include <gtest/gtest.h>

#include <toml++/toml.h>
#include <string>

#include "shells/materials.h"

using namespace foisph::shells;

namespace {
void compare(const std::string& file, const JohnsonCook& jc, const char* name) {
  const toml::table tbl = toml::parse_file(std::string(FOISPH_SOURCE_DIR) + "/shells/materials/" + file);
  const auto mat = tbl["material"][0];
  ASSERT_TRUE(mat.is_table()) << file;
  EXPECT_EQ(mat["name"].value_or(std::string()), name);
  EXPECT_EQ(mat["model"].value_or(std::string()), "johnson_cook");
  const std::pair<const char*, double> fields[] = {{"rho", jc.rho},       {"E", jc.E},
                                                   {"nu", jc.nu},         {"cp", jc.cp},
                                                   {"A", jc.A},           {"B", jc.B},
                                                   {"n", jc.n},           {"C", jc.C},
                                                   {"m", jc.m},           {"eps_dot0", jc.eps_dot0},
                                                   {"T_room", jc.T_room}, {"T_melt", jc.T_melt},
                                                   {"D1", jc.D1},         {"D2", jc.D2},
                                                   {"D3", jc.D3},         {"D4", jc.D4},
                                                   {"D5", jc.D5},         {"taylor_quinney", jc.taylor_quinney}};
  for (const auto& [key, value] : fields) {
    const auto v = mat[key].value<double>();
    ASSERT_TRUE(v.has_value()) << file << ": missing " << key;
    EXPECT_EQ(*v, value) << file << ": " << key;
  }
}

void compare(const std::string& file, const OrthotropicPly& ply, const char* name) {
  const toml::table tbl = toml::parse_file(std::string(FOISPH_SOURCE_DIR) + "/shells/materials/" + file);
  const auto mat = tbl["material"][0];
  ASSERT_TRUE(mat.is_table()) << file;
  EXPECT_EQ(mat["name"].value_or(std::string()), name);
  EXPECT_EQ(mat["model"].value_or(std::string()), "orthotropic_ply");
  const std::pair<const char*, double> fields[] = {
      {"rho", ply.rho}, {"E1", ply.E1},   {"E2", ply.E2},    {"G12", ply.G12}, {"nu12", ply.nu12},
      {"G23", ply.G23}, {"G13", ply.G13}, {"Xt", ply.Xt},    {"Xc", ply.Xc},   {"Yt", ply.Yt},
      {"Yc", ply.Yc},   {"Sc", ply.Sc},   {"beta", ply.beta}};
  for (const auto& [key, value] : fields) {
    const auto v = mat[key].value<double>();
    ASSERT_TRUE(v.has_value()) << file << ": missing " << key;
    EXPECT_EQ(*v, value) << file << ": " << key;
  }
}
}  // namespace

TEST(MaterialFiles, Ti6Al4VMatchesFactory) { compare("ti6al4v.toml", ti6al4v_johnson_cook(), "Ti-6Al-4V"); }
TEST(MaterialFiles, Al6061MatchesFactory) { compare("al6061.toml", al6061_t6_johnson_cook(), "Al-6061-T6"); }
TEST(MaterialFiles, Im7Ply8551MatchesFactory) { compare("im7_8551_7.toml", im7_8551_7_ply(), "IM7/8551-7"); }
