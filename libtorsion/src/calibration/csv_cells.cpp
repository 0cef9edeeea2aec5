#include "calibration/csv_cells.hpp"

#include <algorithm>

namespace torsion {

std::vector<CsvCell> SplitCsvLine(const std::string& line) {
  std::vector<CsvCell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t' || line[b - 1] == '\r')) --b;
    cells.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (end == line.size()) return cells;
    start = end + 1;
  }
}

}  // namespace torsion
