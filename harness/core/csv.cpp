#include "harness/core/csv.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace shadebench {

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {
void append_field(std::string& out, const std::string& f) {
  if (f.find_first_of(",\"\n\r") == std::string::npos) {
    out += f;
    return;
  }
  out += '"';
  for (char c : f) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}
void append_row(std::string& out, const std::vector<std::string>& row) {
  for (size_t i = 0; i < row.size(); ++i) {
    if (i) out += ',';
    append_field(out, row[i]);
  }
  out += '\n';
}
}  // namespace

std::string to_csv(const CsvTable& t) {
  std::string out;
  append_row(out, t.header);
  for (const auto& r : t.rows) {
    if (r.size() != t.header.size()) throw std::logic_error("CSV row width differs from the header");
    append_row(out, r);
  }
  return out;
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  size_t line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"')
          field += '"', ++i;
        else
          quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty()) throw std::runtime_error(source + ":" + std::to_string(line) + ": stray quote in a field");
      quoted = field_started = true;
    } else if (c == ',') {
      record.push_back(field), field.clear(), field_started = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(field), field.clear();
      records.push_back(record), record.clear();
      field_started = false;
      ++line;
    } else {
      field += c, field_started = true;
    }
  }
  if (quoted) throw std::runtime_error(source + ": unterminated quoted field");
  if (field_started || !field.empty()) record.push_back(field), records.push_back(record);
  if (records.empty()) throw std::runtime_error(source + ": empty CSV (no header)");
  CsvTable t;
  t.header = records[0];
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.header.size())
      throw std::runtime_error(source + ": row " + std::to_string(r + 1) + " has " + std::to_string(records[r].size()) +
                               " fields, the header " + std::to_string(t.header.size()));
    t.rows.push_back(records[r]);
  }
  return t;
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string short_number(double v) {
  char buf[32];
  const double e = v > 0 ? std::floor(std::log10(v) + 1e-9) : 0.0, m = v > 0 ? std::round(v / std::pow(10.0, e)) : 0.0;
  if (v > 0 && std::abs(e) >= 3 && m >= 1 && m <= 9 && v == m * std::pow(10.0, e))
    std::snprintf(buf, sizeof buf, "%de%d", static_cast<int>(m), static_cast<int>(e));
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace shadebench
