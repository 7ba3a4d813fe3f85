// ctest-labels: analytic
#include "src/analytic/linear_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "src/analytic/box_barge.h"
#include "src/analytic/paper_model.h"
#include "tests/support/expect_invalid.h"

namespace shipmotion {
namespace {

void expectRel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

// one roll oscillator I phi'' + c phi' + C phi = f(t), other dofs at rest.
LinearModel rollOscillator(double I, double c, double C, TimeFunctionPtr f) {
  LinearModelInput in;
  LinearSegment s;
  s.inertia[kRoll] = I;
  s.damping[kRoll] = c;
  s.stiffness[kRoll] = C;
  in.segments = {s};
  in.forcing[kRoll] = std::move(f);
  return LinearModel(in);
}

double rollAt(const LinearModel& model, double t) { return model.calcMotion({t}).eta[0][kRoll]; }

constexpr double kI = 2.0e9, kC = 3.0e9, kM0 = 4.0e6;  // kg m^2, N m/rad, N m

TEST(LinearModel, StepUnderDamped) {
  // PHYSICS.md 4: phi = phi_st [1 - e^(-zeta wn t)(cos wd t + zeta/sqrt(1-zeta^2) sin wd t)]
  const double zeta = 0.1, wn = std::sqrt(kC / kI), wd = wn * std::sqrt(1 - zeta * zeta);
  const double c = 2.0 * zeta * std::sqrt(kC * kI), st = kM0 / kC;
  const LinearModel model = rollOscillator(kI, c, kC, makeStep(0.0, kM0));
  EXPECT_TRUE(model.isClosedForm(kRoll));
  for (double t : {0.3, 2.0, 7.7, 30.0}) {
    const double e = std::exp(-zeta * wn * t);
    expectRel(
        rollAt(model, t),
        st * (1 - e * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t))),
        1e-10);
  }
}

TEST(LinearModel, StepCriticallyDamped) {
  // zeta = 1: phi = phi_st [1 - e^(-wn t)(1 + wn t)]
  const double wn = std::sqrt(kC / kI), c = 2.0 * std::sqrt(kC * kI), st = kM0 / kC;
  const LinearModel model = rollOscillator(kI, c, kC, makeStep(0.0, kM0));
  for (double t : {0.3, 2.0, 7.7, 30.0}) {
    expectRel(rollAt(model, t), st * (1 - std::exp(-wn * t) * (1 + wn * t)), 1e-10);
  }
  // continuous through critical: zeta = 1 -+ 1e-7 moves the response by O(1e-7) only
  for (double zeta : {1.0 - 1e-7, 1.0 + 1e-7}) {
    const LinearModel near =
        rollOscillator(kI, 2.0 * zeta * std::sqrt(kC * kI), kC, makeStep(0.0, kM0));
    for (double t : {0.3, 7.7}) expectRel(rollAt(near, t), rollAt(model, t), 1e-6);
  }
}

TEST(LinearModel, StepOverDamped) {
  // zeta = 2.5: roots r = wn(-zeta +- sqrt(zeta^2 - 1)), phi = phi_st [1 - (r2 e^(r1 t) - r1 e^(r2
  // t))/(r2 - r1)]
  const double zeta = 2.5, wn = std::sqrt(kC / kI), c = 2.0 * zeta * std::sqrt(kC * kI);
  const double r1 = wn * (-zeta + std::sqrt(zeta * zeta - 1)),
               r2 = wn * (-zeta - std::sqrt(zeta * zeta - 1)), st = kM0 / kC;
  const LinearModel model = rollOscillator(kI, c, kC, makeStep(0.0, kM0));
  for (double t : {0.3, 2.0, 7.7, 30.0}) {
    expectRel(rollAt(model, t),
              st * (1 - (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1)), 1e-10);
  }
}

