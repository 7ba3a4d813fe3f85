// The `shipmotion` command line: subcommands run, compare, hydrostatics, validate, sweep,
// demo; each with --help; --version. Exit codes as in src/app/commands.h (0 ok, 2 bad input
// with nothing written, 3 physical stop, 130 interrupted, 143 terminated, 1 other
// failure).
#pragma once

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

namespace shipmotion {

// args without the program name; messages go to out (results) and err (errors, warnings).
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// set by SIGINT or SIGTERM once installInterruptHandler() ran; runs stop and mark files
// incomplete, and the command exits 130 (SIGINT) or 143 (SIGTERM). A second signal ends
// the process at once.
std::atomic<bool>& getInterruptFlag();
void installInterruptHandler();

// the default demo scenario, from the source tree (SHIPMOTION_SOURCE_DIR).
std::string getDemoScenarioPath();

}  // namespace shipmotion
