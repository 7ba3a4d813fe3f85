"""shipmotion.Simulation: a PID written in Python, stepping at the sample period, gives the
run of the same PID as a scenario controller to 1e-9 relative; set_input drives a pump by
its actuator's name (closed-form tank volumes); the state at a pause; refused inputs."""

import copy

import numpy as np
import pytest

import shipmotion
from conftest import BARGE

KP, KI, KD, T = 2.0e6, 4.0e5, 1.0e6, 0.1  # N m per deg, per deg s, per deg/s; s
SETPOINT = 0.5  # deg


def controlled(law):
    scenario = copy.deepcopy(BARGE)
    scenario["vessel"]["damping"]["roll_damping_ratio"] = 0.02
    scenario["controllers"] = [{
        "name": "fin", "signal": "roll_deg", "setpoint": SETPOINT, "law": law,
        "actuator": {"type": "moment", "axis": "roll", "max_moment": 1.0e9}, "sample_period": T}]
    scenario["simulation"] = {"duration": 6.0, "output_interval": 0.25,
                              "initial_offset": {"roll_deg": 4.0}}
    return scenario


class Pid:
    """stepLaw's PID (src/simulation/controller.cpp) written again in Python: rectangle-rule
    integral, backward-difference derivative, none at the first sample."""

    def __init__(self):
        self.integral, self.last_error, self.first = 0.0, 0.0, True

    def step(self, measured):
        e = SETPOINT - measured
        self.integral = self.integral + KI * e * T
        derivative = 0.0 if self.first else KD * (e - self.last_error) / T
        self.first, self.last_error = False, e
        return KP * e + self.integral + derivative


def run_outside():
    sim = shipmotion.Simulation(controlled({"type": "external"}))
    pid, commands = Pid(), []
    while not sim.finished:
        commands.append(pid.step(sim.state["row"]["roll_deg"]))
        sim.set_input("fin", commands[-1])
        sim.advance(T)
    return sim, commands


def test_python_pid_reproduces_the_scenario_pid():
    inside = shipmotion.run(controlled({"type": "pid", "kp": KP, "ki": KI, "kd": KD}))
    sim, commands = run_outside()
    outside = sim.rows()
    assert 1e6 < max(abs(c) for c in commands) < 1e9  # it worked, never at the limit
    assert list(outside) == list(inside["timeseries"])
    for name, values in inside["timeseries"].items():
        scale = max(np.max(np.abs(values)), 1e-300)
        np.testing.assert_allclose(outside[name], values, rtol=0, atol=1e-9 * scale,
                                   err_msg=name)
    assert abs(outside["roll_deg"][-1] - SETPOINT) < 1.0  # from 4 deg towards the setpoint
    assert sim.result()["exit_code"] == 0


def test_stepped_runs_are_deterministic():
    a, _ = run_outside()
    b, _ = run_outside()
    for name, values in a.rows().items():
        np.testing.assert_array_equal(b.rows()[name], values)


def test_set_input_drives_a_pump():
    scenario = copy.deepcopy(BARGE)
    scenario["vessel"]["mass"] = 9.0e6
    scenario["tanks"] = [
        {"name": "port", "centre": [0.0, 8.0, 2.5], "size": [20.0, 4.0, 5.0], "initial_volume": 200.0},
        {"name": "stbd", "centre": [0.0, -8.0, 2.5], "size": [20.0, 4.0, 5.0], "initial_volume": 200.0}]
    scenario["controllers"] = [{
        "name": "trim", "signal": "roll_deg", "setpoint": 0.0, "law": {"type": "external"},
        "actuator": {"name": "pump", "type": "pump", "from": "port", "to": "stbd", "max_flow": 1.5},
        "sample_period": 0.5}]
    scenario["simulation"] = {"duration": 20.0, "output_interval": 1.0}
    sim = shipmotion.Simulation(scenario)
    assert sim.time == 0.0
    sim.set_input("pump", 0.5)  # m^3/s from port to starboard
    sim.advance(10.0)
    state = sim.state
    assert state["time"] == 10.0
    # Q t of water moved: the tanks' volumes are exact piecewise-linear functions of time
    assert state["row"]["tank_port_m3"] == pytest.approx(195.0, abs=1e-9)
    assert state["row"]["tank_stbd_m3"] == pytest.approx(205.0, abs=1e-9)
    assert state["eta"][3] > 0.0  # water to starboard: starboard down is positive roll
    assert state["loading"]["mass"] == pytest.approx(9.0e6 + 400.0 * 1025.0, rel=1e-12)
    assert set(state) == {"time", "eta", "nu", "loading", "row"}
    rows = sim.rows()
    np.testing.assert_array_equal(rows["time_s"], np.arange(10.0))  # 10 s itself comes next
    with pytest.raises(ValueError, match="nothing"):
        sim.set_input("nothing", 1.0)
    with pytest.raises(ValueError):
        sim.advance(-1.0)
    sim.advance(100.0)
    assert sim.finished and sim.time == 20.0
    with pytest.raises(RuntimeError):
        sim.advance(1.0)
    assert len(sim.result()["timeseries"]["time_s"]) == 21


def test_a_scenario_controller_takes_no_input():
    sim = shipmotion.Simulation(controlled({"type": "pid", "kp": 1.0, "ki": 0.0, "kd": 0.0}))
    with pytest.raises(ValueError, match="no external law"):
        sim.set_input("fin", 1.0)
