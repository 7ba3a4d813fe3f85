#include "src/app/command_line.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <memory>

#include "src/app/commands.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

namespace {

struct OptionText {
  const char* name;
  const char* help;
};

struct Usage {
  const char* name;
  const char* synopsis;
  const char* text;
  std::vector<OptionText> flags;    // options without a value
  std::vector<OptionText> options;  // options with a value
  int positionals;                  // required positional arguments
  const char* positional;           // its name in the help, e.g. SCENARIO
};

const char* const kOutHelp = "the results folder (default out/<name>/)";

const std::vector<Usage>& usages() {
  static const std::vector<Usage> list = {
      {"run",
       "shipmotion run SCENARIO [--out DIR] [--no-report]",
       "Simulates the scenario and writes timeseries.csv, summary.json and report.html to\n"
       "DIR (default out/<scenario name>/).",
       {{"--no-report", "write no report.html"}},
       {{"--out", kOutHelp}},
       1,
       "SCENARIO"},
      {"compare",
       "shipmotion compare SCENARIO [--out DIR] [--no-report]",
       "Simulates the scenario and runs its analytical models (compare: [paper, linear]);\n"
       "adds comparison.csv and error metrics to the results.",
       {{"--no-report", "write no report.html"}},
       {{"--out", kOutHelp}},
       1,
       "SCENARIO"},
      {"hydrostatics",
       "shipmotion hydrostatics SCENARIO [--out DIR]",
       "Writes hydrostatics.json and gz_curve.csv of the loading condition at t = 0 and\n"
       "after all cargo is on board.",
       {},
       {{"--out", kOutHelp}},
       1,
       "SCENARIO"},
      {"validate",
       "shipmotion validate SCENARIO [--echo]",
       "Checks the scenario file and builds the model as run does (so that what run\n"
       "refuses, validate refuses); writes nothing. --echo prints the scenario with its\n"
       "defaults filled in, as JSON.",
       {{"--echo", "print the scenario with its defaults filled in, as JSON"}},
       {},
       1,
       "SCENARIO"},
      {"sweep",
       "shipmotion sweep SWEEP.yaml [--jobs N] [--shard K/N] [--out DIR]\n"
       "       shipmotion sweep --merge SWEEP.yaml [--out DIR]",
       "Runs the cases of a parametric study (cartesian product of the parameter lists)\n"
       "in N parallel jobs (default: all cores) and writes DIR/sweep.csv (default\n"
       "DIR out/<sweep name>/). --shard K/N runs only cases K, K+N, ... (K = 0..N-1) and\n"
       "writes sweep.shard-K-of-N.csv; --merge joins all shard tables into sweep.csv,\n"
       "identical to the unsharded run. For a Slurm job array:\n"
       "  shipmotion sweep S.yaml --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT",
       {{"--merge", "join the shard tables in DIR into sweep.csv"}},
       {{"--jobs", "parallel jobs, 1 to 1024 (default: all cores)"},
        {"--shard", "K/N: run only cases K, K+N, ... (0 <= K < N)"},
        {"--out", "the results folder (default out/<sweep name>/)"}},
       1,
       "SWEEP.yaml"},
      {"demo",
       "shipmotion demo [--out DIR]",
       "Runs the default scenario (scenarios/quay_loading.yaml) with its comparison and\n"
       "prints the path of its report.",
       {},
       {{"--out", "the results folder (default out/quay-loading/)"}},
       0,
       ""},
  };
  return list;
}

const Usage* findUsage(const std::string& name) {
  for (const Usage& u : usages())
    if (name == u.name) return &u;
  return nullptr;
}

// a subcommand's --help: our synopsis and text, then CLI11's list of the options
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_description(const CLI::App*) const override { return ""; }
  std::string make_usage(const CLI::App* app, std::string) const override {
    const Usage* usage = findUsage(app->get_name());
    if (!usage) return getMainUsage();
    return std::string("usage: ") + usage->synopsis + "\n\n" + usage->text + "\n";
  }
};

// CLI11's view of one subcommand: its options, read back after parsing
struct Subcommand {
  const Usage* usage = nullptr;
  CLI::App* app = nullptr;
  CLI::Option* positional = nullptr;
  std::vector<CLI::Option*> flags, options;
};

Subcommand addSubcommand(CLI::App& parent, const Usage& usage) {
  Subcommand sub;
  sub.usage = &usage;
  sub.app = parent.add_subcommand(usage.name, usage.text);
  // unknown options and surplus arguments are collected and answered in our words
  sub.app->allow_extras();
  if (usage.positionals > 0)
    // one value per occurrence; a second file is left among the extras and counted there
    sub.positional = sub.app->add_option(usage.positional, "the file to read");
  for (const OptionText& f : usage.flags) sub.flags.push_back(sub.app->add_flag(f.name, f.help));
  for (const OptionText& o : usage.options) {
    CLI::Option* option = sub.app->add_option(o.name, o.help);
    // given twice, the last one counts (as a shell script that appends an --out expects)
    option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    option->type_name(o.name == std::string("--out") ? "DIR" : "VALUE");
    sub.options.push_back(option);
  }
  return sub;
}

std::vector<std::string> namesOf(const Subcommand& sub) {
  std::vector<std::string> names;
  for (const OptionText& o : sub.usage->options) names.push_back(o.name);
  for (const OptionText& f : sub.usage->flags) names.push_back(f.name);
  names.push_back("--help");
  return names;
}

std::string unknownOption(const std::string& arg, const Subcommand& sub) {
  const std::string name = arg.substr(0, arg.find('='));
  const std::string guess = closestMatch(name, namesOf(sub));
  return "unknown option '" + name + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?");
}

