// ctest-labels: regression
// vessel.hydrodynamics through the command: bad input exits 2 with file:line:column, the
// key, the value and what is allowed, and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "src/core/output_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/deliberate_skip.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

using testing::cli;

const std::string kSphereFile =
    SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere/sphere_hydrodynamics.nc";

std::string sphere(const std::string& file, const std::string& extra_vessel = "",
                   const std::string& hydro_extra = "", const std::string& water = "1000.0") {
  return "name: sphere\nenvironment:\n  water_density: " + water +
         "\nvessel:\n  hull: {type: sphere, radius: 5.0}\n  mass: 2.618e5\n"
         "  centre_of_gravity: [0.0, 0.0, 3.0]\n  radii_of_gyration: [3.0, 3.0, 3.0]\n" +
         extra_vessel + "  hydrodynamics: {file: " + file +
         ", format: capytaine, origin: [0, 0, 5], rotation_centre: [0, 0, -2]" + hydro_extra +
         "}\nsimulation:\n  duration: 1.0\n";
}

struct Outcome {
  int code;
  std::string err;
  bool wrote;
};

Outcome runScenario(const std::string& name, const std::string& text) {
  const std::string file = (testing::testTempRoot() / (name + ".yaml")).string();
  writeFileAtomic(file, text);
  const std::string dir = testing::freshTestDir(name).string();
  const auto r = cli({"run", file, "--out", dir, "--no-report"});
  const bool wrote = std::filesystem::exists(dir + "/timeseries.csv") ||
                     std::filesystem::exists(dir + "/summary.json");
  return {r.code, r.err, wrote};
}

TEST(HydrodynamicsInput, MissingBemFileNamesTheKeyAndThePath) {
  const Outcome o = runScenario("bem_missing", sphere("no_such_dir/sphere.nc"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("vessel.hydrodynamics.file = no_such_dir/sphere.nc"), std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("no such file"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("bem_missing.yaml:"), std::string::npos) << o.err;
  EXPECT_FALSE(o.wrote);
}

TEST(HydrodynamicsInput, AFileThatIsNotNetcdfNamesTheFile) {
  const std::string bad = (testing::testTempRoot() / "not_netcdf.nc").string();
  writeFileAtomic(bad, "this is not a netCDF file\n");
  const Outcome o = runScenario("bem_not_netcdf", sphere(bad));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("vessel.hydrodynamics.file"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("not_netcdf.nc"), std::string::npos) << o.err;
  EXPECT_FALSE(o.wrote);
}

TEST(HydrodynamicsInput, ConstantAddedMassBesideBemDataIsAnError) {
  const Outcome o =
      runScenario("bem_added_mass", sphere(kSphereFile, "  added_mass: {heave: 1.0e5}\n"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("vessel.added_mass"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("not allowed with vessel.hydrodynamics"), std::string::npos) << o.err;
  EXPECT_FALSE(o.wrote);
}

TEST(HydrodynamicsInput, UnknownRadiationMethodListsTheAllowedOnes) {
  const Outcome o = runScenario("bem_radiation", sphere(kSphereFile, "", ", radiation: prony"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("vessel.hydrodynamics.radiation = prony"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("state_space"), std::string::npos) << o.err;
  EXPECT_FALSE(o.wrote);
}

TEST(HydrodynamicsInput, UnknownHydrostaticsWordListsTheAllowedOnes) {
  const Outcome o =
      runScenario("bem_hydrostatics", sphere(kSphereFile, "", ", hydrostatics: quadratic"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("bem_hydrostatics.yaml:9:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("vessel.hydrodynamics.hydrostatics = quadratic"), std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("nonlinear"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("linear"), std::string::npos) << o.err;
  EXPECT_FALSE(o.wrote);
}

// the exact Froude-Krylov integral takes the incident wave's hydrostatic pressure on the
// instantaneous hull, which linear restoring would count a second time, linearly
TEST(HydrodynamicsInput, LinearHydrostaticsWithNonlinearFroudeKrylovIsAnError) {
  const Outcome o = runScenario(
      "bem_linear_fk",
      sphere(kSphereFile, "", ", excitation: nonlinear_froude_krylov, hydrostatics: linear"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("bem_linear_fk.yaml:9:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("vessel.hydrodynamics.hydrostatics = linear"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("excitation: linear"), std::string::npos) << o.err;
  EXPECT_FALSE(o.wrote);
}

TEST(HydrodynamicsInput, WaterOfAnotherDensityThanTheDataIsAnError) {
  if (!std::filesystem::exists(kSphereFile)) SHIPMOTION_SKIP() << kSphereFile << " is absent";
  const Outcome o = runScenario("bem_rho", sphere(kSphereFile, "", "", "1025.0"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("rho = 1000"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("environment.water_density = 1025"), std::string::npos) << o.err;
  EXPECT_FALSE(o.wrote);
}

}  // namespace
}  // namespace shipmotion
