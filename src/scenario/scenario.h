// A scenario as plain input data: SI units, defaults filled, validated by the reader.
// Everything downstream (vessel model, Simbody builder, analytical models, report) reads
// this, never the YAML file.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/core/conventions.h"
#include "src/core/time_function.h"
#include "src/hydrodynamics/bem_data.h"
#include "src/scenario/mooring_spec.h"
#include "src/simulation/controller.h"

namespace shipmotion {

struct WaveSpec {
  enum class Type { kNone, kRegular, kJonswap, kPiersonMoskowitz };
  Type type = Type::kNone;
  double amplitude = 0.0;           // m (regular)
  double period = 0.0;              // s (regular)
  double heading = kPi;             // rad, direction the waves travel to (PHYSICS.md 1)
  double phase = 0.0;               // rad (regular)
  double significant_height = 0.0;  // m, Hs (spectra)
  double peak_period = 0.0;         // s, Tp (spectra)
  double gamma = 3.3;               // JONSWAP peak enhancement, >= 1
  int components = 100;             // spectral components, >= 1
  unsigned seed = 1;                // random phases and frequencies
  double water_depth = 0.0;         // m; 0 = deep water
  double ramp_time = 0.0;           // s, smooth start of the wave loads
};

struct EnvironmentSpec {
  double water_density = kDefaultWaterDensity;  // kg/m^3
  double gravity = kDefaultGravity;             // m/s^2
  WaveSpec waves;
};

struct HullSpec {
  enum class Type { kBox, kWigley, kStl, kSphere };
  Type type = Type::kBox;
  double radius = 0.0;  // m, sphere (length = beam = depth = 2 radius)
  double length = 0.0;  // m
  double beam = 0.0;    // m
  double depth = 0.0;   // m, keel to deck
  double draft = 0.0;   // m, Wigley design draft
  int resolution = 0;   // mesh panels along the length (0 = generator default)
  std::string file;     // STL path (resolved relative to the scenario file)
};

// per-degree-of-freedom 6-vectors are ordered [surge, sway, heave, roll, pitch, yaw].
struct DampingSpec {
  Vector6 linear = Vector6::Zero();          // N s/m and N m s/rad
  Vector6 quadratic = Vector6::Zero();       // N s^2/m^2 and N m s^2/rad^2
  std::optional<double> roll_damping_ratio;  // zeta, adds 2 zeta sqrt(C44 (Ixx + A44))
};

// vessel.hydrodynamics: BEM results (README "vessel.hydrodynamics"), read at reading
struct HydrodynamicsSpec {
  enum class Radiation { kConvolution, kStateSpace };
  enum class Excitation { kLinear, kNonlinearFroudeKrylov };
  enum class Hydrostatics { kNonlinear, kLinear };
  std::string file;       // resolved relative to the scenario file
  std::string format;     // "capytaine" or "wamit"
  std::string body_name;  // empty: body_index
  int body_index = 1;     // >= 1
  Radiation radiation = Radiation::kConvolution;
  Excitation excitation = Excitation::kLinear;
  // kLinear: tau_0 + J dq about the equilibrium of t = 0 (forces/linear_hydrostatic_force.h)
  Hydrostatics hydrostatics = Hydrostatics::kNonlinear;
  Vector3 origin = Vector3::Zero();        // m in B: the BEM frame's origin (on the waterline)
  std::optional<Vector3> rotation_centre;  // m in the BEM frame (Capytaine without one)
  double ulen = 1.0;                       // m, WAMIT's ULEN
  double memory_duration = 40.0;           // s, kernel length T
  double memory_time_step = 0.05;          // s, kernel sample step dt
  double fit_tolerance = 0.005;            // state-space fit, of K's peak
  std::shared_ptr<const BemData> data;     // as read (BEM frame, about the file's point)
};

struct VesselSpec {
  HullSpec hull;
  double mass = 0.0;                            // kg, lightship
  Vector3 centre_of_gravity = Vector3::Zero();  // m in B
  Matrix3 inertia = Matrix3::Zero();            // kg m^2 about G in B (from radii if given)
  Vector6 added_mass = Vector6::Zero();         // A11..A66 (kg, kg m^2), about G, in B
  DampingSpec damping;
  std::optional<HydrodynamicsSpec> hydrodynamics;
  double surge_form_factor = 0.0;  // k in (1 + k) C_F for calm-water resistance; < 0: off
};

struct HandOverSpec {
  double time = 0.0;      // s
  double duration = 0.0;  // s; 0 = instant
};

// cargo[i].lift: the item lifted on a wire (issue 12; README "cargo[i].lift")
struct LiftSpec {
  std::string crane = "quay";             // "quay" (hook ashore) or a name in cranes
  Vector3 hook = Vector3::Zero();         // m in W, the quay's hook
  TimeFunctionPtr wire_length;            // m, unstretched, over time (hoisting)
  std::string wire_length_input;          // as written, for echoes
  double wire_stiffness = 0.0;            // N/m
  double wire_damping = 0.0;              // N s/m
  double start = 0.0;                     // s, hand-over start
  double duration = 0.0;                  // s, hand-over length
  double release = 0.0;                   // s, landed on board
  Vector3 pick_offset = Vector3::Zero();  // m in W, [dx, dy, 0] from below the hook
  bool allow_overload = false;            // a load above the crane's capacity
  std::optional<double> load_drop;        // s, the wire breaks (the load falls away)
  std::optional<double> blend_time;       // s, wire_length's kinks blended; none: the crane's
};

// cranes[i]: a ship's crane (issue 12; README "cranes[i]")
struct CraneSpec {
  std::string name;
  Vector3 pedestal = Vector3::Zero();  // m in B
  double boom_length = 0.0;            // m
  TimeFunctionPtr slew;                // rad (read in deg)
  TimeFunctionPtr luff;                // rad (read in deg)
  std::string slew_input, luff_input;  // as written, for echoes
  double mass = 0.0;                   // kg
  double cog_fraction = 0.5;           // its G along the boom from the heel
  double capacity = 0.0;               // kg; 0 = not stated
  double blend_time = 5.0;             // s, kinks of slew and luff blended over it
};

struct CargoSpec {
  std::string name;
  double mass = 0.0;                            // kg
  Vector3 size = Vector3::Zero();               // m, block for the inertia
  std::optional<Matrix3> inertia;               // kg m^2 about its own G, overrides the block
  Vector3 centre_of_gravity = Vector3::Zero();  // m in B when on board
  HandOverSpec load;
  std::optional<HandOverSpec> unload;
  bool ship_crane = false;  // hook on the hull (reaction on the hull) instead of ashore
  std::string crane;        // crane doing the hand-overs ("quay" or "ship" by default);
                            // the reader checks that one crane's hand-overs do not overlap
  bool allow_outside_footprint = false;  // G may lie outside the hull's plan (an overhang)
  std::optional<LiftSpec> lift;          // lifted on a wire; load is then {release, 0}
};

struct TankSpec {
  std::string name;
  Vector3 centre = Vector3::Zero();             // m in B, centre of the box
  Vector3 size = Vector3::Zero();               // m, box
  double initial_fill = 0.0;                    // m^3
  double water_density = kDefaultWaterDensity;  // kg/m^3
};

struct TransferSpec {
  std::string from;        // tank name, or "sea"
  std::string to;          // tank name, or "sea"
  double start = 0.0;      // s
  double volume = 0.0;     // m^3
  double flow_rate = 0.0;  // m^3/s
};

struct LoadSpec {
  enum class Type { kHeelingMoment, kTrimmingMoment, kYawMoment, kForce, kMoment, kWind, kThrust };
  Type type = Type::kHeelingMoment;
  std::string name;                      // column name in the outputs
  TimeFunctionPtr value;                 // N m or N (or a scale factor for kForce/kMoment);
                                         // kWind: a dimensionless gust factor, default 1
  std::string value_input;               // value as written in the file (compact JSON), for echoes
  Vector3 direction = Vector3::UnitX();  // kForce/kMoment: unit direction
  bool world_frame = false;              // kForce/kMoment: direction fixed in W instead of B
  Vector3 point = Vector3::Zero();       // kForce: point of application in B (m)
  // kWind: steady wind pressure on a lateral area with a lever (IMO weather criterion)
  double wind_speed = 0.0;    // m/s
  double lateral_area = 0.0;  // m^2
  double lever = 0.0;         // m, centre of the lateral area above the half draft
};

// a controller in the loop (README "controllers[i]"): the definition the control system
// takes, with the pump's tanks by name (the definition's tank indices are set when the
// model is built)
struct ControllerSpec {
  ControllerDefinition definition;
  std::string from, to;        // pump tanks (a pump pair's first pump)
  std::string from2, to2;      // a pump pair's second pump
  std::string setpoint_input;  // setpoint as written (compact JSON), for echoes
  // signal unit, > 0: `compare` reports the time with |signal - setpoint| > band
  double band = 0.5;
};

struct SimulationSpec {
  double duration = 60.0;        // s
  double output_interval = 0.1;  // s
  std::string integrator =
      "rk_merson";  // cpodes, rk_merson, rk_feldberg, rk3, verlet (default by benchmark)
  double accuracy = 1e-6;
  bool start_at_equilibrium = true;
  Vector3 initial_offset = Vector3::Zero();  // [roll rad, pitch rad, heave m] from equilibrium
  double capsize_heel = kPi / 2;             // rad, stop when |heel| exceeds it
};

struct Scenario {
  std::string name;
  std::string file;         // the scenario file it was read from (for messages), may be empty
  std::string description;  // free text for the report
  EnvironmentSpec environment;
  VesselSpec vessel;
  std::vector<CargoSpec> cargo;
  std::vector<CraneSpec> cranes;
  std::vector<TankSpec> tanks;
  std::vector<TransferSpec> transfers;
  std::vector<LoadSpec> loads;
  SimulationSpec simulation;
  std::vector<std::string> compare;  // "paper", "linear"
  std::vector<ControllerSpec> controllers;
  std::vector<MooringSpec> moorings;  // issue 12: lines to bollards or anchors
  std::vector<FenderSpec> fenders;    // issue 12: fenders on the quay
};

}  // namespace shipmotion
