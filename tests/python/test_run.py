"""shipmotion.run and shipmotion.hydrostatics: a path, YAML text and a dict are the same
scenario; the arrays are the command's timeseries.csv; the box barge's closed forms; bad
input raises ValueError with the command's exit-2 message."""

import csv
import json
import subprocess

import numpy as np
import pytest

import shipmotion
from conftest import BARGE


def write_scenario(tmp_path, scenario=BARGE):
    path = tmp_path / "barge.yaml"
    path.write_text(json.dumps(scenario))  # JSON is YAML
    return path


def test_path_yaml_text_and_dict_are_the_same_run(tmp_path):
    path = write_scenario(tmp_path)
    runs = [shipmotion.run(str(path)), shipmotion.run(path), shipmotion.run(path.read_text()),
            shipmotion.run(BARGE)]
    for other in runs[1:]:
        assert list(other["timeseries"]) == list(runs[0]["timeseries"])
        for name, values in runs[0]["timeseries"].items():
            np.testing.assert_array_equal(other["timeseries"][name], values)
    result = runs[0]
    assert result["exit_code"] == 0
    assert result["timeseries"]["time_s"].dtype == np.float64
    np.testing.assert_array_equal(result["timeseries"]["time_s"], np.arange(17) * 0.5)
    assert result["summary"]["complete"] is True
    assert result["summary"]["name"] == "py-barge"


def test_arrays_are_the_commands_timeseries(tmp_path, cli):
    path = write_scenario(tmp_path)
    out = tmp_path / "out"
    subprocess.run([str(cli), "run", str(path), "--out", str(out), "--no-report"], check=True,
                   capture_output=True)
    with open(out / "timeseries.csv") as f:
        table = list(csv.reader(f))
    result = shipmotion.run(path)["timeseries"]
    assert table[0] == list(result)
    for c, name in enumerate(table[0]):
        # the CSV holds the shortest text that reads back as the same double
        np.testing.assert_array_equal([float(row[c]) for row in table[1:]], result[name],
                                      err_msg=name)
    summary = json.loads((out / "summary.json").read_text())
    assert shipmotion.run(path)["summary"]["extremes"] == summary["extremes"]


def test_hydrostatics_of_the_box_barge_in_closed_form(tmp_path, cli):
    L, B, T, KG = 100.0, 20.0, 5.0, 6.0
    h = shipmotion.hydrostatics(BARGE)
    assert h["displacement_m3"] == pytest.approx(L * B * T, rel=1e-6)
    assert h["draft_m"] == pytest.approx(T, abs=1e-8)
    assert h["gm_t_m"] == pytest.approx(T / 2 + B * B / (12 * T) - KG, abs=1e-8)
    path = write_scenario(tmp_path)
    subprocess.run([str(cli), "hydrostatics", str(path), "--out", str(tmp_path / "h")],
                   check=True, capture_output=True)
    assert shipmotion.hydrostatics(path) == json.loads((tmp_path / "h/hydrostatics.json").read_text())


def test_bad_input_raises_value_error_with_the_commands_message(tmp_path, cli):
    bad = json.loads(json.dumps(BARGE))
    bad["vessel"]["mass"] = -5.0
    path = write_scenario(tmp_path, bad)
    command = subprocess.run([str(cli), "run", str(path), "--out", str(tmp_path / "o")],
                             capture_output=True, text=True)
    assert command.returncode == 2
    with pytest.raises(ValueError) as error:
        shipmotion.run(path)
    assert command.stderr == "shipmotion run: error: %s\n" % error.value
    assert "barge.yaml:1:" in str(error.value) and "mass" in str(error.value)
    with pytest.raises(shipmotion.InputError):
        shipmotion.hydrostatics("name: x\nvessel: 3\n")
    with pytest.raises(ValueError, match="missing.yaml"):
        shipmotion.run(str(tmp_path / "missing.yaml"))
    with pytest.raises(TypeError):
        shipmotion.run(42)