TEST(LinearModel, RampUnderDamped) {
  // PHYSICS.md 4: phi = (phi_st/t_r)[Y(t) - Y(t - t_r) H(t - t_r)],
  // Y(t) = t - 2 zeta/wn + e^(-zeta wn t)[(2 zeta/wn) cos wd t + ((2 zeta^2 - 1)/wd) sin wd t]
  const double zeta = 0.15, wn = std::sqrt(kC / kI), wd = wn * std::sqrt(1 - zeta * zeta);
  const double c = 2.0 * zeta * std::sqrt(kC * kI), st = kM0 / kC, tr = 5.0;
  const auto Y = [&](double t) {
    return t - 2 * zeta / wn +
           std::exp(-zeta * wn * t) * ((2 * zeta / wn) * std::cos(wd * t) +
                                       ((2 * zeta * zeta - 1) / wd) * std::sin(wd * t));
  };
  const LinearModel model = rollOscillator(kI, c, kC, makeRamp(0.0, tr, 0.0, kM0));
  for (double t : {1.0, 5.0, 6.3, 40.0}) {
    const double expected = st / tr * (Y(t) - (t > tr ? Y(t - tr) : 0.0));
    expectRel(rollAt(model, t), expected, 1e-9);
  }
}

TEST(LinearModel, SinusoidUndampedByHand) {
  // undamped, from rest, f = M0 sin(W t): phi = M0/(I (wn^2 - W^2)) (sin W t - (W/wn) sin wn t)
  const double wn = std::sqrt(kC / kI), W = 0.6 * wn;
  const LinearModel model = rollOscillator(kI, 0.0, kC, makeSine(kM0, 2 * kPi / W, 0.0, 0.0));
  for (double t : {0.5, 3.0, 17.0, 55.0}) {
    const double expected =
        kM0 / (kI * (wn * wn - W * W)) * (std::sin(W * t) - W / wn * std::sin(wn * t));
    EXPECT_NEAR(rollAt(model, t), expected, 1e-10 * kM0 / kC);
  }
}

TEST(LinearModel, FreeBodyWithDamping) {
  // C = 0: M x'' + c x' = F0 gives x = (F0/c)(t - (M/c)(1 - e^(-c t/M))); c = 0: F0 t^2/(2M)
  const double M = 5.0e6, c = 2.0e5, F0 = 1.0e5;
  LinearModelInput in;
  LinearSegment s;
  s.inertia << M, M, 1, 1, 1, 1;
  s.damping << c, 0, 0, 0, 0, 0;
  in.segments = {s};
  in.forcing[kSurge] = makeConstant(F0);
  in.forcing[kSway] = makeConstant(F0);
  const LinearModel model(in);
  for (double t : {0.01, 1.0, 25.0, 300.0}) {
    const MotionHistory h = model.calcMotion({t});
    expectRel(h.eta[0][kSurge], F0 / c * (t + M / c * std::expm1(-c * t / M)), 1e-11);
    expectRel(h.rates[0][kSurge], F0 / c * (1 - std::exp(-c * t / M)), 1e-11);
    expectRel(h.eta[0][kSway], F0 * t * t / (2 * M), 1e-13);
  }
}

