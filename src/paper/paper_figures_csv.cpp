// The output files: one CSV per figure (angles in degrees) and report.html.
#include "src/paper/paper_figures.h"

#include <string>
#include <vector>

#include "src/core/conventions.h"
#include "src/core/output_files.h"
#include "src/output/report.h"

namespace shipmotion {

namespace {

// a figure of Figs. 1-3, one row per grid point: the curve's parameter (times
// parameter_scale), x, then theta of A, of A as written (if the figure has it), of B and of C
void writeStudyFigureCsv(const std::string& path, const std::vector<std::string>& columns,
                         const PaperFigure& f, double parameter_scale) {
  CsvTable t(columns);
  for (size_t i = 0; i < f.study.curves.size(); ++i) {
    const StudyCurve& c = f.study.curves[i];
    for (size_t k = 0; k < c.x.size(); ++k) {
      std::vector<double> row = {c.parameter * parameter_scale, c.x[k], radToDeg(c.theta_a[k])};
      if (!f.theta_a_as_written.empty()) row.push_back(radToDeg(f.theta_a_as_written[i][k]));
      row.push_back(radToDeg(c.theta_b[k]));
      row.push_back(radToDeg(f.theta_c[i][k]));
      t.addRow(row);
    }
  }
  t.write(path);
}

// Fig. 4, one row per output time: roll, heave, pitch and yaw of A, B and C
void writeTimeHistoriesCsv(const std::string& path, const PaperFigure4& f) {
  CsvTable t({"time_s", "roll_a_deg", "roll_b_deg", "roll_c_deg", "heave_a_m", "heave_b_m",
              "heave_c_m", "pitch_a_deg", "pitch_b_deg", "pitch_c_deg", "yaw_a_deg", "yaw_b_deg",
              "yaw_c_deg"});
  for (size_t i = 0; i < f.model_c.time.size(); ++i) {
    const Vector6& A = f.model_a.eta[i];
    const Vector6& B = f.model_b.eta[i];
    const Vector6& C = f.model_c.eta[i];
    t.addRow({f.model_c.time[i], radToDeg(A[kRoll]), radToDeg(B[kRoll]), radToDeg(C[kRoll]),
              A[kHeave], B[kHeave], C[kHeave], radToDeg(A[kPitch]), radToDeg(B[kPitch]),
              radToDeg(C[kPitch]), radToDeg(A[kYaw]), radToDeg(B[kYaw]), radToDeg(C[kYaw])});
  }
  t.write(path);
}

}  // namespace

std::vector<std::string> paperFigureCsvNames() {
  return {"fig1_roll_vs_heeling_moment.csv", "fig2_roll_vs_displacement.csv",
          "fig3_roll_vs_inertia.csv", "fig4_time_histories.csv"};
}

std::string writePaperFigures(const std::string& dir, const PaperStudyAssumptions& a,
                              const PaperSimulationAssumptions& s, const PaperFiguresResult& r,
                              ReportStatus* status) {
  const std::vector<std::string> names = paperFigureCsvNames();
  const auto path = [&](const std::string& name) { return dir + "/" + name; };
  // Fig. 1's P in t
  writeStudyFigureCsv(path(names[0]),
                      {"P_t", "M_kr_N_m", "theta_a_deg", "theta_b_deg", "theta_c_deg"}, r.fig1,
                      1e-3);
  writeStudyFigureCsv(
      path(names[1]),
      {"rho_kg_m3", "V_m3", "theta_a_deg", "theta_a_as_written_deg", "theta_b_deg", "theta_c_deg"},
      r.fig2, 1.0);
  writeStudyFigureCsv(path(names[2]),
                      {"L_x_kg_m2", "L_xx_kg_m2", "theta_a_deg", "theta_b_deg", "theta_c_deg"},
                      r.fig3, 1.0);
  writeTimeHistoriesCsv(path(names[3]), r.fig4);
  const std::string report = path("report.html");
  const ReportStatus written =
      writeReport(report, "shipmotion: the paper's Figs. 1-4 with models A, B and C",
                  makePaperFiguresReport(a, s, r));
  if (status) *status = written;
  return report;
}

}  // namespace shipmotion
