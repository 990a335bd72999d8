#pragma once
// Declared scene parameters, in the manner of deal.II's ParameterHandler:
// each table of a scene file declares its keys (type, unit dimension,
// default or required, allowed range, one-line doc) next to the code that
// reads them, and a ParameterReader refuses any key that was not declared.
// Real values are a bare number (SI) or a string with a unit ("8 mm").
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <toml++/toml.h>

#include "cases/schema/scene_error.h"
#include "cases/schema/units.h"

namespace foisph::schema {

using Vec3 = std::array<double, 3>;

/// An interval with open or closed ends; a missing end is unbounded.
struct Range {
  struct Bound {
    double value;
    bool open;
  };
  std::optional<Bound> lo, hi;

  static Range any() { return {}; }
  static Range positive() { return {Bound{0.0, true}, std::nullopt}; }       ///< (0, inf)
  static Range non_negative() { return {Bound{0.0, false}, std::nullopt}; }  ///< [0, inf)
  static Range at_least(double a) { return {Bound{a, false}, std::nullopt}; }
  static Range above(double a) { return {Bound{a, true}, std::nullopt}; }
  static Range open(double a, double b) { return {Bound{a, true}, Bound{b, true}}; }
  static Range closed(double a, double b) { return {Bound{a, false}, Bound{b, false}}; }
  static Range open_closed(double a, double b) { return {Bound{a, true}, Bound{b, false}}; }
  static Range closed_open(double a, double b) { return {Bound{a, false}, Bound{b, true}}; }

  bool contains(double x) const;
  /// "(0, 1] m", "> 0 kg", ">= 0 Pa", "any value"
  std::string describe(const std::string& unit = "") const;
};

enum class ParamType { real, integer, boolean, string, vector3, string_list, table, custom };
enum class Presence { required, optional, defaulted };

using ParamValue =
    std::variant<std::monostate, double, std::int64_t, bool, std::string, Vec3, std::vector<std::string>>;

struct ParamDecl {
  std::string key;
  ParamType type = ParamType::real;
  Dimension dim = Dimension::dimensionless;
  Presence presence = Presence::defaulted;
  ParamValue default_value;
  Range range;
  std::vector<std::string> choices;  ///< allowed strings (string, string_list)
  std::string doc;
};

/// The keys one TOML table may hold.
class ParameterSchema {
 public:
  /// `header` names the table in messages: "[run]", "[[body]]", "[material.eos] type \"gruneisen\"".
  explicit ParameterSchema(std::string header) : header_(std::move(header)) {}

  ParameterSchema& real(std::string key, Dimension dim, double default_value, Range range, std::string doc);
  ParameterSchema& required_real(std::string key, Dimension dim, Range range, std::string doc);
  ParameterSchema& optional_real(std::string key, Dimension dim, Range range, std::string doc);
  ParameterSchema& integer(std::string key, std::int64_t default_value, Range range, std::string doc);
  ParameterSchema& boolean(std::string key, bool default_value, std::string doc);
  ParameterSchema& string(std::string key, std::string default_value, std::vector<std::string> choices,
                          std::string doc);
  ParameterSchema& required_string(std::string key, std::vector<std::string> choices, std::string doc);
  ParameterSchema& optional_string(std::string key, std::vector<std::string> choices, std::string doc);
  ParameterSchema& vector3(std::string key, Dimension dim, Vec3 default_value, std::string doc);
  ParameterSchema& optional_vector3(std::string key, Dimension dim, std::string doc);
  ParameterSchema& string_list(std::string key, std::vector<std::string> default_value,
                               std::vector<std::string> choices, std::string doc);
  /// A nested table ([material.eos]) read by its own schema.
  ParameterSchema& table(std::string key, Presence presence, std::string doc);
  /// A value the caller reads itself (e.g. EOS table rows); only presence is checked here.
  ParameterSchema& custom(std::string key, Presence presence, std::string doc);
  /// Appends the keys of `other`: a table whose keys several modules declare ([run]).
  ParameterSchema& include(const ParameterSchema& other);

