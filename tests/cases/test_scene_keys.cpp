// Each module owns its scene keys (<module>/scene_keys.h): a key declared
// in a module reaches the reference `foisph help scene` prints with its
// unit, default and range, and no file outside the modules' keys files
// (cases/scene_loader.cpp above all) declares keys of its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cases/ingestion/scene_keys.h"
#include "cases/scene_keys.h"
#include "cases/scene_loader.h"
#include "contact/scene_keys.h"
#include "eos/scene_keys.h"
#include "shells/scene_keys.h"
#include "sph/scene_keys.h"

namespace foisph {
namespace {

namespace fs = std::filesystem;

std::vector<const schema::ParameterSchema*> module_schemas() {
  std::vector<const schema::ParameterSchema*> all{
      &sph::run_schema(),      &sph::material_schema(),    &sph::artificial_viscosity_schema(),
      &sph::body_schema(),     &shells::run_schema(),      &shells::shell_schema(),
      &contact::wall_schema(), &contact::contact_schema(), &ingestion::probe_schema(),
      &cases::output_schema()};
  for (const std::string& type : eos::eos_types()) all.push_back(&eos::eos_schema(type));
  return all;
}

// Every key line of every module's document (key, type and unit, default or
// "required", range, doc) appears in the scene reference.
TEST(SceneKeys, EveryModuleKeyReachesTheReference) {
  const std::string reference = cases::scene_reference();
  std::size_t keys = 0;
  for (const schema::ParameterSchema* s : module_schemas()) {
    std::istringstream lines(s->document());
    std::string line;
    std::getline(lines, line);  // the module's header; the scene shows its table's
    while (std::getline(lines, line)) {
      EXPECT_NE(reference.find(line + "\n"), std::string::npos) << s->header() << ": " << line;
      ++keys;
    }
  }
  EXPECT_GT(keys, 80u);
  // A key of each module, in the form `foisph help scene` prints it.
  for (const char* line :
       {"  cfl (number; default 0.3; (0, 1)): Courant factor",
        "  shell_dt_factor (number; default 0.9; (0, 1]): TSSFAC",
        "  leading_edge_thickness (number, m; default 0 m; >= 0 m): blade: thickness of the leading-edge strip",
        "  penalty_scale (number; default 0.1; (0, 1]): SF in k = SF m / dt^2",
        "  voxel_size (number, m; default 0.005 m; (0, 1) m): voxel of the crossing-mass grid",
        "  C (number, m/s; required; > 0 m/s): bulk sound speed"})
    EXPECT_NE(reference.find(line), std::string::npos) << line;
}

// The [run] table is composed of the run's own keys and those of the SPH
// step and the shells: all of them are accepted and documented.
TEST(SceneKeys, RunTableComposesTheModulesRunKeys) {
  for (const schema::ParameterSchema* part : {&sph::run_schema(), &shells::run_schema()})
    for (const schema::ParamDecl& d : part->decls()) EXPECT_NE(cases::run_schema().find(d.key), nullptr) << d.key;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A schema is built (ParameterSchema p("[[body]]")) and keys are declared
// (.real("pitch", D::length, ...): a key literal followed by more
// arguments; a reader's r.real("pitch") has none) only in the modules'
// scene_keys.cpp files and in the machinery under cases/schema.
TEST(SceneKeys, NoKeysAreDeclaredOutsideTheModulesKeysFiles) {
  const std::regex schema_object(R"(ParameterSchema\s+\w+\s*[({]\s*")");
  const std::regex declaration(
      R"(\.(required_|optional_)?(real|integer|boolean|string|vector3|string_list|table|custom)\(\s*"[^"]*"\s*,)");
  const fs::path root = FOISPH_SOURCE_DIR;
  std::size_t scanned = 0, keys_files = 0;
  for (const char* folder : {"cases", "eos", "sph", "shells", "contact", "tools"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const fs::path& p = entry.path();
      if (p.extension() != ".cpp" && p.extension() != ".h") continue;
      const std::string rel = fs::relative(p, root).generic_string();
      if (rel.rfind("cases/schema/", 0) == 0) continue;
      const std::string text = read_text(p);
      if (p.filename() == "scene_keys.cpp") {
        ++keys_files;
        EXPECT_TRUE(std::regex_search(text, declaration)) << rel << " declares no keys";
        continue;
      }
      ++scanned;
      EXPECT_FALSE(std::regex_search(text, schema_object)) << rel << " builds a ParameterSchema";
      std::smatch m;
      if (std::regex_search(text, m, declaration)) ADD_FAILURE() << rel << " declares a key: " << m.str();
    }
  }
  EXPECT_EQ(keys_files, 6u) << "cases, cases/ingestion, eos, sph, shells, contact";
  EXPECT_GT(scanned, 40u);
  // The check does see a declaration when there is one.
  EXPECT_TRUE(
      std::regex_search(std::string(R"(p.real("cfl", D::dimensionless, 0.3, Range::open(0, 1), "C"))"), declaration));
  EXPECT_FALSE(std::regex_search(std::string(R"(s.cfl = r.real("cfl");)"), declaration));
  EXPECT_TRUE(std::regex_search(read_text(root / "sph/scene_keys.cpp"), schema_object));
}

}  // namespace
}  // namespace foisph
