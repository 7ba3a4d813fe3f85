// ctest-labels: unit
// The vessel force's sum of its hull loads (forces/vessel_force.h).
#include "forces/vessel_force.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "src/simulation/ship_system.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

// a load that writes down when it is prepared and when it is evaluated, and for which time
class RecordingLoad : public HullLoad {
 public:
  RecordingLoad(std::string name, std::vector<std::string>& log)
      : name_(std::move(name)), log_(log) {}
  void prepareLoad(const HullMotion& motion) const override {
    log_.push_back("prepare " + name_ + " " + std::to_string(motion.time));
  }
  Vector6 calcLoad(const HullMotion& motion) const override {
    log_.push_back("calc " + name_ + " " + std::to_string(motion.time));
    return Vector6::Zero();
  }
  std::string name() const override { return name_; }

 private:
  std::string name_;
  std::vector<std::string>& log_;
};

TEST(VesselForce, PreparesEveryLoadBeforeItEvaluatesAny) {
  // so that the loads evaluated first (the hydrostatics) overlap the Froude-Krylov load's
  // helper thread, which prepareLoad starts
  std::vector<std::string> log;
  VesselModel model = testing::BoxBarge().model();
  model.loads.push_back(std::make_shared<RecordingLoad>("first", log));
  model.loads.push_back(std::make_shared<RecordingLoad>("second", log));
  const ShipSystem ship(model);
  HullMotion motion;
  motion.time = 2.5;
  motion.p_WBo = Vector3(0.0, 0.0, -5.0);
  ship.getVesselForce().calcLoadSum(motion);
  const std::vector<std::string> expected = {"prepare first 2.500000", "prepare second 2.500000",
                                             "calc first 2.500000", "calc second 2.500000"};
  EXPECT_EQ(log, expected);
}

}  // namespace
}  // namespace shipmotion
