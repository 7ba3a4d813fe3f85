// The signals a controller can measure: columns of timeseries.csv, in that column's unit,
// taken from an output row of the run and the cargo plan (tank volumes).
#pragma once

#include <string>
#include <vector>

namespace shipmotion {

struct OutputRow;
class CargoPlan;

// the names a controller's `signal` accepts: the motions, their rates, the drafts, GM,
// displacement, mass, hook load, and tank_<name>_m3 for each of the plan's tanks.
std::vector<std::string> controlSignalNames(const std::vector<std::string>& tank_names);

// the physical range of a signal's setpoint (signal unit): +-90 deg for roll_deg and
// pitch_deg, unlimited (+-inf) for the others.
void controlSignalRange(const std::string& signal, double* lo, double* hi);

// the signal's value in row (plan: may be null when there are no tanks); throws
// std::invalid_argument for an unknown name.
double readControlSignal(const std::string& signal, const OutputRow& row, const CargoPlan* plan);

}  // namespace shipmotion
