#include "src/app/cli.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include "src/app/commands.h"
#include "src/app/sweep.h"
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

struct Usage {
  const char* name;
  const char* synopsis;
  const char* text;
  std::vector<std::string> flags;    // options without a value
  std::vector<std::string> options;  // options with a value
  int positionals;                   // required positional arguments
};

const std::vector<Usage>& usages() {
  static const std::vector<Usage> list = {
      {"run",
       "shipmotion run SCENARIO [--out DIR] [--no-report]",
       "Simulates the scenario and writes timeseries.csv, summary.json and report.html to\n"
       "DIR (default out/<scenario name>/).",
       {"--no-report"},
       {"--out"},
       1},
      {"compare",
       "shipmotion compare SCENARIO [--out DIR] [--no-report]",
       "Simulates the scenario and runs its analytical models (compare: [paper, linear]);\n"
       "adds comparison.csv and error metrics to the results.",
       {"--no-report"},
       {"--out"},
       1},
      {"hydrostatics",
       "shipmotion hydrostatics SCENARIO [--out DIR]",
       "Writes hydrostatics.json and gz_curve.csv of the loading condition at t = 0 and\n"
       "after all cargo is on board.",
       {},
       {"--out"},
       1},
      {"validate",
       "shipmotion validate SCENARIO [--echo]",
       "Checks the scenario file and builds the model as run does (so that what run\n"
       "refuses, validate refuses); writes nothing. --echo prints the scenario with its\n"
       "defaults filled in, as JSON.",
       {"--echo"},
       {},
       1},
      {"sweep",
       "shipmotion sweep SWEEP.yaml [--jobs N] [--shard K/N] [--out DIR]\n"
       "       shipmotion sweep --merge SWEEP.yaml [--out DIR]",
       "Runs the cases of a parametric study (cartesian product of the parameter lists)\n"
       "in N parallel jobs (default: all cores) and writes DIR/sweep.csv (default\n"
       "DIR out/<sweep name>/). --shard K/N runs only cases K, K+N, ... (K = 0..N-1) and\n"
       "writes sweep.shard-K-of-N.csv; --merge joins all shard tables into sweep.csv,\n"
       "identical to the unsharded run. For a Slurm job array:\n"
       "  shipmotion sweep S.yaml --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT",
       {"--merge"},
       {"--jobs", "--shard", "--out"},
       1},
      {"demo",
       "shipmotion demo [--out DIR]",
       "Runs the default scenario (scenarios/quay_loading.yaml) with its comparison and\n"
       "prints the path of its report.",
       {},
       {"--out"},
       0},
  };
  return list;
}

std::string mainUsage() {
  std::string text = "usage: shipmotion COMMAND [ARGS]  (shipmotion COMMAND --help)\n\ncommands:\n";
  for (const auto& u : usages()) text += std::string("  ") + u.synopsis + "\n";
  text +=
      "  shipmotion --version\n\nexit codes: 0 ok, 1 failure, 2 bad input (nothing written), "
      "3 physical stop (sinking, capsize, NaN, collapsed step), 4 internal error (a bug), "
      "130 interrupted (SIGINT), 143 terminated (SIGTERM)\n";
  return text;
}

struct Arguments {
  std::vector<std::string> positionals;
  std::map<std::string, std::string> options;
  std::map<std::string, bool> flags;
  bool help = false;
};

// parses args after the subcommand; returns an error message or "".
std::string parseArguments(const Usage& usage, const std::vector<std::string>& args,
                           Arguments& parsed) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      parsed.help = true;
      continue;
    }
    if (a.size() > 1 && a[0] == '-') {
      std::string name = a, value;
      const bool has_equals = a.find('=') != std::string::npos;
      if (has_equals) {
        name = a.substr(0, a.find('='));
        value = a.substr(a.find('=') + 1);
      }
      const auto& o = usage.options;
      const auto& f = usage.flags;
      if (std::find(o.begin(), o.end(), name) != o.end()) {
        if (!has_equals) {
          if (i + 1 >= args.size()) return name + " needs a value";
          value = args[++i];
        }
        // an empty --out would write into the current folder; no option means "nothing"
        if (value.empty())
          return name + " is empty: give a value" +
                 (name == "--out" ? " (a folder; --out . for the current folder)" : "");
        parsed.options[name] = value;
      } else if (std::find(f.begin(), f.end(), name) != f.end() && !has_equals) {
        parsed.flags[name] = true;
      } else {
        std::vector<std::string> all = o;
        all.insert(all.end(), f.begin(), f.end());
        all.push_back("--help");
        const std::string guess = closestMatch(name, all);
        return "unknown option '" + name + "'" +
               (guess.empty() ? "" : "; did you mean '" + guess + "'?");
      }
      continue;
    }
    parsed.positionals.push_back(a);
  }
  if (parsed.help) return "";
  if (static_cast<int>(parsed.positionals.size()) != usage.positionals)
    return "expected " + std::to_string(usage.positionals) + " argument" +
           (usage.positionals == 1 ? "" : "s") + ", got " +
           std::to_string(parsed.positionals.size());
  return "";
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

int runCommand(const std::string& command, const Arguments& args, std::ostream& out,
               std::ostream& err) {
  const std::string path = command == "demo" ? getDemoScenarioPath() : args.positionals.at(0);
  if (command == "sweep") {
    const SweepSpec spec = readSweep(path);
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
    SweepOptions options;
    options.out_dir = dir;
    options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (args.options.count("--jobs")) {
      const std::string& text = args.options.at("--jobs");
      char* end = nullptr;
      const long jobs = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end || jobs < 1 || jobs > 1024)
        throw ScenarioError("--jobs " + text + ": expected a whole number from 1 to 1024");
      options.jobs = static_cast<int>(jobs);
    }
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

  if (command != "demo") {
    // a sweep file (base + parameters) is validated case by case, and only `sweep` runs it
    const InputNode root = InputNode::parseFile(path);
    if (root.isMap() && root.has("base") && root.has("parameters")) {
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
  const Scenario scenario = readScenario(path);
  if (command == "validate") {
    // build the model as run does, so that validate and run can never disagree
    for (const std::string& w : checkScenario(scenario))
      err << "shipmotion validate: warning: " << w << "\n";
    if (args.flags.count("--echo")) out << scenarioToJson(scenario).dump();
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
  if (args.empty()) {
    err << mainUsage();
    return kExitBadInput;
  }
  const std::string& command = args[0];
  if (command == "--version" || command == "version") {
    out << "shipmotion " << SHIPMOTION_VERSION << "\n";
    return kExitOk;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    out << mainUsage();
    return kExitOk;
  }
  const Usage* usage = nullptr;
  std::vector<std::string> names;
  for (const auto& u : usages()) {
    names.push_back(u.name);
    if (command == u.name) usage = &u;
  }
  if (!usage) {
    const std::string guess = closestMatch(command, names);
    err << "shipmotion: unknown command '" << command << "'"
        << (guess.empty() ? "" : "; did you mean '" + guess + "'?") << "\n\n"
        << mainUsage();
    return kExitBadInput;
  }
  Arguments parsed;
  const std::string problem =
      parseArguments(*usage, std::vector<std::string>(args.begin() + 1, args.end()), parsed);
  if (parsed.help) {
    out << "usage: " << usage->synopsis << "\n\n" << usage->text << "\n";
    return kExitOk;
  }
  if (!problem.empty()) {
    err << "shipmotion " << command << ": " << problem << "\nusage: " << usage->synopsis << "\n";
    return kExitBadInput;
  }
  try {
    const int code = runCommand(command, parsed, out, err);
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
