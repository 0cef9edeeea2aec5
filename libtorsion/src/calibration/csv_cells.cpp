#include "calibration/csv_cells.hpp"

#include <algorithm>

namespace torsion {

std::vector<CsvCell> SplitCsvLine(const std::string& line) {
  std::vector<CsvCell> cells;
  // A UTF-8 byte order mark (spreadsheets write one before the header) is no part of a cell, and
  // takes no column an editor shows.
  const std::size_t bom = line.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  std::size_t start = bom;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t' || line[b - 1] == '\r')) --b;
    cells.push_back({line.substr(a, b - a), static_cast<int>(a - bom) + 1});
    if (end == line.size()) return cells;
    start = end + 1;
  }
}

}  // namespace torsion
