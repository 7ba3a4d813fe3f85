// A constant load [force; moment about Bo] in B, for tests.
#pragma once

#include <string>

#include "forces/hull_load.h"

namespace shipmotion::testing {

class ConstantLoad : public HullLoad {
 public:
  explicit ConstantLoad(const Vector6& tau) : tau_(tau) {}
  Vector6 calcLoad(const HullMotion&) const override { return tau_; }
  std::string name() const override { return "constant"; }

 private:
  Vector6 tau_;
};

}  // namespace shipmotion::testing
