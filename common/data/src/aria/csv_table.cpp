#include "gazecast/data/aria/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace gazecast::aria {
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (auto& cell : cells) {
    const size_t first = cell.find_first_not_of(" \t");
    const size_t last = cell.find_last_not_of(" \t");
    cell = first == std::string::npos ? std::string() : cell.substr(first, last - first + 1);
  }
  return cells;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvError(path + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return FromText(buffer.str(), path);
}

CsvTable CsvTable::FromText(const std::string& text, const std::string& origin) {
  CsvTable table;
  table.path_ = origin;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (table.header_.empty()) {
      table.header_ = SplitCells(line);
      table.header_line_ = line_number;
    } else {
      table.rows_.push_back({line_number, SplitCells(line)});
    }
  }
  if (table.header_.empty()) throw CsvError(origin + ": empty file, expected a header line");
  return table;
}

std::optional<size_t> CsvTable::FindColumn(const std::string& name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  return std::nullopt;
}

size_t CsvTable::RequireColumn(const std::string& name) const {
  auto column = FindColumn(name);
  if (!column) throw CsvError(path_ + ":" + std::to_string(header_line_) + ": missing column " + name);
  return *column;
}

RowReader::RowReader(const CsvTable& table, const CsvRow& row) : table_(table), row_(row) {
  if (row.cells.size() != table.Header().size())
    throw CsvError(table.Path() + ":" + std::to_string(row.line) + ": expected " +
                   std::to_string(table.Header().size()) + " columns, got " +
                   std::to_string(row.cells.size()));
}

void RowReader::Fail(size_t column, const std::string& problem) const {
  throw CsvError(table_.Path() + ":" + std::to_string(row_.line) + ": column " + table_.Header()[column] +
                 ": " + problem);
}

double RowReader::Number(size_t column) const {
  auto value = OptionalNumber(column);
  if (!value) Fail(column, "empty value, expected a number");
  return *value;
}

std::optional<double> RowReader::OptionalNumber(size_t column) const {
  const std::string& text = row_.cells[column];
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') Fail(column, "'" + text + "' is not a number");
  if (!std::isfinite(value) || errno == ERANGE) Fail(column, "'" + text + "' is not a finite number");
  return value;
}

std::int64_t RowReader::Integer(size_t column) const {
  const std::string& text = row_.cells[column];
  if (text.empty()) Fail(column, "empty value, expected an integer");
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0') Fail(column, "'" + text + "' is not an integer");
  if (errno == ERANGE) Fail(column, "'" + text + "' is out of range");
  return value;
}

}  // namespace gazecast::aria
