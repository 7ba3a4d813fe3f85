"""examples/sweep_cargo_mass.py: it runs, saves a PNG, and its numbers are physics. The
barge's own crane takes the module's weight onto the hull at lift-off, a step of heeling
moment: the heel settles at the wall-sided box's static heel,
tan(phi) (GM + BM tan^2(phi) / 2) = w y / Delta, and its largest value is that of a damped
oscillator's step response, 1 + exp(-pi zeta / sqrt(1 - zeta^2)) times the static heel."""

import importlib.util
import math

import pytest

import shipmotion


def load_example(source_dir):
    spec = importlib.util.spec_from_file_location(
        "sweep_cargo_mass", source_dir / "examples" / "sweep_cargo_mass.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def static_heel_deg(cargo_mass):
    """the box barge of the example with the module on board, upright hydrostatics of a
    wall-sided box (PHYSICS.md section 4)"""
    L, B, rho = 100.0, 20.0, 1025.0
    m0, kg0, y, kg_cargo = 9.0e6, 5.5, 7.0, 12.0
    mass = m0 + cargo_mass
    T = mass / (rho * L * B)
    KG = (m0 * kg0 + cargo_mass * kg_cargo) / mass
    BM = B * B / (12 * T)
    GM = T / 2 + BM - KG
    lever = cargo_mass * y / mass  # m, the transverse shift of G
    # solve tan(phi) (GM + BM tan^2(phi) / 2) = lever for tan(phi) by Newton
    t = lever / GM
    for _ in range(50):
        t -= (t * (GM + 0.5 * BM * t * t) - lever) / (GM + 1.5 * BM * t * t)
    return math.degrees(math.atan(t))


def test_final_heel_is_the_static_heel(source_dir):
    example = load_example(source_dir)
    roll = shipmotion.run(example.scenario(200e3))["timeseries"]["roll_deg"]
    # 35 s after the lift ends, the roll oscillation (period about 8 s, damping ratio 0.1)
    # has decayed to a few per cent of the small overshoot a 20 s hand-over leaves
    assert abs(roll[-1]) == pytest.approx(static_heel_deg(200e3), rel=0.01)


def test_the_example_sweeps_and_saves_its_figure(source_dir, tmp_path):
    example = load_example(source_dir)
    png = tmp_path / "sweep.png"
    masses, heels = example.main(str(png))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 10000  # a drawn figure, not an empty canvas
    assert all(b > a for a, b in zip(heels, heels[1:]))
    zeta = 0.1  # the scenario's roll_damping_ratio
    overshoot = 1 + math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta))
    for m, h in zip(masses, heels):
        # zeta is set from the loading at t = 0; the module changes GM and the roll inertia
        # by a few per cent, zeta and so the overshoot factor by well under 1 %
        assert h == pytest.approx(static_heel_deg(m) * overshoot, rel=0.01), m
