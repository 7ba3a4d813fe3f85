// ctest-labels: analytic
// The frequency-domain model against hand-built cases: a 1-DOF heave oscillator in real
// arithmetic, a coupled 2-DOF solve by Cramer's rule, and the restoring matrix of the box
// barge against its closed-form hydrostatics.
#include "src/analytic/frequency_domain_model.h"

#include <cmath>
#include <complex>
#include <memory>

#include <gtest/gtest.h>

#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

// constant coefficients over 0.2 .. 3 rad/s, one heading (0): heave excitation F0 (real,
// in phase with the elevation at O), everything else zero
std::shared_ptr<BemData> constantData(double A33, double B33, double F0) {
  auto data = std::make_shared<BemData>();
  data->omega = {0.2, 3.0};
  data->headings = {0.0};
  Matrix6 A = Matrix6::Zero(), B = Matrix6::Zero();
  A(kHeave, kHeave) = A33;
  B(kHeave, kHeave) = B33;
  data->added_mass = {A, A};
  data->radiation_damping = {B, B};
  ComplexVector6 X = ComplexVector6::Zero();
  X(kHeave) = F0;
  data->excitation = {{X, X}};
  return data;
}

// two regular components of a heave oscillator (m, A33, B33, C33, F0): the sum of
// a_j |H_j| cos(k_j x_O + eps_j - omega_j t + phi_j) with |H| = F0 / sqrt(D^2 + (omega B)^2),
// D = C - omega^2 (m + A), phi = atan2(omega B, D) (the response lags the force by
// atan2(-omega B, D) in e^(+i omega t) terms: e^(-i omega t) flips the sign of the phase)
TEST(FrequencyDomainModel, OneDofHeaveMatchesTheRealArithmeticClosedForm) {
  const double m = 2.0e5, A33 = 8.0e4, B33 = 3.0e4, C33 = 7.7e5, F0 = 6.0e5;
  FrequencyDomainInput in;
  in.data = constantData(A33, B33, F0);
  in.mass = m * Matrix6::Identity();  // the other dofs free, unforced: they stay at rest
  in.stiffness(kHeave, kHeave) = C33;
  in.p_WO = Vector3(3.0, -1.0, 0.0);
  WaveComponent c1, c2;
  c1.amplitude = 0.4;
  c1.omega = 1.2;
  c1.wave_number = 1.2 * 1.2 / 9.81;
  c1.phase = 0.7;
  c2.amplitude = 0.15;
  c2.omega = 2.1;  // above resonance sqrt(C / (m + A)) = 1.66 rad/s: phase past 90 deg
  c2.wave_number = 2.1 * 2.1 / 9.81;
  c2.heading = 0.0;
  c2.phase = -2.0;
  in.components = {c1, c2};
  const FrequencyDomainModel model(in);
  EXPECT_EQ(model.getSkipped(), 0);
  EXPECT_DOUBLE_EQ(model.getLongestPeriod(), 2.0 * kPi / 1.2);
  for (double t : {0.0, 1.3, 7.9, 40.25}) {
    double expected = 0.0;
    for (const WaveComponent& c : {c1, c2}) {
      const double D = C33 - c.omega * c.omega * (m + A33), W = c.omega * B33;
      const double gain = F0 / std::sqrt(D * D + W * W), phi = std::atan2(W, D);
      expected += c.amplitude * gain * std::cos(c.wave_number * 3.0 + c.phase - c.omega * t + phi);
    }
    const Vector6 eta = model.calcMotion(t);
    EXPECT_NEAR(eta[kHeave], expected, 1e-10) << t;  // m: amplitudes ~1 m, round-off
    for (int i : {kSurge, kSway, kRoll, kPitch, kYaw}) EXPECT_EQ(eta[i], 0.0) << i;
  }
}

// a component outside the data gets no response and is counted, as in the simulation
TEST(FrequencyDomainModel, ComponentOutsideTheDataIsLeftOut) {
  FrequencyDomainInput in;
  in.data = constantData(1.0, 1.0, 1.0);
  in.mass = Matrix6::Identity();
  WaveComponent c;
  c.amplitude = 1.0;
  c.omega = 5.0;
  in.components = {c};
  const FrequencyDomainModel model(in);
  EXPECT_EQ(model.getSkipped(), 1);
  EXPECT_EQ(model.getLongestPeriod(), 0.0);
  EXPECT_TRUE(model.calcMotion(1.0).isZero(0.0));
}

