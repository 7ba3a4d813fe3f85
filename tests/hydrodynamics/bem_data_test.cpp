// ctest-labels: unit
#include "src/hydrodynamics/bem_data.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace shipmotion {
namespace {

using Complex = std::complex<double>;

// omega = {0.5, 1, 2} rad/s; X[h][i](k) = (k + 1) (10 h + i - i (h + 1) (i + 1)): every
// node different, and linear interpolation of it is easy to do by hand
BemData excitationTable(const std::vector<double>& headings) {
  BemData data;
  data.file = "table.nc";
  data.omega = {0.5, 1.0, 2.0};
  data.headings = headings;
  for (std::size_t h = 0; h < headings.size(); ++h) {
    std::vector<ComplexVector6> row;
    for (int i = 0; i < 3; ++i) {
      ComplexVector6 x;
      const double hh = static_cast<double>(h);
      for (int k = 0; k < 6; ++k)
        x(k) = static_cast<double>(k + 1) * Complex(10.0 * hh + i, -(hh + 1.0) * (i + 1.0));
      row.push_back(x);
    }
    data.excitation.push_back(row);
  }
  return data;
}

// expects (k + 1) z in every dof k; by default within rounding (the interpolation is a few
// additions of numbers of order 10)
void expectScaled(const ComplexVector6& x, Complex z, double tolerance = 1e-12) {
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(x(k).real(), (k + 1) * z.real(), tolerance) << "dof " << k;
    EXPECT_NEAR(x(k).imag(), (k + 1) * z.imag(), tolerance) << "dof " << k;
  }
}

const std::vector<double> kFullCircle = {0.0, kPi / 2.0, kPi, 1.5 * kPi};

TEST(InterpolateExcitation, NodesAndLinearInFrequencyAndHeading) {
  const BemData data = excitationTable(kFullCircle);
  expectScaled(interpolateExcitation(data, 1.0, kPi / 2.0), Complex(11.0, -4.0));
  expectScaled(interpolateExcitation(data, 2.0, 1.5 * kPi), Complex(32.0, -12.0));
  // halfway in frequency (nodes i = 0, 1 at h = 0): (0 + 1) / 2, -(1 + 2) / 2
  expectScaled(interpolateExcitation(data, 0.75, 0.0), Complex(0.5, -1.5));
  // a quarter of the way from 1 to 2 rad/s at h = 2: 20 + 1.25, -3 (2 + 0.25)
  expectScaled(interpolateExcitation(data, 1.25, kPi), Complex(21.25, -6.75));
  // halfway in heading (h = 0, 1 at i = 2): (2 + 12) / 2, -(3 + 6) / 2
  expectScaled(interpolateExcitation(data, 2.0, kPi / 4.0), Complex(7.0, -4.5));
  // bilinear, h = 1.5 and i = 0.5: 15.5, -(2 + 4 + 3 + 6) / 4
  expectScaled(interpolateExcitation(data, 0.75, 0.75 * kPi), Complex(15.5, -3.75));
}

TEST(InterpolateExcitation, HeadingsWrapAroundTheCircle) {
  const BemData data = excitationTable(kFullCircle);
  // 7 pi / 4: halfway between the last heading (h = 3) and the first + 2 pi (h = 0), at
  // i = 1: (31 + 1) / 2, -(8 + 2) / 2
  const Complex across(16.0, -5.0);
  expectScaled(interpolateExcitation(data, 1.0, 1.75 * kPi), across);
  expectScaled(interpolateExcitation(data, 1.0, -0.25 * kPi), across);
  expectScaled(interpolateExcitation(data, 1.0, 3.75 * kPi), across);
  // several turns away (a heading that has been accumulated, not reduced): 10^-14 of
  // rounding per turn in the reduction
  expectScaled(interpolateExcitation(data, 1.0, 5.75 * kPi), across, 1e-11);
  expectScaled(interpolateExcitation(data, 1.0, -6.25 * kPi), across, 1e-11);
  // a quarter from 3 pi / 2 towards 2 pi at i = 0: 30 (0.75), -(4 (0.75) + 1 (0.25))
  expectScaled(interpolateExcitation(data, 0.5, 1.625 * kPi), Complex(22.5, -3.25));
  // whole turns land on the nodes
  expectScaled(interpolateExcitation(data, 1.0, 2.0 * kPi), Complex(1.0, -2.0));
  expectScaled(interpolateExcitation(data, 1.0, -0.5 * kPi), Complex(31.0, -8.0));
  expectScaled(interpolateExcitation(data, 1.0, 2.5 * kPi), Complex(11.0, -4.0));
  // a table from -pi to pi (both ends): pi and -pi are the same wave
  BemData symmetric = excitationTable({-kPi, 0.0, kPi});
  symmetric.excitation[2] = symmetric.excitation[0];
  expectScaled(interpolateExcitation(symmetric, 1.0, 3.0 * kPi), Complex(1.0, -2.0));
  expectScaled(interpolateExcitation(symmetric, 1.0, 1.5 * kPi), Complex(6.0, -3.0));
}

