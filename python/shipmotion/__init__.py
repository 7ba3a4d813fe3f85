"""shipmotion: ship motions during loading and in waves, from Python.

A scenario is a path to a scenario file, YAML text, or a dict with the scenario file's
keys (README, "Scenario files"). Units are those of timeseries.csv and summary.json.

    result = shipmotion.run("scenarios/roll_decay.yaml")
    result["timeseries"]["roll_deg"]   # numpy array, one value per output row
    result["summary"]["extremes"]      # summary.json as a dict

Bad input raises ValueError (shipmotion.InputError) with the message the command prints
for its exit code 2.
"""

import json
import os

import numpy as np  # noqa: F401  (the arrays the module returns are numpy's)

from . import _shipmotion
from ._shipmotion import InputError

__version__ = _shipmotion.version()
__all__ = ["run", "hydrostatics", "Simulation", "InputError", "__version__"]


def _scenario_source(scenario):
    """(kind, text, name) for the C++ module: a file, or YAML text and what names it."""
    if isinstance(scenario, dict):
        # JSON is YAML: the dict goes to the same reader as a file would
        return "yaml", json.dumps(scenario), "<dict>"
    if isinstance(scenario, os.PathLike):
        return "file", os.fspath(scenario), ""
    if not isinstance(scenario, str):
        raise TypeError("scenario: a path, YAML text or a dict, not %s" % type(scenario).__name__)
    looks_like_path = "\n" not in scenario and (
        scenario.endswith((".yaml", ".yml")) or os.path.exists(scenario))
    if looks_like_path:
        return "file", scenario, ""
    return "yaml", scenario, "<string>"


def _result(raw):
    return {
        "timeseries": raw["timeseries"],
        "summary": json.loads(raw["summary_json"]),
        "exit_code": raw["exit_code"],
        "stop_message": raw["stop_message"],
        "warnings": list(raw["warnings"]),
    }


def run(scenario):
    """Simulates the scenario; writes no file.

    Returns a dict: "timeseries" (column name -> numpy array, timeseries.csv's columns),
    "summary" (summary.json as a dict), "exit_code" (0 completed, 3 physical stop),
    "stop_message" and "warnings".
    """
    return _result(_shipmotion.run(*_scenario_source(scenario)))


def hydrostatics(scenario):
    """hydrostatics.json of the scenario as a dict (the loading condition at t = 0, and
    under "after_loading" the one with all cargo on board)."""
    return json.loads(_shipmotion.hydrostatics(*_scenario_source(scenario)))


class Simulation:
    """A run stepped from Python, for controllers of one's own.

    The run pauses at t = 0 and after every advance(dt), before the scenario's controllers
    sample there: a command given with set_input(name, value) to a controller whose law is
    {type: external} (by the controller's or its actuator's name: a pump flow in m^3/s, a
    moment in N m, a force in N) holds from that instant, exactly as a scenario controller's
    would. Stepping by the controllers' sample period thus reproduces a scenario controller.
    """

    def __init__(self, scenario):
        self._sim = _shipmotion.Simulation(*_scenario_source(scenario))

    @property
    def state(self):
        """The exact state at the pause: time (s), eta [x y z roll pitch yaw] (m, rad),
        nu [u v w p q r] in B (m/s, rad/s), loading (mass kg, p_BG m, GM_T m, GM_L m,
        displacement m^3) and row (every timeseries column at that instant)."""
        return self._sim.state()

    @property
    def time(self):
        return self._sim.time()

    @property
    def finished(self):
        """Whether the run has ended (its duration, or a physical stop)."""
        return self._sim.finished()

    def set_input(self, name, value):
        self._sim.set_input(name, float(value))

    def advance(self, dt):
        """Runs dt seconds (stops earlier at the end of the run)."""
        self._sim.advance(float(dt))

    def rows(self):
        """The output rows so far: column name -> numpy array."""
        return self._sim.rows()

    def result(self):
        """Once finished: the same dict as run() returns."""
        return _result(self._sim.result())
