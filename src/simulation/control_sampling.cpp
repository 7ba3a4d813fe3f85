#include "src/simulation/control_sampling.h"

#include <cmath>
#include <utility>

#include "src/simulation/simulator.h"

namespace shipmotion {

ControlSampler::ControlSampler(ShipSystem& ship, ControlSystem& control, RowOf row_of)
    : ship_(ship), control_(control), row_of_(std::move(row_of)) {}

SimTK::State ControlSampler::start(const SimTK::State& state) {
  SimTK::State started = state;
  ship_.setControllerStates(started, control_.reset());
  started = ship_.applyCargoPlan(started);
  sample(started);
  return started;
}

void ControlSampler::sample(SimTK::State& state) {
  std::vector<double> values = ship_.getControllerStates(state);
  control_.handleEvent(state.getTime(), row_of_(state), &values);
  ship_.setControllerStates(state, values);
  ship_.getSystem().realize(state, SimTK::Stage::Velocity);
  ++samples_;
}

bool ControlSampler::sampleInPlace(SimTK::Integrator& integrator, double t, double tolerance) {
  if (std::abs(integrator.getAdvancedTime() - t) > tolerance) return false;
  sample(integrator.updAdvancedState());
  integrator.reinitialize(SimTK::Stage::Dynamics, false);
  return true;
}

}  // namespace shipmotion
