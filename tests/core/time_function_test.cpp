// ctest-labels: analytic
#include "src/core/time_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "src/core/conventions.h"
#include "tests/support/expect_invalid.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

constexpr double kRel = 1e-12;

void expectRel(double actual, double expected, double rel = kRel) {
  EXPECT_NEAR(actual, expected, rel * std::max(1.0, std::abs(expected))) << "expected " << expected;
}

// independent quadrature: 5-point Gauss-Legendre on 400 panels per piece between the
// function's breakpoints (exact for polynomials of degree <= 9 on each panel).
double gauss(const std::function<double(double)>& g, double a, double b,
             const std::vector<double>& breaks) {
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                              0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                              0.2369268850561891, 0.2369268850561891};
  const double sign = b >= a ? 1.0 : -1.0;
  const double lo = std::min(a, b), hi = std::max(a, b);
  std::vector<double> cuts{lo};
  for (double t : breaks)
    if (t > lo && t < hi) cuts.push_back(t);
  cuts.push_back(hi);
  double sum = 0.0;
  for (size_t p = 0; p + 1 < cuts.size(); ++p) {
    const int panels = 400;
    const double h = (cuts[p + 1] - cuts[p]) / panels;
    for (int k = 0; k < panels; ++k) {
      const double mid = cuts[p] + (k + 0.5) * h;
      for (int i = 0; i < 5; ++i) sum += 0.5 * h * w[i] * g(mid + 0.5 * h * x[i]);
    }
  }
  return sign * sum;
}

// checks integral and secondIntegral of f against the quadrature of value().
void expectIntegralsMatchQuadrature(const TimeFunction& f, double t) {
  const std::vector<double> breaks = f.breakpoints();
  const double F = gauss([&](double s) { return f.value(s); }, 0.0, t, breaks);
  const double S = gauss([&](double s) { return (t - s) * f.value(s); }, 0.0, t, breaks);
  const double scale_F = gauss([&](double s) { return std::abs(f.value(s)); }, 0.0, t, breaks);
  const double scale_S =
      gauss([&](double s) { return std::abs((t - s) * f.value(s)); }, 0.0, t, breaks);
  EXPECT_NEAR(f.integral(t), F, 1e-12 * std::max(1e-300, std::abs(scale_F))) << "t = " << t;
  EXPECT_NEAR(f.secondIntegral(t), S, 1e-12 * std::max(1e-300, std::abs(scale_S))) << "t = " << t;
}

TEST(TimeFunction, ConstantClosedForm) {
  const auto f = makeConstant(3.5);
  for (double t : {0.0, 0.7, 12.0, -2.0}) {
    expectRel(f->value(t), 3.5);
    expectRel(f->integral(t), 3.5 * t);
    expectRel(f->secondIntegral(t), 3.5 * t * t / 2.0);
  }
  EXPECT_TRUE(f->breakpoints().empty());
}

TEST(TimeFunction, StepClosedForm) {
  // f = 1 before 2 s, 5 after: F = t for t < 2, 2 + 5 (t - 2) after; S = int F.
  const auto f = makeStep(2.0, 5.0, 1.0);
  EXPECT_EQ(f->value(1.999), 1.0);
  EXPECT_EQ(f->value(2.0), 5.0);
  for (double t : {0.5, 2.0, 3.25, 10.0}) {
    const double F = t < 2.0 ? t : 2.0 + 5.0 * (t - 2.0);
    const double S = t < 2.0 ? t * t / 2.0 : 2.0 + 2.0 * (t - 2.0) + 2.5 * (t - 2.0) * (t - 2.0);
    expectRel(f->integral(t), F);
    expectRel(f->secondIntegral(t), S);
    expectIntegralsMatchQuadrature(*f, t);
  }
  EXPECT_EQ(f->breakpoints(), std::vector<double>{2.0});
}

TEST(TimeFunction, StepAtNegativeTime) {
  // the step at -1 s has already happened by t = 0: f = 4 for t >= 0.
  const auto f = makeStep(-1.0, 4.0, 0.0);
  expectRel(f->integral(3.0), 12.0);
  expectRel(f->secondIntegral(3.0), 18.0);
  // backwards: int_0^-2 f = -(4 * 1) - (0 * 1) = -4
  expectRel(f->integral(-2.0), -4.0);
}

