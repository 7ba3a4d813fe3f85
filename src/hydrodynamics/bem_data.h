// Frequency-domain hydrodynamic coefficients of one rigid body, as a boundary-element (BEM)
// solver gives them (Capytaine, WAMIT), converted once at reading to shipmotion's
// conventions (PHYSICS.md sections 1 and 5):
//   - SI and dimensional (WAMIT's non-dimensional numbers are scaled at reading);
//   - 6-vectors and 6x6 matrices in the ship's order [surge, sway, heave, roll, pitch, yaw],
//     forces first, moments about `reference_point`; the BEM frame's axes are x forward,
//     y to port, z up with z = 0 on the calm free surface, as B's axes (both solvers use
//     right-handed axes with z up; the body's x axis is taken as x_B);
//   - matrix element (i, j) is the load in dof i due to the motion of dof j;
//   - the time factor e^(-i omega t) (Capytaine's): a wave whose elevation at the BEM
//     frame's origin is zeta(t) = Re(a e^(-i omega t)) exerts F(t) = Re(X a e^(-i omega t)).
//     WAMIT's e^(+i omega t) coefficients are complex-conjugated at reading. Check: at long
//     waves the heave excitation tends to C33 (real, positive), in phase with the elevation;
//   - wave headings as in PHYSICS.md (direction of travel, counter-clockwise from x).
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "src/core/conventions.h"

namespace shipmotion {

using ComplexVector6 = Eigen::Matrix<std::complex<double>, 6, 1>;

struct BemData {
  std::string file;                             // the file read (for messages)
  std::string format;                           // "capytaine" or "wamit"
  std::string body_name;                        // the body picked from the file
  double water_density = kDefaultWaterDensity;  // kg/m^3
  double gravity = kDefaultGravity;             // m/s^2
  double water_depth = 0.0;                     // m, infinity for deep water
  Vector3 reference_point = Vector3::Zero();    // m, in the BEM frame: moments about it

  std::vector<double> omega;                   // rad/s, > 0, strictly increasing
  std::vector<Matrix6> added_mass;             // kg, kg m, kg m^2; one per omega
  std::vector<Matrix6> radiation_damping;      // kg/s, kg m/s, kg m^2/s; one per omega
  std::optional<Matrix6> added_mass_infinite;  // A(omega -> infinity) when the file has it
  std::optional<Matrix6> added_mass_zero;      // A(omega -> 0) when the file has it

  std::vector<double> headings;  // rad, strictly increasing
  // [heading][omega], per unit wave amplitude (N/m, N m/m); empty when the file has none.
  // excitation = froude_krylov + diffraction where the file has both parts.
  std::vector<std::vector<ComplexVector6>> excitation;
  std::vector<std::vector<ComplexVector6>> froude_krylov;
  std::vector<std::vector<ComplexVector6>> diffraction;

  std::optional<Matrix6> hydrostatic_stiffness;  // N/m, N, N m (about reference_point)

  std::vector<std::string> warnings;  // e.g. the coupling to other bodies that was dropped
};

// Which body of a multi-body file: by its name in the file, or by its index counted from 1
// (the first body is 1, as WAMIT numbers them).
struct BemBodySelector {
  std::string name;  // empty: use index
  int index = 1;     // >= 1
};

// the same data about another point p_new (in the BEM frame): with r = p_old - p_new,
// forces unchanged, moments M_new = M_old + r x F; velocities v_old = v_new + w x r, so
// matrices become H^T M H and vectors H^T X with H = [[I, -S(r)], [0, I]] (S(r) y = r x y).
void shiftReferencePoint(BemData& data, const Vector3& p_new);

// checks what every reader guarantees (sizes, omega > 0 and strictly increasing, headings
// strictly increasing, every number finite); throws std::invalid_argument naming the file
// and the variable. `what` names each variable as the file calls it.
void checkBemData(const BemData& data);

// excitation per unit amplitude at omega (rad/s) and heading (rad), linear in omega and in
// heading between the tabulated ones (one heading: that heading only, within 1e-9 rad).
// Headings are taken modulo 2 pi; a heading between the last and the first + 2 pi is
// interpolated between those two when the table goes round the circle (that gap no wider
// than the table's widest heading step), else it is outside the data.
// part: the total excitation, or only the diffraction part. A frequency or heading outside
// the data throws std::invalid_argument naming the value and the range.
enum class ExcitationPart { kTotal, kDiffraction };
ComplexVector6 interpolateExcitation(const BemData& data, double omega, double heading,
                                     ExcitationPart part = ExcitationPart::kTotal);

// A(omega) and B(omega), linear between tabulated frequencies; omega inside the table.
Matrix6 interpolateAddedMass(const BemData& data, double omega);
Matrix6 interpolateRadiationDamping(const BemData& data, double omega);

}  // namespace shipmotion
