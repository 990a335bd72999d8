#pragma once
// Command-line parsing shared by the gci, filter and converge subcommands.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace foisph::verify::cli {

/// Bad command-line input; the message names the argument and what is allowed.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct OptionSpec {
  std::string name;  ///< without the leading "--"
  bool takes_value = true;
  bool repeatable = false;
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> options;

  bool has(const std::string& name) const { return options.count(name) != 0; }
  /// The value of a single-valued option, if given.
  std::optional<std::string> get(const std::string& name) const;
  /// All values of a repeatable option (empty if absent).
  std::vector<std::string> all(const std::string& name) const;
};

/// Accepts `--name value` and `--name=value`; a leading word equal to
/// `command` (the subcommand itself) is skipped. Unknown or repeated
/// options and missing values throw UsageError.
Args parse_args(const std::vector<std::string>& args, std::string_view command, const std::vector<OptionSpec>& spec);

/// Whole-string number (e.g. "10e3"); `what` names the argument in errors.
double parse_number(const std::string& text, const std::string& what);
/// Positive integer.
long parse_count(const std::string& text, const std::string& what);
/// "a,b,c" → numbers.
std::vector<double> parse_numbers(const std::string& list, const std::string& what);
std::vector<std::string> split_list(const std::string& text, char separator = ',');

}  // namespace foisph::verify::cli