void expectOutside(const BemData& data, double omega, double heading, const char* what) {
  try {
    interpolateExcitation(data, omega, heading);
    ADD_FAILURE() << "no error for omega " << omega << ", heading " << heading;
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("table.nc"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_NE(message.find("outside"), std::string::npos) << message;
  }
}

TEST(InterpolateExcitation, OutsideTheDataIsAnError) {
  const BemData full = excitationTable(kFullCircle);
  expectOutside(full, 0.49, 0.0, "omega");
  expectOutside(full, 2.01, 0.0, "omega");
  // a half table (a symmetric body's 0 .. pi): the gap pi .. 2 pi is wider than its steps,
  // so the headings there are not covered (the mirror image is not this table's business)
  const BemData half = excitationTable({0.0, kPi / 2.0, kPi});
  expectOutside(half, 1.0, 1.5 * kPi, "heading");
  expectOutside(half, 1.0, -0.25 * kPi, "heading");
  expectOutside(half, 1.0, kPi + 1e-6, "heading");
  // within the 1e-9 rad slack the line is extended: 1e-10 rad of a slope ~ 60 per rad
  expectScaled(interpolateExcitation(half, 1.0, kPi + 1e-10), Complex(21.0, -6.0), 1e-8);
  expectScaled(interpolateExcitation(half, 1.0, -1e-10), Complex(1.0, -2.0), 1e-8);
  expectScaled(interpolateExcitation(half, 1.0, 2.5 * kPi), Complex(11.0, -4.0));
  // one heading: that heading only (modulo 2 pi)
  const BemData one = excitationTable({0.0});
  expectScaled(interpolateExcitation(one, 0.75, 2.0 * kPi), Complex(0.5, -1.5));
  expectOutside(one, 0.75, 0.1, "heading");
  // no diffraction part in the file
  EXPECT_THROW(interpolateExcitation(full, 1.0, 0.0, ExcitationPart::kDiffraction),
               std::invalid_argument);
}

TEST(InterpolateExcitation, DiffractionPartIsItsOwnTable) {
  BemData data = excitationTable(kFullCircle);
  data.diffraction = data.excitation;
  for (auto& row : data.diffraction)
    for (auto& x : row) x *= Complex(0.0, 2.0);
  // 2 i (16 - 5 i) = 10 + 32 i
  expectScaled(interpolateExcitation(data, 1.0, 1.75 * kPi, ExcitationPart::kDiffraction),
               Complex(10.0, 32.0));
}

Matrix3 cross(const Vector3& r) {
  Matrix3 s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

// the 6x6 matrix about a point O of a translational (added) mass m3 (3x3) concentrated at
// q plus a rotational inertia j3 about q, c = q - O, written from the kinetic energy: the
// point's velocity is v_O + w x c = v_O - S(c) w, its momentum p = m3 (v_O - S(c) w), the
// moment about O is c x p + j3 w:
//   [[m3, -m3 S(c)], [S(c) m3, j3 - S(c) m3 S(c)]]
Matrix6 lumpedMatrix(const Matrix3& m3, const Matrix3& j3, const Vector3& c) {
  Matrix6 m;
  m.block<3, 3>(0, 0) = m3;
  m.block<3, 3>(0, 3) = -m3 * cross(c);
  m.block<3, 3>(3, 0) = cross(c) * m3;
  m.block<3, 3>(3, 3) = j3 - cross(c) * m3 * cross(c);
  return m;
}

// a load F at q with a couple Mq, about O: [F; (q - O) x F + Mq]
ComplexVector6 loadAbout(const Eigen::Vector3cd& f, const Eigen::Vector3cd& mq, const Vector3& c) {
  ComplexVector6 x;
  x.head<3>() = f;
  x.tail<3>() = cross(c).cast<Complex>() * f + mq;
  return x;
}

TEST(ShiftReferencePoint, MatchesTheRigidBodyTransformOfALumpedBody) {
  // anisotropic and coupled on purpose, so that every block of the shift matters
  Matrix3 m3;
  m3 << 4.0e3, 0.3e3, -0.2e3, 0.3e3, 5.0e3, 0.1e3, -0.2e3, 0.1e3, 9.0e3;
  Matrix3 j3;
  j3 << 2.0e4, 0.1e4, 0.0, 0.1e4, 3.0e4, -0.2e4, 0.0, -0.2e4, 1.0e4;
  const Vector3 q(1.5, -0.7, -2.2);     // where the lumped body is, BEM frame
  const Vector3 p_old(0.4, 0.3, -0.5);  // the file's reference point
  const Vector3 p_new(-2.0, 1.1, 0.8);  // Bo, say
  const Eigen::Vector3cd f(Complex(1.0e4, -2.0e3), Complex(-3.0e3, 5.0e2), Complex(7.0e4, 1.0e3));
  const Eigen::Vector3cd mq(Complex(2.0e3, 0.0), Complex(0.0, -4.0e3), Complex(1.0e3, 1.0e3));

  BemData data;
  data.file = "lumped";
  data.reference_point = p_old;
  data.omega = {0.5, 1.0};
  data.added_mass = {lumpedMatrix(m3, j3, q - p_old), lumpedMatrix(2.0 * m3, j3, q - p_old)};
  data.radiation_damping = {lumpedMatrix(0.1 * m3, 0.3 * j3, q - p_old),
                            lumpedMatrix(0.2 * m3, 0.1 * j3, q - p_old)};
  data.added_mass_infinite = lumpedMatrix(0.5 * m3, j3, q - p_old);
  data.headings = {0.0};
  data.excitation = {{loadAbout(f, mq, q - p_old), loadAbout(2.0 * f, mq, q - p_old)}};
  data.diffraction = {{loadAbout(0.5 * f, mq, q - p_old), loadAbout(f, 0.0 * mq, q - p_old)}};

  shiftReferencePoint(data, p_new);
  const Vector3 c = q - p_new;
  EXPECT_EQ(data.reference_point, p_new);
  // products of numbers up to ~1e5 with lever arms of a few metres: relative rounding
  const auto expectMatrix = [](const Matrix6& got, const Matrix6& want, const char* name) {
    EXPECT_LT((got - want).norm(), 1e-12 * want.norm()) << name << "\n" << got << "\n" << want;
    EXPECT_LT((got - got.transpose()).norm(), 1e-12 * got.norm()) << name << " not symmetric";
  };
  expectMatrix(data.added_mass[0], lumpedMatrix(m3, j3, c), "A(0.5)");
  expectMatrix(data.added_mass[1], lumpedMatrix(2.0 * m3, j3, c), "A(1)");
  expectMatrix(data.radiation_damping[0], lumpedMatrix(0.1 * m3, 0.3 * j3, c), "B(0.5)");
  expectMatrix(data.radiation_damping[1], lumpedMatrix(0.2 * m3, 0.1 * j3, c), "B(1)");
  expectMatrix(*data.added_mass_infinite, lumpedMatrix(0.5 * m3, j3, c), "A_inf");
  const auto expectLoad = [](const ComplexVector6& got, const ComplexVector6& want,
                             const char* name) {
    EXPECT_LT((got - want).norm(), 1e-12 * want.norm()) << name << "\n" << got << "\n" << want;
  };
  expectLoad(data.excitation[0][0], loadAbout(f, mq, c), "X(0.5)");
  expectLoad(data.excitation[0][1], loadAbout(2.0 * f, mq, c), "X(1)");
  expectLoad(data.diffraction[0][0], loadAbout(0.5 * f, mq, c), "X_D(0.5)");
  expectLoad(data.diffraction[0][1], loadAbout(f, 0.0 * mq, c), "X_D(1)");

  // and back: the shift is a group action, so shifting to the old point gives the old data
  shiftReferencePoint(data, p_old);
  expectMatrix(data.added_mass[0], lumpedMatrix(m3, j3, q - p_old), "A(0.5) back");
}

}  // namespace
}  // namespace shipmotion
