#include "src/simulation/ship_system.h"

#include <algorithm>
#include <stdexcept>

#include "forces/hull_load_force.h"
#include "forces/hydrostatic_force.h"
#include "src/simulation/crane_body.h"

namespace shipmotion {

SimTK::MassProperties toSimbodyMassProperties(const MassProperties& properties) {
  const Vector3& r = properties.p_BG;
  const Matrix3 I_Bo = properties.I_G_B + properties.mass * (r.squaredNorm() * Matrix3::Identity() -
                                                             r * r.transpose());
  const SimTK::Inertia inertia(SimTK::Vec3(I_Bo(0, 0), I_Bo(1, 1), I_Bo(2, 2)),
                               SimTK::Vec3(I_Bo(0, 1), I_Bo(0, 2), I_Bo(1, 2)));
  return {properties.mass, toSimTK(r), inertia};
}

// forwards to the VesselForce, records the first exception it throws and throws while the
// interrupt flag is up
class ForceGuard : public SimTK::Force::Custom::Implementation {
 public:
  explicit ForceGuard(VesselForce* inner) : inner_(inner) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override {
    if (interrupt_ != nullptr && interrupt_->load()) throw ForceEvaluationInterrupted();
    ++evaluations_;
    guarded(state,
            [&] { inner_->calcForce(state, body_forces, particle_forces, mobility_forces); });
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    SimTK::Real energy = 0.0;
    guarded(state, [&] { energy = inner_->calcPotentialEnergy(state); });
    return energy;
  }

  const std::atomic<bool>* interrupt_ = nullptr;
  mutable ForceFailure failure_;
  mutable long evaluations_ = 0;

 private:
  std::unique_ptr<VesselForce> inner_;

  template <typename F>
  void guarded(const SimTK::State& state, F evaluate) const {
    try {
      evaluate();
    } catch (const std::exception& error) {
      record(state, error.what());
      throw;
    } catch (...) {
      record(state, "an exception of unknown type");
      throw;
    }
  }
  void record(const SimTK::State& state, const std::string& what) const {
    if (!failure_.failed) failure_ = {true, what, state.getTime()};
  }
};

// a force element of no force that owns the controllers' discrete variable in the State
class ControllerStateHolder : public SimTK::Force::Custom::Implementation {
 public:
  ControllerStateHolder(const SimTK::Subsystem& forces, int size) : forces_(forces), size_(size) {}
  void calcForce(const SimTK::State& /*state*/, SimTK::Vector_<SimTK::SpatialVec>& /*bodies*/,
                 SimTK::Vector_<SimTK::Vec3>& /*particles*/,
                 SimTK::Vector& /*mobilities*/) const override {}
  SimTK::Real calcPotentialEnergy(const SimTK::State& /*state*/) const override { return 0.0; }
  void realizeTopology(SimTK::State& state) const override {
    index_ = forces_.allocateDiscreteVariable(
        state, SimTK::Stage::Dynamics,
        new SimTK::Value<std::vector<double>>(std::vector<double>(size_, 0.0)));
  }
  const std::vector<double>& get(const SimTK::State& state) const {
    return SimTK::Value<std::vector<double>>::downcast(forces_.getDiscreteVariable(state, index_))
        .get();
  }
  void set(SimTK::State& state, const std::vector<double>& values) const {
    SimTK::Value<std::vector<double>>::updDowncast(forces_.updDiscreteVariable(state, index_))
        .upd() = values;
  }

