// A box barge released at 5 deg heel, simulated through the public API: prints the
// roll column every 10 s and the largest heel of the run.
#include <cmath>
#include <iostream>

#include <shipmotion/shipmotion.h>

int main() {
  const auto scenario = shipmotion::api::Scenario::fromYaml(R"(
name: barge
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  damping: {roll_damping_ratio: 0.05}
simulation: {duration: 60.0, output_interval: 10.0, initial_offset: {roll_deg: 5.0}}
)");
  const auto result = shipmotion::api::simulate(scenario, [](const std::vector<double>& row) {
    std::cout << "t = " << row[0] << " s, roll = " << row[4] << " deg\n";  // time_s, roll_deg
    return true;  // false would stop the run
  });
  std::cout << "max heel " << result.summary[1] << " " << result.summary_columns[1] << "\n";
  return result.exit_code;
}
