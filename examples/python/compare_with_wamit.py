"""hydrobem against WAMIT on WAMIT's own hemisphere input, through the same Dataset.

    python3 examples/python/compare_with_wamit.py [OUTPUT_FOLDER]

Solves tests/data/runs/sphere_two_frequencies.pot (WAMIT's hemisphere R = 1 m of
tests/data/wamit/01, omega = 1 and 2 rad/s, headings 0 and 45 deg) unchanged, reads WAMIT's own
results for that case (tests/data/wamit/01_hemisphere_R1_deep_quarter/sphere.1, .3, ...) into the
same Dataset layout, and compares added mass, damping and excitation mode by mode. Writes
compare_with_wamit.csv (relative differences) and compare_with_wamit.png in OUTPUT_FOLDER.
"""

import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import hydrobem  # noqa: E402

DATA = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data"
MODES = ["Surge", "Heave", "Pitch"]  # the modes a hemisphere's heading-0 problem excites


def relative(ours, theirs):
    return float(abs(ours - theirs) / abs(theirs))


def main(output):
    output.mkdir(parents=True, exist_ok=True)
    ours = hydrobem.solve(DATA / "runs" / "sphere_two_frequencies.pot", output=output / "hydrobem",
                          quiet=True)
    wamit = hydrobem.read_wamit(DATA / "wamit" / "01_hemisphere_R1_deep_quarter" / "sphere")
    # WAMIT's run has both frequencies among its 200 (to the 7 digits of its periods).
    wamit = wamit.sel(omega=ours.omega.values, method="nearest")
    assert np.allclose(wamit.omega, ours.omega, rtol=1e-5)
    wamit = wamit.assign_coords(omega=ours.omega.values)
    rows = []
    for omega in ours.omega.values:
        for mode in MODES:
            pair = dict(omega=omega, radiating_dof=mode, influenced_dof=mode)
            force = dict(omega=omega, wave_direction=0.0, influenced_dof=mode)
            x_ours = ours.excitation_force.sel(force)
            x_wamit = wamit.excitation_force.sel(force)
            rows.append({
                "omega": omega, "mode": mode,
                "added_mass": relative(ours.added_mass.sel(pair), wamit.added_mass.sel(pair)),
                "damping": relative(ours.radiation_damping.sel(pair),
                                    wamit.radiation_damping.sel(pair)),
                "excitation": relative(np.hypot(*x_ours.values), np.hypot(*x_wamit.values)),
            })
            print(f"omega {omega:.1f} rad/s {mode:6s}  A {rows[-1]['added_mass']:.2%}  "
                  f"B {rows[-1]['damping']:.2%}  |X| {rows[-1]['excitation']:.2%}")
    with open(output / "compare_with_wamit.csv", "w", newline="") as file:
        writer = csv.DictWriter(file, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    figure, axes = plt.subplots(figsize=(7, 3.5))
    labels = [f"{r['mode']}\n{r['omega']:.0f} rad/s" for r in rows]
    x = np.arange(len(rows))
    for shift, key in zip((-0.25, 0.0, 0.25), ("added_mass", "damping", "excitation")):
        axes.bar(x + shift, [100 * r[key] for r in rows], width=0.25, label=key)
    axes.set_xticks(x, labels)
    axes.set_ylabel("difference from WAMIT (%)")
    axes.set_title("Hemisphere R = 1 m, WAMIT's mesh and input")
    axes.legend()
    figure.tight_layout()
    figure.savefig(output / "compare_with_wamit.png", dpi=100)


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "."))
