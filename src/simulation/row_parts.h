// The parts of an output row (src/simulation/simulator.h) that a column of timeseries.csv
// reads (timeseries_columns.h), as bits: a controller's sample fills only those its signals
// need. Apart from the column table so that the control system's header needs no more.
#pragma once

namespace shipmotion {

enum RowPart : unsigned {
  kRowMotion = 1u << 0,        // time, eta, nu (always filled)
  kRowLoading = 1u << 1,       // mass, free-surface correction, hook load, items on board
  kRowHydrostatics = 1u << 2,  // submerged volume, drafts, GM_T and GM_L
  kRowWires = 1u << 3,         // wire readings, hanging mass
  kRowControl = 1u << 4,       // the controllers' held values
};
constexpr unsigned kRowAll = kRowMotion | kRowLoading | kRowHydrostatics | kRowWires | kRowControl;

}  // namespace shipmotion
