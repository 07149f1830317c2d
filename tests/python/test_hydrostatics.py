"""Hydrostatics: exact values of a box, the command line's numbers, bad input."""

import numpy as np
import pytest

import hydrobem

from conftest import cli_json


def test_box_barge_has_the_exact_volume_waterplane_and_heave_stiffness():
    mesh = hydrobem.generate_mesh("barge", panels=300, length=10.0, beam=4.0, draft=2.0)
    h = hydrobem.hydrostatics(mesh, rho=1000.0, g=9.81, cog=[0.0, 0.0, -0.5])
    assert h["volume"] == pytest.approx(80.0, rel=1e-10)
    assert h["waterplane_area"] == pytest.approx(40.0, rel=1e-10)
    np.testing.assert_allclose(h["center_of_buoyancy"], [0, 0, -1.0], atol=1e-10)
    assert h["restoring"][2, 2] == pytest.approx(1000.0 * 9.81 * 40.0, rel=1e-10)
    # GM_T = KB + BM - KG = 1 + B^2 / (12 T) - 1.5 (m), about a box (Rawson & Tupper, ch. 4).
    assert h["gm_transverse"] == pytest.approx(1.0 + 16.0 / 24.0 - 1.5, rel=1e-9)
    assert h["mass"] == pytest.approx(80000.0, rel=1e-10)  # rho V when no mass is given


def test_same_numbers_and_keys_as_the_command_line(data, tmp_path):
    path = data / "runs" / "sphere.gdf"
    ours = hydrobem.hydrostatics(hydrobem.read_mesh(path), mass=500.0, cog=[0, 0, -0.3],
                                 gyration_radii=[0.4, 0.4, 0.4], integration="centroid")
    theirs = cli_json("hydrostatics", path, "--mass", 500, "--cog", 0, 0, -0.3,
                      "--gyration", 0.4, 0.4, 0.4, "--integration", "centroid")
    assert set(ours) == set(theirs)
    for key, value in theirs.items():
        if isinstance(value, (int, float, list)) and key != "warnings":
            np.testing.assert_allclose(ours[key], value, rtol=1e-12, atol=1e-12, err_msg=key)
        else:
            assert ours[key] == value, key


@pytest.mark.parametrize("options, field", [
    ({"rho": -1.0}, "rho"), ({"gyration_radii": [-1.0, 0.0, 0.0]}, "r44"),
    ({"integration": "simpson"}, ""),
])
def test_bad_options_are_input_errors(options, field):
    mesh = hydrobem.generate_mesh("hemisphere", panels=100)
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.hydrostatics(mesh, **options)
    assert field in raised.value.field


def test_a_mesh_entirely_above_the_water_is_refused():
    mesh = hydrobem.generate_mesh("hemisphere", panels=100)
    lifted = hydrobem.Mesh(mesh.vertices + [0, 0, 5.0], mesh.panels)
    with pytest.raises(hydrobem.InputError):
        hydrobem.hydrostatics(lifted)
