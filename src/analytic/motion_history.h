// A time history of rigid-body motion, the common result of the analytical models and the
// simulation, so that comparing them is a join on time.
#pragma once

#include <vector>

#include "src/core/conventions.h"

namespace shipmotion {

// eta[i] = [x, y, z, roll, pitch, yaw] (m, rad) relative to the initial equilibrium,
// rates[i] its time derivative (m/s, rad/s), at time[i] (s). The translations are of the
// producer's reference point: the centre of gravity for models A and B (the paper's
// equations are about G), Bo for the simulation; the angles are the same for any point.
struct MotionHistory {
  std::vector<double> time;
  std::vector<Vector6> eta;
  std::vector<Vector6> rates;
};

}  // namespace shipmotion
