// ctest-labels: unit
// The elastic law of lines and fenders (forces/elastic_curve.h): a table is followed exactly
// (piecewise-linear interpolation between its points, the last slope beyond), its energy is
// the integral of the force, its inverse gives the extension for a tension, and bad tables
// and stiffnesses are refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "forces/elastic_curve.h"

namespace shipmotion {
namespace {

// a stiffening synthetic line: 0.5 m -> 100 kN, 1.0 m -> 300 kN, 1.5 m -> 700 kN
ElasticCurve syntheticLine() { return ElasticCurve::table({{0.5, 1e5}, {1.0, 3e5}, {1.5, 7e5}}); }

TEST(ElasticCurve, LinearIsHookesLaw) {
  const ElasticCurve k = ElasticCurve::linear(2.0e5);
  EXPECT_DOUBLE_EQ(k.calcForce(0.3), 6.0e4);
  EXPECT_EQ(k.calcForce(-0.3), 0.0);  // not stretched: nothing
  EXPECT_DOUBLE_EQ(k.calcEnergy(0.3), 0.5 * 2.0e5 * 0.09);
  EXPECT_DOUBLE_EQ(k.calcExtension(6.0e4), 0.3);
}

TEST(ElasticCurve, TableIsFollowedExactlyAtAndBetweenItsPoints) {
  const ElasticCurve c = syntheticLine();
  // at the points (hand values), and halfway between them (the means of the neighbours)
  EXPECT_DOUBLE_EQ(c.calcForce(0.5), 1e5);
  EXPECT_DOUBLE_EQ(c.calcForce(1.0), 3e5);
  EXPECT_DOUBLE_EQ(c.calcForce(1.5), 7e5);
  EXPECT_DOUBLE_EQ(c.calcForce(0.25), 0.5e5);  // from the implicit origin
  EXPECT_DOUBLE_EQ(c.calcForce(0.75), 2e5);
  EXPECT_DOUBLE_EQ(c.calcForce(1.25), 5e5);
  // past the last point: the last slope 8e5 N/m continues
  EXPECT_DOUBLE_EQ(c.calcForce(2.0), 7e5 + 0.5 * 8e5);
  EXPECT_EQ(c.calcForce(0.0), 0.0);
  EXPECT_EQ(c.calcForce(-1.0), 0.0);
  // a first row [0, 0] written out is the same law
  const ElasticCurve with_origin =
      ElasticCurve::table({{0.0, 0.0}, {0.5, 1e5}, {1.0, 3e5}, {1.5, 7e5}});
  EXPECT_DOUBLE_EQ(with_origin.calcForce(1.25), 5e5);
}

TEST(ElasticCurve, EnergyIsTheAreaUnderTheTable) {
  const ElasticCurve c = syntheticLine();
  // trapezoids: 0.5 * 0.5 * 1e5, then 0.5 * (1e5 + 3e5) / 2, then 0.5 * (3e5 + 7e5) / 2
  EXPECT_DOUBLE_EQ(c.calcEnergy(0.5), 2.5e4);
  EXPECT_DOUBLE_EQ(c.calcEnergy(1.0), 2.5e4 + 1e5);
  EXPECT_DOUBLE_EQ(c.calcEnergy(1.5), 2.5e4 + 1e5 + 2.5e5);
  EXPECT_DOUBLE_EQ(c.calcEnergy(2.0), 3.75e5 + 0.5 * (7e5 + 1.1e6) * 0.5);
  // F = dU/dx inside each segment (central differences are exact for a quadratic U up to
  // round-off of U ~ 4e5 J over h = 1e-4 m: ~1e-11 * 4e5 / 1e-4 ~ 0.05 N)
  const double h = 1e-4;
  for (const double x : {0.2, 0.7, 1.3, 1.8}) {
    const double dUdx = (c.calcEnergy(x + h) - c.calcEnergy(x - h)) / (2 * h);
    EXPECT_NEAR(dUdx, c.calcForce(x), 0.1) << x;
  }
}

TEST(ElasticCurve, ExtensionInvertsTheTable) {
  const ElasticCurve c = syntheticLine();
  for (const double x : {0.1, 0.5, 0.8, 1.0, 1.4, 2.5}) {
    EXPECT_NEAR(c.calcExtension(c.calcForce(x)), x, 1e-14) << x;
  }
  EXPECT_EQ(c.calcExtension(0.0), 0.0);
}

TEST(ElasticCurve, RefusesNonIncreasingTablesAndNonPositiveStiffness) {
  EXPECT_THROW(ElasticCurve::linear(0.0), std::invalid_argument);
  EXPECT_THROW(ElasticCurve::linear(-1.0), std::invalid_argument);
  EXPECT_THROW(ElasticCurve::table({}), std::invalid_argument);
  EXPECT_THROW(ElasticCurve::table({{0.5, 1e5}, {0.5, 2e5}}), std::invalid_argument);
  EXPECT_THROW(ElasticCurve::table({{0.5, 1e5}, {1.0, 1e5}}), std::invalid_argument);
  EXPECT_THROW(ElasticCurve::table({{0.5, 1e5}, {1.0, 0.5e5}}), std::invalid_argument);
  EXPECT_THROW(ElasticCurve::table({{0.0, 1e3}, {1.0, 1e5}}), std::invalid_argument);
  EXPECT_THROW(ElasticCurve::table({{-0.5, 1e5}}), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
