"""RAOs of a box barge over wave headings, from one solve with every heading.

    python3 examples/python/heading_sweep.py [OUTPUT_FOLDER]

A generated barge (40 m x 10 m x 4 m draft, floating freely, COG on the waterline) solved at a
few wave periods and headings 0 to 180 deg (the propagation direction, counter-clockwise from +x:
0 is a following sea, 90 a beam sea from starboard). Writes heading_sweep.csv (|RAO| per period,
heading and mode) and heading_sweep.svg, the heave, roll and pitch RAOs against the heading.
"""

import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hydrobem  # noqa: E402

PERIODS = [6.0, 9.0, 12.0]        # s
HEADINGS = list(range(0, 181, 15))  # deg
MODES = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]


def main(output):
    output.mkdir(parents=True, exist_ok=True)
    mesh = hydrobem.generate_mesh("barge", panels=300, symmetry=True, length=40.0, beam=10.0,
                                  draft=4.0)
    ds = hydrobem.solve(mesh=mesh, omega=[2 * math.pi / t for t in PERIODS], headings=HEADINGS,
                        cog=[0.0, 0.0, 0.0], gyration_radii=[3.5, 10.0, 10.0], limits=False,
                        quiet=True)
    # |RAO| from Capytaine's re/im pair (the conjugate of hydrobem's: the same modulus).
    amplitude = np.hypot(ds.RAO.sel(complex="re"), ds.RAO.sel(complex="im"))
    with open(output / "heading_sweep.csv", "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["period_s", "heading_deg", *MODES])
        for omega in ds.omega.values:
            for direction in ds.wave_direction.values:
                values = amplitude.sel(omega=omega, wave_direction=direction)
                writer.writerow([2 * math.pi / omega, math.degrees(direction),
                                 *values.sel(radiating_dof=MODES).values])
    figure, axes = plt.subplots(1, 3, figsize=(11, 3.5), sharex=True)
    for ax, mode, unit in zip(axes, ["Heave", "Roll", "Pitch"], ["m/m", "deg/m", "deg/m"]):
        scale = 1.0 if mode == "Heave" else 180.0 / math.pi
        for omega in ds.omega.values:
            ax.plot(HEADINGS, scale * amplitude.sel(omega=omega, radiating_dof=mode),
                    "o-", label=f"T = {2 * math.pi / omega:.0f} s")
        ax.set_title(f"{mode} RAO")
        ax.set_xlabel("heading (deg)")
        ax.set_ylabel(unit)
        ax.grid(alpha=0.3)
    axes[0].legend()
    figure.tight_layout()
    figure.savefig(output / "heading_sweep.svg")
    print(f"wrote {output / 'heading_sweep.csv'} and {output / 'heading_sweep.svg'}")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "."))
