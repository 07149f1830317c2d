"""solve(): from Python objects and from run files, the Dataset against the command line's NetCDF,
progress, Ctrl-C's path, and bad input."""

import io
import math
import os
import signal
import threading
import time

import numpy as np
import pytest
import xarray as xr

import hydrobem
from hydrobem import _hydrobem

from conftest import run_cli, write_run_file

# The stated tolerance of "equal": the same code on the same mesh, so only the order of floating
# point sums (OpenMP) may differ: 1e-10 of each variable's largest magnitude.
RELATIVE = 1e-10

RUN_LINES = [
    'title = "round trip"',           # 1
    "[mesh]",                         # 2
    'generator = "hemisphere"',       # 3
    "radius = 1.0",                   # 4
    "panels = 128",                   # 5
    "[frequencies]",                  # 6
    'unit = "rad/s"',                 # 7
    "values = [0.8, 1.2]",            # 8
    "[headings]",                     # 9
    "values = [0.0, 45.0]",           # 10
    "[mass]",                         # 11
    "cog = [0.0, 0.0, -0.2]",         # 12
    "gyration_radii = [0.5, 0.5, 0.5]",  # 13
    "[output]",                       # 14
    'prefix = "round"',               # 15
    'formats = ["netcdf"]',           # 16
]


def assert_same_dataset(ours, reference):
    assert set(ours.data_vars) == set(reference.data_vars)
    assert set(ours.coords) == set(reference.coords)
    for name in list(reference.data_vars) + list(reference.coords):
        a, b = ours[name], reference[name]
        assert a.dims == b.dims, name
        assert a.attrs == b.attrs, name
        if b.dtype.kind in "fc":
            scale = float(np.max(np.abs(b.values))) if b.size else 0.0
            np.testing.assert_allclose(a.values, b.values, rtol=0, atol=RELATIVE * scale,
                                       err_msg=name)
        else:
            np.testing.assert_array_equal(a.values, b.values, err_msg=name)
    skip = {"creation_of_dataset"}
    assert {k: v for k, v in ours.attrs.items() if k not in skip} == \
        {k: v for k, v in reference.attrs.items() if k not in skip}


@pytest.fixture(scope="module")
def command_line_case(tmp_path_factory):
    """The run file solved by `hydrobem solve`, and its NetCDF as xarray opens it."""
    folder = tmp_path_factory.mktemp("round_trip")
    run = write_run_file(folder / "round.toml", RUN_LINES)
    run_cli("solve", run, "--quiet")
    with xr.open_dataset(folder / "results" / "round.nc") as reference:
        return run, reference.load()


# Mass properties for the solves below (without inertia, yaw has no mass and its RAO no answer).
BODY = dict(cog=[0.0, 0.0, -0.2], gyration_radii=[0.5, 0.5, 0.5])


def numpy_mesh():
    """The run file's mesh, through numpy arrays and back."""
    generated = hydrobem.generate_mesh("hemisphere", panels=128, symmetry=True, radius=1.0)
    return hydrobem.Mesh(np.array(generated.vertices), np.array(generated.panels),
                         lid=np.array(generated.lid), y_symmetry=generated.y_symmetry)


def test_numpy_mesh_solve_gives_the_command_lines_netcdf(command_line_case):
    _, reference = command_line_case
    ds = hydrobem.solve(mesh=numpy_mesh(), omega=[1.2, 0.8], headings=[0.0, 45.0],
                        prefix="round", quiet=True, **BODY)
    assert_same_dataset(ds, reference)
    # Capytaine's layout as the NetCDF writer states it: wave_direction in radians, complex last
    # of re/im, A[omega, radiating j, influenced i].
    np.testing.assert_allclose(ds.wave_direction, [0.0, math.pi / 4])
    assert list(ds.complex.values) == ["re", "im"]
    assert ds.added_mass.dims == ("omega", "radiating_dof", "influenced_dof")
    assert float(ds.rho) == 1025.0 and math.isinf(float(ds.water_depth))


