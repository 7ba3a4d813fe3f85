// ctest-labels: analytic
// A pump pair for trim (actuator pump_pair) against the closed form of the pitch loop
// (PHYSICS.md section 5, with pitch for roll): a 100 x 20 x 10 m box barge at 5 m draft with
// four tanks at x = +-40 m, y = +-6 m; the pair moves water from the aft tanks to the forward
// ones, half the command through each pump, lever l = 80 m. With q = -Kp theta and the
// linear pitch oscillator I theta'' + b theta' + C55 theta = M + M_w, M_w' = rho g l q: a
// third-order loop, solved exactly for the 0.1 s zero-order hold (solveClosedLoop, whose
// own tests check it against the roots of the cubic). A step trimming moment M then gives
// the closed-form response; the pump, an integrator, brings the trim back to zero, and the
// water moved balances the moment, rho g l V = M.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/analytic/closed_loop_model.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;
constexpr double kL = 100.0, kB = 20.0, kDraft = 5.0;
constexpr double kFill = 60.0;      // m^3 per tank, 10 x 3 m plan: 2 m of water
constexpr double kLever = 80.0;     // m between the aft and the forward tanks
constexpr double kLightKG = 6.2;    // m
constexpr double kRyy = 25.0;       // m, lightship pitch radius of gyration
constexpr double kB55 = 2.0e9;      // N m s/rad, linear pitch damping (about 10 % of critical)
constexpr double kMoment = 5.0e7;   // N m, step trimming moment (bow down) at t = 0
constexpr double kKpPerRad = 1000;  // m^3/s of the pair per rad of trim

// the barge from the box formulas (PHYSICS.md section 4), independent of the code
struct Barge {
  double mass_total = kRho * kL * kB * kDraft;
  double m_water = kRho * kFill;  // per tank
  double m_light = mass_total - 4 * m_water;
  double KG = (m_light * kLightKG + 4 * m_water * 1.0) / mass_total;  // water centroid 1 m
  double GM_L = kDraft / 2 + kL * kL / (12 * kDraft) - KG;
  double C55 = kRho * kG * kL * kB * kDraft * GM_L;
  // lightship m r^2 about its G shifted to the total G; water blocks 10 x 2 m in profile
  double I = m_light * kRyy * kRyy + m_light * (kLightKG - KG) * (kLightKG - KG) +
             4 * (m_water * (100.0 + 4.0) / 12.0 + m_water * (1600.0 + (1.0 - KG) * (1.0 - KG)));
};

std::string scenarioText(double duration) {
  const Barge b;
  const std::string tank = "size: [10.0, 3.0, 4.0], initial_volume: 60.0}\n";
  return "name: trim\n"
         "vessel:\n"
         "  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}\n"
         "  mass: " +
         std::to_string(b.m_light) + "\n  centre_of_gravity: [0.0, 0.0, " +
         std::to_string(kLightKG) + "]\n  radii_of_gyration: [7.0, " + std::to_string(kRyy) +
         ", 25.0]\n  damping: {linear: {roll: 8.0e7, pitch: " + std::to_string(kB55) +
         "}}\n"
         "tanks:\n"
         "  - {name: aft_port, centre: [-40.0, 6.0, 2.0], " +
         tank + "  - {name: aft_stbd, centre: [-40.0, -6.0, 2.0], " + tank +
         "  - {name: fore_port, centre: [40.0, 6.0, 2.0], " + tank +
         "  - {name: fore_stbd, centre: [40.0, -6.0, 2.0], " + tank +
         "loads:\n"
         "  - {type: trimming_moment, value: {type: step, time: 0.0, value: 5.0e7}}\n"
         "controllers:\n"
         "  - name: trim\n"
         "    signal: pitch_deg\n"
         "    law: {type: pid, kp: " +
         std::to_string(kKpPerRad * kPi / 180.0) +
         "}\n"
         "    actuator: {type: pump_pair, from: [aft_port, aft_stbd], to: [fore_port, "
         "fore_stbd], max_flow: 100.0}\n"
         "    sample_period: 0.1\n"
         "simulation: {duration: " +
         std::to_string(duration) + ", output_interval: 0.5, accuracy: 1e-8}\n";
}

TEST(TrimControl, PumpPairMatchesThePitchLoopAndBalancesTheMoment) {
  const Scenario scenario = readScenarioFromString(scenarioText(150.0), "trim.yaml");
  ScenarioModel model = buildScenarioModel(scenario);
  ShipSystem ship(model.vessel);
  const SimulationResult r = simulate(ship, model.options);
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  const Barge b;
  ClosedLoopParameters loop;
  loop.inertia = b.I;
  loop.damping = kB55;
  loop.stiffness = b.C55;
  loop.water_moment = kRho * kG * kLever;
  loop.kp = kKpPerRad;
  loop.sample_period = 0.1;
  std::vector<double> times;
  for (const OutputRow& row : r.rows) times.push_back(row.time);
  const std::vector<double> closed = solveClosedLoop(loop, *makeStep(0.0, kMoment), times);
  double peak = 0.0;
  for (const double x : closed) peak = std::max(peak, std::abs(x));
  EXPECT_LT(radToDeg(peak), 1.0);  // small trim: linear restoring
  EXPECT_GT(peak, 0.5 * kMoment / b.C55);
  for (size_t i = 0; i < times.size(); ++i) {
    // within 1 % of the peak: the moved water's shift of G and the hull's second-order
    // hydrostatics are of order theta^2 and (V l / Delta) / GM_L, well below it
    EXPECT_NEAR(r.rows[i].eta[kPitch], closed[i], 0.01 * peak) << "t = " << times[i];
    EXPECT_LT(std::abs(r.rows[i].eta[kRoll]), 1e-9) << "t = " << times[i];  // the pair is level
  }
  // the slowest pole is -rho g l Kp / C55 = -0.049 1/s: after 150 s e^-7.4 of the transient
  EXPECT_LT(std::abs(radToDeg(r.rows.back().eta[kPitch])), 0.01 * radToDeg(peak));
  // a bow-down moment is balanced by water moved aft: the pair runs backwards, fore -> aft
  const double moved = kFill - model.plan->getTankVolume(2, 150.0);  // out of fore_port
  const double expected = kMoment / (kRho * kG * kLever) / 2;        // half per pump
  EXPECT_NEAR(moved, expected, 0.005 * expected);
  EXPECT_NEAR(kFill - model.plan->getTankVolume(3, 150.0), moved, 1e-9);  // fore_stbd
  EXPECT_NEAR(model.plan->getTankVolume(0, 150.0), kFill + moved, 1e-9);  // aft_port
}

}  // namespace
}  // namespace shipmotion
