// Private to src/paper/paper_figures*.cpp: the sections of report.html, one function each
// (makePaperFiguresReport in paper_figures_report.cpp puts them in order).
#pragma once

#include "src/output/report.h"
#include "src/paper/paper_figures.h"

namespace shipmotion {
namespace paper_figures_detail {

// the loaded condition of the study case by model B
struct LoadedRoll {
  double omega_n = 0.0;       // roll natural frequency (rad/s)
  double zeta = 0.0;          // roll damping ratio
  double static_heel = 0.0;   // (M_kr - P g y_C) / C44 (rad)
  double period = 0.0;        // roll period 2 pi / omega_n (s)
  double GM_T = 0.0;          // transverse metacentric height after loading (m)
  double C44 = 0.0;           // roll stiffness rho g V' GM_T' (N m/rad)
  double sinkage = 0.0;       // static sinkage of G (m), C33 only
  double static_pitch = 0.0;  // P x / C55 (rad)
};
LoadedRoll loadedRoll(const PaperStudyAssumptions& a, const PaperCase& c);

// the case, what the paper states and what this reproduction assumes
// (paper_figures_assumptions.cpp)
ReportSection makeAssumptionsSection(const PaperStudyAssumptions& a,
                                     const PaperSimulationAssumptions& s,
                                     const PaperFiguresResult& r, const LoadedRoll& roll);

// Figs. 1-3, theta at t* against the figure's variable (paper_figures_fig1_3.cpp)
ReportSection makeFig1Section(const PaperStudyAssumptions& a, const PaperFigure& f,
                              const LoadedRoll& roll);
ReportSection makeFig2Section(const PaperStudyAssumptions& a, const PaperFigure& f);
ReportSection makeFig3Section(const PaperStudyAssumptions& a, const PaperFigure& f);

// Fig. 4, the time histories (paper_figures_fig4.cpp)
ReportSection makeFig4Section(const PaperStudyAssumptions& a, const PaperFigure4& f,
                              const LoadedRoll& roll);

}  // namespace paper_figures_detail
}  // namespace shipmotion