TEST(TimeFunction, RampClosedForm) {
  // from 2 to 8 over [1, 4]: slope 2.
  const double t0 = 1.0, d = 3.0, a = 2.0, b = 8.0, k = (b - a) / d;
  const auto f = makeRamp(t0, d, a, b);
  for (double t : {0.5, 1.0, 2.2, 4.0, 7.5}) {
    double v, F, S;
    if (t < t0) {
      v = a;
      F = a * t;
      S = a * t * t / 2.0;
    } else if (t < t0 + d) {
      const double s = t - t0;
      v = a + k * s;
      F = a * t + k * s * s / 2.0;
      S = a * t * t / 2.0 + k * s * s * s / 6.0;
    } else {
      const double s = t - t0, e = t - t0 - d;
      v = b;
      F = a * t + k * (s * s - e * e) / 2.0;
      S = a * t * t / 2.0 + k * (s * s * s - e * e * e) / 6.0;
    }
    expectRel(f->value(t), v);
    expectRel(f->integral(t), F);
    expectRel(f->secondIntegral(t), S);
    expectIntegralsMatchQuadrature(*f, t);
  }
  EXPECT_EQ(f->breakpoints(), (std::vector<double>{1.0, 4.0}));
}

TEST(TimeFunction, IsConstantOnAnIntervalWhereItTakesOneValue) {
  // integrator "auto" reads this (HullLoad::variesWithTime)
  EXPECT_TRUE(makeConstant(3.0)->isConstantOn(0.0, 1e6));
  const TimeFunctionPtr step = makeStep(10.0, 2.0);  // 0 before 10 s, 2 from 10 s on
  EXPECT_TRUE(step->isConstantOn(0.0, 9.9));
  EXPECT_FALSE(step->isConstantOn(0.0, 10.0));  // takes 2 at t = 10
  EXPECT_TRUE(step->isConstantOn(10.0, 1e6));
  const TimeFunctionPtr ramp = makeRamp(5.0, 10.0, 1.0, 3.0);
  EXPECT_TRUE(ramp->isConstantOn(0.0, 5.0));  // 1 at 5 s still
  EXPECT_FALSE(ramp->isConstantOn(0.0, 5.1));
  EXPECT_FALSE(ramp->isConstantOn(14.0, 20.0));
  EXPECT_TRUE(ramp->isConstantOn(15.0, 1e6));
  // a table that comes back to its value is not constant in between
  const TimeFunctionPtr table = makeTable({{0.0, 1.0}, {10.0, 1.0}, {20.0, 4.0}, {30.0, 4.0}});
  EXPECT_TRUE(table->isConstantOn(0.0, 10.0));
  EXPECT_FALSE(table->isConstantOn(5.0, 25.0));
  EXPECT_TRUE(table->isConstantOn(20.0, 1e6));
  EXPECT_FALSE(makeSine(1.0, 10.0, 0.0, 0.0)->isConstantOn(0.0, 1.0));
  EXPECT_TRUE(makeSum({makeConstant(1.0), step})->isConstantOn(10.0, 1e6));
  EXPECT_FALSE(makeSum({makeConstant(1.0), step})->isConstantOn(0.0, 1e6));
  EXPECT_TRUE(makeScaled(-2.0, step)->isConstantOn(10.0, 1e6));
  EXPECT_FALSE(makeScaled(-2.0, ramp)->isConstantOn(0.0, 1e6));
}

TEST(TimeFunction, RampOfZeroDurationIsStep) {
  const auto ramp = makeRamp(2.0, 0.0, 1.0, 5.0);
  const auto step = makeStep(2.0, 5.0, 1.0);
  for (double t : {1.0, 2.0, 6.0}) {
    EXPECT_EQ(ramp->value(t), step->value(t));
    EXPECT_EQ(ramp->secondIntegral(t), step->secondIntegral(t));
  }
}

