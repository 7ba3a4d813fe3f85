// The report's first sentence: what happened in the run, in plain words (cargo taken and
// given, the largest heel and when, the heel at the end, the least GM, the IMO criteria).
#pragma once

#include <string>
#include <vector>

#include "src/output/run_summary.h"

namespace shipmotion {

// the facts the sentence states, in the units it prints them in
struct RunFacts {
  std::string vessel = "The vessel";
  double cargo_loaded_t = 0.0;            // t, items on board at the end that were not at t = 0
  double cargo_unloaded_t = 0.0;          // t, items on board at t = 0 that are not at the end
  double max_heel_deg = 0.0;              // deg, signed (> 0 starboard down), over every step
  double max_heel_time = 0.0;             // s
  double final_heel_deg = 0.0;            // deg, at the last row
  bool settled = false;                   // roll within 0.01 deg over the last 10 % of the run
  double min_gm_m = 0.0;                  // m, the least GM_T (fluid) over the rows
  double min_gm_time = 0.0;               // s
  bool imo_evaluated = false;             // the GZ curves gave the IMO criteria
  std::vector<std::string> imo_failures;  // "<criterion> (<condition>)", empty: all hold
  bool completed = true;
  double end_time = 0.0;     // s, the last row's time
  std::string stop_message;  // why the run stopped early
};

// the facts of a run; rows empty: only the cargo and IMO facts hold
RunFacts collectRunFacts(const RunRecord& run);

// one sentence, e.g. "The box barge took 90.0 t of cargo; the heel reached 0.97 deg to
// port at 133 s and settled at 0.97 deg to port; the least GM_T (fluid) was 3.088 m (at
// 200 s); every IMO 2008 IS Code 2.2 criterion holds at t = 0 and with all cargo on board."
std::string describeRun(const RunFacts& facts);

}  // namespace shipmotion
