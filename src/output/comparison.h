// The simulation (model C) beside the analytical models on the same vessel and loads:
// model A, the paper's eqs. (2)-(3) ("paper"), and model B, linearised restoring ("linear")
// (PHYSICS.md section 3). Roll, pitch and heave relative to the equilibrium at t = 0, joined
// on the simulation's output times, with error metrics over stated windows.
//
// What the models are given (the same numbers the simulation starts from):
// - mass, G and inertia of the loading condition at t = 0 (lightship, tank water, items on
//   board), the added mass about G, the displacement V and GM from the hydrostatic table;
// - each cargo item's supported weight P_n(t) (crane hand-over ramps) with its lever arms
//   from G at t = 0, and its mass m_n(t) (a step when it is attached);
// - the external loads as moments about G at t = 0 (small angles: a load fixed in W is
//   taken as fixed in B);
// - the initial offset: model A as the restoring moment held at its initial value, model B
//   as the initial displacement of its oscillators.
// - ballast transfers as the change of each tank's water weight at the tank's centre
//   (coefficients of model B stay those of the tank levels at t = 0).
// Not given to them: quadratic damping (model B is linear), the free-surface correction (the
// tanks' water is solid, as in C).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "src/analytic/linear_model.h"
#include "src/analytic/paper_model.h"
#include "src/core/json.h"
#include "src/core/output_files.h"
#include "src/scenario/scenario.h"
#include "src/scenario/scenario_model.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

// compared channels, in this order: roll (rad), pitch (rad), heave (m: z of the hull point at
// the centre of gravity of t = 0, so that a rotation about G is no heave)
constexpr int kComparedChannels = 3;

struct ModelRun {
  std::string name;      // "paper" or "linear"
  std::string label;     // "model A (paper)", "model B (linear)"
  std::string validity;  // where the model holds, in one plain sentence
  std::string error;     // why it could not be run on this scenario, empty when it ran
  // [roll, pitch, heave] relative to the equilibrium at t = 0, at ComparisonResult::time
  std::vector<Vector3> motion;
  // s: the model applies from then on, its motion NaN before (the frequency-domain model)
  double applies_from = 0.0;
};

struct ErrorMetric {
  std::string model;  // "paper", "linear"
  // the run the model is measured against: "simulation" without controllers; with them
  // "controlled_run" (the scenario as written) or "uncontrolled_run" (every controller off)
  std::string against = "simulation";
  std::string channel;                // "roll_deg", "pitch_deg", "heave_m"
  std::string window;                 // "first_10_percent", "last_50_percent", "whole_run"
  double t_start = 0.0, t_end = 0.0;  // s
  double max_abs = 0.0;               // max |model - simulation| (deg or m)
  double rms = 0.0;                   // root mean square of model - simulation (deg or m)
  double sim_max_abs = 0.0;           // max |simulation| in the window, for scale (deg or m)
};

// one controller's signal over one run (the controlled run or the one with every controller
// off), from the run's output rows and the pump's exact schedule
struct ControlRunFigures {
  Extreme peak;               // signal unit: the value of largest magnitude and its time
  double final_value = 0.0;   // signal unit, at the last row
  double max_flow = 0.0;      // m^3/s, the largest |flow| of the controller's pump (0: none)
  double water_moved = 0.0;   // m^3 through the pump, either direction
  double time_outside = 0.0;  // s, with |signal - setpoint| > band (rows joined linearly)
};

struct ControlFigures {
  std::string controller, signal;  // signal: its timeseries column, e.g. roll_deg
  double band = 0.0;               // signal unit (the controller's `band`)
  bool pump = false;               // the actuator is a pump (the flow figures apply)
  ControlRunFigures controlled, uncontrolled;
};

// `compare` of a scenario with controllers: the same scenario run with every controller off,
// and model B of the closed loop
struct ControlComparison {
  // [roll, pitch, heave] of the uncontrolled run, like ComparisonResult::simulation, at
  // ComparisonResult::time (NaN past the end of a run that stopped early)
  std::vector<Vector3> uncontrolled;
  std::string uncontrolled_stop;  // why the uncontrolled run stopped early; empty: completed
  // model B of the closed loop (closed_loop_model.h), name "closed_loop": motion holds the
  // controlled channel (roll or pitch) and NaN in the others; error says why it is not drawn
  // (saturation, on/off, a law or actuator it does not model)
  ModelRun closed_loop;
  int closed_loop_channel = 0;  // 0 roll, 1 pitch
  std::vector<ControlFigures> figures;
  // the open-loop models (ComparisonResult::models) against the uncontrolled run, every
  // channel and window as ComparisonResult::metrics, and model B of the closed loop against
  // the controlled run on its channel; rows past the end of a run that stopped early left out
  std::vector<ErrorMetric> metrics;
};

