// The paper's Figs. 1-4 with models A, B and C side by side
// (src/paper/paper_figures.h): one CSV per figure and report.html in
// out/paper-figures/ (or --out DIR).
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "src/paper/paper_figures.h"

namespace {

constexpr int kBadArguments = 2;

void printUsage(std::ostream& out) {
  out << "usage: paper_figures [--out DIR] [--fig4-duration SECONDS]\n"
         "\n"
         "Reproduces the paper's Figs. 1-4 (roll vs heeling moment, vs "
         "displacement, vs\n"
         "moment of inertia; time histories of roll, heave, pitch and yaw) "
         "with model A (the\n"
         "paper's eq. 3), model B (linearised restoring) and model C (the "
         "Simbody simulation of\n"
         "the 250 x 32 x 12.5 m box barge), from the paper's values and the "
         "assumptions stated\n"
         "in the report.\n"
         "\n"
         "  --out DIR                output directory (default "
         "out/paper-figures)\n"
         "  --fig4-duration SECONDS  length of Fig. 4's time histories "
         "(default 120, > 0)\n"
         "  --help                   this text\n"
         "\n"
         "Writes fig1_roll_vs_heeling_moment.csv, "
         "fig2_roll_vs_displacement.csv,\n"
         "fig3_roll_vs_inertia.csv, fig4_time_histories.csv and report.html; "
         "prints the\n"
         "report's path. Exit codes: 0 success, 1 failure, 2 bad arguments.\n";
}

int badArguments(const std::string& message) {
  std::cerr << "paper_figures: " << message << "\n(try paper_figures --help)\n";
  return kBadArguments;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/paper-figures";
  shipmotion::PaperSimulationAssumptions simulation;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printUsage(std::cout);
      return 0;
    }
    if (arg == "--out" || arg == "--fig4-duration") {
      if (i + 1 >= argc) return badArguments(arg + " needs a value");
      const std::string value = argv[++i];
      if (arg == "--out") {
        if (value.empty()) return badArguments("--out needs a non-empty directory");
        out_dir = value;
      } else {
        char* end = nullptr;
        const double seconds = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !(seconds > 0.0) || seconds > 1e5) {
          return badArguments("--fig4-duration '" + value +
                              "' is invalid; allowed: a number of seconds in (0, 1e5]");
        }
        simulation.fig4_duration = seconds;
      }
      continue;
    }
    return badArguments("unknown argument '" + arg +
                        "'; allowed: --out DIR, --fig4-duration "
                        "SECONDS, --help");
  }
  try {
    const shipmotion::PaperStudyAssumptions assumptions;
    const shipmotion::PaperFiguresResult result =
        shipmotion::computePaperFigures(assumptions, simulation);
    shipmotion::ReportStatus status;
    const std::string report =
        shipmotion::writePaperFigures(out_dir, assumptions, simulation, result, &status);
    for (const std::string& warning : status.warnings) {
      std::cerr << "paper_figures: warning: " << warning << "\n";
    }
    std::cout << report << "\n";
  } catch (const std::exception& error) {
    std::cerr << "paper_figures: error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