// surge and pitch coupled through A15, B15 and a restoring C55: the 6x6 complex solve against
// Cramer's rule on the 2x2 block, written out here
TEST(FrequencyDomainModel, CoupledSolveMatchesCramersRule) {
  using cd = std::complex<double>;
  Matrix6 M = Matrix6::Identity(), A = Matrix6::Zero(), B = Matrix6::Zero(), C = Matrix6::Zero();
  M(kSurge, kSurge) = 3.0e5;
  M(kPitch, kPitch) = 2.0e7;
  A(kSurge, kSurge) = 1.0e5;
  A(kSurge, kPitch) = A(kPitch, kSurge) = -4.0e5;
  A(kPitch, kPitch) = 3.0e6;
  B(kSurge, kSurge) = 2.0e4;
  B(kSurge, kPitch) = B(kPitch, kSurge) = 5.0e4;
  B(kPitch, kPitch) = 4.0e5;
  C(kPitch, kPitch) = 6.0e7;
  ComplexVector6 F = ComplexVector6::Zero();
  F(kSurge) = cd(2.0e5, -1.0e5);
  F(kPitch) = cd(-3.0e5, 4.0e5);
  const double w = 0.9;
  const auto h = [&](int i, int j) {
    return cd(C(i, j) - w * w * (M(i, j) + A(i, j)), -w * B(i, j));
  };
  const cd a = h(kSurge, kSurge), b = h(kSurge, kPitch), c = h(kPitch, kSurge),
           d = h(kPitch, kPitch);
  const cd det = a * d - b * c;
  const cd x1 = (F(kSurge) * d - b * F(kPitch)) / det, x5 = (a * F(kPitch) - c * F(kSurge)) / det;
  const ComplexVector6 X = solveFrequencyResponse(M, A, B, C, F, w);
  EXPECT_NEAR(std::abs(X(kSurge) - x1), 0.0, 1e-12 * std::abs(x1));
  EXPECT_NEAR(std::abs(X(kPitch) - x5), 0.0, 1e-12 * std::abs(x5));
  for (int i : {kSway, kHeave, kRoll, kYaw}) EXPECT_EQ(X(i), cd(0.0)) << i;
  // a dof with nothing at all: singular, said so
  Matrix6 M0 = M;
  M0(kYaw, kYaw) = 0.0;
  EXPECT_THROW(solveFrequencyResponse(M0, A, B, C, F, w), std::invalid_argument);
}

// the box barge about G: C33 = rho g L B, C44 = rho g V GM_T, C55 = rho g V GM_L, no
// coupling; about a point d aft of G (x_P = -d): C35 = -rho g A_wp (x_F - x_P) = -rho g A d,
// C46 = -rho g V x'_C + m g x'_G = 0 (x_C = x_G), C55 gains rho g A d^2
TEST(FrequencyDomainModel, RestoringMatrixOfTheBoxBargeMatchesItsHydrostatics) {
  const testing::BoxBarge box;
  const HullMesh mesh = makeBoxHull(box.L, box.B, box.D);
  const HullPose pose = box.equilibrium();
  const SubmergedProperties submerged = computeSubmerged(mesh, pose);
  const Vector3 p_WG(0.0, 0.0, box.KG - box.T);
  const Matrix6 C = calcRestoringMatrix(submerged, box.mass(), p_WG, p_WG, box.rho, box.g);
  EXPECT_NEAR(C(kHeave, kHeave), box.C33(), 1e-9 * box.C33());
  EXPECT_NEAR(C(kRoll, kRoll), box.C44(), 1e-9 * box.C44());
  EXPECT_NEAR(C(kPitch, kPitch), box.C55(), 1e-9 * box.C55());
  Matrix6 off = C;
  off(kHeave, kHeave) = off(kRoll, kRoll) = off(kPitch, kPitch) = 0.0;
  EXPECT_LT(off.cwiseAbs().maxCoeff(), 1e-9 * box.C33());
  const double d = 7.0, A_wp = box.L * box.B;
  const Matrix6 Cp =
      calcRestoringMatrix(submerged, box.mass(), p_WG, p_WG - Vector3(d, 0, 0), box.rho, box.g);
  EXPECT_NEAR(Cp(kHeave, kPitch), -box.rho * box.g * A_wp * d, 1e-9 * box.C33() * d);
  EXPECT_NEAR(Cp(kPitch, kHeave), Cp(kHeave, kPitch), 1e-9 * box.C33() * d);
  EXPECT_NEAR(Cp(kPitch, kPitch), box.C55() + box.rho * box.g * A_wp * d * d, 1e-9 * box.C55());
  EXPECT_NEAR(Cp(kRoll, kYaw), 0.0, 1e-9 * box.C44());
}

}  // namespace
}  // namespace shipmotion
