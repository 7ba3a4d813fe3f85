// The scenario's mooring lines and fenders (issue 12; README "moorings[i]", "fenders[i]") as
// plain input data, SI, validated by src/scenario/mooring_reader.cpp.
#pragma once

#include "forces/fender.h"
#include "forces/mooring_line.h"

namespace shipmotion {

// a line as read: either its unstretched length (line.length > 0) or a pretension
// (line.length = 0), from which the model sets the length at the start pose
struct MooringSpec {
  MooringLineParameters line;
  double pretension = 0.0;  // N, > 0 when given instead of the length
};

using FenderSpec = FenderParameters;

}  // namespace shipmotion
