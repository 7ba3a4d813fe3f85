// ctest-labels: unit
#include "src/hydrodynamics/wamit_reader.h"

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/deliberate_skip.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const std::string kRm3Dir = SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/wamit-rm3";

// Values printed in rm3.out (WAMIT's text output, lines 18012-18190: "Wave period (sec)
// = 3.173328E+00", omega = 1.98 rad/s), non-dimensional with ULEN = 1 ("Length scale: 1.00000");
// the expected dimensional values follow the WAMIT manual's scaling with rho = 1000, g = 9.81: A =
// rho Abar, B = rho omega Bbar, X = rho g Xbar (L = 1 removes the powers of L; the powers are
// checked with ULEN = 2 below). Tolerance: half a unit of the 7th printed digit, relative.
constexpr double kPeriod = 3.173328;
constexpr double kRho = 1000.0;
constexpr double kG = 9.81;

std::size_t periodIndex(const BemData& data, double period) {
  for (std::size_t i = 0; i < data.omega.size(); ++i)
    if (std::abs(2.0 * kPi / data.omega[i] - period) < 1e-6 * period) return i;
  ADD_FAILURE() << "period " << period << " not found";
  return 0;
}

void expectPrinted(double actual, double printed, double scale) {
  EXPECT_NEAR(actual, printed * scale, 5e-7 * std::abs(printed * scale) + 1e-12);
}

TEST(WamitReader, Rm3FloatMatchesRm3OutAtOnePeriod) {
  if (!std::filesystem::exists(kRm3Dir)) {
    SHIPMOTION_SKIP() << kRm3Dir << " is absent";
  }
  WamitReadOptions options;
  options.water_density = kRho;
  options.gravity = kG;
  options.body.name = "float";
  const BemData data = readWamit(kRm3Dir + "/rm3.1", options);
  EXPECT_EQ(data.body_name, "float");
  EXPECT_EQ(data.omega.size(), 260u);
  EXPECT_EQ(data.reference_point, Vector3(0.0, 0.0, -0.72));  // XBODY of float.gdf (rm3.pot)
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_NE(data.warnings[0].find("body float picked of 2 bodies; its hydrodynamic coupling to "
                                  "the other bodies is dropped"),
            std::string::npos)
      << data.warnings[0];
  const std::size_t i = periodIndex(data, kPeriod);
  const double w = 2.0 * kPi / kPeriod;
  const Matrix6& A = data.added_mass[i];
  const Matrix6& B = data.radiation_damping[i];
  expectPrinted(A(0, 0), 8.419586E+01, kRho);
  expectPrinted(B(0, 0), 1.401068E+02, kRho * w);
  expectPrinted(A(0, 4), 2.782785E+02, kRho);
  expectPrinted(B(0, 4), 5.361882E+02, kRho * w);
  expectPrinted(A(2, 2), 1.024271E+03, kRho);
  expectPrinted(B(2, 2), 1.073698E+02, kRho * w);
  expectPrinted(A(4, 4), 1.752731E+04, kRho);
  expectPrinted(B(4, 4), 1.930191E+03, kRho * w);
  // excitation: rm3.out prints |X| and the phase in whole degrees, e^(+i omega t); ours is
  // e^(-i omega t), the conjugate: the phase changes sign
  const ComplexVector6& X = data.excitation[0][i];
  expectPrinted(std::abs(X(0)), 3.831445E+01, kRho * kG);
  EXPECT_NEAR(radToDeg(std::arg(X(0))), 158.0, 0.5);
  expectPrinted(std::abs(X(2)), 2.312119E+01, kRho * kG);
  EXPECT_NEAR(radToDeg(std::arg(X(2))), 167.0, 0.5);
  expectPrinted(std::abs(X(4)), 1.379276E+02, kRho * kG);
  EXPECT_NEAR(radToDeg(std::arg(X(4))), 158.0, 0.5);
  // restoring, rm3.out "C(3,3),C(3,4),C(3,5): 285.52" and "C(4,4) ... 7347.0" (5 digits)
  ASSERT_TRUE(data.hydrostatic_stiffness.has_value());
  EXPECT_NEAR((*data.hydrostatic_stiffness)(2, 2), 285.52 * kRho * kG, 0.005 * kRho * kG);
  EXPECT_NEAR((*data.hydrostatic_stiffness)(3, 3), 7347.0 * kRho * kG, 0.05 * kRho * kG);
  // zero and infinite frequency rows (PER = -1 and 0)
  ASSERT_TRUE(data.added_mass_infinite.has_value());
  ASSERT_TRUE(data.added_mass_zero.has_value());
  EXPECT_GT((*data.added_mass_infinite)(2, 2), 0.0);
}

TEST(WamitReader, Rm3SparByIndexIsModesSevenToTwelve) {
  if (!std::filesystem::exists(kRm3Dir)) {
    SHIPMOTION_SKIP() << kRm3Dir << " is absent";
  }
  WamitReadOptions options;
  options.water_density = kRho;
  options.gravity = kG;
  options.body.index = 2;
  const BemData data = readWamit(kRm3Dir + "/rm3", options);
  EXPECT_EQ(data.body_name, "spar");
  // rm3.out lines 9339-9520, "Wave period (sec) = 6.283188E+00"
  const std::size_t i = periodIndex(data, 6.283188);
  const double w = 2.0 * kPi / 6.283188;
  expectPrinted(data.added_mass[i](2, 2), 8.850835E+03, kRho);             // (9, 9)
  expectPrinted(data.radiation_damping[i](2, 2), 7.917316E+01, kRho * w);  // (9, 9)
  expectPrinted(std::abs(data.excitation[0][i](2)), 3.945180E+01, kRho * kG);
  EXPECT_NEAR(radToDeg(std::arg(data.excitation[0][i](2))), 144.0, 0.5);
  options.body.index = 3;
  EXPECT_THROW(readWamit(kRm3Dir + "/rm3", options), std::invalid_argument);
}