def test_run_file_solve_gives_the_same_and_writes_what_the_command_line_writes(
        command_line_case, tmp_path):
    run, reference = command_line_case
    assert_same_dataset(hydrobem.solve(run, write=False, quiet=True), reference)
    ds = hydrobem.solve(run, output=tmp_path, quiet=True)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["round.nc"]
    with xr.open_dataset(tmp_path / "round.nc") as written:
        assert_same_dataset(written.load(), reference)
    assert_same_dataset(ds, reference)


def test_wamit_input_set_solves_like_the_command_line(data, tmp_path):
    pot = data / "runs" / "sphere_two_frequencies.pot"
    with pytest.warns(hydrobem.HydrobemWarning, match=r"IOPTN\(7\)"):  # as the CLI warns
        ds = hydrobem.solve(pot, output=tmp_path / "ours", quiet=True)
    run_cli("solve", pot, "-o", tmp_path / "theirs", "--quiet")
    ours = sorted(p.name for p in (tmp_path / "ours").iterdir())
    assert ours == sorted(p.name for p in (tmp_path / "theirs").iterdir())
    for name in ours:
        if name.endswith((".1", ".3", ".hst", ".4")):
            assert (tmp_path / "ours" / name).read_text() == \
                (tmp_path / "theirs" / name).read_text(), name
    assert ds.sizes["omega"] == 2


def test_objects_with_output_write_the_formats_asked_for(tmp_path):
    hydrobem.solve(mesh=numpy_mesh(), omega=[1.0], headings=[0.0], output=tmp_path,
                   prefix="one", formats=["wamit", "netcdf"], quiet=True, **BODY)
    names = {p.name for p in tmp_path.iterdir()}
    assert {"one.1", "one.3", "one.4", "one.hst", "one.out", "one.nc"} <= names
    assert not any(n.endswith((".csv", ".svg")) for n in names)


