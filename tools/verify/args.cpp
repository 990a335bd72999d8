#include "tools/verify/args.h"

#include <cmath>
#include <cstdlib>

namespace foisph::verify::cli {

std::optional<std::string> Args::get(const std::string& name) const {
  const auto it = options.find(name);
  if (it == options.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::all(const std::string& name) const {
  const auto it = options.find(name);
  return it == options.end() ? std::vector<std::string>{} : it->second;
}

Args parse_args(const std::vector<std::string>& args, std::string_view command, const std::vector<OptionSpec>& spec) {
  auto allowed = [&] {
    std::string s;
    for (const auto& o : spec) s += (s.empty() ? "--" : ", --") + o.name;
    return s;
  };
  Args out;
  std::size_t i = 0;
  if (!args.empty() && args[0] == command) i = 1;
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      out.positional.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    bool inline_value = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    const OptionSpec* o = nullptr;
    for (const auto& s : spec)
      if (s.name == name) o = &s;
    if (!o) throw UsageError("unknown option --" + name + " (allowed: " + allowed() + ")");
    if (!o->repeatable && out.has(name)) throw UsageError("option --" + name + " given twice");
    if (o->takes_value && !inline_value) {
      if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
      value = args[++i];
    } else if (!o->takes_value && inline_value) {
      throw UsageError("option --" + name + " takes no value");
    }
    out.options[name].push_back(value);
  }
  return out;
}

double parse_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw UsageError(what + ": '" + text + "' is not a finite number");
  return v;
}

long parse_count(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || v <= 0)
    throw UsageError(what + ": '" + text + "' is not a positive integer");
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

}  // namespace foisph::verify::cli
