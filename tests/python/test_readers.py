"""read_wamit and read_netcdf: WAMIT's own numbers in the Dataset (read here from the text with
nothing of hydrobem's), our NetCDF through hydrobem's reader, and bad input."""

import math

import numpy as np
import pytest
import xarray as xr

import hydrobem

from conftest import run_cli, write_run_file
from test_solve import RUN_LINES, assert_same_dataset

SPHERE = "wamit/01_hemisphere_R1_deep_quarter/sphere"
DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]


def wamit_rows(path):
    """The numeric rows of a WAMIT output file (the header line, if any, skipped)."""
    rows = []
    for line in path.read_text().splitlines():
        try:
            rows.append([float(v) for v in line.split()])
        except ValueError:
            continue
    return rows


def test_read_wamit_holds_wamits_coefficients_dimensional_and_conjugated(data):
    rho, g = 1000.0, 9.81
    ds = hydrobem.read_wamit(data / SPHERE, rho=rho, g=g)
    checked = 0
    added_mass, damping = ds.added_mass.values, ds.radiation_damping.values
    omegas = list(ds.omega.values)
    # .1: PER I J Abar Bbar; with ULEN = 1, A = rho Abar and B = rho omega Bbar (WAMIT manual 4.2);
    # element [omega, j, i] is A_ij (radiating j, influenced i).
    for per, i, j, *values in wamit_rows(data / (SPHERE + ".1")):
        if per <= 0 or len(values) < 2:
            continue
        omega = 2 * math.pi / per
        k = min(range(len(omegas)), key=lambda n: abs(omegas[n] - omega))
        assert omegas[k] == pytest.approx(omega, rel=1e-6)
        at = (k, int(j) - 1, int(i) - 1)
        assert added_mass[at] == pytest.approx(rho * values[0], rel=1e-6, abs=1e-9)
        assert damping[at] == pytest.approx(rho * omega * values[1], rel=1e-6, abs=1e-9)
        checked += 1
    assert checked > 100
    # .3: PER BETA I |X| phase Re Im, X = rho g Xbar (forces, ULEN = 1) in exp(+i w t); the
    # Dataset holds Capytaine's exp(-i w t): the conjugate.
    for per, beta, i, _, _, re, im in wamit_rows(data / (SPHERE + ".3"))[:40]:
        x = ds.excitation_force.sel(influenced_dof=DOFS[int(i) - 1]).sel(
            omega=2 * math.pi / per, wave_direction=math.radians(beta), method="nearest")
        scale = rho * g  # ULEN = 1: forces and moments alike
        assert float(x.sel(complex="re")) == pytest.approx(scale * re, rel=1e-6, abs=1e-9)
        assert float(x.sel(complex="im")) == pytest.approx(-scale * im, rel=1e-6, abs=1e-9)
    # PER = 0 rows: A(inf) (this run has no PER = -1 rows, so no A(0)).
    limits = {(int(i), int(j)): v[0] for per, i, j, *v in wamit_rows(data / (SPHERE + ".1"))
              if per == 0}
    assert "zero_frequency_added_mass" not in ds and limits
    for (i, j), value in limits.items():
        a = ds.infinite_frequency_added_mass.sel(radiating_dof=DOFS[j - 1],
                                                 influenced_dof=DOFS[i - 1])
        assert float(a) == pytest.approx(rho * value, rel=1e-6, abs=1e-9)
    assert float(ds.rho) == rho and float(ds.g) == g


def test_read_netcdf_of_the_command_lines_file_gives_the_dataset_xarray_opens(tmp_path):
    run = write_run_file(tmp_path / "round.toml", RUN_LINES)
    run_cli("solve", run, "--quiet")
    path = tmp_path / "results" / "round.nc"
    ours = hydrobem.read_netcdf(path)
    with xr.open_dataset(path) as opened:
        reference = opened.load()
    # hydrobem's reader keeps what the file holds except the derived parts (none here) and the
    # creation time, which the in-memory dataset takes anew.
    assert_same_dataset(ours, reference)


def test_readers_name_the_missing_or_bad_file(tmp_path, data):
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.read_wamit(tmp_path / "none")
    assert "none.1" in raised.value.file
    bad = tmp_path / "bad"
    (tmp_path / "bad.1").write_text("  1.0  1  1  x  0.5\n")
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.read_wamit(bad)
    assert raised.value.line == 1 and raised.value.file.endswith("bad.1")
    with pytest.raises(hydrobem.InputError):
        hydrobem.read_wamit(data / SPHERE, rho=-1.0)
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.read_netcdf(tmp_path / "none.nc")
    assert "none.nc" in raised.value.file
    not_ours = tmp_path / "other.nc"
    xr.Dataset({"x": ("n", np.arange(3.0))}).to_netcdf(not_ours)
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.read_netcdf(not_ours)
    # The first variable the layout requires that the file lacks.
    assert raised.value.field in ("omega", "rho", "g", "water_depth")
    assert raised.value.file.endswith("other.nc")
