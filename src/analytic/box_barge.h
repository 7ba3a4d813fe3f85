// Box barge for model B (PHYSICS.md section 4): L x B hull at draft T, lightship KG, cargo
// items landed at given times; after each event the new draft T', KG', KB' = T'/2,
// BM' = B^2/(12 T'), GM' and the oscillator coefficients, plus the forcing of the cargo weight
// and its moments. Used by the tests and the paper-figure studies.
#pragma once

#include <array>
#include <vector>

#include "src/analytic/linear_model.h"
#include "src/core/conventions.h"
#include "src/core/time_function.h"

namespace shipmotion {

struct BoxBargeCargo {
  double mass = 0.0;               // kg, > 0
  Vector3 p_BC = Vector3::Zero();  // centre in B: x from midship, y to port, z above keel (m)
  Vector3 size = Vector3::Zero();  // block dimensions (m) for its own inertia; 0 = point mass
  double time = 0.0;               // start of loading (s), >= 0
  double duration = 0.0;           // loading ramp (s), >= 0; 0 = landed at once
};

struct BoxBargeInput {
  double L = 100.0, B = 20.0, T = 5.0;  // length, beam, initial draft (m)
  double KG = 6.0;                      // lightship centre of gravity above keel (m)
  double rho = kDefaultWaterDensity;    // kg/m^3
  double g = kDefaultGravity;           // m/s^2
  // lightship radii of gyration about G (m); <= 0 picks 0.35 B, 0.25 L, 0.25 L
  Vector3 radius_of_gyration = Vector3::Zero();
  Vector6 added_mass_fraction = Vector6::Zero();  // A_ii / M_ii per dof, >= 0
  Vector6 damping_ratio = Vector6::Zero();  // zeta for heave, roll, pitch (b = 2 zeta sqrt(C(M+A)))
  Vector6 free_damping = Vector6::Zero();   // b for surge, sway, yaw (C = 0) (N s/m, N m s/rad)
  std::vector<BoxBargeCargo> cargo;
  std::array<TimeFunctionPtr, 6> external;  // extra forcing per dof, e.g. M_kr on roll (N, N m)
};

// the loading condition after an event (the first at t = 0 is the lightship).
struct BoxBargeCondition {
  double time = 0.0;  // s
  double mass = 0.0;  // displacement Delta' (kg)
  double T = 0.0, KG = 0.0, KB = 0.0, BM_T = 0.0, BM_L = 0.0, GM_T = 0.0, GM_L = 0.0;  // m
  Vector3 p_BG = Vector3::Zero();  // centre of gravity in B (m)
  LinearSegment segment;           // coefficients from this time on
};

struct BoxBargeModel {
  LinearModelInput input;
  std::vector<BoxBargeCondition> conditions;
};

// coefficients change when an item is fully on board (time + duration); its weight and
// moments ramp in the forcing: heave -sum P_n(t), roll -sum P_n(t) y_n, pitch +sum P_n(t) x_n
// (moments about the lightship G on the centreline at midship). throws std::invalid_argument
// for bad input and when a condition has GM_T <= 0 or GM_L <= 0.
BoxBargeModel buildBoxBarge(const BoxBargeInput& input);

}  // namespace shipmotion