def test_rao_failures_are_warnings_and_the_rest_is_returned():
    # No inertia: yaw has neither mass nor stiffness, so the RAOs cannot be solved (the command
    # line warns and exits 2); the coefficients are still there.
    with pytest.warns(hydrobem.HydrobemWarning, match="RAO at omega = 1 rad/s"):
        ds = hydrobem.solve(mesh=numpy_mesh(), omega=[1.0], headings=[0.0], quiet=True)
    assert float(ds.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave")) > 0


class FakeTerminal(io.StringIO):
    def isatty(self):
        return True


def test_progress_is_the_command_lines_line_on_a_terminal_only(monkeypatch):
    terminal = FakeTerminal()
    monkeypatch.setattr("sys.stderr", terminal)
    hydrobem.solve(mesh=numpy_mesh(), omega=[0.8, 1.2], headings=[0.0], quiet=False, **BODY)
    shown = terminal.getvalue()
    # Two frequencies and the two limits: 4 steps, as `hydrobem solve` counts them.
    assert "\rfrequency 4 of 4, elapsed " in shown and "remaining 0.0 s" in shown
    assert shown.endswith("\n")
    quiet = FakeTerminal()
    monkeypatch.setattr("sys.stderr", quiet)
    hydrobem.solve(mesh=numpy_mesh(), omega=[0.8], headings=[0.0], quiet=True, **BODY)
    assert quiet.getvalue() == ""
    piped = io.StringIO()  # not a terminal: no progress either
    monkeypatch.setattr("sys.stderr", piped)
    hydrobem.solve(mesh=numpy_mesh(), omega=[0.8], headings=[0.0], **BODY)
    assert piped.getvalue() == ""


def test_an_error_in_progress_stops_the_run_between_frequencies_writing_nothing(tmp_path):
    # The path Ctrl-C takes: the callback's exception cancels the run (run_case's Cancellation)
    # after the steps under way, and comes out as it was raised; no file is written. Small
    # systems run two frequencies at once (one per core), so the other one under way may still
    # finish and report: at most two of the four steps.
    steps = []

    def stop(done, total):
        steps.append(done)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        _hydrobem.solve_objects(stop, mesh=numpy_mesh(), omega=[0.6, 0.8, 1.0, 1.2],
                                headings=[0.0], output=str(tmp_path / "out"))
    assert steps[0] == 1 and len(steps) <= 2, steps
    assert not (tmp_path / "out").exists()


def test_ctrl_c_during_a_solve_stops_it_between_frequencies_writing_nothing(tmp_path):
    # SIGINT while the sweep runs without the GIL: seen at the next step, as `hydrobem solve`
    # sees it (run_case's Cancellation), then KeyboardInterrupt; the output folder stays empty.
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            hydrobem.solve(mesh=hydrobem.generate_mesh("hemisphere", panels=400, symmetry=True),
                           omega=np.linspace(0.3, 3.0, 60), headings=[0.0], output=tmp_path / "out",
                           quiet=True, **BODY)
    finally:
        timer.cancel()
    assert time.monotonic() - started >= 0.5
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("arguments, field", [
    ({"omega": [-1.0]}, "frequencies"), ({"omega": []}, "frequencies"),
    ({"headings": [400.0]}, "headings"), ({"depth": -5.0}, "environment.depth"),
    ({"mass": -1.0}, "mass.mass"), ({"gyration_radii": [1, 2]}, "mass.gyration_radii"),
    ({"external_damping": np.eye(3)}, "damping.external"),
    ({"quadratic_damping": [-1, 0, 0, 0, 0, 0]}, "damping.quadratic"),
    ({"field_points": [[0.0, 0.0, 1.0]]}, "field_points.points"),
    ({"formats": ["excel"]}, "output.formats"), ({"mesh": None}, "mesh"),
    ({"method": "lu"}, "solver.method"),
    ({"lid_panel_size": -0.1}, "solver.lid_panel_size"),
    ({"lid": False, "lid_panel_size": 0.3}, "solver.lid_panel_size"),
    ({"run": "x.toml"}, "run"),
])
def test_bad_objects_are_input_errors_naming_the_run_file_key(arguments, field):
    given = dict(mesh=numpy_mesh(), omega=[1.0], headings=[0.0])
    given.update(arguments)
    run = given.pop("run", None)
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.solve(run, quiet=True, **given)
    assert raised.value.field == field, str(raised.value)


def test_bad_run_file_names_file_line_and_key(tmp_path):
    lines = list(RUN_LINES)
    lines[4] = "panels = -3"
    run = write_run_file(tmp_path / "bad.toml", lines)
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.solve(run, quiet=True)
    error = raised.value
    assert error.file == str(run) and error.line == 5 and error.field == "mesh.panels"
    assert str(error).startswith(f"{run}:5: mesh.panels:")
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.solve(tmp_path / "missing.toml")
    assert "missing.toml" in raised.value.file


def test_a_mesh_that_cannot_be_solved_is_refused_before_any_frequency():
    mesh = numpy_mesh()
    lifted = hydrobem.Mesh(mesh.vertices + [0, 0, 3.0], mesh.panels, y_symmetry=True)
    with pytest.raises(hydrobem.Error):
        hydrobem.solve(mesh=lifted, omega=[1.0], headings=[0.0], quiet=True)


def test_the_iterative_method_gives_the_direct_methods_dataset():
    # Issue 17: GMRES's A, B and X equal the dense LU's within 1e-5 of each variable's largest
    # magnitude (docs/theory.md, "Iterative solver").
    given = dict(mesh=numpy_mesh(), omega=[0.8, 1.2], headings=[0.0, 45.0], quiet=True, **BODY)
    direct = hydrobem.solve(method="direct", **given)
    iterative = hydrobem.solve(method="iterative", **given)
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        scale = float(np.abs(direct[name]).max())
        assert float(np.abs(iterative[name] - direct[name]).max()) <= 1e-5 * scale, name