TEST(TimeFunction, SineClosedForm) {
  const double A = 2.0, T = 7.0, p = 0.4, mean = 0.3, w = 2.0 * kPi / T;
  const auto f = makeSine(A, T, p, mean);
  for (double t : {0.3, 1.0, 6.5, 40.0}) {
    expectRel(f->value(t), mean + A * std::sin(w * t + p));
    // F = mean t + A (cos p - cos(w t + p)) / w
    expectRel(f->integral(t), mean * t + A * (std::cos(p) - std::cos(w * t + p)) / w);
    // S = mean t^2/2 + A [t cos p / w - (sin(w t + p) - sin p) / w^2]
    expectRel(f->secondIntegral(t),
              mean * t * t / 2.0 +
                  A * (t * std::cos(p) / w - (std::sin(w * t + p) - std::sin(p)) / (w * w)));
    expectIntegralsMatchQuadrature(*f, t);
  }
}

TEST(TimeFunction, CosineClosedForm) {
  const double A = 1.5, T = 3.0, p = -1.1, mean = -0.2, w = 2.0 * kPi / T;
  const auto f = makeCosine(A, T, p, mean);
  for (double t : {0.3, 1.0, 6.5, 40.0}) {
    expectRel(f->value(t), mean + A * std::cos(w * t + p));
    expectRel(f->integral(t), mean * t + A * (std::sin(w * t + p) - std::sin(p)) / w);
    // S = mean t^2/2 + A [(cos p - cos(w t + p)) / w^2 - t sin p / w]
    expectRel(f->secondIntegral(t),
              mean * t * t / 2.0 +
                  A * ((std::cos(p) - std::cos(w * t + p)) / (w * w) - t * std::sin(p) / w));
    expectIntegralsMatchQuadrature(*f, t);
  }
}

TEST(TimeFunction, SineSecondIntegralAccurateAtSmallTime) {
  // free-body sine kernel (PHYSICS.md section 4): int_0^t (t-s) sin(W s) ds = (W t - sin W t)/W^2,
  // here by its series W t^3/6 - W^3 t^5/120 + W^5 t^7/5040 at W t = 1e-3.
  const double T = 10.0, W = 2.0 * kPi / T, t = 1e-3 / W;
  const auto f = makeSine(1.0, T, 0.0, 0.0);
  const double x = W * t;
  const double expected =
      (x * x * x / 6.0 - std::pow(x, 5) / 120.0 + std::pow(x, 7) / 5040.0) / (W * W);
  expectRel(f->secondIntegral(t) / expected, 1.0);
}

TEST(TimeFunction, TableMatchesRampClosedForm) {
  const auto table = makeTable({{1.0, 2.0}, {4.0, 8.0}});
  const auto ramp = makeRamp(1.0, 3.0, 2.0, 8.0);
  for (double t : {-1.0, 0.0, 0.5, 1.0, 2.2, 4.0, 9.0}) {
    expectRel(table->value(t), ramp->value(t));
    expectRel(table->integral(t), ramp->integral(t));
    expectRel(table->secondIntegral(t), ramp->secondIntegral(t));
  }
}

TEST(TimeFunction, TableManyPointsMatchesQuadrature) {
  const auto f = makeTable({{-2.0, 1.0}, {0.5, -3.0}, {1.0, 4.0}, {2.5, 4.0}, {6.0, 0.5}});
  for (double t : {0.25, 0.5, 0.9, 3.0, 6.0, 8.0}) expectIntegralsMatchQuadrature(*f, t);
  // held constant outside the table
  EXPECT_EQ(f->value(-10.0), 1.0);
  EXPECT_EQ(f->value(10.0), 0.5);
  // linear inside: halfway between (1, 4) and ... (2.5, 4) to (6, 0.5)
  expectRel(f->value(4.25), 2.25);
}

TEST(TimeFunction, SingleRowTableIsConstant) {
  const auto f = makeTable({{3.0, 2.0}});
  expectRel(f->secondIntegral(4.0), 16.0);
}

