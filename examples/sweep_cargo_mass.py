"""Notebook-style example: how far does the barge heel while its own crane lifts a module
aboard, as the module gets heavier? The crane takes the module's weight onto the hull at
lift-off (a step of heeling moment), so the heel overshoots its static value. Sweeps the
cargo mass through shipmotion.run, plots the largest heel against the mass and saves the
figure.

    PYTHONPATH=build/python /usr/bin/python3 examples/sweep_cargo_mass.py [OUT.png]
"""

import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import shipmotion  # noqa: E402


def scenario(cargo_mass):
    """scenarios/anti_heeling.yaml's barge and lift, without the controller, shortened."""
    return {
        "name": "sweep-%g-t" % (cargo_mass / 1000),
        "vessel": {
            "hull": {"type": "box", "length": 100.0, "beam": 20.0, "depth": 10.0},
            "mass": 9.0e6,
            "centre_of_gravity": [0.0, 0.0, 5.5],
            "radii_of_gyration": [7.0, 25.0, 25.0],
            "added_mass": {"heave": 1.0e7, "roll": 1.6e8, "pitch": 6.4e9},
            "damping": {"linear": {"heave": 2.0e6, "pitch": 1.0e9}, "roll_damping_ratio": 0.1},
        },
        "cargo": [{"name": "module", "mass": cargo_mass, "size": [10.0, 6.0, 4.0],
                   "centre_of_gravity": [0.0, 7.0, 12.0], "load": {"time": 5.0, "duration": 20.0},
                   "ship_crane": True}],
        "simulation": {"duration": 60.0, "output_interval": 0.5},
    }


def sweep(masses):
    """max |heel| (deg) per cargo mass (kg)"""
    return [abs(shipmotion.run(scenario(m))["summary"]["extremes"]["max_heel"]["value_deg"])
            for m in masses]


def main(out_png):
    masses = [50e3, 100e3, 150e3, 200e3, 250e3, 300e3]
    heels = sweep(masses)
    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    ax.plot([m / 1000 for m in masses], heels, "o-", color="tab:blue")
    ax.set_xlabel("cargo mass (t)")
    ax.set_ylabel("max heel (deg)")
    ax.set_title("Barge lifting a module 7 m off the centreline (shipmotion %s)"
                 % shipmotion.__version__, fontsize=10)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out_png)
    for m, h in zip(masses, heels):
        print("%8.0f kg  %6.3f deg" % (m, h))
    return masses, heels


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "sweep_cargo_mass.png")
