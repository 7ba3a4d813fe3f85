// The consumer of an installed shipmotion: simulates an installed scenario file for a few
// seconds (its in-memory copy with a shorter duration) and checks the box barge's
// hydrostatics against their closed form. Prints "consumer ok" and exits 0 on success.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <shipmotion/shipmotion.h>

namespace api = shipmotion::api;

int main(int argc, char** argv) {
  const std::string expected_version = argc > 1 ? argv[1] : "";
  if (api::version() != expected_version) {
    std::cerr << "version " << api::version() << ", expected " << expected_version << "\n";
    return 1;
  }
  // the installed roll-decay scenario, shortened to 2 s
  std::ifstream file(SHIPMOTION_DATA_DIR "/scenarios/roll_decay.yaml");
  std::stringstream text;
  text << file.rdbuf();
  std::string yaml = text.str();
  const size_t at = yaml.find("duration: 120.0");
  if (at == std::string::npos) {
    std::cerr << "no installed scenarios/roll_decay.yaml with duration 120 s\n";
    return 1;
  }
  yaml.replace(at, 15, "duration: 2.0");
  const api::RunResult run = api::simulate(api::Scenario::fromYaml(yaml, "roll_decay.yaml"));
  if (run.exit_code != 0 || run.rows.size() != 41 || run.columns.at(4) != "roll_deg") {
    std::cerr << "run: exit " << run.exit_code << ", " << run.rows.size() << " rows\n";
    return 1;
  }
  // roll decay from 5 deg: the first row is the released heel
  if (std::abs(run.rows.front().at(4) - 5.0) > 1e-9) {
    std::cerr << "initial roll " << run.rows.front().at(4) << " deg, expected 5\n";
    return 1;
  }
  // the box 100 x 20 m of 1.025e7 kg floats at T = 5 m: V = 1e4 m^3
  const std::string json = api::computeHydrostaticsJson(api::Scenario::fromYaml(yaml));
  const size_t key = json.find("\"displacement_m3\": ");
  if (key == std::string::npos || std::abs(std::stod(json.substr(key + 19)) - 1e4) > 1e-2) {
    std::cerr << "hydrostatics: " << json.substr(0, 300) << "\n";
    return 1;
  }
  try {
    api::Scenario::fromYaml("name: x\nvessel: 3\n");
    return 1;
  } catch (const api::InputError& error) {
    std::cout << "bad input refused: " << error.what() << "\n";
  }
  std::cout << "consumer ok\n";
  return 0;
}