TEST(TimeFunction, SumAndScaled) {
  const auto ramp = makeRamp(1.0, 2.0, 0.0, 4.0);
  const auto sine = makeSine(1.0, 5.0, 0.0, 0.0);
  const auto step = makeStep(0.5, 1.0);
  const auto f = makeSum({ramp, makeScaled(-3.0, sine), step});
  for (double t : {0.2, 1.7, 5.0}) {
    expectRel(f->value(t), ramp->value(t) - 3.0 * sine->value(t) + step->value(t));
    expectRel(f->integral(t), ramp->integral(t) - 3.0 * sine->integral(t) + step->integral(t));
    expectRel(f->secondIntegral(t),
              ramp->secondIntegral(t) - 3.0 * sine->secondIntegral(t) + step->secondIntegral(t));
    expectIntegralsMatchQuadrature(*f, t);
  }
  EXPECT_EQ(f->breakpoints(), (std::vector<double>{0.5, 1.0, 3.0}));
  EXPECT_EQ(makeSum({})->value(1.0), 0.0);
}

TEST(TimeFunction, DecomposeReproducesValues) {
  const auto f = makeSum({makeRamp(1.0, 2.0, 0.0, 4.0),
                          makeScaled(-3.0, makeSine(1.0, 5.0, 0.3, 2.0)), makeStep(0.5, 1.0),
                          makeCosine(0.5, 2.0, -0.2, 0.0), makeTable({{-1.0, 2.0}, {2.5, -1.0}})});
  const auto terms = decompose(*f);
  ASSERT_TRUE(terms.has_value());
  EXPECT_EQ(terms->harmonics.size(), 2u);
  for (double t : {-3.0, 0.0, 0.7, 1.5, 2.5, 4.0}) {
    double v = terms->before;
    for (const auto& q : terms->pieces)
      if (t >= q.t) v = q.a + q.b * (t - q.t);
    for (const auto& h : terms->harmonics)
      v += h.sin_coefficient * std::sin(h.omega * t) + h.cos_coefficient * std::cos(h.omega * t);
    expectRel(v, f->value(t));
  }
}

TEST(TimeFunction, MakeFromTermsEqualsOriginal) {
  const auto f = makeSum({makeRamp(1.0, 2.0, 0.0, 4.0), makeSine(1.0, 5.0, 0.3, 2.0),
                          makeStep(0.5, 1.0), makeScaled(2.0, makeRamp(1.0, 2.0, 0.0, 1.0))});
  const auto g = makeFromTerms(*decompose(*f));
  for (double t : {-1.0, 0.2, 0.5, 1.5, 3.0, 9.0}) {
    expectRel(g->value(t), f->value(t));
    expectRel(g->integral(t), f->integral(t));
    expectRel(g->secondIntegral(t), f->secondIntegral(t));
  }
  EXPECT_EQ(g->breakpoints(), f->breakpoints());
}

struct UserFunction final : TimeFunction {
  double value(double t) const override { return t * t; }
  double integral(double t) const override { return t * t * t / 3.0; }
  double secondIntegral(double t) const override { return t * t * t * t / 12.0; }
};

TEST(TimeFunction, DecomposeOfUserFunctionIsEmpty) {
  const TimeFunctionPtr user = std::make_shared<UserFunction>();
  EXPECT_FALSE(decompose(*makeSum({makeConstant(1.0), user})).has_value());
  EXPECT_TRUE(user->breakpoints().empty());
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = (::shipmotion::testing::testTempRoot().string() + "/") + name;
  std::ofstream(path) << text;
  return path;
}

TEST(TimeFunction, CsvTableByNameAndDefault) {
  const std::string path =
      writeTemp("tf_ok.csv", "time_s, moment_Nm, weight_N\n0, 0, 10\n2.0, 4.0, 30\n\n5, 4, 30\n");
  const auto moment = makeTableFromCsv(path);
  const auto weight = makeTableFromCsv(path, "weight_N");
  expectRel(moment->value(1.0), 2.0);
  expectRel(weight->value(1.0), 20.0);
  const auto same = makeTable({{0.0, 0.0}, {2.0, 4.0}, {5.0, 4.0}});
  expectRel(moment->secondIntegral(4.0), same->secondIntegral(4.0));
}

using testing::expectThrowsMentioning;

