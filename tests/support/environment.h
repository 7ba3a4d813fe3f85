// Water density and gravity other than the usual 1025 kg/m^3 and 9.81 m/s^2, for the
// closed-form tests that must not pass by a constant written into the code.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>

namespace shipmotion::testing {

struct Environment {
  const char* name;
  double rho;  // kg/m^3
  double g;    // m/s^2
};

// the moon's gravity in fresh water, and standard gravity in a heavy brine
inline auto otherEnvironments() {
  return ::testing::Values(Environment{"MoonGravityFreshWater", 1000.0, 1.62},
                           Environment{"StandardGravityBrine", 1200.0, 9.80665});
}

// the instance's name in the test's name
inline std::string environmentName(const ::testing::TestParamInfo<Environment>& instance) {
  return instance.param.name;
}

// how ctest lists the parameter
inline void PrintTo(const Environment& e, std::ostream* out) {
  *out << "rho = " << e.rho << " kg/m^3, g = " << e.g << " m/s^2";
}

}  // namespace shipmotion::testing
