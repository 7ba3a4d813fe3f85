// Builds the Simbody model of a vessel: the hull as a Free body from Ground and one
// VesselForce carrying the composite's weight, hydrostatics, damping, the other loads and
// the added-mass correction (Simbody's gravity acts on the crane and lift bodies alone).
//
// Cargo items and ballast water are bodies of their own: one MobilizedBody::Weld slot on
// the hull per item (frame at its centre of gravity) and one for the water of every tank
// (frame at the hull's: a body per tank would cost each force evaluation 0.45 us more, and
// ships have tens of tanks). Simbody fixes mass properties at Topology stage, so the cargo
// plan is applied at events: the slots' masses are set (an item's whole mass from the start
// of its load hand-over to the end of its unload hand-over, CargoPlan::isAttached, CargoLoad
// carrying the crane's share meanwhile; zero otherwise; the water as folded then), the
// topology realized again and the state (t, q, u, z) carried over. Velocities are
// unchanged, as the item arrives moving with the hull (m dv/dt = F).
#pragma once

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Simbody.h>

#include "forces/cargo_load.h"
#include "forces/vessel_force.h"
#include "src/hydrostatics/hydrostatics.h"
#include "src/simulation/lift_system.h"
#include "src/simulation/vessel_model.h"

namespace shipmotion {

class ForceGuard;
class ControllerStateHolder;

// thrown by a force evaluation while the interrupt flag is up: the integrator abandons the
// step it is in and restores the last good state
class ForceEvaluationInterrupted : public std::runtime_error {
 public:
  ForceEvaluationInterrupted() : std::runtime_error("force evaluation interrupted") {}
};

// the first exception a force element threw (a bug: force elements never throw for a
// physical situation, STYLE.md)
struct ForceFailure {
  bool failed = false;
  std::string what;   // the exception's message
  double time = 0.0;  // s, time of the state being evaluated
};

class ShipSystem {
 public:
  explicit ShipSystem(const VesselModel& model);
  ShipSystem(const ShipSystem&) = delete;
  ShipSystem& operator=(const ShipSystem&) = delete;

  // a realized (Velocity stage) state with Bo at `pose` and the hull moving with nu.
  SimTK::State makeState(const HullPose& pose, const Vector6& nu = Vector6::Zero()) const;

  // sets the slots' masses to the cargo plan at state's time and returns the state carried
  // over to the new topology, realized to Velocity stage; the integrator must then be
  // initialized with it.
  SimTK::State applyCargoPlan(const SimTK::State& state) {
    return applyCargoPlan(state, state.getTime());
  }
  // the same at `time` instead of state's own (an event's exact time), so that the caller
  // need not copy the state to change its time
  SimTK::State applyCargoPlan(const SimTK::State& state, double time);
  // a fresh state of the current topology with state's time, q, u, z and controller states,
  // realized to Velocity stage (an integrator is initialized with it after a control sample:
  // a copy of the integrator's own state keeps caches Simbody then finds stale).
  SimTK::State carryState(const SimTK::State& state) const {
    return carryState(state, state.getTime());
  }
  SimTK::State carryState(const SimTK::State& state, double time) const;

  // the hull's pose and nu in `state` (Position / Velocity stage).
  HullMotion getMotion(const SimTK::State& state) const;
  // kinetic (rigid + added mass) and potential (gravity + hydrostatics) energy, J.
  double calcTotalEnergy(const SimTK::State& state) const;

  // while *flag is true (null: never), every force evaluation throws
  // ForceEvaluationInterrupted, so that a run stops within an integrator step.
  void setInterruptFlag(const std::atomic<bool>* flag);
  // the first exception thrown by a force element since clearForceFailure(); Simbody's
  // integrators swallow such exceptions as failed steps, so this is how the driver tells a
  // bug from a step size that collapses.
  const ForceFailure& getForceFailure() const;
  void clearForceFailure();
  // evaluations of the vessel's loads so far (one per realization of Dynamics stage), by
  // whoever asked: an integrator's stages, the run's realization of each step's end, a
  // Jacobian or a stiffness diagnosis; one whose load threw counts, one refused because the
  // interrupt flag was up does not
  long getForceEvaluations() const;

  // the controllers' state vector kept in the State as a discrete variable (empty without
  // controllers); setting it invalidates the Dynamics stage.
  const std::vector<double>& getControllerStates(const SimTK::State& state) const;
  void setControllerStates(SimTK::State& state, const std::vector<double>& values) const;

  const SimTK::MultibodySystem& getSystem() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& getMatter() const { return matter_; }
  const SimTK::MobilizedBody::Free& getHull() const { return hull_; }
  const VesselForce& getVesselForce() const { return *vessel_force_; }
  const VesselModel& getModel() const { return model_; }
  // the suspended loads and their wires; null without lifts
  const LiftSystem* getLifts() const { return lifts_.get(); }

 private:
  VesselModel model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  // Simbody's gravity, on the crane and lift bodies only (empty without them)
  SimTK::Force::Gravity gravity_;
  SimTK::MobilizedBody::Free hull_;
  VesselForce* vessel_force_;  // owned by force_guard_
  ForceGuard* force_guard_;    // owned by the Force::Custom below
  SimTK::Force::Custom vessel_force_handle_;
  std::vector<SimTK::MobilizedBody::Weld> item_slots_;
  SimTK::MobilizedBody::Weld ballast_slot_;  // every tank's water; empty without tanks
  std::shared_ptr<CargoLoad> cargo_load_;
  ControllerStateHolder* controller_states_ = nullptr;  // owned by the handle below
  SimTK::Force::Custom controller_states_handle_;
  std::unique_ptr<LiftSystem> lifts_;
  const RadiationMemory* radiation_ = nullptr;  // owned by forces_; null without BEM data

  void setSlotMasses(double t);
};

// Simbody mass properties (inertia about the body origin) from ours (inertia about G).
SimTK::MassProperties toSimbodyMassProperties(const MassProperties& properties);

}  // namespace shipmotion
