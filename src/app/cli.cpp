#include "src/app/cli.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include "src/app/command_line.h"
#include "src/app/commands.h"
#include "src/app/sweep.h"
#include "src/core/json.h"
#include "src/core/output_files.h"
#include "src/output/progress_bar.h"
#include "src/scenario/scenario_reader.h"
#include "src/scenario/yaml_input.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

// the first SIGINT or SIGTERM asks the run to stop and write what it has; a second one
// ends the process at once, as the signal's default action would
extern "C" void onInterrupt(int signal) {
  if (g_interrupted.load()) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_signal = signal;
  g_interrupted = true;
}

std::string defaultOutDir(const std::string& name) {
  return (std::filesystem::path("out") / name).string();
}

int reportOutcome(const RunOutcome& outcome, std::ostream& out, std::ostream& err,
                  const char* command) {
  for (const auto& w : outcome.warnings)
    err << "shipmotion " << command << ": warning: " << w << "\n";
  for (const auto& f : outcome.files) out << "wrote " << f << "\n";
  if (!outcome.message.empty()) {
    std::ostream& stream = outcome.exit_code == kExitOk ? out : err;
    stream << "shipmotion " << command << ": " << outcome.message << "\n";
  }
  return outcome.exit_code;
}

int runCommand(const std::string& command, const CommandLine& args, std::ostream& out,
               std::ostream& err) {
  const std::string path = command == "demo" ? getDemoScenarioPath() : args.positionals.at(0);
  if (command == "sweep") {
    SweepOptions options;
    options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (args.options.count("--jobs")) {
      const std::string& text = args.options.at("--jobs");
      char* end = nullptr;
      const long jobs = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end || jobs < 1 || jobs > 1024)
        throw ScenarioError("--jobs " + text + ": expected a whole number from 1 to 1024");
      options.jobs = static_cast<int>(jobs);
    }
    // the cases are checked on as many threads as they will run on
    const SweepSpec spec = readSweep(path, options.jobs);
    const std::string dir =
        args.options.count("--out") ? args.options.at("--out") : defaultOutDir(spec.name);
    if (args.flags.count("--merge")) {
      if (args.options.count("--jobs") || args.options.count("--shard"))
        throw ScenarioError("sweep --merge takes no --jobs or --shard");
      const CsvTable merged = mergeSweepShards(spec, dir);
      out << "wrote " << getSweepTablePath(dir, 0, 1) << " (" << merged.getRowCount()
          << " cases)\n";
      return kExitOk;
    }
    options.out_dir = dir;
    if (args.options.count("--shard")) {
      const std::string& text = args.options.at("--shard");
      int k = -1, n = -1;
      char tail = 0;
      if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 0 || k >= n)
        throw ScenarioError("--shard " + text + ": expected K/N with N >= 1 and 0 <= K < N");
      options.shard = k;
      options.shards = n;
    }
    options.progress = ProgressBar::stderrIsTerminal();
    options.interrupted = &g_interrupted;
    const int code = runSweep(spec, options);
    if (code == kExitOk)
      out << "wrote " << getSweepTablePath(dir, options.shard, options.shards) << "\n";
    else if (code == kExitInterrupted)
      err << "shipmotion sweep: interrupted; the table was not written\n";
    return code;
  }

  std::optional<InputNode> root;  // the file parsed once, for both questions
  if (command != "demo") {
    // a sweep file (base + parameters) is validated case by case, and only `sweep` runs it
    root = InputNode::parseFile(path);
    if (root->isMap() && root->has("base") && root->has("parameters")) {
      const SweepSpec spec = readSweep(path);
      if (command != "validate")
        throw ScenarioError(path +
                            ": a sweep file (base and parameters), not a scenario; "
                            "run it with `shipmotion sweep " +
                            path + "`");
      out << path << ": ok (sweep of " << getCaseCount(spec) << " cases over " << spec.base_file
          << ")\n";
      return kExitOk;
    }
  }
  const Scenario scenario = root ? readScenarioFromNode(*root) : readScenario(path);
  if (command == "validate") {
    // build the model as run does, so that validate and run can never disagree
    for (const std::string& w : checkScenario(scenario))
      err << "shipmotion validate: warning: " << w << "\n";
    if (args.flags.count("--echo")) out << dumpJson(scenarioToJson(scenario));
    out << path << ": ok (" << scenario.cargo.size() << " cargo items, " << scenario.loads.size()
        << " loads, " << scenario.simulation.duration << " s)\n";
    return kExitOk;
  }
  RunOptions options;
  options.out_dir =
      args.options.count("--out") ? args.options.at("--out") : defaultOutDir(scenario.name);
  options.compare = command == "compare" || command == "demo";
  options.report = !args.flags.count("--no-report");
  options.progress = ProgressBar::stderrIsTerminal();
  options.interrupted = &g_interrupted;
  options.interrupt_signal = &g_signal;
  if (command == "hydrostatics")
    return reportOutcome(computeHydrostatics(scenario, options), out, err, "hydrostatics");
  const RunOutcome outcome = runScenario(scenario, options);
  const int code = reportOutcome(outcome, out, err, command.c_str());
  if (command == "demo" && !outcome.files.empty()) {
    const std::string report = (std::filesystem::path(options.out_dir) / "report.html").string();
    if (std::filesystem::exists(report))
      out << "report: " << std::filesystem::absolute(report).string() << "\n";
  }
  return code;
}

}  // namespace

std::atomic<bool>& getInterruptFlag() { return g_interrupted; }

void installInterruptHandler() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

std::string getDemoScenarioPath() {
  return std::string(SHIPMOTION_SOURCE_DIR) + "/scenarios/quay_loading.yaml";
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedCommandLine parsed = parseCommandLine(args, out, err);
  if (!parsed.line) return parsed.exit_code;
  const std::string& command = parsed.line->command;
  try {
    const int code = runCommand(command, *parsed.line, out, err);
    // a sweep stopped by SIGTERM says so like a run (Slurm's scancel and time limit)
    return code == kExitInterrupted && g_signal == SIGTERM ? kExitTerminated : code;
  } catch (const ScenarioError& e) {
    err << "shipmotion " << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InternalError& e) {
    err << "shipmotion " << command << ": " << e.what() << " (a bug; please report it)\n";
    return kExitInternalError;
  } catch (const std::exception& e) {
    err << "shipmotion " << command << ": failed: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace shipmotion
