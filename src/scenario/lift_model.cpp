#include "src/scenario/lift_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "src/core/output_files.h"
#include "src/scenario/yaml_input.h"
#include "src/simulation/crane_body.h"

namespace shipmotion {

std::shared_ptr<const LiftPlan> buildLiftPlan(const Scenario& scenario) {
  auto plan = std::make_shared<LiftPlan>();
  for (const CraneSpec& spec : scenario.cranes) {
    ShipCrane crane;
    crane.name = spec.name;
    crane.p_B_pedestal = spec.pedestal;
    crane.boom_length = spec.boom_length;
    crane.slew = spec.slew;
    crane.luff = spec.luff;
    crane.mass = spec.mass;
    crane.cog_fraction = spec.cog_fraction;
    crane.capacity = spec.capacity;
    crane.blend_time = spec.blend_time;
    crane.prepareMotion();
    plan->cranes.push_back(crane);
  }
  for (size_t i = 0; i < scenario.cargo.size(); ++i) {
    const CargoSpec& item = scenario.cargo[i];
    if (!item.lift) continue;
    const LiftSpec& spec = *item.lift;
    SuspendedLoad lift;
    lift.item = static_cast<int>(i);
    lift.name = item.name;
    lift.mass = item.mass;
    for (size_t c = 0; c < scenario.cranes.size(); ++c) {
      if (scenario.cranes[c].name == spec.crane) lift.crane = static_cast<int>(c);
    }
    lift.p_W_hook = spec.hook;
    lift.wire_length = spec.wire_length;
    lift.wire_stiffness = spec.wire_stiffness;
    lift.wire_damping = spec.wire_damping;
    lift.start = spec.start;
    lift.duration = spec.duration;
    lift.release = spec.release;
    lift.pick_offset = spec.pick_offset;
    if (spec.load_drop) lift.load_drop = *spec.load_drop;
    // the wire's kinks blended as its crane's angles; on the quay as a crane's default
    lift.blend_time = spec.blend_time ? *spec.blend_time
                      : lift.crane >= 0
                          ? scenario.cranes[static_cast<size_t>(lift.crane)].blend_time
                          : kDefaultBlendTime;
    lift.prepareMotion();
    plan->lifts.push_back(lift);
  }
  if (plan->empty()) return nullptr;
  return plan;
}

void checkHooksOutsideHull(const Scenario& scenario, const LiftPlan& plan, const HullMesh& mesh,
                           const HullPose& start) {
  Vector3 low = Vector3::Constant(HUGE_VAL), high = Vector3::Constant(-HUGE_VAL);
  for (const Vector3& v : mesh.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  for (const SuspendedLoad& lift : plan.lifts) {
    if (lift.crane >= 0) continue;
    const Vector3 p_B = start.R_WB.transpose() * (lift.p_W_hook - start.p_WBo);
    if ((p_B.array() >= low.array()).all() && (p_B.array() <= high.array()).all()) {
      const std::string file = scenario.file.empty() ? "<scenario>" : scenario.file;
      throw ScenarioError(file + ": cargo[" + std::to_string(lift.item) + "].lift.hook = [" +
                          formatNumber(lift.p_W_hook.x()) + ", " + formatNumber(lift.p_W_hook.y()) +
                          ", " + formatNumber(lift.p_W_hook.z()) +
                          "]: the quay's hook lies inside the hull at the start (at [" +
                          formatNumber(p_B.x()) + ", " + formatNumber(p_B.y()) + ", " +
                          formatNumber(p_B.z()) + "] m in B); it must be outside the hull");
    }
  }
}

std::vector<LiftingCase> buildLiftingCases(const LiftPlan& plan, const CargoPlan& cargo,
                                           const MassProperties& lightship) {
  std::vector<LiftingCase> cases;
  for (const SuspendedLoad& lift : plan.lifts) {
    if (lift.crane < 0) continue;
    const ShipCrane& crane = plan.cranes.at(static_cast<size_t>(lift.crane));
    const double from = lift.end(), to = std::min(lift.release, lift.load_drop);
    LiftingCase worst;
    double worst_offset = -1.0;
    constexpr int kSamples = 200;
    for (int i = 0; i < kSamples; ++i) {
      const double t = from + (to - from) * i / kSamples;
      LiftingCase c;
      c.name = lift.name;
      c.time = t;
      c.vessel = addCraneMasses(plan, cargo.calcMassProperties(lightship, t), t);
      c.load_mass = lift.mass;
      c.p_B_tip = crane.calcTip(t);
      const double offset =
          std::fabs(c.vessel.mass * c.vessel.p_BG.y() + lift.mass * c.p_B_tip.y());
      if (offset > worst_offset) {
        worst_offset = offset;
        worst = c;
      }
    }
    cases.push_back(worst);
  }
  return cases;
}

}  // namespace shipmotion
