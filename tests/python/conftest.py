"""Shared fixtures of the Python tests: where the build put the command and the module.

ctest runs each file with PYTHONPATH=<build>/python and SHIPMOTION_CLI, SHIPMOTION_BUILD_DIR
and SHIPMOTION_SOURCE_DIR set (cmake/package_tests.cmake)."""

import os
import pathlib

import pytest


def _env_path(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail("%s is not set: run the Python tests through ctest" % name)
    return pathlib.Path(value)


@pytest.fixture
def cli():
    return _env_path("SHIPMOTION_CLI")


@pytest.fixture
def build_dir():
    return _env_path("SHIPMOTION_BUILD_DIR")


@pytest.fixture
def source_dir():
    return _env_path("SHIPMOTION_SOURCE_DIR")


# the box barge of tests/support/box_barge.h (L 100, B 20, T 5, KG 6 m) as a dict
BARGE = {
    "name": "py-barge",
    "vessel": {
        "hull": {"type": "box", "length": 100.0, "beam": 20.0, "depth": 10.0},
        "mass": 1.025e7,
        "centre_of_gravity": [0.0, 0.0, 6.0],
        "radii_of_gyration": [8.0, 25.0, 26.0],
        "damping": {"linear": {"heave": 2.0e6, "pitch": 1.0e9}, "roll_damping_ratio": 0.05},
    },
    "simulation": {"duration": 8.0, "output_interval": 0.5,
                   "initial_offset": {"roll_deg": 3.0}},
}
