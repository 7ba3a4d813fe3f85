// ctest-labels: analytic
// External loads: signs, frames, and the static heel of the box barge under a constant
// heeling moment on Simbody against the wall-sided closed form (PHYSICS.md section 4).
#include "forces/external_load.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

// wall-sided box: M / (rho g V) = sin(phi) (GM + BM tan^2(phi) / 2), solved by bisection
double wallSidedHeel(const testing::BoxBarge& box, double moment) {
  const double lever = moment / (box.rho * box.g * box.volume());
  double lo = 0.0, hi = 0.4;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double gz = std::sin(mid) * (box.GM_T() + 0.5 * box.BM_T() * std::pow(std::tan(mid), 2));
    (gz < lever ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// the box with near-critical damping in heave, roll and pitch (about G)
VesselModel dampedBox(const testing::BoxBarge& box) {
  VesselModel model = box.model();
  const double zeta = 0.7;
  model.damping.linear[kHeave] = 2 * zeta * std::sqrt(box.C33() * box.mass());
  model.damping.linear[kRoll] = 2 * zeta * std::sqrt(box.C44() * box.Ixx());
  model.damping.linear[kPitch] = 2 * zeta * std::sqrt(box.C55() * box.Iyy());
  return model;
}

double finalHeel(const VesselModel& model, double duration) {
  const testing::BoxBarge box;
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = duration;
  options.output_interval = 1.0;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  return result.rows.back().eta[kRoll];
}

TEST(ExternalLoad, AxisMomentsActAboutTheirBodyAxes) {
  HullMotion motion;
  motion.time = 2.0;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(0.3, -0.2, 1.0));
  const auto heel = makeHeelingMoment(makeRamp(0.0, 4.0, 0.0, 8.0e6));
  const auto trim = makeTrimmingMoment(makeConstant(-3.0e6));
  const auto yaw = makeYawMoment(makeConstant(5.0e5));
  Vector6 expected = Vector6::Zero();
  expected[kRoll] = 4.0e6;
  EXPECT_EQ(heel->calcLoad(motion), expected);
  expected.setZero();
  expected[kPitch] = -3.0e6;
  EXPECT_EQ(trim->calcLoad(motion), expected);
  expected.setZero();
  expected[kYaw] = 5.0e5;
  EXPECT_EQ(yaw->calcLoad(motion), expected);
  EXPECT_EQ(heel->name(), "heeling_moment");
  EXPECT_EQ(trim->name(), "trimming_moment");
  EXPECT_EQ(yaw->name(), "yaw_moment");
  EXPECT_FALSE(heel->dependsOnlyOnPose());
}

TEST(ExternalLoad, ConstantHeelingMomentGivesTheStaticHeel) {
  const testing::BoxBarge box;
  // a moment for about 3 deg of heel
  const double moment = box.C44() * degToRad(3.0);
  VesselModel model = dampedBox(box);
  model.loads.push_back(makeHeelingMoment(makeConstant(moment)));
  const double heel = finalHeel(model, 40.0);
  // positive moment: starboard down = positive roll
  const double exact = wallSidedHeel(box, moment);
  EXPECT_GT(heel, 0.0);
  EXPECT_NEAR(heel, exact, 0.005 * exact);
  // small-angle model B: M / (rho g V GM) = M / C44 (within 0.5 % at 3 deg)
  EXPECT_NEAR(heel, moment / box.C44(), 0.005 * heel);
}

TEST(ExternalLoad, TableDrivenMomentEqualsTheRamp) {
  const testing::BoxBarge box;
  const double moment = box.C44() * degToRad(2.0);
  const TimeFunctionPtr ramp = makeRamp(1.0, 6.0, 0.0, moment);
  const TimeFunctionPtr table = makeTable({{1.0, 0.0}, {7.0, moment}});
  const auto ramp_load = makeHeelingMoment(ramp);
  const auto table_load = makeHeelingMoment(table);
  for (double t = -1.0; t < 12.0; t += 0.37) {
    HullMotion motion;
    motion.time = t;
    EXPECT_NEAR(ramp_load->calcLoad(motion)[kRoll], table_load->calcLoad(motion)[kRoll],
                1e-9 * moment);
  }
  VesselModel with_ramp = dampedBox(box), with_table = dampedBox(box);
  with_ramp.loads.push_back(ramp_load);
  with_table.loads.push_back(table_load);
  const double heel_ramp = finalHeel(with_ramp, 15.0);
  const double heel_table = finalHeel(with_table, 15.0);
  EXPECT_NEAR(heel_ramp, heel_table, 1e-6 * std::abs(heel_ramp));
}

TEST(ExternalLoad, BodyAndWorldFrameForcesDifferOnAHeeledHull) {
  // a sideways force F (along y) at the height h above Bo, on a hull heeled by phi
  const double F = 2.0e5, h = 12.0, phi = degToRad(20.0);
  const Vector3 p_BoP(5.0, 0.0, h);
  HullMotion motion;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(phi, 0, 0));
  const PointLoad body("push_body", LoadFrame::kBody, p_BoP, {nullptr, makeConstant(F), nullptr});
  const PointLoad world("push_world", LoadFrame::kWorld, p_BoP,
                        {nullptr, makeConstant(F), nullptr});
  const Vector6 tau_body = body.calcLoad(motion);
  const Vector6 tau_world = world.calcLoad(motion);
  // in B: F_B = (0, F, 0), M = p x F = (-h F, 0, 5 F)
  EXPECT_NEAR(tau_body[kSway], F, 1e-9 * F);
  EXPECT_NEAR(tau_body[kHeave], 0.0, 1e-9 * F);
  EXPECT_NEAR(tau_body[kRoll], -h * F, 1e-9 * h * F);
  EXPECT_NEAR(tau_body[kYaw], 5.0 * F, 1e-9 * h * F);
  // in W: F_B = R_WB^T (0, F, 0) = (0, F cos phi, -F sin phi): the roll moment shrinks by
  // cos phi, and the vertical part at x = 5 adds a pitch moment (z F_x - x F_z) = -5 F_z
  const double Fy = F * std::cos(phi), Fz = -F * std::sin(phi);
  EXPECT_NEAR(tau_world[kSway], Fy, 1e-9 * F);
  EXPECT_NEAR(tau_world[kHeave], Fz, 1e-9 * F);
  EXPECT_NEAR(tau_world[kRoll], -h * Fy, 1e-9 * h * F);
  EXPECT_NEAR(tau_world[kPitch], -5.0 * Fz, 1e-9 * h * F);
  EXPECT_NEAR(tau_world[kYaw], 5.0 * Fy, 1e-9 * h * F);
  // a world-frame moment about x_W becomes (M, 0, 0) turned into B
  const PointLoad couple("couple", LoadFrame::kWorld, Vector3::Zero(), {},
                         {nullptr, nullptr, makeConstant(1.0e6)});
  const Vector6 tau_couple = couple.calcLoad(motion);
  EXPECT_NEAR(tau_couple[kPitch], 1.0e6 * std::sin(phi), 1e-3);
  EXPECT_NEAR(tau_couple[kYaw], 1.0e6 * std::cos(phi), 1e-3);
  EXPECT_TRUE(tau_couple.head<3>().isZero(0.0));
}

