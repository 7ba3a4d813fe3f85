// The output rows of a run: the hull's motion with the loading condition of that instant
// (mass, drafts, GM from the current waterplane, hook load, items on board, wires, the
// controllers' held values).
#pragma once

#include <optional>
#include <vector>

#include <Simbody.h>
#include <Eigen/Dense>

#include "forces/hydrostatic_force.h"
#include "src/simulation/row_parts.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

class RowMaker {
 public:
  // the ship's hydrostatic element and the ends of its hull; record_energy: rows from an
  // exact state carry its energy (one force evaluation a row)
  RowMaker(const ShipSystem& ship, bool record_energy);

  // a row from the hull's motion; `state` (may be null) is the exact state at that time,
  // needed only for the energy; q and u (may be null when `state` is given) are every
  // body's coordinates, for the wires. parts (RowPart bits, row_parts.h): the
  // parts filled, the others left at their defaults (a controller's sample fills what its
  // signals read)
  OutputRow make(const HullMotion& motion, const SimTK::State* state,
                 const Eigen::VectorXd* q = nullptr, const Eigen::VectorXd* u = nullptr,
                 unsigned parts = kRowAll) const;

  // m, the deepest of the drafts at midship and at the hull's ends
  double deepestDraft(const HullMotion& motion) const;

  const HydrostaticLoad& getHydrostatics() const { return hydrostatics_; }

 private:
  const ShipSystem& ship_;
  const HydrostaticLoad& hydrostatics_;
  double x_fwd_ = -1e300, x_aft_ = 1e300;  // m, ends of the hull in B
  bool record_energy_;

  // the loading condition of a row, a function of time alone
  struct Loading {
    double time;  // s
    MassProperties mass;
    double free_surface_correction, hook_load;
    int items_on_board;
  };
  std::vector<double> plan_events_;  // s, CargoPlan::getEventTimes, sorted
  // the last row's (rows come one at a time, from the run's thread): most rows fall where
  // the plan holds still, and a row's loading costs more than its angles
  mutable std::optional<Loading> last_loading_;
  const Loading& loadingAt(double t) const;
};

}  // namespace shipmotion
