#include "src/scenario/timeseries_sources.h"

namespace shipmotion {

std::string loadColumnName(const LoadSpec& load) {
  const bool force = load.type == LoadSpec::Type::kForce || load.type == LoadSpec::Type::kThrust;
  return load.name + (force ? "_N" : "_N_m");
}

SignalSources signalSourcesOf(const Scenario& scenario,
                              const std::vector<std::string>& controllers) {
  SignalSources sources;
  for (const CargoSpec& item : scenario.cargo) {
    sources.items.push_back(item.name);
    if (item.lift) sources.lifts.push_back(item.name);
  }
  for (const LoadSpec& load : scenario.loads) sources.loads.push_back(loadColumnName(load));
  sources.waves = scenario.environment.waves.type != WaveSpec::Type::kNone;
  for (const TankSpec& tank : scenario.tanks) sources.tanks.push_back(tank.name);
  sources.controllers = controllers;
  for (const CraneSpec& crane : scenario.cranes) sources.cranes.push_back(crane.name);
  for (const MooringSpec& line : scenario.moorings) sources.moorings.push_back(line.line.name);
  for (const FenderSpec& fender : scenario.fenders) sources.fenders.push_back(fender.name);
  return sources;
}

SignalSources signalSourcesOf(const ScenarioModel& model) {
  const VesselModel& vessel = model.vessel;
  SignalSources sources;
  if (vessel.cargo) {
    for (const CargoItem& item : vessel.cargo->getItems()) sources.items.push_back(item.name);
  }
  for (const LoadChannel& channel : model.load_channels) sources.loads.push_back(channel.column);
  sources.waves = model.waves != nullptr;
  for (const BallastTank& tank : model.plan->getTanks()) sources.tanks.push_back(tank.name);
  if (vessel.control) {
    for (const ControllerDefinition& c : vessel.control->getControllers())
      sources.controllers.push_back(c.name);
  }
  if (vessel.lifts) {
    for (const SuspendedLoad& lift : vessel.lifts->lifts) sources.lifts.push_back(lift.name);
    for (const ShipCrane& crane : vessel.lifts->cranes) sources.cranes.push_back(crane.name);
  }
  for (const auto& line : vessel.mooring_lines) sources.moorings.push_back(line->name());
  for (const auto& fender : vessel.fenders) sources.fenders.push_back(fender->name());
  return sources;
}

ColumnReaders columnReadersOf(const ScenarioModel& model) {
  ColumnReaders readers;
  readers.plan = model.plan;
  for (const LoadChannel& channel : model.load_channels) readers.loads.push_back(channel.value);
  readers.waves = model.waves;
  readers.lifts = model.vessel.lifts;
  readers.moorings = model.vessel.mooring_lines;
  readers.fenders = model.vessel.fenders;
  return readers;
}

std::vector<TimeSeriesColumn> makeTimeSeriesColumns(const ScenarioModel& model) {
  const ColumnReaders readers = columnReadersOf(model);
  return makeTimeSeriesColumns(signalSourcesOf(model), &readers);
}

}  // namespace shipmotion