TEST(ExternalLoad, StandAloneForceElementAcceleratesAFreeBody) {
  // a free body with inertia I about x: alpha = M / I from the heeling moment element
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const double mass = 10.0, I = 4.0, moment = 3.0;
  SimTK::MobilizedBody::Free body(matter.Ground(), SimTK::Transform(),
                                  SimTK::Body::Rigid(SimTK::MassProperties(
                                      mass, SimTK::Vec3(0), SimTK::Inertia(I, 2 * I, 3 * I))),
                                  SimTK::Transform());
  SimTK::Force::Custom heel = addHeelingMomentForce(forces, body, makeConstant(moment));
  SimTK::Force::Custom push =
      addPointLoadForce(forces, body, "push", LoadFrame::kBody, Vector3(0, 0, 0),
                        {makeConstant(5.0), nullptr, nullptr});
  system.realizeTopology();
  SimTK::State state = system.getDefaultState();
  system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_NEAR(body.getBodyAngularAcceleration(state)[0], moment / I, 1e-12);
  EXPECT_NEAR(body.getBodyOriginAcceleration(state)[0], 5.0 / mass, 1e-12);
}

TEST(ExternalLoad, RejectsBadInput) {
  EXPECT_THROW(makeHeelingMoment(nullptr), std::invalid_argument);
  EXPECT_THROW(AxisMomentLoad(kSurge, makeConstant(1.0), "m"), std::invalid_argument);
  EXPECT_THROW(PointLoad("", LoadFrame::kBody, Vector3::Zero(), {}), std::invalid_argument);
  try {
    PointLoad("tow", LoadFrame::kBody, Vector3(std::nan(""), 0, 0), {});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tow"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos);
  }
  // a table with non-increasing times comes from the time-function library
  EXPECT_THROW(makeTable({{1.0, 0.0}, {1.0, 2.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
