#include "src/simulation/control_sampling.h"

#include <utility>

#include "src/simulation/simulator.h"

namespace shipmotion {

ControlSampler::ControlSampler(ShipSystem& ship, ControlSystem& control, RowOf row_of)
    : ship_(ship), control_(control), row_of_(std::move(row_of)) {}

SimTK::State ControlSampler::reset(const SimTK::State& state) {
  SimTK::State started = state;
  ship_.setControllerStates(started, control_.reset());
  return ship_.applyCargoPlan(started);
}

void ControlSampler::sample(SimTK::State& state) {
  // the row reads positions and velocities: a state fresh from the plan (no cargo, no tank:
  // nothing realized it) is realized here
  ship_.getSystem().realize(state, SimTK::Stage::Velocity);
  std::vector<double> values = ship_.getControllerStates(state);
  control_.handleEvent(state.getTime(), row_of_(state), &values);
  ship_.setControllerStates(state, values);
  ship_.getSystem().realize(state, SimTK::Stage::Velocity);
  ++samples_;
}

void ControlSampler::sampleInPlace(SimTK::Integrator& integrator) {
  sample(integrator.updAdvancedState());
  integrator.reinitialize(SimTK::Stage::Dynamics, false);
}

}  // namespace shipmotion
