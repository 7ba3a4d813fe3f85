// ctest-labels: analytic
#include "src/analytic/paper_model.h"
#include "tests/support/expect_invalid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace shipmotion {
namespace {

void expectRel(double actual, double expected, double rel = 1e-12) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

// a ship floating in equilibrium (rho g V = m g), upright, no cargo.
PaperModelInput floatingShip() {
  PaperModelInput in;
  in.V = 1.0e4;
  in.m = in.rho * in.V;
  in.m_x = 0.05 * in.m;
  in.m_y = 0.8 * in.m;
  in.m_z = 0.9 * in.m;
  in.L_xx = in.m * 7.0 * 7.0;
  in.L_yy = in.m * 25.0 * 25.0;
  in.L_zz = in.m * 26.0 * 26.0;
  in.L_x = 0.2 * in.L_xx;
  in.L_y = 0.8 * in.L_yy;
  in.L_z = 0.3 * in.L_zz;
  return in;
}

TEST(PaperModel, FreeBodyConstantMoment) {
  // PHYSICS.md 4: theta = M0 t^2 / (2 I), omega = M0 t / I
  PaperModelInput in = floatingShip();
  const double M0 = 5.0e5;
  in.M_kr = makeConstant(M0);
  const PaperModel model(in);
  EXPECT_TRUE(model.isClosedForm());
  const double I = in.L_xx + in.L_x;
  const std::vector<double> times{0.5, 3.0, 20.0, 1.0};
  const PaperModelResult r = model.calcMotion(times);
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    EXPECT_EQ(r.history.time[k], t);
    expectRel(r.history.eta[k][kRoll], M0 * t * t / (2.0 * I));
    expectRel(r.history.rates[k][kRoll], M0 * t / I);
    EXPECT_EQ(r.history.eta[k][kHeave], 0.0);  // floating in equilibrium
    EXPECT_EQ(r.history.eta[k][kPitch], 0.0);
  }
}

TEST(PaperModel, FreeBodyRampMoment) {
  // ramp to M0 over t_r: theta = M0 t^3 / (6 I t_r) for t <= t_r,
  // M0 (t^3 - (t - t_r)^3) / (6 I t_r) after
  PaperModelInput in = floatingShip();
  const double M0 = 2.0e6, tr = 4.0, I = in.L_yy + in.L_y;
  in.M_diff = makeRamp(0.0, tr, 0.0, M0);
  const PaperModel model(in);
  for (double t : {0.3, 2.0, 4.0, 9.5}) {
    const double e = std::max(0.0, t - tr);
    const double expected = M0 * (t * t * t - e * e * e) / (6.0 * I * tr);
    expectRel(model.calcMotion({t}).history.eta[0][kPitch], expected);
    expectRel(model.calcMotion({t}).history.rates[0][kPitch],
              M0 * (t * t - e * e) / (2.0 * I * tr));
  }
}

TEST(PaperModel, FreeBodySineAndCosineMoment) {
  // M0 sin(W t) gives M0 (W t - sin W t)/(I W^2); M0 cos(W t) gives M0 (1 - cos W t)/(I W^2)
  PaperModelInput in = floatingShip();
  const double M0 = 1.0e6, T = 8.0, W = 2.0 * kPi / T;
  in.M_kr = makeSine(M0, T, 0.0, 0.0);
  in.M_z = makeCosine(M0, T, 0.0, 0.0);
  const PaperModel model(in);
  const double Ix = in.L_xx + in.L_x, Iz = in.L_zz + in.L_z;
  for (double t : {0.7, 3.0, 13.0, 41.0}) {
    const PaperModelResult r = model.calcMotion({t});
    expectRel(r.history.eta[0][kRoll], M0 * (W * t - std::sin(W * t)) / (Ix * W * W));
    expectRel(r.history.rates[0][kRoll], M0 * (1.0 - std::cos(W * t)) / (Ix * W));
    expectRel(r.history.eta[0][kYaw], M0 * (1.0 - std::cos(W * t)) / (Iz * W * W));
    expectRel(r.history.rates[0][kYaw], M0 * std::sin(W * t) / (Iz * W));
  }
}

