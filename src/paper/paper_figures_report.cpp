// makePaperFiguresReport: the report's sections in order, each built in its own file
// (src/paper/paper_figures_report.h), and model B's loaded roll they quote.
#include "src/paper/paper_figures_report.h"

#include <cmath>
#include <vector>

#include "src/analytic/box_barge.h"
#include "src/analytic/linear_model.h"
#include "src/core/conventions.h"

namespace shipmotion {

namespace paper_figures_detail {

LoadedRoll loadedRoll(const PaperStudyAssumptions& a, const PaperCase& c) {
  const BoxBargeModel barge = buildBoxBarge(makePaperBoxBargeInput(a, c));
  const BoxBargeCondition& loaded = barge.conditions.back();
  const LinearSegment& segment = loaded.segment;
  LoadedRoll r;
  r.C44 = segment.stiffness[kRoll];
  r.omega_n = std::sqrt(r.C44 / segment.inertia[kRoll]);
  // zeta = b / (2 sqrt(C I)) with I the roll inertia including the added inertia
  r.zeta = segment.damping[kRoll] / (2.0 * std::sqrt(r.C44 * segment.inertia[kRoll]));
  r.period = 2.0 * kPi / r.omega_n;
  r.GM_T = loaded.GM_T;
  // the cargo's weight P g at y_C heels like M_kr
  const double moment = c.M_kr - c.cargo_mass * a.g * a.p_BC.y();
  r.static_heel = moment / r.C44;
  r.sinkage = -c.cargo_mass * a.g / segment.stiffness[kHeave];
  r.static_pitch = c.cargo_mass * a.g * a.p_BC.x() / segment.stiffness[kPitch];
  return r;
}

}  // namespace paper_figures_detail

using paper_figures_detail::LoadedRoll;
using paper_figures_detail::loadedRoll;
using paper_figures_detail::makeAssumptionsSection;
using paper_figures_detail::makeFig1Section;
using paper_figures_detail::makeFig2Section;
using paper_figures_detail::makeFig3Section;
using paper_figures_detail::makeFig4Section;

std::vector<ReportSection> makePaperFiguresReport(const PaperStudyAssumptions& a,
                                                  const PaperSimulationAssumptions& s,
                                                  const PaperFiguresResult& r) {
  const LoadedRoll roll = loadedRoll(a, makeStudyCase(a));
  return {makeAssumptionsSection(a, s, r, roll), makeFig1Section(a, r.fig1, roll),
          makeFig2Section(a, r.fig2), makeFig3Section(a, r.fig3), makeFig4Section(a, r.fig4, roll)};
}

}  // namespace shipmotion
