#include "src/scenario/mooring_model.h"

#include <memory>
#include <string>

#include "src/core/output_files.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

void addMooring(const Scenario& scenario, const HullPose& start, VesselModel* vessel) {
  const std::string file = scenario.file.empty() ? "<scenario>" : scenario.file;
  for (size_t i = 0; i < scenario.moorings.size(); ++i) {
    const MooringSpec& spec = scenario.moorings[i];
    MooringLineParameters line = spec.line;
    if (spec.pretension > 0.0) {
      const Vector3 p_W_fairlead = start.p_WBo + start.R_WB * line.p_B_fairlead;
      line.length =
          calcUnstretchedLength(p_W_fairlead, line.p_W_anchor, line.curve, spec.pretension);
      if (!(line.length > 0.0)) {
        throw ScenarioError(file + ": moorings[" + std::to_string(i) +
                            "].pretension = " + formatNumber(spec.pretension) + " N: the line '" +
                            line.name + "' would have to " + "stretch by " +
                            formatNumber(line.curve.calcExtension(spec.pretension)) +
                            " m, more than the fairlead-anchor distance at the start pose, " +
                            formatNumber((line.p_W_anchor - p_W_fairlead).norm()) +
                            " m; lower the pretension or stiffen the line");
      }
    }
    vessel->mooring_lines.push_back(std::make_shared<MooringLine>(line));
  }
  for (const FenderSpec& fender : scenario.fenders)
    vessel->fenders.push_back(std::make_shared<Fender>(fender));
}

}  // namespace shipmotion