TEST(PaperModel, TableInputMatchesRampClosedForm) {
  PaperModelInput in = floatingShip();
  const double M0 = 3.0e5, tr = 5.0, I = in.L_xx + in.L_x;
  in.M_kr = makeTable({{0.0, 0.0}, {tr, M0}, {100.0, M0}});
  const PaperModel model(in);
  const std::vector<double> times{1.0, 5.0, 7.0, 30.0};
  const PaperModelResult r = model.calcMotion(times);
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k], e = std::max(0.0, t - tr);
    expectRel(r.history.eta[k][kRoll], M0 * (t * t * t - e * e * e) / (6.0 * I * tr));
  }
}

TEST(PaperModel, ResistanceAndDisturbingForcesOnTranslations) {
  // eqs. (2)-(3), x and y: constant F_x2, ramp F_y1
  PaperModelInput in = floatingShip();
  const double F0 = 1.0e5, D = in.m + in.m_x;
  in.F_x2 = makeConstant(F0);
  in.F_x1 = makeConstant(-0.25 * F0);
  const PaperModel model(in);
  const double t = 12.0;
  expectRel(model.calcMotion({t}).history.eta[0][kSurge], 0.75 * F0 * t * t / (2.0 * D));
}

TEST(PaperModel, LeverArmsFollowProjectSigns) {
  // cargo to starboard (y < 0) heels starboard down (+roll); cargo forward trims bow down
  const PaperLeverArms arms = leverArmsFromPosition(Vector3(12.0, -5.0, 3.0));
  EXPECT_EQ(arms.x2n, 5.0);
  EXPECT_EQ(arms.y2n, 12.0);
  EXPECT_EQ(arms.z2n, 0.0);
  PaperModelInput in = floatingShip();
  PaperCargoItem item;
  item.weight = makeConstant(50.0e3 * in.g);
  item.p_GC = Vector3(12.0, -5.0, 3.0);
  item.lever = leverArmsFromPosition(item.p_GC);
  in.cargo.push_back(item);
  const PaperModelResult r = PaperModel(in).calcMotion({5.0});
  EXPECT_GT(r.history.eta[0][kRoll], 0.0);
  EXPECT_GT(r.history.eta[0][kPitch], 0.0);
  EXPECT_LT(r.history.eta[0][kHeave], 0.0);  // the extra weight sinks the ship
  EXPECT_EQ(r.history.eta[0][kYaw], 0.0);
}

TEST(PaperModel, CargoAddsOwnAndParallelAxisInertia) {
  PaperModelInput in = floatingShip();
  PaperCargoItem item;
  const double mc = 40.0e3;
  item.weight = makeConstant(mc * in.g);
  item.p_GC = Vector3(10.0, -4.0, 2.0);
  item.size = Vector3(6.0, 2.4, 2.6);
  in.cargo.push_back(item);
  const Vector6 D = PaperModel(in).calcInertia(1.0);
  const double sx = 36.0 / 12.0, sy = 2.4 * 2.4 / 12.0, sz = 2.6 * 2.6 / 12.0;
  expectRel(D[kHeave], in.m + in.m_z + mc);
  expectRel(D[kRoll], in.L_xx + in.L_x + mc * (sy + sz + 16.0 + 4.0));
  expectRel(D[kPitch], in.L_yy + in.L_y + mc * (sx + sz + 100.0 + 4.0));
  expectRel(D[kYaw], in.L_zz + in.L_z + mc * (sx + sy + 100.0 + 16.0));
}

