// Frames, units and signs of shipmotion (PHYSICS.md section 1), written down once.
//
// SI everywhere inside. Degrees, knots and tonnes only at input/output, named so
// (heel_deg, mass_t).
//
// Frames:
//   W  world (Simbody Ground): origin on the calm free surface, z_W up, water below z = 0,
//      gravity -g z_W.
//   B  hull body frame: origin Bo at midship, on the centreline, on the baseline (keel);
//      x_B to the bow, y_B to port, z_B up.
// Motions:
//   eta = [x, y, z, roll, pitch, yaw] of Bo in W; nu = [u, v, w, p, q, r] expressed in B.
//   Positive roll = starboard side down, positive pitch = bow down, positive yaw = bow to
//   port (all right-handed about x_B, y_B, z_B). Attitude R_WB = Rz(yaw) Ry(pitch) Rx(roll).
// 6-vectors:
//   the ship's loads are [force; moment] (Fx, Fy, Fz, Mx, My, Mz) in B, moment about Bo;
//   Simbody's SpatialVec is [torque; force] in Ground, and a Free mobilizer's speeds are
//   [w_WB; v_WBo] in Ground. This header holds the only conversions between the two.
#pragma once

#include <stdexcept>

#include <SimTKcommon.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shipmotion {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDefaultWaterDensity = 1025.0;  // kg/m^3, sea water
constexpr double kDefaultGravity = 9.81;         // m/s^2

constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

// index of each degree of freedom in eta, nu and in a ship 6-vector [force; moment].
enum Dof : int { kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4, kYaw = 5 };

inline Vector3 toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
inline SimTK::Vec3 toSimTK(const Vector3& v) { return {v.x(), v.y(), v.z()}; }
inline Matrix3 toEigen(const SimTK::Mat33& m) {
  Matrix3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = m(i, j);
  return out;
}
inline Matrix3 toEigen(const SimTK::Rotation& R) { return toEigen(R.asMat33()); }
// a State's vectors (q, u, y and their derivatives), element for element: one copy of a
// contiguous block (as a State's are), where SimTK::Vector's operator[] is a call into
// SimTKcommon per element
inline Eigen::VectorXd toEigenVector(const SimTK::Vector& v) {
  if (v.hasContiguousData())
    return Eigen::Map<const Eigen::VectorXd>(v.getContiguousScalarData(), v.size());
  Eigen::VectorXd out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
  return out;
}
// `to` takes v's values; a bug (std::logic_error) unless it has v's size
inline void copyToSimTKVector(const Eigen::Ref<const Eigen::VectorXd>& v, SimTK::Vector& to) {
  if (v.size() != to.size()) throw std::logic_error("copyToSimTKVector: the sizes differ");
  if (to.hasContiguousData()) {
    Eigen::Map<Eigen::VectorXd>(to.updContiguousScalarData(), to.size()) = v;
    return;
  }
  for (int i = 0; i < to.size(); ++i) to[i] = v[i];
}
inline SimTK::Vector toSimTKVector(const Eigen::VectorXd& v) {
  SimTK::Vector out(static_cast<int>(v.size()));
  copyToSimTKVector(v, out);
  return out;
}
// R must be orthonormal (as every R_WB here is); re-orthonormalised to round-off.
inline SimTK::Rotation toSimTKRotation(const Matrix3& R) {
  const SimTK::Mat33 m(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                       R(2, 2));
  return SimTK::Rotation(m);
}

// attitude R_WB from roll, pitch, yaw (rad): R_WB = Rz(yaw) Ry(pitch) Rx(roll).
inline SimTK::Rotation rotationFromRollPitchYaw(double roll, double pitch, double yaw) {
  return SimTK::Rotation(SimTK::BodyRotationSequence, yaw, SimTK::ZAxis, pitch, SimTK::YAxis, roll,
                         SimTK::XAxis);
}

// [roll, pitch, yaw] (rad) of R_WB; pitch in [-pi/2, pi/2].
inline Vector3 rollPitchYawFromRotation(const SimTK::Rotation& R_WB) {
  const SimTK::Vec3 zyx = R_WB.convertThreeAxesRotationToThreeAngles(
      SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis);
  return {zyx[2], zyx[1], zyx[0]};
}
// the same of an R_WB already orthonormal to round-off (from Simbody's body rotation or
// from a quaternion, as every HullMotion's): not re-orthonormalised first, which would
// cost more than the angles
inline Vector3 rollPitchYawFromRotation(const Matrix3& R_WB) {
  const SimTK::Mat33 m(R_WB(0, 0), R_WB(0, 1), R_WB(0, 2), R_WB(1, 0), R_WB(1, 1), R_WB(1, 2),
                       R_WB(2, 0), R_WB(2, 1), R_WB(2, 2));
  return rollPitchYawFromRotation(SimTK::Rotation(m, true));
}

// ship load [force; moment about Bo] in B -> Simbody SpatialVec [torque; force] in W,
// still applied at Bo.
inline SimTK::SpatialVec spatialForceInGround(const Vector6& tau_Bo_B,
                                              const SimTK::Rotation& R_WB) {
  const SimTK::Vec3 f_B(tau_Bo_B[0], tau_Bo_B[1], tau_Bo_B[2]);
  const SimTK::Vec3 m_B(tau_Bo_B[3], tau_Bo_B[4], tau_Bo_B[5]);
  return {R_WB * m_B, R_WB * f_B};
}

// Simbody SpatialVec [torque; force] in W at Bo -> ship load [force; moment about Bo] in B.
inline Vector6 shipLoadInBody(const SimTK::SpatialVec& F_Bo_W, const SimTK::Rotation& R_WB) {
  const SimTK::Vec3 m_B = ~R_WB * F_Bo_W[0];
  const SimTK::Vec3 f_B = ~R_WB * F_Bo_W[1];
  Vector6 tau;
  tau << f_B[0], f_B[1], f_B[2], m_B[0], m_B[1], m_B[2];
  return tau;
}

// Free mobilizer speeds [w_WB; v_WBo] in W -> nu = [u v w p q r] in B.
inline Vector6 nuFromFreeSpeeds(const SimTK::Vec3& w_WB_W, const SimTK::Vec3& v_WBo_W,
                                const SimTK::Rotation& R_WB) {
  const SimTK::Vec3 v_B = ~R_WB * v_WBo_W;
  const SimTK::Vec3 w_B = ~R_WB * w_WB_W;
  Vector6 nu;
  nu << v_B[0], v_B[1], v_B[2], w_B[0], w_B[1], w_B[2];
  return nu;
}

// nu = [u v w p q r] in B -> Free mobilizer speeds [w_WB; v_WBo] in W.
inline SimTK::SpatialVec freeSpeedsFromNu(const Vector6& nu, const SimTK::Rotation& R_WB) {
  const SimTK::Vec3 v_B(nu[0], nu[1], nu[2]);
  const SimTK::Vec3 w_B(nu[3], nu[4], nu[5]);
  return {R_WB * w_B, R_WB * v_B};
}

// skew-symmetric matrix S(a) with S(a) b = a x b.
inline Matrix3 skew(const Vector3& a) {
  Matrix3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

}  // namespace shipmotion
