// ctest-labels: regression
// vessel.hydrodynamics in the scenario model: a cargo event that changes the mean draft by
// more than 10 % of the draft at t = 0 gives a warning naming the event and the draft
// change; a smaller one gives none. The sphere of ../shared/reference/bem/capytaine-sphere
// (radius 5 m, floating with its centre on the waterline, draft 5 m): its draft with a
// cargo mass m_c on board solves rho pi h^2 (3 R - h) / 3 = M + m_c (a spherical cap).
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/deliberate_skip.h"

namespace shipmotion {
namespace {

const std::string kSphereDir = SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere";
constexpr double kR = 5.0, kRho = 1000.0, kMass = 2.618e5;

Scenario sphereWithCargo(double cargo_mass, const std::string& unload = "") {
  return readScenarioFromString(
      "name: sphere\nenvironment:\n  water_density: 1000.0\n"
      "vessel:\n  hull: {type: sphere, radius: 5.0}\n  mass: 2.618e5\n"
      "  centre_of_gravity: [0.0, 0.0, 3.0]\n  radii_of_gyration: [3.0, 3.0, 3.0]\n"
      "  hydrodynamics: {file: " +
          kSphereDir +
          "/sphere_hydrodynamics.nc, format: capytaine, origin: [0, 0, 5], "
          "rotation_centre: [0, 0, -2]}\n"
          "cargo:\n  - {name: block, mass: " +
          std::to_string(cargo_mass) +
          ", size: [1.0, 1.0, 1.0], centre_of_gravity: [0.0, 0.0, 3.0], load: {time: 10.0}" +
          unload + "}\nsimulation:\n  duration: 60.0\n",
      SHIPMOTION_SOURCE_DIR "/sphere.yaml");
}

// the cap's height h with rho pi h^2 (3 R - h) / 3 = mass, by bisection on [0, 2 R]
double capDraft(double mass) {
  double lo = 0.0, hi = 2.0 * kR;
  for (int i = 0; i < 100; ++i) {
    const double h = 0.5 * (lo + hi);
    (kRho * kPi * h * h * (3.0 * kR - h) / 3.0 < mass ? lo : hi) = h;
  }
  return 0.5 * (lo + hi);
}

std::vector<std::string> draftWarnings(const ScenarioModel& model) {
  std::vector<std::string> found;
  for (const std::string& w : model.warnings) {
    if (w.find("draft change") != std::string::npos) found.push_back(w);
  }
  return found;
}

// the number after `key` in text
double numberAfter(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key << " in " << text;
  return at == std::string::npos ? NAN : std::stod(text.substr(at + key.size()));
}

TEST(HydrodynamicsDraftChange, CargoBeyondTenPercentOfTheDraftWarnsNamingTheChange) {
  if (!std::filesystem::exists(kSphereDir)) SHIPMOTION_SKIP() << kSphereDir << " is absent";
  const double cargo = 47.0e3;  // 12 % deeper: h = 5.60 m
  const double expected_change = capDraft(kMass + cargo) - capDraft(kMass);
  ASSERT_GT(expected_change, 0.11 * kR);
  const ScenarioModel model = buildScenarioModel(sphereWithCargo(cargo, ", unload: {time: 30.0}"));
  const std::vector<std::string> warnings = draftWarnings(model);
  // on board at 10 s: warned; off at 30 s: back at the draft of t = 0, no warning
  ASSERT_EQ(warnings.size(), 1u);
  const std::string& w = warnings.front();
  EXPECT_NE(w.find("at t = 10 s (cargo 'block' on board)"), std::string::npos) << w;
  EXPECT_NE(w.find("sphere_hydrodynamics.nc"), std::string::npos) << w;
  EXPECT_NE(w.find("more than the 10 %"), std::string::npos) << w;
  // the mesh's volume is within 1 % below the sphere's (sphere_hull_test): the draft at
  // t = 0 within 5 cm of R, the change within 5 % of the cap's
  const double T0 = numberAfter(w, "%) from the ");
  EXPECT_NEAR(T0, kR, 0.05);
  const double change = numberAfter(w, "a draft change of ");
  EXPECT_NEAR(change, expected_change, 0.05 * expected_change);
  EXPECT_NEAR(numberAfter(w, "the mean draft is "), T0 + change, 1.5e-3);  // printed to 1 mm
  EXPECT_NEAR(numberAfter(w, "m ("), 100.0 * change / T0, 0.1);
}

// a lighter hull counts as well: on board from t = 0, off at 10 s, the draft falls by 10.7 %
TEST(HydrodynamicsDraftChange, CargoOffThatRaisesTheHullBeyondTenPercentWarns) {
  if (!std::filesystem::exists(kSphereDir)) SHIPMOTION_SKIP() << kSphereDir << " is absent";
  const double cargo = 47.0e3;
  Scenario scenario = sphereWithCargo(cargo);
  scenario.cargo.front().load.time = 0.0;
  scenario.cargo.front().unload = HandOverSpec{10.0, 0.0};
  const ScenarioModel model = buildScenarioModel(scenario);
  const std::vector<std::string> warnings = draftWarnings(model);
  ASSERT_EQ(warnings.size(), 1u);
  const std::string& w = warnings.front();
  EXPECT_NE(w.find("at t = 10 s (cargo 'block' off)"), std::string::npos) << w;
  const double expected_change = capDraft(kMass) - capDraft(kMass + cargo);
  EXPECT_NEAR(numberAfter(w, "a draft change of "), expected_change,
              0.05 * std::abs(expected_change));
}

TEST(HydrodynamicsDraftChange, CargoWithinTenPercentOfTheDraftGivesNoWarning) {
  if (!std::filesystem::exists(kSphereDir)) SHIPMOTION_SKIP() << kSphereDir << " is absent";
  const double cargo = 30.0e3;  // h = 5.38 m: 7.6 % deeper
  ASSERT_LT(capDraft(kMass + cargo) - capDraft(kMass), 0.09 * kR);
  const ScenarioModel model = buildScenarioModel(sphereWithCargo(cargo));
  EXPECT_TRUE(draftWarnings(model).empty()) << draftWarnings(model).front();
}

}  // namespace
}  // namespace shipmotion