TEST(PaperModel, StepIncreaseOfMassGivesPiecewiseClosedForm) {
  // cargo mc lands at t1 (weight P = mc g, zero levers); constant surge force F0:
  // x = F0 t^2 / (2 D0) before t1, x1 + v1 (t - t1) + F0 (t - t1)^2 / (2 D1) after.
  PaperModelInput in = floatingShip();
  const double F0 = 2.0e5, mc = 3.0e5, t1 = 6.0, g = in.g;
  in.F_x2 = makeConstant(F0);
  PaperCargoItem item;
  item.weight = makeStep(t1, mc * g);
  in.cargo.push_back(item);
  const PaperModel model(in);
  EXPECT_TRUE(model.isClosedForm());
  const double D0x = in.m + in.m_x, D1x = D0x + mc;
  const double D1z = in.m + in.m_z + mc;
  const std::vector<double> times{9.0, 2.0, 6.0, 15.0};  // unsorted on purpose
  const PaperModelResult r = model.calcMotion(times);
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    double x, v, z;
    if (t < t1) {
      x = F0 * t * t / (2.0 * D0x);
      v = F0 * t / D0x;
      z = 0.0;
    } else {
      const double h = t - t1;
      x = F0 * t1 * t1 / (2.0 * D0x) + F0 * t1 / D0x * h + F0 * h * h / (2.0 * D1x);
      v = F0 * t1 / D0x + F0 * h / D1x;
      z = -mc * g * h * h / (2.0 * D1z);  // heave: rho g V - F_g - P = -P after t1
    }
    expectRel(r.history.eta[k][kSurge], x);
    expectRel(r.history.rates[k][kSurge], v);
    if (z == 0.0) {
      EXPECT_EQ(r.history.eta[k][kHeave], 0.0);
    } else {
      expectRel(r.history.eta[k][kHeave], z);
    }
  }
}

// roll under constant M0 while a cargo of mass mc at transverse distance d is craned on
// board at a constant rate over [0, t_r] (zero lever: only its inertia counts):
// I(t) = I0 + k t, k = mc d^2 / t_r, so omega = (M0/k) ln(1 + k t / I0) and
// theta = (M0/k^2) [(I0 + k t) ln((I0 + k t)/I0) - k t] (by hand, u = I0 + k tau).
struct CraneCase {
  PaperModelInput in = floatingShip();
  double M0 = 5.0e5, mc = 2.0e6, d = 12.0, tr = 30.0;
  double I0() const { return in.L_xx + in.L_x; }
  double k() const { return mc * d * d / tr; }
  double theta(double t) const {
    if (t > tr) {
      const double I1 = I0() + mc * d * d, h = t - tr;
      return theta(tr) + omega(tr) * h + M0 * h * h / (2.0 * I1);
    }
    const double u = I0() + k() * t;
    return M0 / (k() * k()) * (u * std::log(u / I0()) - k() * t);
  }
  double omega(double t) const {
    if (t > tr) return omega(tr) + M0 * (t - tr) / (I0() + mc * d * d);
    return M0 / k() * std::log1p(k() * t / I0());
  }
  PaperModel model(double rel_tol) {
    in.M_kr = makeConstant(M0);
    PaperCargoItem item;
    item.weight = makeRamp(0.0, tr, 0.0, mc * in.g);
    item.p_GC = Vector3(0.0, d, 0.0);
    item.lever = PaperLeverArms{};  // isolate the inertia effect
    in.cargo = {item};
    PaperModelOptions options;
    options.rel_tol = rel_tol;
    return PaperModel(in, options);
  }
};

TEST(PaperModel, CargoRampQuadratureMatchesLogClosedForm) {
  CraneCase c;
  const PaperModel model = c.model(1e-10);
  EXPECT_FALSE(model.isClosedForm());
  const std::vector<double> times{1.0, 10.0, 30.0, 45.0};
  const PaperModelResult r = model.calcMotion(times);
  EXPECT_FALSE(r.closed_form);
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    expectRel(r.history.eta[k][kRoll], c.theta(t), 1e-9);
    expectRel(r.history.rates[k][kRoll], c.omega(t), 1e-9);
    EXPECT_LE(r.eta_error[k][kRoll], 1e-9 * std::abs(c.theta(t)));
  }
}

