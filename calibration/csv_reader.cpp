#include "calibration/csv_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "solver/common/errors.hpp"

namespace pcrit::calib {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s;
}
}  // namespace

void csv_fail(const CsvFile& file, int line, const std::string& column, const std::string& message) {
  std::string where = "'" + file.path + "' line " + std::to_string(line);
  if (!column.empty()) where += " column '" + column + "'";
  throw InputError(where + ": " + message);
}

CsvFile read_csv(const std::string& path, const std::vector<std::string>& expected_header) {
  return read_csv(path, std::vector<std::vector<std::string>>{expected_header});
}

namespace {
CsvFile parse_csv(const std::string& path, std::istream& in,
                  const std::vector<std::vector<std::string>>& accepted_headers) {
  CsvFile f;
  f.path = path;
  std::string expected;
  for (const auto& h : accepted_headers) expected += (expected.empty() ? "'" : "' or '") + join(h);
  expected += "'";
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string t = trim(raw);
    if (t.empty()) continue;
    if (t[0] == '#') {
      f.comments.push_back(trim(t.substr(1)));
      continue;
    }
    if (f.header.empty()) {
      f.header = split(t);
      f.header_line = line;
      if (std::find(accepted_headers.begin(), accepted_headers.end(), f.header) == accepted_headers.end())
        csv_fail(f, line, "", "header is '" + t + "', expected " + expected);
      continue;
    }
    CsvRow row{line, split(t)};
    if (row.fields.size() != f.header.size())
      csv_fail(f, line, "", "has " + std::to_string(row.fields.size()) + " fields, expected " +
                                std::to_string(f.header.size()) + " (" + join(f.header) + ")");
    f.rows.push_back(std::move(row));
  }
  if (f.header.empty()) csv_fail(f, line, "", "no header line (expected " + expected + ")");
  if (f.rows.empty()) csv_fail(f, line, "", "no data rows after the header");
  return f;
}
}  // namespace

CsvFile read_csv(const std::string& path, const std::vector<std::vector<std::string>>& accepted_headers) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "' (file missing or unreadable)");
  return parse_csv(path, in, accepted_headers);
}

CsvFile read_csv_text(const std::string& name, const std::string& text,
                      const std::vector<std::vector<std::string>>& accepted_headers) {
  std::istringstream in(text);
  return parse_csv(name, in, accepted_headers);
}

double csv_number(const CsvFile& file, const CsvRow& row, std::size_t column) {
  const std::string& s = row.fields.at(column);
  const std::string& name = file.header.at(column);
  if (s.empty()) csv_fail(file, row.line, name, "empty, expected a number");
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    csv_fail(file, row.line, name, "'" + s + "' is not a number");
  }
  if (used != s.size()) csv_fail(file, row.line, name, "'" + s + "' is not a number");
  if (!std::isfinite(v)) csv_fail(file, row.line, name, "'" + s + "' is not finite");
  return v;
}

}  // namespace pcrit::calib