  const ParamDecl* find(const std::string& key) const;
  const std::vector<ParamDecl>& decls() const { return decls_; }
  const std::string& header() const { return header_; }
  /// "name, material, shape, ..."
  std::string key_list() const;
  /// "; did you mean 'material'?" for a near miss of a declared key, else "".
  std::string suggest(const std::string& key) const;
  /// One line per key: key, type/unit, default or "required", range, doc.
  std::string document() const;

 private:
  ParameterSchema& add(ParamDecl d);
  std::string header_;
  std::vector<ParamDecl> decls_;
};

/// Where a scene's values come from, for error messages.
struct SceneSource {
  std::string file;  ///< the path as given to the loader
  /// key path ("body.bird.pitch") -> the --set text that wrote it.
  std::map<std::string, std::string> overrides;
};

/// Reads one TOML table against its schema. Every accessor checks type,
/// unit and range and throws SceneError naming file, line, key path and the
/// allowed values. Absent keys give their declared default.
class ParameterReader {
 public:
  /// path: key path prefix for messages and overrides ("run", "body.bird",
  /// "material.bird.eos"); what: the table in words ("[[body]] 'bird'").
  ParameterReader(const toml::table& table, const ParameterSchema& schema, const SceneSource& source, std::string path,
                  std::string what);

  /// Throws on an undeclared key or a missing required key. Call first.
  void check_keys() const;

  bool has(const std::string& key) const;
  double real(const std::string& key) const;
  std::optional<double> optional_real(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::optional<std::string> optional_string(const std::string& key) const;
  Vec3 vector3(const std::string& key) const;
  std::optional<Vec3> optional_vector3(const std::string& key) const;
  std::vector<std::string> string_list(const std::string& key) const;
  /// A declared nested table, or nullptr when absent (throws if not a table).
  const toml::table* table(const std::string& key) const;
  /// The raw node of a declared key, or nullptr.
  const toml::node* node(const std::string& key) const;

  /// "file:12" or "file: command line (--set k=v)" for a key; the table's
  /// header line when the key is absent.
  std::string where(const std::string& key) const;
  /// The table's own location (its header line).
  std::string where_table() const;
  /// "body.bird.pitch"
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& what() const { return what_; }

  /// file:line: path.key = <value>: message
  [[noreturn]] void fail_value(const std::string& key, const std::string& message) const;
  /// file:line: message (at the key's line, or the table's if absent)
  [[noreturn]] void fail_at(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_table(const std::string& message) const;

 private:
  const ParamDecl& decl(const std::string& key) const;
  double to_real(const toml::node& n, const ParamDecl& d, const std::string& key, const char* element) const;
  void check_range(double v, const ParamDecl& d, const std::string& key) const;
  std::string shown_value(const std::string& key) const;

  const toml::table& table_;
  const ParameterSchema& schema_;
  const SceneSource& source_;
  std::string path_;
  std::string what_;
};

/// The reader of one element of an array of tables: key paths "<kind>.<name>.key",
/// messages about "[[<kind>]] '<name>'".
ParameterReader element_reader(const toml::table& table, const ParameterSchema& schema, const SceneSource& source,
                               const std::string& kind, const std::string& name);

/// A declared vector3 key normalised to unit length; a zero or non-finite vector is refused.
Vec3 unit_vector(const ParameterReader& r, const std::string& key);

/// Names appear in --set key paths (so no '.') and in file names: letters,
/// digits, '_', '-' (and '.' where allow_dot).
void check_name(const ParameterReader& r, const std::string& key, const std::string& name, bool allow_dot = false);

/// "a, b, c" for messages that list the names defined; "none" when empty.
std::string name_list(const std::vector<std::string>& names);

/// "file:12" for a node parsed from the file.
std::string where_node(const SceneSource& source, const toml::source_region& region);
/// Formats an SI number for messages: 0.001, 2.5e+06.
std::string format_number(double v);

}  // namespace foisph::schema