TEST(TimeFunction, BadParametersThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectThrowsMentioning([&] { makeConstant(nan); }, {"value", "nan", "finite"});
  expectThrowsMentioning([&] { makeStep(inf, 1.0); }, {"time", "inf", "finite"});
  expectThrowsMentioning([&] { makeStep(1.0, 1.0, nan); }, {"before"});
  expectThrowsMentioning([&] { makeRamp(0.0, -1.0, 0.0, 1.0); }, {"duration", "-1", ">= 0"});
  expectThrowsMentioning([&] { makeRamp(0.0, 1.0, nan, 1.0); }, {"from", "finite"});
  expectThrowsMentioning([&] { makeSine(1.0, 0.0, 0.0, 0.0); }, {"period", "0", "> 0"});
  expectThrowsMentioning([&] { makeSine(1.0, -2.0, 0.0, 0.0); }, {"period", "-2", "> 0"});
  expectThrowsMentioning([&] { makeCosine(inf, 1.0, 0.0, 0.0); }, {"amplitude", "inf"});
  expectThrowsMentioning([&] { makeCosine(1.0, 1.0, nan, 0.0); }, {"phase_rad"});
  expectThrowsMentioning([&] { makeTable({}); }, {"points", "empty"});
  expectThrowsMentioning(
      [&] {
        makeTable({{0.0, 1.0}, {0.0, 2.0}});
      },
      {"points[1].time", "strictly increasing"});
  expectThrowsMentioning(
      [&] {
        makeTable({{0.0, 1.0}, {2.0, 2.0}, {1.0, 0.0}});
      },
      {"points[2].time", "1", "> points[1].time = 2"});
  expectThrowsMentioning([&] { makeTable({{0.0, nan}}); }, {"points[0].value", "finite"});
  expectThrowsMentioning([&] { makeScaled(nan, makeConstant(1.0)); }, {"factor"});
  expectThrowsMentioning([&] { makeScaled(1.0, nullptr); }, {"null"});
  expectThrowsMentioning([&] { makeSum({nullptr}); }, {"terms[0]"});
}

TEST(TimeFunction, BadCsvThrowsWithFileAndLine) {
  expectThrowsMentioning([] { makeTableFromCsv("/nonexistent/x.csv"); },
                         {"/nonexistent/x.csv", "cannot open"});
  const std::string no_header = writeTemp("tf_noheader.csv", "0, 1\n1, 2\n");
  expectThrowsMentioning([&] { makeTableFromCsv(no_header); }, {no_header + ":1", "header"});
  const std::string empty = writeTemp("tf_empty.csv", "");
  expectThrowsMentioning([&] { makeTableFromCsv(empty); }, {empty, "header"});
  const std::string one_column = writeTemp("tf_onecol.csv", "time\n0\n");
  expectThrowsMentioning([&] { makeTableFromCsv(one_column); }, {one_column + ":1", "at least 2"});
  const std::string ok = writeTemp("tf_col.csv", "t, a\n0, 1\n");
  expectThrowsMentioning([&] { makeTableFromCsv(ok, "b"); }, {ok + ":1", "'b'", "not in header"});
  const std::string missing = writeTemp("tf_missing.csv", "t, a\n0, 1\n1,\n");
  expectThrowsMentioning([&] { makeTableFromCsv(missing); }, {missing + ":3", "'a'"});
  const std::string short_row = writeTemp("tf_short.csv", "t, a, b\n0, 1, 2\n1, 2\n");
  expectThrowsMentioning([&] { makeTableFromCsv(short_row); }, {short_row + ":3", "2 values"});
  const std::string text = writeTemp("tf_text.csv", "t, a\n0, 1\n1, abc\n");
  expectThrowsMentioning([&] { makeTableFromCsv(text); },
                         {text + ":3", "'abc'", "not a finite number"});
  const std::string order = writeTemp("tf_order.csv", "t, a\n0, 1\n2, 2\n1, 3\n");
  expectThrowsMentioning([&] { makeTableFromCsv(order); }, {order + ":4", "strictly increasing"});
  const std::string no_rows = writeTemp("tf_norows.csv", "t, a\n");
  expectThrowsMentioning([&] { makeTableFromCsv(no_rows); }, {no_rows, "no data rows"});
}

}  // namespace
}  // namespace shipmotion
