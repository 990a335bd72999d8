#pragma once
// The `foisph` command line: one CLI11 parser with a subcommand per command.
// Each command registers its options on it (add_command) and runs after a
// successful parse. Bad input of any command is reported one way: exit 2,
// "foisph COMMAND: message" on stderr, then the command's synopsis; help
// (`foisph COMMAND --help`, `foisph help COMMAND`) prints its usage on stdout.
#include <CLI/CLI.hpp>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace foisph::cli {

/// Bad command-line input; the message names the argument and what is allowed.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class CommandLine {
 public:
  /// `usage` is what `foisph help` (and `foisph` alone, on stderr) prints.
  explicit CommandLine(std::string usage = {});

  /// Adds the subcommand `name`. `usage` is printed by `--help` and
  /// `help NAME`; its synopsis (the lines before the first indented one)
  /// follows a bad-input message. `run` runs after a successful parse and
  /// returns the exit code; a UsageError it throws exits 2 like a parse error.
  CLI::App& add_command(const std::string& name, std::string usage, std::function<int()> run);

  /// A `foisph help TOPIC` topic besides the commands (e.g. "scene").
  void add_help_topic(const std::string& name, std::function<int()> print);

  /// Parses `words` (argv after the program name), runs the command they
  /// name and returns its exit code.
  int run(const std::vector<std::string>& words);

  /// Runs command `name` on the words after it (a leading `name` is skipped).
  int run_command(const std::string& name, std::vector<std::string> words);

 private:
  struct Command {
    std::string name, usage;
    CLI::App* app = nullptr;
    std::function<int()> run;
  };
  const Command* parsed_command() const;
  int refuse(const std::string& message, const std::vector<std::string>& words) const;
  int help(const std::string& topic) const;
  std::string help_topics() const;

  CLI::App app_;
  std::string usage_;
  std::vector<Command> commands_;
  std::vector<std::pair<std::string, std::function<int()>>> topics_;
  std::string help_topic_;
};

constexpr long long kNoUpperLimit = std::numeric_limits<long long>::max();

/// The option takes a whole number in [lo, hi] (hi = kNoUpperLimit: >= lo);
/// anything else ("1.5", "abc", "0" below lo) is refused with
/// "--name VALUE: must be a whole number in [lo, hi]".
CLI::Option* whole_number(CLI::Option* option, long long lo, long long hi = kNoUpperLimit);

/// The option takes a finite number > 0, or >= `minimum` when that is given
/// (`what` names it, e.g. "a frequency in Hz"; `why` explains the minimum).
CLI::Option* positive_number(CLI::Option* option, const std::string& what, double minimum = 0.0,
                             const std::string& why = {});

/// The option takes a number of bytes > 0 with an optional suffix K, M, G
/// or T (powers of 1024): "8G", "512M", "1e9". The value it stores is the
/// byte count; anything else ("0", "-1G", "8GB", "lots") is refused with
/// "--name VALUE: must be a positive number of bytes ...".
CLI::Option* byte_count(CLI::Option* option);

/// Whole-string finite number (e.g. "10e3"); `what` names the argument in errors.
double parse_number(const std::string& text, const std::string& what);
/// "a,b,c" → finite numbers.
std::vector<double> parse_numbers(const std::string& list, const std::string& what);
std::vector<std::string> split_list(const std::string& text, char separator = ',');

}  // namespace foisph::cli
