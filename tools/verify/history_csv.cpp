#include "tools/verify/history_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <stdexcept>

namespace foisph::verify {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

bool skip_line(std::string_view line) {
  const auto t = trim(line);
  return t.empty() || t.front() == '#';
}

}  // namespace

bool CsvTable::has(std::string_view name) const {
  for (const auto& n : names_)
    if (n == name) return true;
  return false;
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return columns_[i];
  std::string present;
  for (const auto& n : names_) present += (present.empty() ? "" : ", ") + n;
  throw std::out_of_range("no column '" + std::string(name) + "' (columns: " + present + ")");
}

const std::vector<double>& CsvTable::first() const {
  if (columns_.empty()) throw std::out_of_range("CSV table has no columns");
  return columns_.front();
}

CsvTable read_csv(std::istream& in, const std::string& source) {
  CsvTable table;
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (skip_line(line)) continue;
    const auto fields = split_fields(line);
    if (!have_header) {
      for (auto f : fields) {
        if (f.empty())
          throw std::runtime_error(source + ":" + std::to_string(line_no) + ": empty column name in header");
        table.names_.emplace_back(f);
      }
      table.columns_.resize(fields.size());
      have_header = true;
      continue;
    }
    if (fields.size() != table.names_.size())
      throw std::runtime_error(source + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                               " fields, header has " + std::to_string(table.names_.size()));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!fields[i].empty()) {
        const std::string text(fields[i]);
        char* end = nullptr;
        errno = 0;
        v = std::strtod(text.c_str(), &end);
        // ERANGE on underflow is fine (a denormal or 0); only reject non-numbers.
        if (end == text.c_str() || *end != '\0')
          throw std::runtime_error(source + ":" + std::to_string(line_no) + ": column '" + table.names_[i] + "': '" +
                                   text + "' is not a number");
      }
      table.columns_[i].push_back(v);
    }
  }
  if (!have_header) throw std::runtime_error(source + ": no header line");
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return read_csv(in, path.string());
}

}  // namespace foisph::verify
