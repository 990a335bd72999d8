#include "tools/command_line/command_line.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace foisph::cli {
namespace {

constexpr const char* help_usage =
    "usage: foisph help [TOPIC]\n"
    "  prints the usage of a command (TOPIC = its name) or a reference (TOPIC = scene)\n";

// The lines of a usage text before its first indented line.
std::string synopsis(const std::string& usage) {
  std::string out;
  std::size_t start = 0;
  while (start < usage.size() && usage.compare(start, 2, "  ") != 0) {
    const std::size_t end = usage.find('\n', start);
    out += usage.substr(start, end == std::string::npos ? std::string::npos : end + 1 - start);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string format_number(double v, int digits = 6) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace

CommandLine::CommandLine(std::string usage) : app_("foisph"), usage_(std::move(usage)) {
  app_.require_subcommand(1);
  CLI::App& help_app = add_command("help", help_usage, [this] { return help(help_topic_); });
  help_app.add_option("TOPIC", help_topic_);
}

CLI::App& CommandLine::add_command(const std::string& name, std::string usage, std::function<int()> run) {
  CLI::App* app = app_.add_subcommand(name);
  commands_.push_back({name, std::move(usage), app, std::move(run)});
  return *app;
}

void CommandLine::add_help_topic(const std::string& name, std::function<int()> print) {
  topics_.emplace_back(name, std::move(print));
}

const CommandLine::Command* CommandLine::parsed_command() const {
  for (const CLI::App* parsed : app_.get_subcommands())
    for (const Command& c : commands_)
      if (c.app == parsed) return &c;
  return nullptr;
}

int CommandLine::run(const std::vector<std::string>& words) {
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 takes them last first
  try {
    app_.parse(reversed);
    const Command* command = parsed_command();
    if (!command) throw UsageError("no command given");
    return command->run();
  } catch (const CLI::CallForHelp&) {
    const Command* command = parsed_command();
    std::cout << (command ? command->usage : usage_);
    return 0;
  } catch (const CLI::ParseError& e) {
    return refuse(e.what(), words);
  } catch (const UsageError& e) {
    return refuse(e.what(), words);
  }
}

int CommandLine::run_command(const std::string& name, std::vector<std::string> words) {
  if (words.empty() || words.front() != name) words.insert(words.begin(), name);
  return run(words);
}

int CommandLine::refuse(const std::string& message, const std::vector<std::string>& words) const {
  const Command* command = parsed_command();
  if (!command) {
    if (!words.empty()) std::cerr << "foisph: unknown command '" << words.front() << "'\n";
    std::cerr << usage_;
    return 2;
  }
  std::cerr << "foisph " << command->name << ": " << message << '\n' << synopsis(command->usage);
  if (command->name != "help") std::cerr << "(foisph " << command->name << " --help lists the options)\n";
  return 2;
}

std::string CommandLine::help_topics() const {
  std::string list;
  for (const auto& [name, print] : topics_) list += (list.empty() ? "" : ", ") + name;
  for (const Command& c : commands_)
    if (c.name != "help") list += (list.empty() ? "" : ", ") + c.name;
  return list;
}

int CommandLine::help(const std::string& topic) const {
  if (topic.empty()) {
    std::cout << usage_;
    return 0;
  }
  for (const auto& [name, print] : topics_)
    if (name == topic) return print();
  for (const Command& c : commands_)
    if (c.name == topic) {
      std::cout << c.usage;
      return 0;
    }
  throw UsageError("unknown topic '" + topic + "' (allowed: " + help_topics() + ")");
}

CLI::Option* whole_number(CLI::Option* option, long long lo, long long hi) {
  const std::string name = option->get_name();
  const std::string range =
      hi == kNoUpperLimit ? ">= " + std::to_string(lo) : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  // Thrown rather than returned: CLI11 would put the option name in front
  // of the message a second time.
  auto check = [name, lo, hi, range](std::string& text) -> std::string {
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < lo || v > hi)
      throw UsageError(name + " " + text + ": must be a whole number " + range);
    return {};
  };
  return option->type_name("N")->check(CLI::Validator(check, ""));
}

CLI::Option* positive_number(CLI::Option* option, const std::string& what, double minimum, const std::string& why) {
  const std::string name = option->get_name();
  const std::string bound = minimum > 0.0 ? ">= " + format_number(minimum) : "> 0";
  const std::string allowed = what + ", finite and " + bound + (why.empty() ? "" : " (" + why + ")");
  auto check = [name, minimum, allowed](std::string& text) -> std::string {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    const bool number = !text.empty() && end == text.c_str() + text.size() && std::isfinite(v);
    if (!number || !(minimum > 0.0 ? v >= minimum : v > 0.0))
      throw UsageError(name + " " + text + ": must be " + allowed);
    return {};
  };
  return option->check(CLI::Validator(check, ""));
}

CLI::Option* byte_count(CLI::Option* option) {
  const std::string name = option->get_name();
  // Rewrites the text to the plain byte count the option's value is read from.
  auto to_bytes = [name](std::string& text) -> std::string {
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    const std::string suffix = text.empty() ? std::string() : std::string(end);
    const std::string units = "KMGT";
    if (suffix.size() == 1 && units.find(suffix[0]) != std::string::npos)
      v *= std::pow(1024.0, static_cast<double>(units.find(suffix[0]) + 1));
    else if (!suffix.empty() || text.empty())
      v = -1.0;
    if (!(v > 0.0) || !std::isfinite(v))
      throw UsageError(name + " " + text +
                       ": must be a positive number of bytes, with an optional suffix K, M, G or T (powers of 1024)");
    text = format_number(v, 17);
    return {};
  };
  return option->type_name("BYTES")->transform(CLI::Validator(to_bytes, ""));
}

double parse_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw UsageError(what + ": '" + text + "' is not a finite number");
  return v;
}

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto pos = text.find(separator, start);
    out.push_back(text.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return out;
}

std::vector<double> parse_numbers(const std::string& list, const std::string& what) {
  std::vector<double> out;
  for (const auto& item : split_list(list)) out.push_back(parse_number(item, what));
  return out;
}

}  // namespace foisph::cli
