// Result tables and JSON blocks of a run: the time series (timeseries.csv), the loading
// condition of a hydrostatic table, the GZ curve. Units in every column and key name;
// angles in degrees at this edge only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/core/csv_number_writer.h"
#include "src/core/json.h"
#include "src/core/output_files.h"
#include "src/hydrostatics/hydrostatic_table.h"
#include "src/scenario/scenario_model.h"
#include "src/simulation/simulator.h"
#include "src/simulation/timeseries_columns.h"

namespace shipmotion {

// the documented columns of timeseries.csv (src/simulation/timeseries_columns.h), in order: time_s,
// x_m, y_m, z_m, roll_deg, pitch_deg, yaw_deg, u_m_s, v_m_s, w_m_s, p_deg_s, q_deg_s, r_deg_s,
// mass_kg, xg_m, yg_m, zg_m, ixx_kg_m2, iyy_kg_m2, izz_kg_m2 (diagonal of the rigid inertia about
// the current G, in B), draft_mid_m, draft_fwd_m, draft_aft_m, gm_t_m, gm_l_m, then gm_t_fluid_m,
// free_surface_correction_m, displacement_m3, hook_load_N, items_on_board, one
// on_board_<item> (0 or 1) per cargo item, one column per load (its value at that time),
// and wave_elevation_m (the incident wave at the horizontal position of Bo) with waves, then
// tank_<name>_m3 per tank and <name>_measured, _setpoint, _command, _saturated per
// controller, per lift <item>_wire_tension_N, _swing_deg, _offset_x_m, _offset_y_m,
// _wire_slack, per ship's crane <crane>_tip_x_m, _tip_y_m, _tip_z_m, hanging_load_kg with
// lifts, per mooring line <line>_tension_N, _slack and per fender <fender>_force_N.
std::vector<std::string> timeSeriesColumns(const ScenarioModel& model);

// the values of one row of timeseries.csv, in timeSeriesColumns(model) order.
std::vector<double> timeSeriesValues(const ScenarioModel& model, const OutputRow& row);

CsvTable makeTimeSeriesTable(const ScenarioModel& model, const std::vector<OutputRow>& rows);

// timeseries.csv written row by row while the run produces them, so that no formatted table
// is held in memory (a CsvTable of text cells costs about 2 KB a row): the header at once,
// each row's values as it comes, formatted and written in blocks of rows, on a thread of
// their own once the run is long (CsvNumberWriter), all under a temporary name until
// commit() (an AtomicFile). The bytes are those of makeTimeSeriesTable(model, rows).toString().
class TimeSeriesWriter {
 public:
  TimeSeriesWriter(const ScenarioModel& model, const std::string& path);
  void addRow(const OutputRow& row);
  size_t getRowCount() const { return row_count_; }
  void commit() { writer_->commit(); }

 private:
  std::vector<TimeSeriesColumn> columns_;
  std::vector<double> values_;  // one row's, reused
  std::unique_ptr<CsvNumberWriter> writer_;
  size_t row_count_ = 0;
};

// heels 0, 1, ..., 80 deg (rad) of gz_curve.csv.
std::vector<double> gzCurveHeels();

// the GZ curve of a loading condition (heels from gzCurveHeels()), free trim.
std::vector<GzPoint> calcGzCurve(const HullMesh& mesh, const MassProperties& loading, double rho,
                                 double g);

// a loading condition and its hydrostatics: displacement_m3, mass_kg, draft_m, ...,
// gm_t_m, gm_l_m, km_t_m, tpc_t_cm, mct1cm_t_m_cm, waterplane_area_m2, lcf_m, lcb_m and, if
// curve is not empty, the IMO 2008 IS Code 2.2 criteria on GM_T fluid.
Json hydrostaticTableToJson(const HydrostaticTable& table, const MassProperties& loading,
                            const std::vector<GzPoint>& curve);

// criteria as a JSON array of {name, value, required, pass}, in their order (the IMO
// criteria of a loading condition, the lifting criteria of a lift)
Json stabilityCriteriaToJson(const std::vector<StabilityCriterion>& criteria);

}  // namespace shipmotion