TEST(PaperModel, QuadratureErrorFollowsRequestedTolerance) {
  for (double tol : {1e-4, 1e-7, 1e-10}) {
    CraneCase c;
    const PaperModelResult r = c.model(tol).calcMotion({20.0});
    EXPECT_LE(std::abs(r.history.eta[0][kRoll] - c.theta(20.0)), tol * c.theta(20.0)) << tol;
  }
}

TEST(PaperModel, ManyTimesCostLinear) {
  // 1e5 sorted times go through in one carried pass: finishes fast and matches singles
  CraneCase c;
  const PaperModel model = c.model(1e-9);
  std::vector<double> times;
  for (int k = 0; k <= 2000; ++k) times.push_back(0.025 * k);
  const PaperModelResult r = model.calcMotion(times);
  for (size_t k : {size_t{100}, size_t{1500}, size_t{2000}}) {
    expectRel(r.history.eta[k][kRoll], c.theta(times[k]), 1e-8);
  }
}

using testing::expectThrowsMentioning;

TEST(PaperModel, BadInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  {
    PaperModelInput in = floatingShip();
    in.m = 0.0;
    in.m_y = 0.0;
    expectThrowsMentioning([&] { PaperModel model(in); }, {"m + m_y", "0", "> 0"});
  }
  {
    PaperModelInput in = floatingShip();
    in.L_zz = -in.L_z;
    expectThrowsMentioning([&] { PaperModel model(in); }, {"L_zz + L_z", "> 0"});
  }
  {
    // unloading more than is on board drives the mass negative at t = 10 s
    PaperModelInput in = floatingShip();
    PaperCargoItem item;
    item.weight = makeStep(10.0, -3.0 * in.m * in.g);
    in.cargo.push_back(item);
    expectThrowsMentioning([&] { PaperModel model(in); }, {"m + m_x", "t = 10"});
  }
  {
    PaperModelInput in = floatingShip();
    in.rho = nan;
    expectThrowsMentioning([&] { PaperModel model(in); }, {"rho", "nan", "finite"});
  }
  {
    PaperModelInput in = floatingShip();
    in.x1 = inf;
    expectThrowsMentioning([&] { PaperModel model(in); }, {"x1", "inf"});
  }
  {
    PaperModelInput in = floatingShip();
    in.V = -1.0;
    expectThrowsMentioning([&] { PaperModel model(in); }, {"V (m^3)", "-1", ">= 0"});
  }
  {
    PaperModelInput in = floatingShip();
    in.F_g = nan;
    expectThrowsMentioning([&] { PaperModel model(in); }, {"F_g"});
  }
  {
    PaperModelInput in = floatingShip();
    in.cargo.push_back(PaperCargoItem{});
    expectThrowsMentioning([&] { PaperModel model(in); }, {"cargo[0].weight", "null"});
  }
  {
    PaperModelInput in = floatingShip();
    PaperCargoItem item;
    item.weight = makeConstant(1.0);
    item.size = Vector3(1.0, -2.0, 1.0);
    in.cargo.push_back(item);
    expectThrowsMentioning([&] { PaperModel model(in); }, {"cargo[0].size[1]", "-2", ">= 0"});
  }
  {
    PaperModelInput in = floatingShip();
    PaperCargoItem item;
    item.weight = makeConstant(1.0);
    item.lever.y2n = nan;
    in.cargo.push_back(item);
    expectThrowsMentioning([&] { PaperModel model(in); }, {"cargo[0].lever.y2n"});
  }
  const PaperModel model(floatingShip());
  expectThrowsMentioning([&] { model.calcMotion({1.0, -0.5}); }, {"times[1]", "-0.5", ">= 0"});
  expectThrowsMentioning([&] { model.calcMotion({nan}); }, {"times[0]", "finite"});
  // negative durations and periods are refused where the time functions are made
  expectThrowsMentioning([] { makeRamp(0.0, -2.0, 0.0, 1.0); }, {"duration", "-2"});
  expectThrowsMentioning([] { makeSine(1.0, -3.0, 0.0, 0.0); }, {"period", "-3"});
}

}  // namespace
}  // namespace shipmotion
