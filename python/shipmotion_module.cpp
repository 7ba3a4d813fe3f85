// _shipmotion: the Python binding of the public C++ API (include/shipmotion/shipmotion.h);
// python/shipmotion/__init__.py builds the user's interface on it. Bad input raises
// shipmotion.InputError, a ValueError whose message is the command's exit-2 message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <shipmotion/shipmotion.h>

namespace py = pybind11;
namespace api = shipmotion::api;

namespace {

// rows (one vector per row) -> {column: 1-D float64 array}
py::dict columnsToArrays(const std::vector<std::string>& columns,
                         const std::vector<std::vector<double>>& rows) {
  py::dict out;
  for (size_t c = 0; c < columns.size(); ++c) {
    py::array_t<double> values(static_cast<py::ssize_t>(rows.size()));
    auto view = values.mutable_unchecked<1>();
    for (size_t r = 0; r < rows.size(); ++r) view(static_cast<py::ssize_t>(r)) = rows[r][c];
    out[py::str(columns[c])] = values;
  }
  return out;
}

py::dict resultToDict(const api::RunResult& result) {
  py::dict out;
  out["timeseries"] = columnsToArrays(result.columns, result.rows);
  out["summary_json"] = result.summary_json;
  out["exit_code"] = result.exit_code;
  out["stop_message"] = result.stop_message;
  out["warnings"] = result.warnings;
  return out;
}

py::dict stateToDict(const api::State& state) {
  py::dict out;
  out["time"] = state.time;
  out["eta"] = py::array_t<double>(6, state.eta.data());
  out["nu"] = py::array_t<double>(6, state.nu.data());
  py::dict loading;
  loading["mass"] = state.mass;
  loading["p_BG"] = py::array_t<double>(3, state.p_BG.data());
  loading["GM_T"] = state.GM_T;
  loading["GM_L"] = state.GM_L;
  loading["displacement"] = state.displacement;
  out["loading"] = loading;
  py::dict row;
  for (size_t i = 0; i < state.names.size(); ++i) row[py::str(state.names[i])] = state.values[i];
  out["row"] = row;
  return out;
}

api::Scenario loadScenario(const std::string& kind, const std::string& text,
                           const std::string& name) {
  return kind == "file" ? api::Scenario::fromFile(text) : api::Scenario::fromYaml(text, name);
}

}  // namespace

PYBIND11_MODULE(_shipmotion, m) {
  m.doc() = "shipmotion's C++ API; use the shipmotion package, not this module";
  py::register_exception<api::InputError>(m, "InputError", PyExc_ValueError);
  m.def("version", &api::version);
  // kind: "file" (text is a path) or "yaml" (text is YAML, name stands for the file)
  m.def("run", [](const std::string& kind, const std::string& text, const std::string& name) {
    const api::Scenario scenario = loadScenario(kind, text, name);
    api::RunResult result;
    {
      py::gil_scoped_release release;
      result = api::simulate(scenario);
    }
    return resultToDict(result);
  });
  m.def("hydrostatics",
        [](const std::string& kind, const std::string& text, const std::string& name) {
          const api::Scenario scenario = loadScenario(kind, text, name);
          py::gil_scoped_release release;
          return api::computeHydrostaticsJson(scenario);
        });
  py::class_<api::Simulation>(m, "Simulation")
      .def(py::init([](const std::string& kind, const std::string& text, const std::string& name) {
        const api::Scenario scenario = loadScenario(kind, text, name);
        py::gil_scoped_release release;
        return std::make_unique<api::Simulation>(scenario);
      }))
      .def("state", [](const api::Simulation& sim) { return stateToDict(sim.getState()); })
      .def("time", &api::Simulation::getTime)
      .def("finished", &api::Simulation::isFinished)
      .def("set_input", &api::Simulation::setInput)
      .def("advance", &api::Simulation::advance, py::call_guard<py::gil_scoped_release>())
      .def("rows",
           [](const api::Simulation& sim) {
             return columnsToArrays(sim.getColumns(), sim.getRows());
           })
      .def("result", [](const api::Simulation& sim) { return resultToDict(sim.getResult()); });
}
