// shipmotion's public C++ API (installed as <shipmotion/shipmotion.h>; the only header a
// program that links shipmotion::shipmotion needs). Small and stable: load a scenario
// (a file or YAML text), build its model, simulate it with an observer of the output rows
// or step it from outside (a controller of one's own), read the rows and the summary,
// compute the hydrostatics. Everything else of the library is private and may change.
//
// Units are SI, angles in the output columns in degrees, exactly as in timeseries.csv
// (README, "Output files"); frames and signs as in PHYSICS.md section 1.
//
// Errors: bad input throws shipmotion::api::InputError whose what() is the message the
// command prints for its exit code 2 (after "shipmotion run: error: "), naming the file,
// the key (file:line:column), the value and what is allowed.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipmotion::api {

// the library's version, "MAJOR.MINOR.PATCH" (the package's and `shipmotion --version`'s).
std::string version();

// bad user input (a scenario key, an input name, a step): the command's exit code 2.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// a validated scenario (every key checked, defaults filled). Cheap to copy.
class Scenario {
 public:
  // the scenario file at path; relative file names in it (hull STL, tables) are relative
  // to the file.
  static Scenario fromFile(const std::string& path);
  // YAML text; `name` stands for the file in messages and its folder is the base of
  // relative file names (default: the current folder).
  static Scenario fromYaml(const std::string& text, const std::string& name = "<string>");
  // the scenario's `name` key.
  std::string getName() const;

  struct Impl;
  const Impl& getImpl() const { return *impl_; }

 private:
  explicit Scenario(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

// the output columns of a scenario's run, in timeseries.csv's order and units.
std::vector<std::string> getColumns(const Scenario& scenario);

// called with each output row as the run records it (values in getColumns() order);
// returning false stops the run (exit_code 130 in the result, like Ctrl-C).
using RowObserver = std::function<bool(const std::vector<double>& values)>;

struct RunResult {
  std::vector<std::string> columns;          // timeseries.csv's header
  std::vector<std::vector<double>> rows;     // one vector per output row, in columns order
  int exit_code = 0;                         // 0 completed, 3 physical stop, 130 stopped
  std::string stop_message;                  // why the run stopped early, empty when completed
  std::vector<std::string> summary_columns;  // the sweep table's columns (name_unit)
  std::vector<double> summary;               // their values for this run
  std::string summary_json;                  // summary.json's content ("complete" first)
  std::vector<std::string> warnings;         // what the command prints as warnings
};

// builds the model (every check a run makes) and simulates it; writes no file.
RunResult simulate(const Scenario& scenario, const RowObserver& observer = {});

// hydrostatics.json's content for the scenario (the loading condition at t = 0 and after
// all cargo is on board, GZ curves and the IMO criteria); writes no file.
std::string computeHydrostaticsJson(const Scenario& scenario);

// the state at a pause of a Simulation
struct State {
  double time = 0.0;               // s
  std::vector<double> eta;         // [x y z roll pitch yaw] of Bo in W (m, rad)
  std::vector<double> nu;          // [u v w p q r] in B (m/s, rad/s)
  double mass = 0.0;               // kg, rigid mass of the vessel now
  std::vector<double> p_BG;        // m, its centre of gravity in B
  double GM_T = 0.0, GM_L = 0.0;   // m, from the current waterplane
  double displacement = 0.0;       // m^3, submerged volume
  std::vector<std::string> names;  // the row's columns (getColumns()) ...
  std::vector<double> values;      // ... and their values at `time`
};

// A run stepped from outside: the run pauses at t = 0 and at the end of every advance(),
// before the scenario's controllers sample there, so that a command set with setInput()
// holds from that instant (a controller written outside closes the loop at its own sample
// times exactly as one in the scenario would). Deterministic: the same inputs at the same
// times give the same run. The simulation runs on a thread of its own between pauses.
class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // the exact state at the current pause.
  State getState() const;
  double getTime() const;
  // whether the run has ended (duration reached or a physical stop): advance() then throws.
  bool isFinished() const;
  // the command of the external-law controller named `name` (or of its actuator, by the
  // actuator's name: a pump's flow in m^3/s, a moment in N m, a force in N) from now on;
  // throws InputError for an unknown name, a law that is not external or a non-finite value.
  void setInput(const std::string& name, double value);
  // runs dt seconds (> 1e-9 s) and pauses; stops earlier at the end of the run.
  void advance(double dt);
  // the output rows so far (getColumns() order) and their column names.
  const std::vector<std::string>& getColumns() const;
  std::vector<std::vector<double>> getRows() const;
  // the whole run's result once it has finished (rows, summary); throws std::logic_error
  // before that.
  RunResult getResult() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipmotion::api
