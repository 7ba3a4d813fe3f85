// ctest-labels: analytic
// The paper-figure reproduction (src/paper/paper_figures.h): model C, the Simbody box
// barge of the study case, against the free body of model A at early time and
// against the static heel at late time; the Fig. 3 trend in all three models;
// the scenario program end to end.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "src/core/output_files.h"
#include "src/paper/paper_figures.h"
#include "tests/support/report_numbers.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

// the study case's numbers by formula (PHYSICS.md sections 2 and 4),
// independent of the code: lightship m = rho V on the 250 x 32 m box at T
// = 12.5 m, KG = 11 m; P = 50 t at y = -10 m, z = 15 m; k_xx = 0.35 B; L_x =
// 0.2 L_xx; roll damping ratio 0.05 of the loaded condition.
struct StudyFormulas {
  double rho = 1025.0, g = 9.81, V = 1.0e5, B = 32.0, T = 12.5, KG = 11.0;
  double P = 5.0e4, y = -10.0, z = 15.0, M_kr = 5.0e5, zeta = 0.05;
  double L() const { return V / (B * T); }
  double m() const { return rho * V; }
  double L_xx() const { return m() * std::pow(0.35 * B, 2); }
  // heeling moment: M_kr plus the cargo weight's -P g y (starboard cargo heels
  // starboard down)
  double moment() const { return M_kr - P * g * y; }
  // model A's roll inertia: L_xx + L_x + the cargo's parallel-axis term about
  // the lightship G
  double inertiaA() const { return 1.2 * L_xx() + P * (y * y + (z - KG) * (z - KG)); }
  // loaded condition: C44 = rho g V' GM_T'
  double C44() const {
    const double delta = m() + P;
    const double T1 = delta / (rho * L() * B);
    const double KG1 = (m() * KG + P * z) / delta;
    const double GM1 = T1 / 2 + B * B / (12 * T1) - KG1;
    return g * delta * GM1;
  }
  double omega() const { return std::sqrt(C44() / inertiaA()); }
  double staticHeel() const { return moment() / C44(); }
};

// step response of the damped oscillator against the free body at small t
// (series of PHYSICS.md's step formula): theta / theta_A = 1 - delta, delta =
// (omega t)^2 (1 - 4 zeta^2) / 12 + 2 zeta omega t / 3 + O((omega t)^3).
double earlyDeficit(double omega, double zeta, double t) {
  const double wt = omega * t;
  return wt * wt * (1 - 4 * zeta * zeta) / 12 + 2 * zeta * wt / 3;
}

TEST(PaperFigures, ModelAOfFig1IsTheFreeBody) {
  const StudyFormulas f;
  const PaperStudyAssumptions a;
  const StudyFigure fig = studyRollVsHeelingMoment(a, {f.M_kr}, {f.P});
  const double expected = f.moment() * a.t_star * a.t_star / (2 * f.inertiaA());
  EXPECT_NEAR(fig.curves[0].theta_a[0], expected, 1e-10 * expected);
}

TEST(PaperFigures, ModelCAtEarlyTimeIsModelALessTheRestoringDeficit) {
  const StudyFormulas f;
  const PaperStudyAssumptions a;
  const PaperSimulationAssumptions s;
  const MotionHistory c = simulatePaperCase(a, makeStudyCase(a), s, 1.0, 0.5);
  ASSERT_EQ(c.time.size(), 3u);
  for (size_t i = 1; i < c.time.size(); ++i) {
    const double t = c.time[i];
    const double theta_A = f.moment() * t * t / (2 * f.inertiaA());
    const double delta = earlyDeficit(f.omega(), f.zeta, t);
    const double ratio = c.eta[i][kRoll] / theta_A;
    // C below the free body, by the deficit the restoring and the damping
    // predict. The tolerance: 2 % of delta for the O((omega t)^3) remainder (1
    // % at t = 1 s), plus P / (m + P) = 4.9e-4 for the moment arm: A takes the
    // cargo's lever about the lightship G, C turns about the combined G, 10 P /
    // (m + P) = 4.9 mm nearer the cargo (partly offset by the heave added mass
    // acting at the lightship G); the inertia differences (the cargo's own
    // block, ~1e-5) are smaller still
    EXPECT_LT(ratio, 1.0) << "t = " << t;
    EXPECT_NEAR(ratio, 1.0 - delta, 0.02 * delta + f.P / (f.m() + f.P)) << "t = " << t;
  }
}

