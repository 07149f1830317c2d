"""The examples of examples/python/ run as a user runs them (a fresh interpreter, an output
folder), and what they write says what they claim."""

import csv
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(os.environ.get(
    "HYDROBEM_EXAMPLES", pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))


def run_example(name, output):
    done = subprocess.run([sys.executable, str(EXAMPLES / name), str(output)],
                          capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr
    return done


def read_csv(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def assert_image(path, signature):
    assert path.stat().st_size > 1000 and path.read_bytes().startswith(signature)


def test_convergence_study_converges_to_hulme(tmp_path):
    run_example("convergence_study.py", tmp_path)
    rows = read_csv(tmp_path / "convergence.csv")
    errors = [abs(float(r["A33_error"])) for r in rows]
    # Refining the mesh brings A33 closer to Hulme's value, to within 2 % on the finest mesh.
    assert errors[-1] < errors[0] and errors[-1] < 0.02, errors
    assert abs(float(rows[-1]["B33_error"])) < 0.03
    assert_image(tmp_path / "convergence.png", b"\x89PNG")


def test_heading_sweep_rao_obeys_the_barges_symmetry(tmp_path):
    run_example("heading_sweep.py", tmp_path)
    rows = read_csv(tmp_path / "heading_sweep.csv")
    by = {(round(float(r["period_s"]), 6), round(float(r["heading_deg"]))): r for r in rows}
    assert len(by) == 3 * 13
    for (period, heading), r in by.items():
        mirror = by[(period, 180 - heading)]
        # The barge is symmetric fore and aft: heave and roll are the same for beta and 180 - beta.
        for mode in ("Heave", "Roll"):
            assert float(r[mode]) == pytest.approx(float(mirror[mode]), rel=1e-6, abs=1e-9)
        if heading in (0, 180):  # head and following seas excite no sway, roll or yaw
            assert max(float(r[m]) for m in ("Sway", "Roll", "Yaw")) < 1e-6 * float(r["Heave"])
    assert (tmp_path / "heading_sweep.svg").read_text().lstrip().startswith("<?xml")


def test_comparison_with_wamit_agrees_within_the_validated_margin(tmp_path):
    run_example("compare_with_wamit.py", tmp_path)
    rows = read_csv(tmp_path / "compare_with_wamit.csv")
    assert len(rows) == 6
    for r in rows:  # WAMIT's own mesh and the same constant-panel method: within 0.1 %
        for key in ("added_mass", "damping", "excitation"):
            assert float(r[key]) < 1e-3, (r["mode"], r["omega"], key, r[key])
    assert_image(tmp_path / "compare_with_wamit.png", b"\x89PNG")
    assert (tmp_path / "hydrobem" / "sphere_two_frequencies.1").exists()
