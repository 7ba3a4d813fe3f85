// ctest-labels: unit
// The vessel force's sum of its hull loads (forces/vessel_force.h).
#include "forces/vessel_force.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "forces/external_load.h"
#include "forces/wave_load.h"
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

TEST(VesselForce, VariesWithTimeOnlyThroughALoadThatReadsTheClock) {
  // integrator "auto" goes implicit only where this is false (integrator_switch.h)
  const testing::BoxBarge box;
  VesselModel model = box.model();
  model.damping.linear[kRoll] = 1e8;
  CargoItem item;
  item.name = "c1";
  item.properties.mass = 5e4;
  item.properties.p_BG = Vector3(0, 5, 11.3);
  item.properties.I_G_B = blockInertia(5e4, Vector3(12.2, 2.44, 2.59));
  item.load = {100.0, 30.0};  // a crane hand-over from 100 to 130 s
  model.cargo = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{item}, std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  const ShipSystem still(model);  // hydrostatics, damping, resistance and the cargo's hoist
  EXPECT_FALSE(still.getVesselForce().variesWithTime(0.0, 100.0));
  EXPECT_TRUE(still.getVesselForce().variesWithTime(0.0, 100.5));
  EXPECT_FALSE(still.getVesselForce().variesWithTime(130.0, 1e4));

  RegularWave wave;
  wave.amplitude = 0.1;
  wave.length = 150.0;
  auto field = std::make_shared<WaveField>(makeRegularWaveField(wave, kDeepWater, box.g, 20.0));
  model.loads.push_back(std::make_shared<FroudeKrylovLoad>(model.mesh, field, box.rho));
  const ShipSystem in_waves(model);
  EXPECT_TRUE(in_waves.getVesselForce().variesWithTime(130.0, 1e4));
  // a load that does not say: assumed to vary
  std::vector<std::string> log;
  model.loads.back() = std::make_shared<RecordingLoad>("unknown", log);
  const ShipSystem unknown(model);
  EXPECT_TRUE(unknown.getVesselForce().variesWithTime(130.0, 1e4));
}

TEST(VesselForce, ExternalLoadsVaryWithTimeOnlyWhereTheirFunctionsDo) {
  const TimeFunctionPtr step = makeStep(10.0, 1e6);
  EXPECT_TRUE(makeHeelingMoment(step)->variesWithTime(0.0, 20.0));
  EXPECT_FALSE(makeHeelingMoment(step)->variesWithTime(10.0, 1e4));
  // a tug's constant push at the bow and a moment that steps on (a null component is zero)
  const PointLoad tug("tug", LoadFrame::kWorld, Vector3(50, 0, 5),
                      {makeConstant(1e5), nullptr, nullptr}, {nullptr, nullptr, step});
  EXPECT_TRUE(tug.variesWithTime(0.0, 20.0));
  EXPECT_FALSE(tug.variesWithTime(10.0, 1e4));
  const PointLoad swell("swell", LoadFrame::kBody, Vector3(0, 0, 0),
                        {nullptr, makeSine(1e5, 9.0, 0.0, 0.0), nullptr});
  EXPECT_TRUE(swell.variesWithTime(10.0, 1e4));
}

}  // namespace
}  // namespace shipmotion