 private:
  const SimTK::Subsystem& forces_;
  int size_;
  mutable SimTK::DiscreteVariableIndex index_;
};

namespace {

const VesselModel& validated(const VesselModel& model) {
  if (!model.mesh) throw std::invalid_argument("vessel: no hull mesh");
  validateMassProperties(model.lightship, "vessel lightship");
  validateAddedMass(model.added_mass_Bo);
  return model;
}

}  // namespace

ShipSystem::ShipSystem(const VesselModel& model)
    : model_(validated(model)),
      matter_(system_),
      forces_(system_),
      hull_(matter_.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(toSimbodyMassProperties(model.lightship)), SimTK::Transform()),
      vessel_force_(new VesselForce(hull_, model.added_mass_Bo, model.gravity)),
      force_guard_(new ForceGuard(vessel_force_)),
      vessel_force_handle_(forces_, force_guard_) {
  vessel_force_->setRigidMassProperties(model.lightship);
  // the mesh's exact hydrostatics, unless the loads bring their own (linear hydrostatics,
  // forces/linear_hydrostatic_force.h, is a HydrostaticLoad among model.loads)
  const bool own_hydrostatics = std::any_of(
      model.loads.begin(), model.loads.end(),
      [](const auto& load) { return dynamic_cast<const HydrostaticLoad*>(load.get()) != nullptr; });
  if (!own_hydrostatics) {
    vessel_force_->addLoad(
        std::make_shared<HydrostaticLoad>(model.mesh, model.water_density, model.gravity));
  }
  if (!model.damping.linear.isZero(0.0) || !model.damping.quadratic.isZero(0.0)) {
    vessel_force_->addLoad(std::make_shared<DampingLoad>(model.damping));
  }
  for (const auto& load : model.loads) vessel_force_->addLoad(load);
  for (const auto& line : model.mooring_lines) vessel_force_->addLoad(line);
  for (const auto& fender : model.fenders) vessel_force_->addLoad(fender);
  if (model.radiation)
    radiation_ = addRadiationForce(forces_, hull_, model.radiation, *vessel_force_);
  if (model.cargo && !model.cargo->empty()) {
    const SimTK::Body::Rigid empty_slot(
        SimTK::MassProperties(0, SimTK::Vec3(0), SimTK::Inertia(0)));
    for (const auto& item : model.cargo->getItems()) {
      item_slots_.emplace_back(hull_, SimTK::Transform(toSimTK(item.properties.p_BG)), empty_slot,
                               SimTK::Transform());
    }
    if (!model.cargo->getTanks().empty()) {
      ballast_slot_ =
          SimTK::MobilizedBody::Weld(hull_, SimTK::Transform(), empty_slot, SimTK::Transform());
    }
    cargo_load_ = std::make_shared<CargoLoad>(model.cargo, model.gravity);
    vessel_force_->addLoad(cargo_load_);
    setSlotMasses(0.0);
  }
  if (model.control) {
    controller_states_ = new ControllerStateHolder(forces_, model.control->getStateSize());
    controller_states_handle_ = SimTK::Force::Custom(forces_, controller_states_);
  }
  if (model.lifts) {
    // the composite's weight is the vessel force's (vessel_force.h): Simbody's gravity acts
    // on the crane and lift bodies alone, and without them there is none (a gravity
    // element that excludes every body still costs a sweep of them each evaluation)
    gravity_ = SimTK::Force::Gravity(forces_, matter_, -SimTK::ZAxis, model.gravity);
    gravity_.setDefaultBodyIsExcluded(hull_.getMobilizedBodyIndex(), true);
    for (const auto& slot : item_slots_)
      gravity_.setDefaultBodyIsExcluded(slot.getMobilizedBodyIndex(), true);
    if (!ballast_slot_.isEmptyHandle())
      gravity_.setDefaultBodyIsExcluded(ballast_slot_.getMobilizedBodyIndex(), true);
    addCraneBodies(*model.lifts, matter_, hull_);
    vessel_force_->setCranes(model.lifts->cranes);
  }
  if (model.lifts && !model.lifts->lifts.empty()) {
    lifts_ = std::make_unique<LiftSystem>(*model.lifts, model.gravity, matter_, forces_, hull_,
                                          *vessel_force_);
  }
  system_.realizeTopology();
}

void ShipSystem::setSlotMasses(double t) {
  const CargoPlan& plan = *model_.cargo;
  std::vector<bool> items_in_slots(item_slots_.size());
  for (size_t i = 0; i < item_slots_.size(); ++i) {
    const CargoItem& item = plan.getItems()[i];
    MassProperties in_slot;  // about the slot frame at the item's G
    items_in_slots[i] = CargoPlan::isAttached(item, t);
    if (items_in_slots[i]) {
      in_slot.mass = item.properties.mass;
      in_slot.I_G_B = item.properties.I_G_B;
    }
    item_slots_[i].setDefaultMassProperties(toSimbodyMassProperties(in_slot));
  }
  cargo_load_->setItemsInSlots(std::move(items_in_slots));
  // the water of every tank in the one ballast slot, whose frame is the hull's: the sum of
  // the tanks' masses, first moments and inertias about Bo
  std::vector<MassProperties> folded(plan.getTanks().size());
  double water_mass = 0.0;
  SimTK::Vec3 first_moment(0);
  SimTK::Inertia water_inertia(0);
  for (size_t i = 0; i < folded.size(); ++i) {
    folded[i] = plan.calcTankWater(static_cast<int>(i), plan.getTankVolume(static_cast<int>(i), t));
    const SimTK::MassProperties water = toSimbodyMassProperties(folded[i]);
    water_mass += water.getMass();
    first_moment += water.getMass() * water.getMassCenter();
    water_inertia += water.calcInertia();
  }
  if (!ballast_slot_.isEmptyHandle()) {
    const SimTK::Vec3 centre = water_mass > 0.0 ? first_moment / water_mass : SimTK::Vec3(0);
    ballast_slot_.setDefaultMassProperties(
        SimTK::MassProperties(water_mass, centre, water_inertia));
  }
  cargo_load_->setFoldedWater(std::move(folded));
  vessel_force_->setRigidMassProperties(plan.calcMassProperties(model_.lightship, t));
}

SimTK::State ShipSystem::applyCargoPlan(const SimTK::State& state, double time) {
  if (!cargo_load_ && !lifts_) {
    SimTK::State same = state;
    same.setTime(time);
    return same;
  }
  if (cargo_load_) setSlotMasses(time);
  system_.realizeTopology();
  return carryState(state, time);
}

SimTK::State ShipSystem::carryState(const SimTK::State& state, double time) const {
  SimTK::State carried = system_.getDefaultState();
  carried.setTime(time);
  carried.updQ() = state.getQ();
  carried.updU() = state.getU();
  carried.updZ() = state.getZ();
  if (controller_states_) controller_states_->set(carried, controller_states_->get(state));
  if (radiation_) radiation_->carryMemory(state, carried);
  if (lifts_) lifts_->applyPhase(carried);
  system_.realize(carried, SimTK::Stage::Velocity);
  return carried;
}

SimTK::State ShipSystem::makeState(const HullPose& pose, const Vector6& nu) const {
  SimTK::State state = system_.getDefaultState();
  const SimTK::Rotation R_WB = toSimTKRotation(pose.R_WB);
  hull_.setQToFitTransform(state, SimTK::Transform(R_WB, toSimTK(pose.p_WBo)));
  if (lifts_) lifts_->placeLoads(system_, state);
  system_.realize(state, SimTK::Stage::Position);
  const SimTK::SpatialVec speeds = freeSpeedsFromNu(nu, R_WB);
  hull_.setUToFitAngularVelocity(state, speeds[0]);
  hull_.setUToFitLinearVelocity(state, speeds[1]);
  system_.realize(state, SimTK::Stage::Velocity);
  return state;
}

const std::vector<double>& ShipSystem::getControllerStates(const SimTK::State& state) const {
  static const std::vector<double> kNone;
  return controller_states_ ? controller_states_->get(state) : kNone;
}

void ShipSystem::setControllerStates(SimTK::State& state, const std::vector<double>& values) const {
  if (!controller_states_) {
    if (!values.empty()) throw std::logic_error("ship system without controller states");
    return;
  }
  controller_states_->set(state, values);
}

HullMotion ShipSystem::getMotion(const SimTK::State& state) const {
  return calcHullMotion(state, hull_);
}

double ShipSystem::calcTotalEnergy(const SimTK::State& state) const {
  system_.realize(state, SimTK::Stage::Dynamics);
  return system_.calcEnergy(state) + vessel_force_->calcAddedMassKineticEnergy(state);
}

void ShipSystem::setInterruptFlag(const std::atomic<bool>* flag) {
  force_guard_->interrupt_ = flag;
}

const ForceFailure& ShipSystem::getForceFailure() const { return force_guard_->failure_; }

void ShipSystem::clearForceFailure() { force_guard_->failure_ = ForceFailure(); }

long ShipSystem::getForceEvaluations() const { return force_guard_->evaluations_; }

}  // namespace shipmotion
