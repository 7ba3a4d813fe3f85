// The work behind the subcommands of `shipmotion`, one function each, so that the CLI only
// parses arguments and the simulation side fills these in (src/app/commands.cpp).
#pragma once

#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "src/scenario/scenario.h"

namespace shipmotion {

// exit codes of the command and of these functions
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;        // could not write results
constexpr int kExitBadInput = 2;       // bad scenario or arguments; nothing written
constexpr int kExitPhysicalStop = 3;   // sinking, capsize, NaN, integrator failure; partial results
constexpr int kExitInternalError = 4;  // a bug (InternalError, src/simulation/simulator.h)
constexpr int kExitInterrupted = 130;  // Ctrl-C; files written so far marked incomplete
constexpr int kExitTerminated = 143;   // SIGTERM (scancel, a time limit): as kExitInterrupted

struct RunOptions {
  std::string out_dir;    // results directory (created; files replaced atomically)
  bool compare = false;   // also run the scenario's analytical models (`compare`)
  bool progress = false;  // draw a ProgressBar on stderr
  bool report = true;     // write report.html
  // set by the SIGINT handler: stop at the next output time, write what there is with
  // "complete": false in summary.json, return kExitInterrupted. May be null.
  const std::atomic<bool>* interrupted = nullptr;
  // the signal that raised `interrupted`: SIGTERM gives kExitTerminated, anything else (or
  // null) kExitInterrupted. May be null.
  const std::atomic<int>* interrupt_signal = nullptr;
};

struct RunOutcome {
  int exit_code = kExitOk;
  std::string message;  // the physical stop reason, or a note for the user
  // one value per summaryColumns() (src/output/run_summary.h) entry, in that order
  std::vector<double> summary;
  std::vector<std::string> files;  // files written, report.html last when written
  std::vector<std::string> warnings;
};

// `run` and `compare`: simulate (and compare) the validated scenario into options.out_dir:
// timeseries.csv (streamed while the run goes), comparison.csv (compare), report.html,
// then summary.json with the exit code the run ends with. The folder is locked for the
// run (OutputFolderLock: a folder another run holds throws ScenarioError, exit 2) and the
// files of an earlier run in it are removed first. A file that cannot be written ends
// the run with kExitFailure and summary.json "complete": false. Must be safe to call from
// several threads at once on different scenarios (sweeps run cases in parallel).
RunOutcome runScenario(const Scenario& scenario, const RunOptions& options);

// `validate`: everything `run` and `compare` build before they write (the model, the Simbody
// system, the static conditions), so that the two can never disagree; writes nothing.
// Returns the warnings a run would print; throws ScenarioError as a run would.
std::vector<std::string> checkScenario(const Scenario& scenario);

// `hydrostatics`: hydrostatics.json and gz_curve.csv of the loading condition at t = 0
// and after all cargo is on board.
RunOutcome computeHydrostatics(const Scenario& scenario, const RunOptions& options);

}  // namespace shipmotion