std::string emptyValue(const std::string& name) {
  // an empty --out would write into the current folder; no option means "nothing"
  return name + " is empty: give a value" +
         (name == "--out" ? " (a folder; --out . for the current folder)" : "");
}

// `--out=` (CLI11 would take the next argument as the value) and `--no-report=x` (CLI11
// would take x as the flag's value): refused before CLI11 sees them
std::string findBadAssignment(const std::vector<std::string>& args, const Usage& usage) {
  for (const std::string& a : args) {
    const std::string name = a.substr(0, a.find('='));
    if (name.size() == a.size()) continue;
    for (const OptionText& o : usage.options)
      if (a == std::string(o.name) + "=") return emptyValue(o.name);
    for (const OptionText& f : usage.flags)
      if (name == f.name) return name + " takes no value (got '" + a + "')";
  }
  return "";
}

// CLI11's parse errors in the command's words
std::string describeParseError(const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && what.find(" missing") != std::string::npos)
    return what.substr(0, what.find(':')) + " needs a value";
  return what;
}

// checks what CLI11 parsed; fills line or returns the problem
std::string readSubcommand(const Subcommand& sub, CommandLine& line) {
  line.command = sub.usage->name;
  if (sub.positional) line.positionals = sub.positional->results();
  for (const std::string& extra : sub.app->remaining()) {
    if (extra.size() > 1 && extra[0] == '-') return unknownOption(extra, sub);
    line.positionals.push_back(extra);
  }
  for (CLI::Option* o : sub.options) {
    if (!o->count()) continue;
    const std::string value = o->results().back();
    if (value.empty()) return emptyValue(o->get_name());
    line.options[o->get_name()] = value;
  }
  for (CLI::Option* f : sub.flags)
    if (f->count()) line.flags.insert(f->get_name());
  const int got = static_cast<int>(line.positionals.size());
  const int expected = sub.usage->positionals;
  if (got != expected)
    return "expected " + std::to_string(expected) + " argument" + (expected == 1 ? "" : "s") +
           ", got " + std::to_string(got);
  return "";
}

// --version, help, or an unknown command
ParsedCommandLine answerWithoutCommand(const CLI::App& app, const std::string& first,
                                       const std::string& problem, std::ostream& out,
                                       std::ostream& err) {
  if (problem.empty() && (first == "--version" || first == "version") &&
      (app.get_option("--version")->count() || app.got_subcommand("version"))) {
    out << "shipmotion " << SHIPMOTION_VERSION << "\n";
    return {std::nullopt, kExitOk};
  }
  if (problem.empty() && first == "help" && app.got_subcommand("help")) {
    out << getMainUsage();
    return {std::nullopt, kExitOk};
  }
  std::vector<std::string> names;
  for (const Usage& u : usages()) names.push_back(u.name);
  const std::string guess = closestMatch(first, names);
  err << "shipmotion: unknown command '" << first << "'"
      << (guess.empty() ? "" : "; did you mean '" + guess + "'?") << "\n\n"
      << getMainUsage();
  return {std::nullopt, kExitBadInput};
}

}  // namespace

std::string getMainUsage() {
  std::string text = "usage: shipmotion COMMAND [ARGS]  (shipmotion COMMAND --help)\n\ncommands:\n";
  for (const auto& u : usages()) text += std::string("  ") + u.synopsis + "\n";
  text +=
      "  shipmotion --version\n\nexit codes: 0 ok, 1 failure, 2 bad input (nothing written), "
      "3 physical stop (sinking, capsize, NaN, collapsed step), 4 internal error (a bug), "
      "130 interrupted (SIGINT), 143 terminated (SIGTERM)\n";
  return text;
}

ParsedCommandLine parseCommandLine(const std::vector<std::string>& args, std::ostream& out,
                                   std::ostream& err) {
  if (args.empty()) {
    err << getMainUsage();
    return {std::nullopt, kExitBadInput};
  }
  CLI::App app("", "shipmotion");
  app.formatter(std::make_shared<HelpFormatter>());
  app.allow_extras();
  // one command at most: a scenario file called `run` is then a file, not a second command
  app.require_subcommand(0, 1);
  app.add_flag("--version", "print the version");
  // the words `version` and `help` as in the usage of older releases; hidden from --help
  app.add_subcommand("version", "print the version")->group("")->allow_extras();
  app.add_subcommand("help", "print this help")->group("")->allow_extras();
  std::vector<Subcommand> subs;
  for (const Usage& u : usages()) subs.push_back(addSubcommand(app, u));
  // the command is the first argument, as the usage says
  const Subcommand* chosen = nullptr;
  for (const Subcommand& s : subs)
    if (args[0] == s.usage->name) chosen = &s;
  std::string problem = chosen ? findBadAssignment(args, *chosen->usage) : "";
  try {
    if (problem.empty()) {
      std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11's order
      app.parse(reversed);
    }
  } catch (const CLI::CallForHelp&) {
    out << (chosen ? app.help() : getMainUsage());
    return {std::nullopt, kExitOk};
  } catch (const CLI::ParseError& e) {
    problem = describeParseError(e);
  }
  if (!chosen) return answerWithoutCommand(app, args[0], problem, out, err);
  CommandLine line;
  if (problem.empty()) problem = readSubcommand(*chosen, line);
  if (!problem.empty()) {
    err << "shipmotion " << chosen->usage->name << ": " << problem
        << "\nusage: " << chosen->usage->synopsis << "\n";
    return {std::nullopt, kExitBadInput};
  }
  return {line, kExitOk};
}

}  // namespace shipmotion
