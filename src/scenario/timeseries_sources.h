// The entities behind the per-entity columns of timeseries.csv (src/simulation/
// timeseries_columns.h), gathered from a scenario as read (the controllers' signals are
// checked against them) and from its model (the values), side by side so that both list
// the same names in the same order.
#pragma once

#include <string>
#include <vector>

#include "src/scenario/scenario.h"
#include "src/scenario/scenario_model.h"
#include "src/simulation/timeseries_columns.h"

namespace shipmotion {

// the column of a load's value: its name with the unit, _N for a force or a thrust, _N_m
// for the moments and the wind's heeling moment.
std::string loadColumnName(const LoadSpec& load);

// the names of a scenario as read; controllers: the names of its controllers (the scenario
// reader has not read them yet when it checks their signals).
SignalSources signalSourcesOf(const Scenario& scenario,
                              const std::vector<std::string>& controllers);

// the names and the readers of a model's columns.
SignalSources signalSourcesOf(const ScenarioModel& model);
ColumnReaders columnReadersOf(const ScenarioModel& model);

// the columns of a model's timeseries.csv, with their values.
std::vector<TimeSeriesColumn> makeTimeSeriesColumns(const ScenarioModel& model);

}  // namespace shipmotion
