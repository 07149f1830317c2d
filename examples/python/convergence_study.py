"""Mesh convergence of a floating hemisphere's heave added mass and damping against Hulme (1982).

    python3 examples/python/convergence_study.py [OUTPUT_FOLDER]

Solves the generated hemisphere (R = 1 m, deep water) at K R = 0.5 (K = omega^2 / g) on meshes of
increasing panel count, compares A33 and B33 with Hulme's semi-analytic values
(tests/data/analytic/hulme1982_hemisphere.csv: A_bar = A / (rho 2/3 pi R^3), B_bar = B / (rho omega
2/3 pi R^3)), and writes convergence.csv and the plot convergence.png in OUTPUT_FOLDER (default .).
"""

import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hydrobem  # noqa: E402

RADIUS, G, RHO = 1.0, 9.80665, 1025.0
KR = 0.5
HULME_A, HULME_B = 0.5861, 0.3391  # heave at K a = 0.5 (Hulme 1982, Table 1, as transcribed)
PANELS = [64, 128, 256, 512]


def main(output):
    output.mkdir(parents=True, exist_ok=True)
    omega = math.sqrt(KR * G / RADIUS)
    volume = 2.0 / 3.0 * math.pi * RADIUS**3
    rows = []
    for panels in PANELS:
        mesh = hydrobem.generate_mesh("hemisphere", panels=panels, symmetry=True, radius=RADIUS)
        # A mass for the RAOs the solve also gives (A and B do not depend on it).
        ds = hydrobem.solve(mesh=mesh, omega=[omega], headings=[0.0], rho=RHO, g=G,
                            cog=[0.0, 0.0, -0.2], gyration_radii=[0.5, 0.5, 0.5], limits=False,
                            quiet=True)
        heave = dict(omega=omega, radiating_dof="Heave", influenced_dof="Heave")
        a_bar = float(ds.added_mass.sel(heave)) / (RHO * volume)
        b_bar = float(ds.radiation_damping.sel(heave)) / (RHO * omega * volume)
        full_body = 2 * int((~mesh.lid).sum())  # the stored half, mirrored on y = 0
        rows.append({"panels": full_body, "A33_bar": a_bar, "B33_bar": b_bar,
                     "A33_error": a_bar / HULME_A - 1.0, "B33_error": b_bar / HULME_B - 1.0})
        print(f"{rows[-1]['panels']:5d} panels  A33 {a_bar:.4f} ({rows[-1]['A33_error']:+.2%})"
              f"  B33 {b_bar:.4f} ({rows[-1]['B33_error']:+.2%})")
    with open(output / "convergence.csv", "w", newline="") as file:
        writer = csv.DictWriter(file, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    figure, axes = plt.subplots(figsize=(6, 4))
    n = [r["panels"] for r in rows]
    axes.loglog(n, [abs(r["A33_error"]) for r in rows], "o-", label="added mass A33")
    axes.loglog(n, [abs(r["B33_error"]) for r in rows], "s-", label="damping B33")
    axes.set_xlabel("panels (full body)")
    axes.set_ylabel("|relative difference| from Hulme (1982)")
    axes.set_title(f"Hemisphere R = {RADIUS} m, heave at KR = {KR}")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(output / "convergence.png", dpi=100)


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "."))