struct ComparisonResult {
  std::vector<double> time;         // s
  std::vector<Vector3> simulation;  // [roll, pitch, heave] relative to the equilibrium at t = 0
  std::vector<ModelRun> models;
  std::vector<ErrorMetric> metrics;
  std::string validity;  // the simulation's own statement (model C)
  // undamped natural periods 2 pi sqrt((M + A) / C) of model B's coefficients at t = 0
  // (s), [roll, pitch, heave]; NaN where there is no restoring or model B does not apply
  Vector3 natural_periods = Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
  std::optional<ControlComparison> control;  // with controllers (addControlComparison)
};

// the error of one model run against the simulation in one channel (0 roll, 1 pitch, 2 heave)
// over the rows with from <= t <= to (1e-9 s of slack), in the output units (deg, m)
ErrorMetric measureError(const ComparisonResult& result, const ModelRun& run, int channel,
                         const std::string& window, double from, double to);
// the same against another run's motions at result.time (reference, e.g. the uncontrolled
// run's; rows where it is NaN are left out), recorded as measured against `against`
ErrorMetric measureError(const ComparisonResult& result, const std::vector<Vector3>& reference,
                         const std::string& against, const ModelRun& run, int channel,
                         const std::string& window, double from, double to);
// the errors of run against reference in one channel over the standard windows: the first
// 10 % of the run, the last 50 % and the whole run
void addWindowMetrics(std::vector<ErrorMetric>& metrics, const ComparisonResult& result,
                      const std::vector<Vector3>& reference, const std::string& against,
                      const ModelRun& run, int channel);

// inputs of model A and B for the scenario (throw std::invalid_argument when a model does
// not apply, e.g. a loading condition with GM_T <= 0 for model B).
PaperModelInput makePaperModelInput(const Scenario& scenario, const ScenarioModel& model);
LinearModelInput makeLinearModelInput(const Scenario& scenario, const ScenarioModel& model);

// runs the scenario's compare models on the times of rows (the simulation's output).
ComparisonResult compareWithModels(const Scenario& scenario, const ScenarioModel& model,
                                   const std::vector<OutputRow>& rows);

// a scenario with BEM data (vessel.hydrodynamics) and waves: `compare` adds the
// frequency-domain model (frequency_domain_comparison.cpp)
bool hasFrequencyDomainModel(const Scenario& scenario);

// the model "frequency_domain": the steady response of the BEM data per wave component at
// the loading condition of t = 0 (src/analytic/frequency_domain_model.h), motions of G, NaN
// before the steady part (from the ramp-in + four periods of the longest component), with
// its error metrics over that window ("steady_state"); error says why it is not drawn.
// The incident wave's phase is taken at the rows' slowly drifting mean position (x, y of Bo
// averaged over the longest component's period): linear theory has no drift.
void addFrequencyDomainComparison(ComparisonResult& comparison, const Scenario& scenario,
                                  const ScenarioModel& model, const std::vector<OutputRow>& rows);

// the uncontrolled run and model B of the closed loop beside the controlled run
// (control_comparison.cpp): controlled is the scenario's own model and run (comparison holds
// its rows' times), uncontrolled the same scenario with `controllers` empty.
void addControlComparison(ComparisonResult& comparison, const Scenario& scenario,
                          const ScenarioModel& controlled, const SimulationResult& controlled_run,
                          const Scenario& uncontrolled_scenario, const ScenarioModel& uncontrolled,
                          const SimulationResult& uncontrolled_run);

// the figures of a controller's signal over one run's rows (model: the run's, whose
// timeseries columns give the signal; schedule and pump: the run's pump of that controller,
// null and -1 for a run without it)
ControlRunFigures calcControlRunFigures(const ControllerSpec& controller,
                                        const std::vector<OutputRow>& rows,
                                        const ScenarioModel& model, const PumpSchedule* schedule,
                                        int pump);

// [roll, pitch, heave] of rows relative to the equilibrium at t = 0 of model: heave of the
// hull point at G of t = 0 (ComparisonResult::simulation)
std::vector<Vector3> calcRelativeMotions(const ScenarioModel& model,
                                         const std::vector<OutputRow>& rows);

// comparison.csv: time_s, then for roll (deg), pitch (deg), heave (m): <ch>_sim, and per
// model <ch>_<model>, <ch>_<model>_diff (model - simulation), e.g. roll_sim_deg,
// roll_paper_deg, roll_paper_diff_deg, ..., heave_linear_diff_m.
CsvTable makeComparisonTable(const ComparisonResult& comparison);

Json comparisonToJson(const ComparisonResult& comparison);

// error_metrics: per metric model, against, channel, window, t_start_s, t_end_s, max_abs,
// rms, sim_max_abs (the reference run's max |motion|)
Json errorMetricsToJson(const std::vector<ErrorMetric>& metrics);

// comparison.json's "control": model B of the closed loop's statement, the uncontrolled
// run's stop, each controller's figures with and without control, and error_metrics
// (ControlComparison::metrics).
Json controlComparisonToJson(const ControlComparison& control);

}  // namespace shipmotion
