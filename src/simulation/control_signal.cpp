#include "src/simulation/control_signal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shipmotion {

namespace {

std::vector<std::string> signalNames(const std::vector<TimeSeriesColumn>& columns) {
  std::vector<std::string> names;
  for (const TimeSeriesColumn& column : columns)
    if (!column.controller_output) names.push_back(column.name);
  return names;
}

std::string problemIn(const std::vector<TimeSeriesColumn>& columns, const std::string& signal) {
  const auto found = std::find_if(columns.begin(), columns.end(),
                                  [&](const TimeSeriesColumn& c) { return c.name == signal; });
  if (found != columns.end() && !found->controller_output) return "";
  if (found != columns.end())
    return "'" + signal +
           "' is a controller's column: the controllers set it at the sample where they read "
           "their signals, so measuring it would be an algebraic loop; measure the quantity "
           "itself (e.g. roll_deg, a tank's volume)";
  std::string allowed;
  for (const std::string& name : signalNames(columns))
    allowed += (allowed.empty() ? "" : " ") + name;
  return "'" + signal + "' is not a column of timeseries.csv; allowed: " + allowed;
}

}  // namespace

std::vector<std::string> controlSignalNames(const SignalSources& sources) {
  return signalNames(makeTimeSeriesColumns(sources));
}

bool isControllerColumn(const SignalSources& sources, const std::string& signal, std::string* why) {
  const std::vector<TimeSeriesColumn> columns = makeTimeSeriesColumns(sources);
  const auto found = std::find_if(columns.begin(), columns.end(),
                                  [&](const TimeSeriesColumn& c) { return c.name == signal; });
  if (found == columns.end() || !found->controller_output) return false;
  *why = problemIn(columns, signal);
  return true;
}

void controlSignalRange(const std::string& signal, double* lo, double* hi) {
  const bool angle = signal == "roll_deg" || signal == "pitch_deg";
  *lo = angle ? -90.0 : -HUGE_VAL;
  *hi = angle ? 90.0 : HUGE_VAL;
}

const TimeSeriesColumn& findControlSignal(const std::vector<TimeSeriesColumn>& columns,
                                          const std::string& signal) {
  const std::string problem = problemIn(columns, signal);
  if (!problem.empty()) throw std::invalid_argument("controller signal " + problem);
  return *std::find_if(columns.begin(), columns.end(),
                       [&](const TimeSeriesColumn& c) { return c.name == signal; });
}

}  // namespace shipmotion
