#pragma once
// RFC 4180 CSV: a header and rows of strings; fields with commas, quotes or newlines are quoted.
#include <string>
#include <vector>

namespace shadebench {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
};

std::string to_csv(const CsvTable& table);
// Throws std::runtime_error (with the line number) on a malformed file or a row of the wrong width.
CsvTable parse_csv(const std::string& text, const std::string& source);

// Number formatting for CSV cells: shortest round-trip form for doubles, `inf`/`-inf`/`nan` spelled out.
std::string format_number(double v);

}  // namespace shadebench
