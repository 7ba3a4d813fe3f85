// A digital controller in the loop: it samples one signal of the run every sample_period
// seconds, computes a command with its law and holds it until the next sample (zero-order
// hold). Conventions (PHYSICS.md section 5): error e = setpoint - signal, in the signal's
// unit (e.g. deg for roll_deg); the command is in the actuator's unit (m^3/s for a pump,
// N m for a moment, N for a force). A pump's positive command moves water from its `from`
// tank to its `to` tank, so with positive gains a port heel (roll < 0) pumps to starboard
// when `from` is the port tank.
//
// The law's state (integral, last error, filtered signal, on/off latch, last command for
// the rate limit, the noise generator's counter) is a plain vector of numbers that the ship
// system keeps in the Simbody State as a discrete variable (ControllerState below is its
// layout), so a State carried across a cargo event keeps it and a run is deterministic.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "src/core/conventions.h"
#include "src/core/time_function.h"

namespace shipmotion {

struct ControllerLaw {
  enum class Type { kPid, kOnOff, kFeedForward, kExternal };
  enum class AntiWindup { kClamping, kNone };
  Type type = Type::kPid;
  // pid: command per unit of error, per unit of error and second, per unit of error rate
  double kp = 0.0, ki = 0.0, kd = 0.0;
  // pid: command limits (actuator unit) and rate limit (actuator unit per s)
  double output_min = -std::numeric_limits<double>::infinity();
  double output_max = std::numeric_limits<double>::infinity();
  double rate_limit = std::numeric_limits<double>::infinity();
  // clamping (conditional integration): the integral does not grow while the command is
  // limited and the error would drive it further into the limit
  AntiWindup anti_windup = AntiWindup::kClamping;
  // on_off: the command is +-output while |e| > deadband, and stays on until |e| falls
  // below deadband - hysteresis (signal unit)
  double deadband = 0.0, hysteresis = 0.0, output = 0.0;
  // the feed-forward from the cargo plan is added to the law's command (pid, on_off), or is
  // the whole command (kFeedForward); gain scales it
  bool feed_forward = false;
  double feed_forward_gain = 1.0;
  // external: the command held from outside (ControlSystem::setExternalCommand)
  double initial_command = 0.0;
};

struct ActuatorDefinition {
  enum class Type { kPump, kMoment, kForce, kPumpPair };
  Type type = Type::kPump;
  std::string name;
  // pump: tank indices into the cargo plan, flow limit +-max (m^3/s)
  int from = -1, to = -1;
  // pump pair (a trim system: two pumps on one command, e.g. fore -> aft on each side): the
  // second pump's tanks; the command is the pair's total flow, limited to +-max, each pump
  // carrying half of it
  int from2 = -1, to2 = -1;
  // moment: about axis (kRoll, kPitch, kYaw) in B, limit +-max (N m); force: along a unit
  // direction in B at point (m in B), limit +-max (N)
  Dof axis = kRoll;
  Vector3 direction = Vector3::UnitX();
  Vector3 point = Vector3::Zero();
  double max = 0.0;  // m^3/s, N m or N, > 0
};

struct ControllerDefinition {
  std::string name;
  std::string signal;         // a column of timeseries.csv (control_signal.h)
  TimeFunctionPtr setpoint;   // in the signal's unit
  double signal_lag = 0.0;    // s, first-order measurement lag (0: none)
  double signal_noise = 0.0;  // standard deviation of white noise added per sample
  unsigned seed = 1;          // of the noise
  ControllerLaw law;
  ActuatorDefinition actuator;
  double sample_period = 0.1;  // s
};

// the law's state between samples, as kept in the State (see the file comment)
struct ControllerState {
  double integral = 0.0;    // actuator unit: the integral term so far
  double last_error = 0.0;  // signal unit
  double filtered = 0.0;    // signal unit, the lagged measurement
  double latch = 0.0;       // on_off: -1, 0 or +1
  double command = 0.0;     // actuator unit, held until the next sample
  double samples = 0.0;     // samples taken (the noise counter)
  double measured = 0.0;    // signal unit, what the law saw at the last sample
  double setpoint = 0.0;    // signal unit at the last sample
  double saturated = 0.0;   // 1 while the command is limited (output, rate, actuator, tank)
  double switches = 0.0;    // on_off: latch changes so far
  static constexpr int kSize = 10;
  void toVector(double* out) const;
  static ControllerState fromVector(const double* in);
};

// what one sample of a law needs besides its state
struct LawInput {
  double measured = 0.0;      // signal unit, after lag and noise
  double setpoint = 0.0;      // signal unit
  double dt = 0.0;            // s, the sample period
  double feed_forward = 0.0;  // actuator unit, from the cargo plan (already scaled by gain)
  double limit = 0.0;         // actuator limit now (+-), > 0
  double lower = 0.0;         // what the actuator can do now: the command is clamped to
  double upper = 0.0;         //   [lower, upper] (a pump from an empty tank: upper = 0)
  double external = 0.0;      // external law's command
};

// one sample: the new state, with state.command the command to hold.
ControllerState stepLaw(const ControllerLaw& law, const ControllerState& previous,
                        const LawInput& input);

// white noise of unit standard deviation, the k-th sample of seed (deterministic).
double noiseSample(unsigned seed, long long k);

}  // namespace shipmotion
