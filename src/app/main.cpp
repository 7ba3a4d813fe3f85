// The shipmotion command.
#include <iostream>
#include <string>
#include <vector>

#include "src/app/cli.h"

int main(int argc, char** argv) {
  shipmotion::installInterruptHandler();
  const std::vector<std::string> args(argv + 1, argv + argc);
  return shipmotion::runCli(args, std::cout, std::cerr);
}
