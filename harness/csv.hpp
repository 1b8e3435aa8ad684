#pragma once
// Plain CSV as CONTRACTS.md fixes it: comma-separated, '.' decimal point, full float
// precision, booleans true/false; a field is quoted only when it holds a comma, a quote or a
// line break (quotes doubled).

#include <string>
#include <string_view>
#include <vector>

namespace tabv::harness {

/// One field, quoted if needed.
[[nodiscard]] std::string csv_field(std::string_view value);
/// A double with the shortest round-trip representation ("0.1", "1e-07"); NaN -> "".
[[nodiscard]] std::string csv_number(double value);
/// Joins fields (already formatted) into one line, without the newline.
[[nodiscard]] std::string csv_line(const std::vector<std::string>& fields);
/// Splits one CSV record (no trailing newline) into unquoted fields.
/// Throws std::invalid_argument for an unterminated quote.
[[nodiscard]] std::vector<std::string> parse_csv_line(std::string_view line);

/// A whole CSV text: header row then records. Records may contain quoted line breaks.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// Index of a column; -1 when absent.
  [[nodiscard]] int column(std::string_view name) const;
};
/// Throws std::invalid_argument naming the line for a ragged row or a bad quote.
[[nodiscard]] CsvTable parse_csv(std::string_view text);

}  // namespace tabv::harness