TEST(PaperFigures, ModelCLateMeanRollIsTheStaticHeelOfModelB) {
  const StudyFormulas f;
  const PaperStudyAssumptions a;
  PaperSimulationAssumptions s;
  const double duration = 200.0, dt = 0.1;
  const MotionHistory c = simulatePaperCase(a, makeStudyCase(a), s, duration, dt);
  ASSERT_NEAR(c.time.back(), duration, 1e-9);
  // model B's static heel is the small-angle formula tan(phi) ~ phi = M /
  // (Delta' g GM_T')
  const BoxBargeModel barge = buildBoxBarge(makePaperBoxBargeInput(a, makeStudyCase(a)));
  const double theta_st = f.staticHeel();
  EXPECT_NEAR(f.moment() / barge.conditions.back().segment.stiffness[kRoll], theta_st,
              1e-9 * theta_st);
  // the mean over the last damped period, by the trapezoidal rule. For the
  // oscillator integrating I x'' + c x' + C x = C x_st over a window W gives
  // mean - x_st = -(I dx' + c dx) / (C W): with amplitude a_t at the window it
  // is about zeta a_t, a_t = x_st e^(-zeta omega t0) / sqrt(1 - zeta^2); twice
  // that is allowed, plus 1e-4 x_st for the wall-sided term BM tan^2 / (2 GM) ~
  // 1e-5 and the sampling
  const double omega_d = f.omega() * std::sqrt(1 - f.zeta * f.zeta);
  const double t0 = duration - 2 * kPi / omega_d;
  const double amplitude =
      theta_st * std::exp(-f.zeta * f.omega() * t0) / std::sqrt(1 - f.zeta * f.zeta);
  const double tolerance = 2 * f.zeta * amplitude + 1e-4 * theta_st;
  const auto mean = [&](const MotionHistory& h) {
    double sum = 0, width = 0;
    for (size_t i = 1; i < h.time.size(); ++i) {
      if (h.time[i - 1] < t0) continue;
      const double h_i = h.time[i] - h.time[i - 1];
      sum += 0.5 * h_i * (h.eta[i - 1][kRoll] + h.eta[i][kRoll]);
      width += h_i;
    }
    return sum / width;
  };
  EXPECT_NEAR(mean(c), theta_st, tolerance);
  const StudyTimeHistories ab = studyTimeHistories(a, c.time);
  EXPECT_NEAR(mean(ab.model_b), theta_st, tolerance);
  EXPECT_NEAR(mean(c), mean(ab.model_b), tolerance);
  // and the heave of G settles at the sinkage P / (rho A_wp) (heave damping
  // 0.2: at rest)
  EXPECT_NEAR(c.eta.back()[kHeave], -f.P / (f.rho * f.L() * f.B),
              1e-3 * f.P / (f.rho * f.L() * f.B));
}

TEST(PaperFigures, Fig3RollFallsWithAddedInertiaInAllThreeModels) {
  const PaperStudyAssumptions a;
  PaperSimulationAssumptions s;
  s.fig4_duration = 1.0;
  const PaperFiguresResult r = computePaperFigures(a, s);
  const PaperFigure& fig = r.fig3;
  ASSERT_EQ(fig.study.curves.size(), 3u);
  int compared_c = 0;
  for (size_t i = 1; i < fig.study.curves.size(); ++i) {
    const StudyCurve& lower = fig.study.curves[i - 1];
    const StudyCurve& upper = fig.study.curves[i];
    ASSERT_GT(upper.parameter, lower.parameter);
    for (size_t k = 0; k < upper.x.size(); ++k) {
      EXPECT_LT(upper.theta_a[k], lower.theta_a[k]) << "A, L_xx = " << upper.x[k];
      EXPECT_LT(upper.theta_b[k], lower.theta_b[k]) << "B, L_xx = " << upper.x[k];
      if (std::isfinite(fig.theta_c[i][k]) && std::isfinite(fig.theta_c[i - 1][k])) {
        EXPECT_LT(fig.theta_c[i][k], fig.theta_c[i - 1][k]) << "C, L_xx = " << upper.x[k];
        ++compared_c;
      }
    }
  }
  EXPECT_GE(compared_c, 6);
  // eq. (3): theta(t*) = M t*^2 / (2 (L_xx + L_x + m_c d^2)) for each point of
  // model A
  const StudyFormulas f;
  for (const StudyCurve& curve : fig.study.curves) {
    for (size_t k = 0; k < curve.x.size(); ++k) {
      const double I =
          curve.x[k] + curve.parameter + f.P * (f.y * f.y + (f.z - f.KG) * (f.z - f.KG));
      const double expected = f.moment() * a.t_star * a.t_star / (2 * I);
      EXPECT_NEAR(curve.theta_a[k], expected, 1e-10 * expected);
    }
  }
}

