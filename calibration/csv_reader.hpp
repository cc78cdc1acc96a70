#pragma once
// Minimal CSV reading shared by every table pcrit loads (measured data, surrogate tables):
// '#' lines are comments (kept, they carry provenance), the first other line is the header,
// fields are comma-separated without quoting. Every error names the file, line and column
// (InputError -> exit 2).
#include <string>
#include <vector>

namespace pcrit::calib {

struct CsvRow {
  int line = 0;                     // 1-based line number in the file
  std::vector<std::string> fields;  // trimmed
};

struct CsvFile {
  std::string path;
  std::vector<std::string> comments;  // '#' lines without the leading '#', trimmed
  std::vector<std::string> header;
  int header_line = 0;
  std::vector<CsvRow> rows;
};

// Reads `path`; checks that the header is exactly `expected_header` and every row has as
// many fields. Throws InputError naming the file and the line.
CsvFile read_csv(const std::string& path, const std::vector<std::string>& expected_header);
// The same for a file whose header may be any one of `accepted_headers` (e.g. with and without an
// optional last column); rows must have as many fields as the header found.
CsvFile read_csv(const std::string& path, const std::vector<std::vector<std::string>>& accepted_headers);

// The same for CSV text held in memory (a table compiled into the binary); `name` stands for the
// path in messages.
CsvFile read_csv_text(const std::string& name, const std::string& text,
                      const std::vector<std::vector<std::string>>& accepted_headers);

// Parses field `column` of `row` as a finite double; throws InputError naming
// file, line and column if it is not one.
double csv_number(const CsvFile& file, const CsvRow& row, std::size_t column);

// Throws InputError "file line N column 'name': message".
[[noreturn]] void csv_fail(const CsvFile& file, int line, const std::string& column, const std::string& message);

}  // namespace pcrit::calib
