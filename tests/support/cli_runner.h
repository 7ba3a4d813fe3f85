// Runs the command in-process, as `shipmotion ARGS...` would, and keeps its exit code,
// standard output and standard error.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "src/app/cli.h"

namespace shipmotion::testing {

struct CliResult {
  int code;
  std::string out, err;
};

inline CliResult cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = runCli(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace shipmotion::testing
