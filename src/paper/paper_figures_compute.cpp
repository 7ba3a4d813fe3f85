// computePaperFigures: models A and B on the studies' full grids (src/paper/paper_studies.h),
// model C on every grid_stride-th point of Figs. 1-3 and over the whole of Fig. 4.
#include "src/paper/paper_figures.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/paper/paper_figures_common.h"

namespace shipmotion {

namespace {

using paper_figures_detail::kNaN;

// a bad value as given, in an error message (%g: not rounded to the report's decimals)
std::string asGiven(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

void checkSimulationAssumptions(const PaperSimulationAssumptions& s) {
  if (s.grid_stride < 1) {
    throw std::invalid_argument("paper figures: grid_stride = " + std::to_string(s.grid_stride) +
                                " is invalid; valid range: >= 1");
  }
  if (!(s.fig4_duration > 0.0) || !(s.fig4_output_interval > 0.0)) {
    throw std::invalid_argument("paper figures: fig4_duration = " + asGiven(s.fig4_duration) +
                                " s and fig4_output_interval = " + asGiven(s.fig4_output_interval) +
                                " s must both be > 0");
  }
}

bool simulatedPoint(size_t k, size_t n, int stride) {
  return k % static_cast<size_t>(stride) == 0 || k + 1 == n;
}

// model C at the reduced grid of a figure; case_at(curve, point) gives the case
template <class CaseAt>
std::vector<std::vector<double>> simulateGrid(const PaperStudyAssumptions& a,
                                              const PaperSimulationAssumptions& s,
                                              const StudyFigure& figure, CaseAt case_at,
                                              int& runs) {
  std::vector<std::vector<double>> theta(figure.curves.size());
  for (size_t i = 0; i < figure.curves.size(); ++i) {
    const size_t n = figure.curves[i].x.size();
    theta[i].assign(n, kNaN);
    for (size_t k = 0; k < n; ++k) {
      if (!simulatedPoint(k, n, s.grid_stride)) continue;
      theta[i][k] = simulateRollAtTStar(a, case_at(i, k), s);
      ++runs;
    }
  }
  return theta;
}

// Fig. 1: theta(t*) vs M_kr for P = 20, 50, 80 t
PaperFigure computeFig1(const PaperStudyAssumptions& a, const PaperSimulationAssumptions& s,
                        const PaperCase& study, int& runs) {
  PaperFigure fig;
  fig.study = studyRollVsHeelingMoment(a, defaultHeelingMoments(), defaultCargoMasses());
  const auto case_at = [&](size_t i, size_t k) {
    PaperCase c = study;
    c.cargo_mass = fig.study.curves[i].parameter;
    c.M_kr = fig.study.curves[i].x[k];
    return c;
  };
  fig.theta_c = simulateGrid(a, s, fig.study, case_at, runs);
  return fig;
}

// Fig. 2: theta(t*) vs V for rho = 1000, 1025, 1050; A also as written (inertia fixed)
PaperFigure computeFig2(const PaperStudyAssumptions& a, const PaperSimulationAssumptions& s,
                        const PaperCase& study, int& runs) {
  PaperFigure fig;
  fig.study = studyRollVsDisplacement(a, defaultDisplacements(), defaultDensities());
  PaperStudyAssumptions as_written = a;
  as_written.inertia_from_displacement = false;
  const StudyFigure written =
      studyRollVsDisplacement(as_written, defaultDisplacements(), defaultDensities());
  for (const StudyCurve& curve : written.curves) fig.theta_a_as_written.push_back(curve.theta_a);
  const auto case_at = [&](size_t i, size_t k) {
    PaperCase c = study;
    c.rho = fig.study.curves[i].parameter;
    c.V = fig.study.curves[i].x[k];
    return c;
  };
  fig.theta_c = simulateGrid(a, s, fig.study, case_at, runs);
  return fig;
}

// Fig. 3: theta(t*) vs L_xx for three L_x
PaperFigure computeFig3(const PaperStudyAssumptions& a, const PaperSimulationAssumptions& s,
                        const PaperCase& study, int& runs) {
  PaperFigure fig;
  fig.study = studyRollVsInertia(a, defaultRollInertias(a), defaultAddedRollInertias(a));
  const auto case_at = [&](size_t i, size_t k) {
    PaperCase c = study;
    c.L_x = fig.study.curves[i].parameter;
    c.L_xx = fig.study.curves[i].x[k];
    return c;
  };
  fig.theta_c = simulateGrid(a, s, fig.study, case_at, runs);
  return fig;
}

// Fig. 4: time histories of the study case; A and B at model C's output times
PaperFigure4 computeFig4(const PaperStudyAssumptions& a, const PaperSimulationAssumptions& s,
                         const PaperCase& study, int& runs) {
  PaperFigure4 fig;
  fig.model_c = simulatePaperCase(a, study, s, s.fig4_duration, s.fig4_output_interval);
  ++runs;
  const StudyTimeHistories histories = studyTimeHistories(a, fig.model_c.time);
  fig.model_a = histories.model_a;
  fig.model_b = histories.model_b;
  return fig;
}

}  // namespace

PaperFiguresResult computePaperFigures(const PaperStudyAssumptions& a,
                                       const PaperSimulationAssumptions& s) {
  checkSimulationAssumptions(s);
  const auto start = std::chrono::steady_clock::now();
  const PaperCase study = makeStudyCase(a);
  PaperFiguresResult result;
  result.fig1 = computeFig1(a, s, study, result.simulations);
  result.fig2 = computeFig2(a, s, study, result.simulations);
  result.fig3 = computeFig3(a, s, study, result.simulations);
  result.fig4 = computeFig4(a, s, study, result.simulations);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace shipmotion
