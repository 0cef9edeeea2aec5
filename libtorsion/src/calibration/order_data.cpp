#include "torsion/order_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <tuple>

#include "calibration/csv_cells.hpp"
#include "torsion/order_response.hpp"

namespace torsion {
namespace {

const std::vector<std::string> kRequired = {"speed_rpm", "signal", "order", "amplitude"};
const std::vector<std::string> kOptional = {"phase", "sigma"};
// Known and not read: what orders.csv of torsion-sim adds for a model with coupling laws, so that
// a model's own order responses are data as written.
const std::vector<std::string> kIgnored = {"orbit"};

}  // namespace

std::vector<OrderPoint> ReadOrderData(const std::string& path, const Model& model,
                                      const std::vector<double>& params,
                                      const std::vector<OrderPoint>& earlier) {
  std::ifstream in(path);
  if (!in) throw ModelError({path, 0, 0}, "", "cannot read the data file");
  const std::vector<double> excited = ExcitedOrders(model.Assemble(params.data(), {}));
  std::string excited_list;
  for (double e : excited) excited_list += (excited_list.empty() ? "" : ", ") + ShortestText(e);
  const SpeedGrid& grid = model.speeds();

  std::vector<std::string> known = kRequired;
  known.insert(known.end(), kOptional.begin(), kOptional.end());
  known.insert(known.end(), kIgnored.begin(), kIgnored.end());
  std::map<std::string, int> column_of;  // column name → cell index
  std::vector<OrderPoint> points;
  std::map<std::tuple<double, int, double>, SourceMark> seen;
  for (const OrderPoint& p : earlier) seen[{p.speed_rpm, p.signal, p.order}] = p.mark;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<CsvCell> cells = SplitCsvLine(line);
    if (IsBlankOrComment(cells)) continue;
    const SourceMark row_mark{path, number, 1};
    if (!header) {
      header = true;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const SourceMark at{path, number, cells[c].column};
        if (std::find(known.begin(), known.end(), cells[c].text) == known.end())
          throw ModelError(at, "",
                           "unknown column '" + cells[c].text + "'" +
                               DidYouMean(cells[c].text, known) +
                               " (the columns: speed_rpm, signal, order, amplitude and "
                               "optionally phase, sigma; orbit is not read)");
        if (column_of.count(cells[c].text))
          throw ModelError(at, "", "column '" + cells[c].text + "' appears twice");
        column_of[cells[c].text] = static_cast<int>(c);
      }
      for (const std::string& name : kRequired)
        if (!column_of.count(name))
          throw ModelError(row_mark, "",
                           "missing column '" + name +
                               "' (the header must name "
                               "speed_rpm, signal, order and amplitude)");
      continue;
    }
    if (cells.size() != column_of.size())
      throw ModelError(row_mark, "",
                       std::to_string(cells.size()) + " cells where the header has " +
                           std::to_string(column_of.size()));
    const auto cell = [&](const std::string& name) -> const CsvCell& {
      return cells[column_of.at(name)];
    };
    const auto at = [&](const std::string& name) {
      return SourceMark{path, number, cell(name).column};
    };
    const auto number_of = [&](const std::string& name) {
      const std::optional<double> v = ParseNumberText(cell(name).text);
      if (!v) throw ModelError(at(name), name, "'" + cell(name).text + "' is not a finite number");
      return *v;
    };
    OrderPoint p;
    p.mark = row_mark;
    p.speed_rpm = number_of("speed_rpm");
    if (!(p.speed_rpm >= grid.from_rpm && p.speed_rpm <= grid.to_rpm))
      throw ModelError(at("speed_rpm"), "speed_rpm",
                       ShortestText(p.speed_rpm) + " rpm lies outside the model's speeds (" +
                           ShortestText(grid.from_rpm) + " to " + ShortestText(grid.to_rpm) +
                           " rpm)");
    const std::string& signal = cell("signal").text;
    p.signal = model.FindSignal(signal);
    if (p.signal < 0)
      throw ModelError(
          at("signal"), "signal",
          "unknown signal '" + signal + "'" + DidYouMean(signal, model.signal_names()));
    p.order = number_of("order");
    const auto match = std::find_if(excited.begin(), excited.end(), [&](double e) {
      return std::abs(e - p.order) <= 1e-9 * std::max(1.0, std::abs(e));
    });
    if (match == excited.end())
      throw ModelError(at("order"), "order",
                       "no torque of the model excites order " + ShortestText(p.order) +
                           " (its orders: " + excited_list + ")");
    p.order = *match;
    p.amplitude = number_of("amplitude");
    if (p.amplitude < 0) throw ModelError(at("amplitude"), "amplitude", "an amplitude is >= 0");
    if (column_of.count("phase") && !cell("phase").text.empty()) {
      p.has_phase = true;
      p.phase = number_of("phase");
    }
    if (column_of.count("sigma")) {
      p.has_sigma = true;
      p.sigma = number_of("sigma");
      if (!(p.sigma > 0)) throw ModelError(at("sigma"), "sigma", "a standard deviation is > 0");
    }
    const auto [it, fresh] =
        seen.emplace(std::make_tuple(p.speed_rpm, p.signal, p.order), row_mark);
    if (!fresh)
      throw ModelError(row_mark, "",
                       "a second row for " + signal + " order " + ShortestText(p.order) + " at " +
                           ShortestText(p.speed_rpm) + " rpm (the first: line " +
                           std::to_string(it->second.line) + " of " + it->second.file + ")");
    points.push_back(p);
  }
  if (!header) throw ModelError({path, 0, 0}, "", "the data file is empty (no header, no rows)");
  if (points.empty()) throw ModelError({path, number, 1}, "", "the data file has no rows");
  return points;
}

}  // namespace torsion
