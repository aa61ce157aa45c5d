// A whole CSV file in memory, as the MPS writers produce it: one header line, comma-separated cells, no
// quoting. Rows keep their 1-based line numbers so every error can say `file:line: column X: problem`.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace gazecast::aria {

// Thrown for a file or a row that cannot be read; what() starts with `file:line:`.
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a reader does with a row it cannot parse: drop it and note why, or stop with the error.
enum class BadRowPolicy { kSkip, kFail };

// The outcome of reading one file: data rows accepted, and one message per row that was skipped.
struct ReadReport {
  std::string path;
  size_t rows_read = 0;
  std::vector<std::string> skipped_rows;
};

struct CsvRow {
  int line = 0;  // 1-based line number in the file
  std::vector<std::string> cells;
};

class CsvTable {
 public:
  // Throws CsvError if the file cannot be opened or has no header line. Blank lines are ignored.
  static CsvTable Read(const std::string& path);
  static CsvTable FromText(const std::string& text, const std::string& origin);

  const std::string& Path() const { return path_; }
  const std::vector<std::string>& Header() const { return header_; }
  const std::vector<CsvRow>& Rows() const { return rows_; }

  bool HasColumn(const std::string& name) const { return FindColumn(name).has_value(); }
  std::optional<size_t> FindColumn(const std::string& name) const;
  // Throws CsvError `file:line-of-header: missing column X` when the header lacks `name`.
  size_t RequireColumn(const std::string& name) const;

 private:
  std::string path_;
  int header_line_ = 0;
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

// Typed access to the cells of one row; every failure throws CsvError naming file, line and column.
class RowReader {
 public:
  // Throws if the row does not have as many cells as the header.
  RowReader(const CsvTable& table, const CsvRow& row);

  double Number(size_t column) const;  // finite double
  // A finite double, or nullopt for an empty cell.
  std::optional<double> OptionalNumber(size_t column) const;
  std::int64_t Integer(size_t column) const;
  const std::string& Text(size_t column) const { return row_.cells[column]; }

 private:
  [[noreturn]] void Fail(size_t column, const std::string& problem) const;

  const CsvTable& table_;
  const CsvRow& row_;
};

// Runs `parse_row` on every data row. A CsvError from it either stops the read (kFail) or is noted in
// `report` and the row skipped (kSkip).
template <typename ParseRow>
void ForEachRow(const CsvTable& table, BadRowPolicy policy, ReadReport* report, ParseRow&& parse_row) {
  report->path = table.Path();
  for (const CsvRow& row : table.Rows()) {
    try {
      RowReader reader(table, row);
      parse_row(reader, row.line);
      ++report->rows_read;
    } catch (const CsvError& e) {
      if (policy == BadRowPolicy::kFail) throw;
      report->skipped_rows.push_back(e.what());
    }
  }
}

}  // namespace gazecast::aria
