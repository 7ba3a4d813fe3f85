// The box barge of the control tests (tests/simulation/control_*_test.cpp): 100 x 20 x 10 m
// at 5 m draft with two wing tanks at y = +-6 m (lever l = 12 m), its numbers from the box
// formulas (PHYSICS.md section 4), independent of the code; the scenario text with given
// loads, controllers and cargo; one run; a controller's columns in a row.
#pragma once

#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion::control_barge {

constexpr double kRho = 1025.0, kG = 9.81;
constexpr double kL = 100.0, kB = 20.0, kDraft = 5.0;
constexpr double kTankFill = 120.0;  // m^3 per wing tank, 20 x 3 m plan: 2 m of water
constexpr double kLever = 12.0;      // m between the tank centres
constexpr double kLightKG = 6.2;     // m
constexpr double kRxx = 7.0;         // m, lightship roll radius of gyration
constexpr double kB44 = 8.0e7;       // N m s/rad, linear roll damping

// the barge's numbers from the box formulas (PHYSICS.md section 4), independent of the code
struct Barge {
  double mass_total = kRho * kL * kB * kDraft;  // floats at 5 m
  double m_water = kRho * kTankFill;            // per tank
  double m_light = mass_total - 2 * m_water;
  double KG = (m_light * kLightKG + 2 * m_water * 1.0) / mass_total;  // water centroid 1 m
  double GM = kDraft / 2 + kB * kB / (12 * kDraft) - KG;
  double C44 = kRho * kG * kL * kB * kDraft * GM;
  // lightship m r^2 about its G, shifted to the total G; water blocks 3 x 2 m in section
  double I = m_light * kRxx * kRxx + m_light * (kLightKG - KG) * (kLightKG - KG) +
             2 * (m_water * (9.0 + 4.0) / 12.0 + m_water * (36.0 + (1.0 - KG) * (1.0 - KG)));
};

inline std::string bargeScenario(const std::string& extra_loads, const std::string& controllers,
                                 double duration, double output_interval,
                                 const std::string& cargo = "") {
  const Barge b;
  return "name: loop\n"
         "vessel:\n"
         "  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}\n"
         "  mass: " +
         std::to_string(b.m_light) + "\n" + "  centre_of_gravity: [0.0, 0.0, " +
         std::to_string(kLightKG) + "]\n" + "  radii_of_gyration: [" + std::to_string(kRxx) +
         ", 25.0, 25.0]\n" + "  damping: {linear: {roll: " + std::to_string(kB44) + "}}\n" +
         "tanks:\n"
         "  - {name: wing_port, centre: [0.0, 6.0, 2.0], size: [20.0, 3.0, 4.0], "
         "initial_volume: 120.0}\n"
         "  - {name: wing_stbd, centre: [0.0, -6.0, 2.0], size: [20.0, 3.0, 4.0], "
         "initial_volume: 120.0}\n" +
         cargo + (extra_loads.empty() ? "" : "loads:\n" + extra_loads) + "controllers:\n" +
         controllers + "simulation: {duration: " + std::to_string(duration) +
         ", output_interval: " + std::to_string(output_interval) + ", accuracy: 1e-8}\n";
}

inline SimulationResult run(const std::string& text, ScenarioModel* model_out = nullptr) {
  const Scenario scenario = readScenarioFromString(text, "loop.yaml");
  ScenarioModel model = buildScenarioModel(scenario);
  ShipSystem ship(model.vessel);
  SimulationResult result = simulate(ship, model.options);
  if (model_out) *model_out = model;
  return result;
}

constexpr double kMoment = 2.0e6;  // N m, the step heeling moment of kStepMoment
// a step heeling moment of kMoment at t = 0 (a `loads:` item)
inline const std::string kStepMoment =
    "  - {type: heeling_moment, value: {type: step, time: 0.0, value: 2.0e6}}\n";

// a PID controller `name` on the pump from wing_port to wing_stbd, gains per rad of heel
inline std::string piController(const std::string& name, double kp_per_rad, double ki_per_rad_s,
                                double max_flow, const std::string& extra = "",
                                double sample_period = 0.1) {
  return "  - name: " + name +
         "\n"
         "    signal: roll_deg\n"
         "    law: {type: pid, kp: " +
         std::to_string(kp_per_rad * kPi / 180.0) +
         ", ki: " + std::to_string(ki_per_rad_s * kPi / 180.0) + extra + "}\n" +
         "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: " +
         std::to_string(max_flow) + "}\n" + "    sample_period: " + std::to_string(sample_period) +
         "\n";
}

// the column values of controller k in a row: measured, setpoint, command, saturated
inline double commandOf(const OutputRow& row, int k = 0) { return row.control.at(4 * k + 2); }
inline double measuredOf(const OutputRow& row, int k = 0) { return row.control.at(4 * k); }

}  // namespace shipmotion::control_barge
