// Scene errors for shells: bad lay-ups and unknown materials stop with a
// message that names the field and the allowed range.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "shells/shells.h"

using namespace foisph::shells;

namespace {
ShellPartSpec coupon() {
  ShellPartSpec s;
  s.name = "coupon";
  s.geometry = RectangularPlate{.length = 0.308, .width = 0.0254, .element_size = 0.00635};
  s.section = LayupSection{{{0.0, 0.125e-3, "graphite-epoxy-C3"}, {90.0, 0.125e-3, "graphite-epoxy-C3"}}};
  return s;
}

std::string error_of(const ShellPartSpec& s) {
  try {
    validate(s, builtin_materials());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ShellSpec, GoodSpecPasses) { EXPECT_EQ(error_of(coupon()), ""); }

TEST(ShellSpec, EmptyLayup) {
  ShellPartSpec s = coupon();
  s.section = LayupSection{};
  const std::string m = error_of(s);
  EXPECT_NE(m.find("section.plies is empty"), std::string::npos) << m;
  EXPECT_NE(m.find("coupon"), std::string::npos) << m;
}

TEST(ShellSpec, ZeroAndNegativePlyThickness) {
  for (double t : {0.0, -1e-4}) {
    ShellPartSpec s = coupon();
    std::get<LayupSection>(s.section).plies[1].thickness_m = t;
    const std::string m = error_of(s);
    EXPECT_NE(m.find("section.plies[1].thickness_m"), std::string::npos) << m;
    EXPECT_NE(m.find("must be > 0"), std::string::npos) << m;
  }
}

TEST(ShellSpec, ZeroIsotropicThickness) {
  ShellPartSpec s = coupon();
  s.section = IsotropicSection{.thickness_m = 0.0, .material = "Ti-6Al-4V"};
  const std::string m = error_of(s);
  EXPECT_NE(m.find("section.thickness_m = 0 is out of range (must be > 0)"), std::string::npos) << m;
}

TEST(ShellSpec, UnknownMaterialListsKnownOnes) {
  ShellPartSpec s = coupon();
  std::get<LayupSection>(s.section).plies[0].material = "unobtainium";
  const std::string m = error_of(s);
  EXPECT_NE(m.find("section.plies[0].material 'unobtainium' is not defined"), std::string::npos) << m;
  EXPECT_NE(m.find("Ti-6Al-4V"), std::string::npos) << m;
}

TEST(ShellSpec, WrongMaterialKind) {
  ShellPartSpec s = coupon();
  std::get<LayupSection>(s.section).plies[0].material = "Ti-6Al-4V";
  EXPECT_NE(error_of(s).find("not an orthotropic ply"), std::string::npos);
  s = coupon();
  s.section = IsotropicSection{.thickness_m = 1e-3, .material = "graphite-epoxy-C3"};
  EXPECT_NE(error_of(s).find("isotropic section needs a metal"), std::string::npos);
}

TEST(ShellSpec, OtherRanges) {
  ShellPartSpec s = coupon();
  s.formulation.hourglass_coefficient = 0.0;
  EXPECT_NE(error_of(s).find("formulation.hourglass_coefficient = 0 is out of range (allowed (0, 0.5])"),
            std::string::npos);
  s = coupon();
  s.erosion.failed_layers = 3;
  EXPECT_NE(error_of(s).find("erosion.failed_layers = 3 is out of range (allowed 0...2"), std::string::npos);
  s = coupon();
  s.fixed.push_back(FixedBoundary{.nodes = NodeSelection{.set = "root", .box = {}, .ids = {}}});
  EXPECT_NE(error_of(s).find("fixed[0].nodes.set 'root' is not a node set"), std::string::npos);
  s = coupon();
  s.geometry = FanBlade{.r_root = 0.42, .r_tip = 0.4, .chord_root = 0.1, .chord_tip = 0.1, .element_size = 0.02};
  EXPECT_NE(error_of(s).find("blade.r_tip = 0.4 is out of range (must be > blade.r_root = 0.42)"), std::string::npos);
  // build_shell_model validates too
  s = coupon();
  s.section = LayupSection{};
  EXPECT_THROW(build_shell_model(s, builtin_materials()), std::invalid_argument);
}
