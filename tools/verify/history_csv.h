#pragma once
// Reading `history.csv` (and `convergence.csv`): a header line naming the
// columns, comma-separated numbers, '#' comment lines.
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace foisph::verify {

/// Columns by name; all values numeric (an empty field or "nan" reads NaN).
class CsvTable {
 public:
  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool has(std::string_view name) const;
  /// Throws std::out_of_range naming the column and the columns present.
  const std::vector<double>& column(std::string_view name) const;
  /// The first column (time_s in history.csv).
  const std::vector<double>& first() const;

 private:
  friend CsvTable read_csv(std::istream& in, const std::string& source);
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

/// Parses CSV text; `source` names it in error messages (std::runtime_error
/// with the line number for a wrong field count or a non-number).
CsvTable read_csv(std::istream& in, const std::string& source = "<stream>");
CsvTable read_csv(const std::filesystem::path& path);

}  // namespace foisph::verify
