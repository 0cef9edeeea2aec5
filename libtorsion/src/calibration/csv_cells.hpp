// The cells of a line of a measured-data CSV file, each with the column where it starts (for
// errors at file:line:col). No quoting: every value is a number or a name. A leading UTF-8 byte
// order mark is skipped.
#pragma once

#include <string>
#include <vector>

namespace torsion {

struct CsvCell {
  std::string text;  // trimmed of spaces and tabs
  int column = 1;    // 1-based, where the text starts
};

std::vector<CsvCell> SplitCsvLine(const std::string& line);

// A blank line, or a comment ('#' first).
inline bool IsBlankOrComment(const std::vector<CsvCell>& cells) {
  return (cells.size() == 1 && cells[0].text.empty()) ||
         (!cells.empty() && !cells[0].text.empty() && cells[0].text[0] == '#');
}

}  // namespace torsion
