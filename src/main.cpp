// The shipmotion command.
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "--version") {
    std::printf("shipmotion %s\n", SHIPMOTION_VERSION);
    return 0;
  }
  std::fprintf(stderr, "usage: shipmotion --version\n");
  return 2;
}