// independent fixed-step RK4 of M x'' + c x' + C x = f(t) for one dof, with the coefficients
// switching at segment starts; steps end exactly on every breakpoint.
double rk4(const LinearModelInput& in, int dof, double t_end, const std::vector<double>& breaks,
           double dt) {
  std::vector<double> cuts{0.0};
  for (double b : breaks)
    if (b > 0.0 && b < t_end) cuts.push_back(b);
  for (const auto& s : in.segments)
    if (s.start > 0.0 && s.start < t_end) cuts.push_back(s.start);
  cuts.push_back(t_end);
  std::sort(cuts.begin(), cuts.end());
  double x = 0.0, v = 0.0;
  for (size_t p = 0; p + 1 < cuts.size(); ++p) {
    const double a = cuts[p], b = cuts[p + 1];
    if (b <= a) continue;
    const LinearSegment* seg = &in.segments[0];
    for (const auto& s : in.segments)
      if (s.start <= a) seg = &s;
    const double M = seg->inertia[dof], c = seg->damping[dof], C = seg->stiffness[dof];
    const int steps = static_cast<int>(std::ceil((b - a) / dt));
    const double h = (b - a) / steps;
    // forcing evaluated inside (a, b) only: the left limit at b is the continuous extension
    const auto f = [&](double t) {
      return in.forcing[dof]->value(
          std::min(std::max(t, a + 1e-12 * (b - a)), b - 1e-12 * (b - a)));
    };
    const auto acc = [&](double t, double xx, double vv) { return (f(t) - c * vv - C * xx) / M; };
    for (int k = 0; k < steps; ++k) {
      const double t = a + k * h;
      const double k1x = v, k1v = acc(t, x, v);
      const double k2x = v + 0.5 * h * k1v,
                   k2v = acc(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v,
                   k3v = acc(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = acc(t + h, x + h * k3x, v + h * k3v);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return x;
}

TEST(LinearModel, FreeBodyDofsMatchRk4) {
  // C = 0: surge damped with a table force, yaw undamped with a sine moment, over two segments
  LinearModelInput in;
  LinearSegment s0;
  s0.inertia[kSurge] = 5.0e6;
  s0.damping[kSurge] = 4.0e5;
  s0.inertia[kYaw] = 3.0e9;
  LinearSegment s1 = s0;
  s1.start = 7.0;
  s1.inertia[kSurge] = 6.0e6;
  s1.damping[kSurge] = 1.0e5;
  s1.inertia[kYaw] = 4.0e9;
  in.segments = {s0, s1};
  in.forcing[kSurge] = makeTable({{0.0, 0.0}, {3.0, 2.0e5}, {10.0, -1.0e5}});
  in.forcing[kYaw] = makeSine(1.0e6, 6.0, 0.2, 0.0);
  const LinearModel model(in);
  for (double t : {2.0, 7.0, 12.5}) {
    const Vector6 eta = model.calcMotion({t}).eta[0];
    const double ref_x = rk4(in, kSurge, t, in.forcing[kSurge]->breakpoints(), 2e-3);
    const double ref_yaw = rk4(in, kYaw, t, {}, 2e-3);
    EXPECT_NEAR(eta[kSurge], ref_x, 1e-8 * std::max(1e-3, std::abs(ref_x)));
    EXPECT_NEAR(eta[kYaw], ref_yaw, 1e-8 * std::max(1e-6, std::abs(ref_yaw)));
  }
}

TEST(LinearModel, SegmentsAndMixedForcingMatchRk4) {
  // three segments (under-damped, over-damped, critically damped) with a table, a step and a
  // cosine in the forcing
  LinearModelInput in;
  const double I = kI;
  const auto seg = [&](double start, double C, double zeta) {
    LinearSegment s;
    s.start = start;
    s.inertia[kRoll] = I;
    s.stiffness[kRoll] = C;
    s.damping[kRoll] = 2 * zeta * std::sqrt(C * I);
    return s;
  };
  in.segments = {seg(0.0, kC, 0.05), seg(6.0, 0.7 * kC, 1.8), seg(13.0, 1.2 * kC, 1.0)};
  in.forcing[kRoll] = makeSum({makeTable({{1.0, 0.0}, {4.0, kM0}, {9.0, -0.5 * kM0}}),
                               makeStep(11.0, 0.3 * kM0), makeCosine(0.2 * kM0, 3.3, 0.4, 0.0)});
  const LinearModel model(in);
  EXPECT_TRUE(model.isClosedForm(kRoll));
  const std::vector<double> times{2.5, 6.0, 9.7, 13.0, 20.0};
  const MotionHistory h = model.calcMotion(times);
  const double scale = kM0 / kC;
  for (size_t k = 0; k < times.size(); ++k) {
    const double reference = rk4(in, kRoll, times[k], in.forcing[kRoll]->breakpoints(), 2e-3);
    EXPECT_NEAR(h.eta[k][kRoll], reference, 1e-8 * scale) << "t = " << times[k];
  }
}

struct SmoothUserForcing final : TimeFunction {
  // not built by the factories: model B falls back to numerical convolution
  double value(double t) const override { return kM0 * t / (1.0 + 0.1 * t * t); }
  double integral(double t) const override { return kM0 * 5.0 * std::log1p(0.1 * t * t); }
  double secondIntegral(double) const override { return 0.0; }  // unused by model B
};

TEST(LinearModel, UserForcingByNumericalConvolutionMatchesRk4) {
  LinearModelInput in;
  LinearSegment s0, s1;
  s0.inertia[kRoll] = kI;
  s0.stiffness[kRoll] = kC;
  s0.damping[kRoll] = 0.2 * std::sqrt(kC * kI);
  s1 = s0;
  s1.start = 8.0;
  s1.stiffness[kRoll] = 0.5 * kC;
  in.segments = {s0, s1};
  in.forcing[kRoll] = std::make_shared<SmoothUserForcing>();
  const LinearModel model(in);
  EXPECT_FALSE(model.isClosedForm(kRoll));
  std::vector<double> times;
  for (int k = 1; k <= 40; ++k) times.push_back(0.5 * k);
  const MotionHistory h = model.calcMotion(times);
  for (size_t k : {size_t{3}, size_t{15}, size_t{39}}) {
    EXPECT_NEAR(h.eta[k][kRoll], rk4(in, kRoll, times[k], {}, 2e-3), 1e-8 * kM0 / kC);
  }
}

TEST(LinearModel, ReducesToModelAAtEarlyTimes) {
  // undamped roll under a step M0: theta_B / theta_A = 2 (1 - cos wn t) / (wn t)^2
  // = 1 - (wn t)^2 / 12 + ..., so the deviation scales as t^2.
  PaperModelInput a;
  a.m = 1.0e7;
  a.L_xx = kI;
  a.L_yy = a.L_zz = kI;
  a.M_kr = makeConstant(kM0);
  const PaperModel model_a(a);
  const LinearModel model_b = rollOscillator(kI, 0.0, kC, makeConstant(kM0));
  const double wn = std::sqrt(kC / kI);
  std::vector<double> deviation;
  for (double t : {0.01 / wn, 0.02 / wn, 0.04 / wn}) {
    const double ratio = rollAt(model_b, t) / model_a.calcMotion({t}).history.eta[0][kRoll];
    deviation.push_back(1.0 - ratio);
    EXPECT_NEAR((1.0 - ratio) / (wn * wn * t * t), 1.0 / 12.0, 1e-3);
  }
  EXPECT_NEAR(deviation[1] / deviation[0], 4.0, 0.01);
  EXPECT_NEAR(deviation[2] / deviation[1], 4.0, 0.01);
}

TEST(LinearModel, BoxBargeInitialCoefficients) {
  // PHYSICS.md 4 example: L 100, B 20, T 5, KG 6
  const BoxBargeModel barge = buildBoxBarge(BoxBargeInput{});
  const BoxBargeCondition& c = barge.conditions.at(0);
  const double rho = 1025.0, g = 9.81, V = 100.0 * 20.0 * 5.0;
  expectRel(c.BM_T, 400.0 / 60.0, 1e-14);
  expectRel(c.GM_T, 2.5 + 400.0 / 60.0 - 6.0, 1e-14);
  expectRel(c.GM_L, 2.5 + 10000.0 / 60.0 - 6.0, 1e-14);
  expectRel(c.segment.stiffness[kHeave], rho * g * 2000.0, 1e-14);
  expectRel(c.segment.stiffness[kRoll], rho * g * V * (2.5 + 400.0 / 60.0 - 6.0), 1e-14);
  // heave period without added mass 2 pi sqrt(M / C33) = 2 pi sqrt(T / g)
  expectRel(2 * kPi * std::sqrt(c.segment.inertia[kHeave] / c.segment.stiffness[kHeave]),
            2 * kPi * std::sqrt(5.0 / g), 1e-14);
}

TEST(LinearModel, BoxBargeStaticLimitAfterLoading) {
  // 300 t landed at t = 5 s at y = 6 m (port), x = 20 m, kg = 9 m; damped so it settles.
  BoxBargeInput in;
  in.damping_ratio << 0, 0, 0.4, 0.4, 0.4, 0;
  in.added_mass_fraction << 0, 0, 0.8, 0.2, 0.8, 0;
  BoxBargeCargo item;
  item.mass = 3.0e5;
  item.p_BC = Vector3(20.0, 6.0, 9.0);
  item.time = 5.0;
  in.cargo = {item};
  const BoxBargeModel barge = buildBoxBarge(in);
  ASSERT_EQ(barge.conditions.size(), 2u);
  const double rho = 1025.0, L = 100.0, B = 20.0, T = 5.0, KG = 6.0;
  const double delta = rho * L * B * T, w = item.mass, delta1 = delta + w;
  const double T1 = T + w / (rho * L * B);  // sinkage w/(rho A_wp)
  const double KG1 = (delta * KG + w * 9.0) / delta1;
  const double GM1 = T1 / 2 + B * B / (12 * T1) - KG1;
  const double GML1 = T1 / 2 + L * L / (12 * T1) - KG1;
  const BoxBargeCondition& c = barge.conditions[1];
  expectRel(c.T, T1, 1e-14);
  expectRel(c.KG, KG1, 1e-14);
  expectRel(c.GM_T, GM1, 1e-13);
  const LinearModel model(barge.input);
  const MotionHistory h = model.calcMotion({2.0, 3000.0});
  EXPECT_EQ(h.eta[0][kHeave], 0.0);  // before loading: at rest in the initial equilibrium
  expectRel(h.eta[1][kHeave], -w / (rho * L * B), 1e-9);
  // small-angle heel tan(phi) = w y / (Delta' GM'), port cargo: port down = negative roll
  expectRel(h.eta[1][kRoll], -w * 6.0 / (delta1 * GM1), 1e-9);
  // trim: cargo forward, bow down = positive pitch
  expectRel(h.eta[1][kPitch], w * 20.0 / (delta1 * GML1), 1e-9);
}

using testing::expectThrowsMentioning;

TEST(LinearModel, BadInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectThrowsMentioning([] { LinearModel m{LinearModelInput{}}; }, {"segments", "empty"});
  const auto withSegments = [](std::vector<LinearSegment> s) {
    LinearModelInput in;
    in.segments = std::move(s);
    return in;
  };
  LinearSegment ok;
  LinearSegment late = ok;
  late.start = 2.0;
  expectThrowsMentioning([&] { LinearModel m(withSegments({late})); }, {"segments[0].start", "2"});
  expectThrowsMentioning(
      [&] {
        LinearModel m(withSegments({ok, late, late}));
      },
      {"segments[2].start", "strictly increasing"});
  LinearSegment bad = ok;
  bad.inertia[kHeave] = 0.0;
  expectThrowsMentioning([&] { LinearModel m(withSegments({bad})); },
                         {"segments[0].inertia[2]", "0", "> 0"});
  bad = ok;
  bad.damping[kRoll] = -1.0;
  expectThrowsMentioning([&] { LinearModel m(withSegments({bad})); },
                         {"segments[0].damping[3]", "-1", ">= 0"});
  bad = ok;
  bad.stiffness[kPitch] = nan;
  expectThrowsMentioning([&] { LinearModel m(withSegments({bad})); },
                         {"segments[0].stiffness[4]", "nan"});
  const LinearModel model(withSegments({ok}));
  expectThrowsMentioning([&] { model.calcMotion({-1.0}); }, {"times[0]", "-1", ">= 0"});
  // undamped resonance has no bounded particular solution
  const LinearModel resonant = rollOscillator(1.0, 0.0, 4.0, makeSine(1.0, kPi, 0.0, 0.0));
  expectThrowsMentioning([&] { resonant.calcMotion({1.0}); }, {"omega", "natural frequency"});
  // the box barge builder
  BoxBargeInput barge;
  barge.T = -1.0;
  expectThrowsMentioning([&] { buildBoxBarge(barge); }, {"T (m)", "-1", "> 0"});
  barge = BoxBargeInput{};
  barge.KG = 10.0;  // GM_T = 2.5 + 6.667 - 10 < 0
  expectThrowsMentioning([&] { buildBoxBarge(barge); }, {"GM_T", "> 0"});
  barge = BoxBargeInput{};
  BoxBargeCargo item;
  item.mass = 1e5;
  item.duration = -3.0;
  barge.cargo = {item};
  expectThrowsMentioning([&] { buildBoxBarge(barge); }, {"cargo[0].duration", "-3", ">= 0"});
  barge.cargo[0].duration = 0.0;
  barge.cargo[0].mass = nan;
  expectThrowsMentioning([&] { buildBoxBarge(barge); }, {"cargo[0].mass"});
}

}  // namespace
}  // namespace shipmotion
