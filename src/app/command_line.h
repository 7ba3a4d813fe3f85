// The `shipmotion` command line parsed with CLI11: the subcommands, their options and
// --help texts, and CLI11's errors mapped to the command's own messages (exit code 2).
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace shipmotion {

// one parsed command: the subcommand, its positional arguments, the options with a value
// ("--out" -> "results") and the flags given ("--no-report")
struct CommandLine {
  std::string command;
  std::vector<std::string> positionals;
  std::map<std::string, std::string> options;
  std::set<std::string> flags;
};

// the outcome of parsing: a command to run, or the exit code once --help, --version or a
// usage error has been answered on out (help, version) or err (usage errors, exit 2)
struct ParsedCommandLine {
  std::optional<CommandLine> line;
  int exit_code = 0;
};

// args without the program name
ParsedCommandLine parseCommandLine(const std::vector<std::string>& args, std::ostream& out,
                                   std::ostream& err);

// the main usage text (commands, exit codes), as printed by `shipmotion --help`
std::string getMainUsage();

}  // namespace shipmotion
