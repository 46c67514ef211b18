#pragma once
// RFC 4180 CSV: a header and rows of strings; fields with commas, quotes or newlines are quoted.
#include <functional>
#include <string>
#include <vector>

namespace shadebench {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
};

std::string to_csv(const CsvTable& table);

// A table written from typed records, one column each: its name and how a record shows it, declared
// once so that the header and every row come from the same list (results.csv, stress.csv).
template <class... Record>
struct CsvColumn {
  const char* name;
  std::function<std::string(const Record&...)> write;
};
template <class Column>
std::vector<std::string> csv_header(const std::vector<Column>& columns) {
  std::vector<std::string> names;
  for (const auto& c : columns) names.push_back(c.name);
  return names;
}
template <class Column, class... Record>
std::vector<std::string> csv_row(const std::vector<Column>& columns, const Record&... record) {
  std::vector<std::string> cells;
  for (const auto& c : columns) cells.push_back(c.write(record...));
  return cells;
}
// Throws std::runtime_error (with the line number) on a malformed file or a row of the wrong width.
CsvTable parse_csv(const std::string& text, const std::string& source);

// Number formatting for CSV cells: shortest round-trip form for doubles, `inf`/`-inf`/`nan` spelled out.
std::string format_number(double v);
// For people: m x 10^e with a one-digit m and |e| >= 3 as "me" + e (1e6, 2e3, 1e-6), as the options take
// counts; anything else as %g.
std::string short_number(double v);

}  // namespace shadebench
