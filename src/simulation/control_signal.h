// The signals a controller can measure: the columns of timeseries.csv (timeseries_columns.h),
// in that column's unit, but the controllers' own columns.
#pragma once

#include <string>
#include <vector>

#include "src/simulation/timeseries_columns.h"

namespace shipmotion {

// the names a controller's `signal` accepts: every column of timeseries.csv but the
// controllers' columns (<controller>_measured, _setpoint, _command, _saturated), which the
// controllers set at the very sample where they read their signals: reading one would be an
// algebraic loop.
std::vector<std::string> controlSignalNames(const SignalSources& sources);

// whether signal names a controller's column of sources, and if so why it is refused (the
// algebraic loop) in *why.
bool isControllerColumn(const SignalSources& sources, const std::string& signal, std::string* why);

// the physical range of a signal's setpoint (signal unit): +-90 deg for roll_deg and
// pitch_deg, unlimited (+-inf) for the others.
void controlSignalRange(const std::string& signal, double* lo, double* hi);

// the column of signal in columns; throws std::invalid_argument with
// controlSignalProblem's message for a controller's column or an unknown name.
const TimeSeriesColumn& findControlSignal(const std::vector<TimeSeriesColumn>& columns,
                                          const std::string& signal);

}  // namespace shipmotion
