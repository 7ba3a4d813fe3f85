#include "forces/radiation_force.h"

#include <utility>

#include "forces/radiation_convolution_force.h"
#include "forces/radiation_state_space_force.h"

namespace shipmotion {

const RadiationMemory* addRadiationForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         std::shared_ptr<const RadiationModel> model,
                                         VesselForce& vessel) {
  RadiationMemory* memory = nullptr;
  if (model->method == RadiationModel::Method::kStateSpace) {
    memory = new RadiationStateSpaceForce(forces, hull, std::move(model));
  } else {
    memory = new RadiationConvolutionForce(forces, hull, std::move(model));
  }
  const SimTK::Force::Custom radiation_force(forces, memory);  // the subsystem owns memory
  vessel.addLoad(std::make_shared<RadiationLoad>(memory));
  return memory;
}

}  // namespace shipmotion
