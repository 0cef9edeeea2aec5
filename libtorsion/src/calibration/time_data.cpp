#include "torsion/time_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "calibration/csv_cells.hpp"

namespace torsion {

TimeData ReadTimeData(const std::string& path, const Model& model) {
  std::ifstream in(path);
  if (!in) throw ModelError({path, 0, 0}, "", "cannot read the data file");
  TimeData data;
  data.file = path;
  int time_column = -1, number = 0;  // time_s's cell
  std::vector<int> column_signal;    // per cell: its signal's place in data.signals, −1: time_s
  bool header = false;
  std::vector<int> lines, time_columns;  // per row: its line, its time cell's column
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::vector<CsvCell> cells = SplitCsvLine(line);
    if (IsBlankOrComment(cells)) continue;
    if (!header) {
      header = true;
      const auto has = [&](const std::string& name) {
        return std::any_of(cells.begin(), cells.end(),
                           [&](const CsvCell& cell) { return cell.text == name; });
      };
      if (!has("time_s"))
        throw ModelError({path, number, 1}, "",
                         std::string("missing column 'time_s'") +
                             (has("speed_rpm") ? " (these look like order data: give them "
                                                 "without --time)"
                                               : ""));
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const SourceMark at{path, number, cells[c].column};
        const std::string& name = cells[c].text;
        if (name == "time_s") {
          if (time_column >= 0) throw ModelError(at, "", "column 'time_s' appears twice");
          time_column = static_cast<int>(c);
          column_signal.push_back(-1);
          continue;
        }
        const int signal = model.FindSignal(name);
        if (signal < 0)
          throw ModelError(
              at, "",
              "unknown signal column '" + name + "'" + DidYouMean(name, model.signal_names()));
        if (std::find(data.signals.begin(), data.signals.end(), signal) != data.signals.end())
          throw ModelError(at, "", "column '" + name + "' appears twice");
        column_signal.push_back(static_cast<int>(data.signals.size()));
        data.signals.push_back(signal);
      }
      if (time_column < 0) throw ModelError({path, number, 1}, "", "missing column 'time_s'");
      if (data.signals.empty())
        throw ModelError({path, number, 1}, "", "no signal column beside time_s");
      data.values.resize(data.signals.size());
      continue;
    }
    if (cells.size() != column_signal.size())
      throw ModelError({path, number, 1}, "",
                       std::to_string(cells.size()) + " cells where the header has " +
                           std::to_string(column_signal.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::optional<double> v = ParseNumberText(cells[c].text);
      const std::string key = c == static_cast<std::size_t>(time_column)
                                  ? "time_s"
                                  : model.signal_names()[data.signals[column_signal[c]]];
      if (!v)
        throw ModelError({path, number, cells[c].column}, key,
                         "'" + cells[c].text + "' is not a finite number");
      if (column_signal[c] < 0) {
        if (*v < 0) throw ModelError({path, number, cells[c].column}, key, "a time is >= 0");
        data.time_s.push_back(*v);
        time_columns.push_back(cells[c].column);
      } else {
        data.values[column_signal[c]].push_back(*v);
      }
    }
    lines.push_back(number);
  }
  if (!header) throw ModelError({path, 0, 0}, "", "the data file is empty (no header, no rows)");
  if (data.time_s.size() < 2)
    throw ModelError({path, number, 1}, "", "a time history needs at least two rows");
  // The model's history is sampled on t = k·step from rest: the data must lie on such a grid.
  data.step_s = data.time_s[1] - data.time_s[0];
  const double tolerance = 1e-6 * data.step_s;
  const double first = data.time_s[0] / data.step_s;
  data.first = static_cast<int>(std::lround(first));
  for (std::size_t i = 0; i < data.time_s.size(); ++i) {
    const double expected = (data.first + static_cast<double>(i)) * data.step_s;
    if (!(data.step_s > 0) || std::abs(data.time_s[i] - expected) > tolerance)
      throw ModelError({path, lines[i], time_columns[i]}, "time_s",
                       "times step evenly from a multiple of the step (" +
                           ShortestText(data.step_s) + " s, from the first two rows): expected " +
                           ShortestText(expected) + " s");
  }
  return data;
}

}  // namespace torsion