int runProgram(const std::string& arguments, const std::string& stdout_path) {
  const std::string command = "./paper_figures " + arguments + " >" + stdout_path + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PaperFiguresProgram, WritesTheReportAndOneCsvPerFigure) {
  namespace fs = std::filesystem;
  // built with this test (tests/CMakeLists.txt): its absence is a build error, not a skip
  ASSERT_TRUE(fs::exists("paper_figures")) << "./paper_figures is missing from the build folder";
  const fs::path dir = ::shipmotion::testing::testTempRoot() / "shipmotion_paper_figures_test";
  fs::remove_all(dir);
  const std::string log = (dir.string() + ".log");
  ASSERT_EQ(runProgram("--out " + dir.string() + " --fig4-duration 30", log), 0) << readFile(log);
  // prints the report's path
  std::string printed = readFile(log);
  EXPECT_NE(printed.find((dir / "report.html").string()), std::string::npos) << printed;
  const std::string report = readFile((dir / "report.html").string());
  EXPECT_NE(report.find("Fig. 1"), std::string::npos);
  EXPECT_NE(report.find("Fig. 4"), std::string::npos);
  EXPECT_NE(report.find("<html"), std::string::npos);
  // the run report's number formats and units in the headings (src/output/report_format.h)
  for (const std::string& bad : ::shipmotion::testing::checkReportNumbers(report))
    ADD_FAILURE() << "paper report.html: " << bad;
  const std::vector<std::string> headers = {
      "P_t,M_kr_N_m,theta_a_deg,theta_b_deg,theta_c_deg",
      "rho_kg_m3,V_m3,theta_a_deg,theta_a_as_written_deg,theta_b_deg,theta_c_"
      "deg",
      "L_x_kg_m2,L_xx_kg_m2,theta_a_deg,theta_b_deg,theta_c_deg",
      "time_s,roll_a_deg,roll_b_deg,roll_c_deg,heave_a_m,heave_b_m,heave_c_m,"
      "pitch_a_deg,"
      "pitch_b_deg,pitch_c_deg,yaw_a_deg,yaw_b_deg,yaw_c_deg"};
  const std::vector<std::string> names = paperFigureCsvNames();
  ASSERT_EQ(names.size(), headers.size());
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string text = readFile((dir / names[i]).string());
    EXPECT_EQ(text.substr(0, text.find('\n')), headers[i]) << names[i];
    const CsvTable table = CsvTable::parse(text, names[i]);
    EXPECT_GT(table.getRowCount(), 10u) << names[i];
  }
  // Fig. 4 over 30 s every 0.25 s
  EXPECT_EQ(CsvTable::parse(readFile((dir / names[3]).string()), names[3]).getRowCount(), 121u);
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(PaperFiguresProgram, BadArgumentsExitWithTwo) {
  namespace fs = std::filesystem;
  // built with this test (tests/CMakeLists.txt): its absence is a build error, not a skip
  ASSERT_TRUE(fs::exists("paper_figures")) << "./paper_figures is missing from the build folder";
  const std::string log =
      (::shipmotion::testing::testTempRoot() / "shipmotion_paper_figures_bad.log").string();
  EXPECT_EQ(runProgram("--bogus", log), 2);
  EXPECT_NE(readFile(log).find("unknown argument '--bogus'"), std::string::npos) << readFile(log);
  EXPECT_EQ(runProgram("--out", log), 2);
  EXPECT_NE(readFile(log).find("--out needs a value"), std::string::npos);
  EXPECT_EQ(runProgram("--fig4-duration -3", log), 2);
  EXPECT_NE(readFile(log).find("--fig4-duration '-3' is invalid"), std::string::npos);
  EXPECT_EQ(runProgram("--help", log), 0);
  EXPECT_NE(readFile(log).find("usage: paper_figures"), std::string::npos);
  fs::remove(log);
}

}  // namespace
}  // namespace shipmotion
