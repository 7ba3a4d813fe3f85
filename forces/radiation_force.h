// Radiation memory of the Cummins equation (Cummins 1962; radiation_kernel.h) in the Simbody
// model of the vessel:
//   (M + A_inf) nu' + int_0^t K(t - s) nu(s) ds + ... = tau
// A_inf joins the constant added mass of the VesselForce (added_mass.h); this element gives
// the memory load  tau_rad = -int_0^T K(tau) nu(t - tau) d tau  as a HullLoad of the
// VesselForce (the added-mass treatment needs every load in tau), [F; M about Bo] in B,
// with nu = [u v w p q r] of Bo in B: the linear-theory velocity of the BEM data shifted to
// Bo. Two implementations, each a Simbody force element of zero force that owns the memory
// in the State, so that the load is a function of the state alone (never of the order in
// which the integrator evaluates trial states):
//   - convolution (radiation_convolution_force.h): the velocity history, sampled at the
//     accepted steps, in an auto-update discrete variable;
//   - state space (radiation_state_space_force.h): the states z of the realisation as
//     Simbody continuous states.
#pragma once

#include <memory>
#include <string>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "forces/vessel_force.h"
#include "src/hydrodynamics/radiation_kernel.h"
#include "src/hydrodynamics/radiation_state_space.h"

namespace shipmotion {

// the radiation model as the vessel model holds it (no Simbody types): the kernel about Bo
// in B, and its realisation when the state space is used.
struct RadiationModel {
  enum class Method { kConvolution, kStateSpace };
  Method method = Method::kConvolution;
  RadiationKernel kernel;           // K(t_k) about Bo in B
  RadiationStateSpace state_space;  // fitted to `kernel` (kStateSpace only)
};

// the memory a radiation force element keeps in the State
class RadiationMemory : public SimTK::Force::Custom::Implementation {
 public:
  // -int K(tau) nu(t - tau) d tau at the state's time, [F; M about Bo] in B; state realized
  // to Velocity stage.
  virtual Vector6 calcMemoryLoad(const SimTK::State& state) const = 0;
  // copies the memory of `from` into `to` (a fresh state of a new topology at the same time,
  // after a cargo event), so that the history carries across the event.
  virtual void carryMemory(const SimTK::State& from, SimTK::State& to) const = 0;

  void calcForce(const SimTK::State& /*state*/, SimTK::Vector_<SimTK::SpatialVec>& /*bodies*/,
                 SimTK::Vector_<SimTK::Vec3>& /*particles*/,
                 SimTK::Vector& /*mobilities*/) const override {}
  SimTK::Real calcPotentialEnergy(const SimTK::State& /*state*/) const override { return 0.0; }
};

// the memory load as a HullLoad of the VesselForce
class RadiationLoad : public HullLoad {
 public:
  explicit RadiationLoad(const RadiationMemory* memory) : memory_(memory) {}
  Vector6 calcLoad(const HullMotion& motion) const override {
    return motion.state ? memory_->calcMemoryLoad(*motion.state) : Vector6::Zero();
  }
  bool variesWithTime(double /*t0*/, double /*t1*/) const override { return false; }
  std::string name() const override { return "radiation"; }

 private:
  const RadiationMemory* memory_;  // owned by its Force::Custom in the same system
};

// adds the memory element (convolution or state space, as model.method says) to `forces`
// and its RadiationLoad to `vessel`; returns the memory (owned by the subsystem).
const RadiationMemory* addRadiationForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         std::shared_ptr<const RadiationModel> model,
                                         VesselForce& vessel);

}  // namespace shipmotion
