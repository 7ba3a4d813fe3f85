// Model A: the paper's analytical model as written (paper eqs. 1-3; PHYSICS.md sections 2-3).
//
// Each axis is integrated on its own (no coupling), with right-hand sides known as functions
// of time:
//   (m + m_x) dv_x/dt = F_x1 + F_x2
//   (m + m_y) dv_y/dt = F_y1 + F_y2
//   (m + m_z) dv_z/dt = rho g V - F_g - sum P_n + F_z1 + F_z2
//   (L_xx + L_x) dw_x/dt = M_kr   - rho g V x1 + sum P_n x2n + M_x1 + M_x2
//   (L_yy + L_y) dw_y/dt = M_diff - rho g V y1 + sum P_n y2n + M_y1 + M_y2
//   (L_zz + L_z) dw_z/dt = M_z    - rho g V z1 + sum P_n z2n + M_z1 + M_z2
// velocities by eq. (2), v(t) = int_0^t f/(m+m_a) dtau, and displacements by eq. (3),
// x(t) = int_0^t (t - tau) f/(m+m_a) dtau, zero initial state. The restoring levers x1, y1, z1
// and the resistance F_1, M_1 are prescribed functions of time, not of the state: the model
// holds only while they stay near their initial values (the early-time asymptote).
//
// Mass and inertias vary with the cargo on board (PHYSICS.md section 2): m(t) = m + sum m_n(t),
// L_xx(t) = L_xx + sum m_n(t) (k_xx,n^2 + y_n^2 + z_n^2) and likewise (own block inertia plus
// parallel-axis term about G). Cargo placed on board moves with the hull, so m(t) dv/dt = F.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "src/analytic/motion_history.h"
#include "src/core/conventions.h"
#include "src/core/time_function.h"

namespace shipmotion {

// the paper's cargo lever arms x2n, y2n, z2n (m): P_n x2n is the roll moment, P_n y2n the
// pitch moment, P_n z2n the yaw moment of the cargo weight about the axes through G.
struct PaperLeverArms {
  double x2n = 0.0;
  double y2n = 0.0;
  double z2n = 0.0;
};

// lever arms of a weight at p_GC = (x_n, y_n, z_n) (m, from G, B axes). the project's signs
// (PHYSICS.md section 1, positive roll = starboard down, positive pitch = bow down): a weight
// -P z_B at (x_n, y_n) has roll moment -P y_n and pitch moment +P x_n, so x2n = -y_n and
// y2n = +x_n. a vertical weight has no moment about the vertical axis: z2n = 0 (the paper's
// z2n term stays an input for loads that do have one).
PaperLeverArms leverArmsFromPosition(const Vector3& p_GC);

struct PaperCargoItem {
  TimeFunctionPtr weight;  // P_n(t), weight supported by the hull (N); e.g. a crane hand-over ramp
  PaperLeverArms lever;    // x2n, y2n, z2n (m)
  // cargo mass on board m_n(t) (kg); null means P_n(t)/g.
  TimeFunctionPtr mass;
  Vector3 p_GC = Vector3::Zero();  // centre of the item from G, B axes (m), for the parallel axis
  Vector3 size = Vector3::Zero();  // block dimensions (m) for the item's own inertia; 0 = point
};

// all terms of eqs. (1)-(3), named as in the paper. null time functions are zero.
struct PaperModelInput {
  double m = 0.0;                             // vessel (lightship) mass (kg)
  double m_x = 0.0, m_y = 0.0, m_z = 0.0;     // added masses of water (kg)
  double L_xx = 0.0, L_yy = 0.0, L_zz = 0.0;  // central moments of inertia of the vessel (kg m^2)
  double L_x = 0.0, L_y = 0.0, L_z = 0.0;     // added moments of inertia of water (kg m^2)
  double rho = kDefaultWaterDensity;          // water density (kg/m^3)
  double g = kDefaultGravity;                 // gravity (m/s^2)
  double V = 0.0;                             // volumetric displacement (m^3), >= 0
  std::optional<double> F_g;                  // vessel weight (N); unset means m g
  double x1 = 0.0, y1 = 0.0, z1 = 0.0;        // restoring levers B - G (m), held at initial values
  std::vector<PaperCargoItem> cargo;
  // resistance (F_1, M_1) and disturbing (F_2, M_2) forces (N) and moments (N m)
  TimeFunctionPtr F_x1, F_y1, F_z1, M_x1, M_y1, M_z1;
  TimeFunctionPtr F_x2, F_y2, F_z2, M_x2, M_y2, M_z2;
  TimeFunctionPtr M_kr;    // heeling moment of external forces (N m)
  TimeFunctionPtr M_diff;  // trimming moment of external forces (N m)
  TimeFunctionPtr M_z;     // external moment about z (N m)
};

struct PaperModelOptions {
  double rel_tol = 1e-10;  // quadrature relative tolerance (continuously varying mass only)
  // quadrature absolute tolerance on the acceleration (m/s^2 or rad/s^2): v to abs_tol h,
  // x to abs_tol h^2 over each interval of length h
  double abs_tol = 0.0;
  int max_evaluations_per_interval = 200000;
};

struct PaperModelResult {
  // eta = [x, y, z, theta, psi, phi], rates = [v_x .. w_z]. the paper's equations are
  // Newton's law for the centre of mass, so x, y, z are displacements of G (not Bo); the
  // angles are the same for every point of the hull.
  MotionHistory history;
  bool closed_form = true;  // true: exact closed form; false: G7-K15 quadrature was needed
  // estimated absolute error of eta and rates at each time (zero when closed form)
  std::vector<Vector6> eta_error;
  std::vector<Vector6> rate_error;
};

class PaperModel {
 public:
  // throws std::invalid_argument naming the parameter, its value and the valid range.
  explicit PaperModel(PaperModelInput input, PaperModelOptions options = {});

  // the right-hand side of eq. (1) per axis: forces (N) and moments (N m) at t (s).
  Vector6 calcRightHandSide(double t) const;
  // the inertia of eq. (1) per axis: m + m_a (kg) and L + L_a (kg m^2) at t (s).
  Vector6 calcInertia(double t) const;

  // v and x (eqs. 2-3) at the given times (s, each >= 0, any order). cost O(n log n + events).
  PaperModelResult calcMotion(const std::vector<double>& times) const;

  // eq. (3) for one axis at n times (s) into out, x = S(t)/D: the batched fast path for
  // constant inertia (no cargo mass events); throws std::logic_error otherwise.
  void calcDisplacementBatch(Dof dof, const double* times, double* out, size_t n) const;

  // true when all cargo masses are piecewise constant, so eqs. (2)-(3) are closed form.
  bool isClosedForm() const { return closed_form_; }

 private:
  PaperModelInput input_;
  PaperModelOptions options_;
  std::array<TimeFunctionPtr, 6> rhs_;         // right-hand side per axis
  Vector6 base_inertia_;                       // without cargo
  std::vector<TimeFunctionPtr> cargo_mass_;    // m_n(t) (kg)
  std::vector<Vector6> cargo_inertia_factor_;  // d(inertia)/d m_n per axis (1 or m^2)
  std::vector<double> mass_events_;            // breakpoints of the cargo masses (s)
  bool closed_form_ = true;
};

}  // namespace shipmotion
