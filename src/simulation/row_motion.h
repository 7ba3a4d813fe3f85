// The hull's motion of an output row (pose from eta, nu as recorded), for the loads that the
// writers and the report read back from a row (mooring lines, fenders).
#pragma once

#include "forces/hull_load.h"
#include "src/core/conventions.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

inline HullMotion rowMotion(const OutputRow& row) {
  HullMotion motion;
  motion.time = row.time;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(row.eta[kRoll], row.eta[kPitch], row.eta[kYaw]));
  motion.p_WBo = row.eta.head<3>();
  motion.nu = row.nu;
  return motion;
}

}  // namespace shipmotion