// A one-body WAMIT set made by the test: periods 10 s and 5 s, Abar_ij = i + j / 10,
// Bbar_ij = 2 Abar_ij, one heading, Xbar_i = i + 0.5 i (re, im); ULEN = 2 checks the
// manual's powers of L.
std::string writeWamitSet(const std::string& stem_name, const std::string& defect) {
  const std::string stem = (testing::testTempRoot() / stem_name).string();
  std::ofstream one(stem + ".1");
  one << " WAMIT Numeric Output -- Filename  test.1\n";
  const double periods[2] = {10.0, defect == "order" ? 20.0 : 5.0};
  for (int k = 0; k < 2; ++k) {
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) {
        if (defect == "truncated" && k == 1 && i == 6 && j > 3) continue;
        const double a = i + j / 10.0;
        one << "  " << periods[k] << " " << i << " " << j << " ";
        if (defect == "nan" && k == 1 && i == 2 && j == 3) {
          one << "NaN";
        } else {
          one << a;
        }
        if (defect == "malformed" && k == 0 && i == 4 && j == 4) {
          one << " 1.0x\n";
        } else {
          one << " " << 2.0 * a << "\n";
        }
      }
    }
  }
  std::ofstream three(stem + ".3");
  for (int k = 0; k < 2; ++k)
    for (int i = 1; i <= 6; ++i)
      three << periods[k] << " 0.0 " << i << " 0 0 " << i << " " << 0.5 * i << "\n";
  return stem;
}

std::string readError(const std::string& stem) {
  try {
    readWamit(stem, {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(WamitReader, DimensionalisesWithThePowersOfUlen) {
  const std::string stem = writeWamitSet("scaled", "");
  WamitReadOptions options;
  options.water_density = 1025.0;
  options.gravity = 9.8;
  options.ulen = 2.0;
  const BemData data = readWamit(stem + ".1", options);
  ASSERT_EQ(data.omega.size(), 2u);
  EXPECT_DOUBLE_EQ(data.omega[0], 2.0 * kPi / 10.0);
  EXPECT_DOUBLE_EQ(data.omega[1], 2.0 * kPi / 5.0);
  const double w = data.omega[1];
  EXPECT_DOUBLE_EQ(data.added_mass[1](0, 1), 1025.0 * 8.0 * (1.2));                // L^3
  EXPECT_DOUBLE_EQ(data.added_mass[1](1, 4), 1025.0 * 16.0 * (2.5));               // L^4
  EXPECT_DOUBLE_EQ(data.added_mass[1](3, 5), 1025.0 * 32.0 * (4.6));               // L^5
  EXPECT_DOUBLE_EQ(data.radiation_damping[1](4, 1), 1025.0 * 16.0 * w * 2 * 5.2);  // L^4 omega
  EXPECT_DOUBLE_EQ(data.excitation[0][0](2).real(), 1025.0 * 9.8 * 4.0 * 3.0);     // L^2
  EXPECT_DOUBLE_EQ(data.excitation[0][0](2).imag(), -1025.0 * 9.8 * 4.0 * 1.5);    // conjugated
  EXPECT_DOUBLE_EQ(data.excitation[0][0](4).real(), 1025.0 * 9.8 * 8.0 * 5.0);     // L^3
  EXPECT_TRUE(data.warnings.empty());
}

TEST(WamitReader, MalformedLineNamesFileAndLine) {
  const std::string stem = writeWamitSet("malformed", "malformed");
  const std::string message = readError(stem);
  EXPECT_EQ(message.rfind(stem + ".1:23: not a row of numbers (PER I J Abar [Bbar])", 0), 0u)
      << message;
}

TEST(WamitReader, TruncatedTableIsAnError) {
  const std::string stem = writeWamitSet("truncated", "truncated");
  const std::string message = readError(stem);
  EXPECT_EQ(message.rfind(stem + ".1: PER = 5", 0), 0u) << message;
  EXPECT_NE(message.find("has 33 rows, the first period 36 (truncated?)"), std::string::npos)
      << message;
}

TEST(WamitReader, NaNNamesFileAndLine) {
  const std::string stem = writeWamitSet("nan", "nan");
  const std::string message = readError(stem);
  EXPECT_EQ(message.rfind(stem + ".1:46: not a finite number in PER I J Abar [Bbar]", 0), 0u)
      << message;
}

TEST(WamitReader, PeriodsThatDoNotDecreaseAreAnError) {
  const std::string stem = writeWamitSet("order", "order");
  const std::string message = readError(stem);
  EXPECT_EQ(message.rfind(stem + ".1:38: frequencies not strictly increasing", 0), 0u) << message;
}

TEST(WamitReader, MissingFileNamesIt) {
  EXPECT_EQ(readError("/nonexistent/rm3"), "/nonexistent/rm3.1: cannot be opened");
}

}  // namespace
}  // namespace shipmotion
