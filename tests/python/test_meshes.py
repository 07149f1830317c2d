"""Meshes as numpy arrays: in and out, files, generators, and their bad input."""

import math

import numpy as np
import pytest

import hydrobem

from conftest import cli_json

# A closed unit cube below the waterline (z from -1 to 0), normals out, with a lid panel on top.
CUBE_VERTICES = np.array([[0, 0, -1], [1, 0, -1], [1, 1, -1], [0, 1, -1],
                          [0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
CUBE_PANELS = np.array([[0, 3, 2, 1], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]])


def test_arrays_round_trip_with_triangles_and_lid():
    panels = np.vstack([CUBE_PANELS, [[4, 5, 6, 7]]])
    lid = np.array([False] * 5 + [True])
    mesh = hydrobem.Mesh(CUBE_VERTICES, panels, lid=lid, name="cube")
    assert len(mesh) == 6
    np.testing.assert_array_equal(mesh.vertices, CUBE_VERTICES)
    np.testing.assert_array_equal(mesh.panels, panels)
    np.testing.assert_array_equal(mesh.lid, lid)
    assert mesh.name == "cube" and not mesh.x_symmetry and not mesh.y_symmetry
    # (M, 3) triangles come back with their third vertex repeated.
    triangles = hydrobem.Mesh(CUBE_VERTICES, np.array([[0, 1, 2]]), y_symmetry=True)
    np.testing.assert_array_equal(triangles.panels, [[0, 1, 2, 2]])
    assert triangles.y_symmetry


@pytest.mark.parametrize("vertices, panels, lid, field", [
    (np.zeros((4, 2)), CUBE_PANELS, None, "vertices"),
    (np.array([[0, 0, np.nan]] * 8), CUBE_PANELS, None, "vertices"),
    (CUBE_VERTICES, np.zeros((2, 5), dtype=int), None, "panels"),
    (CUBE_VERTICES, np.array([[0, 1, 2, 8]]), None, "panels"),
    (CUBE_VERTICES, np.array([[0, 1, 2, -1]]), None, "panels"),
    (CUBE_VERTICES, CUBE_PANELS, np.array([True]), "lid"),
])
def test_bad_arrays_are_input_errors_naming_the_field(vertices, panels, lid, field):
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.Mesh(vertices, panels, lid=lid)
    assert raised.value.field == field
    assert isinstance(raised.value, ValueError)


def test_file_round_trip_keeps_the_mesh(tmp_path):
    mesh = hydrobem.Mesh(CUBE_VERTICES, CUBE_PANELS, name="cube")
    mesh.write(tmp_path / "cube.gdf")
    back = hydrobem.read_mesh(tmp_path / "cube.gdf")
    assert len(back) == len(mesh)
    np.testing.assert_allclose(back.vertices[back.panels], mesh.vertices[mesh.panels], atol=1e-9)
    assert back.source.endswith("cube.gdf")
    with pytest.raises(hydrobem.InputError) as raised:  # a format no extension names
        mesh.write(tmp_path / "cube.xyz")
    assert raised.value.file.endswith("cube.xyz")
    assert not (tmp_path / "cube.xyz").exists()


def test_read_mesh_of_a_data_file_matches_the_command_line(data):
    path = data / "runs" / "sphere.gdf"
    mesh = hydrobem.read_mesh(path)
    info = cli_json("mesh", "info", path)
    assert len(mesh) == info["panels"]
    assert mesh.vertices.shape[1] == 3 and mesh.panels.shape == (len(mesh), 4)


def test_missing_or_malformed_mesh_file_is_an_input_error_naming_it(tmp_path):
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.read_mesh(tmp_path / "none.gdf")
    assert "none.gdf" in raised.value.file
    bad = tmp_path / "bad.gdf"
    bad.write_text("header\n1.0 9.80665\n0 0\n1\n0 0 0\n1 0 x\n")
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.read_mesh(bad)
    assert raised.value.file.endswith("bad.gdf") and raised.value.line > 0


@pytest.mark.parametrize("generator, dimensions", [
    ("hemisphere", {"radius": 2.0}), ("cylinder", {"radius": 1.0, "draft": 2.0}),
    ("barge", {"length": 10.0, "beam": 4.0, "draft": 2.0}),
    ("wigley", {"length": 10.0, "beam": 1.0, "draft": 0.625}),
    ("tanker", {"length": 100.0, "beam": 16.0, "draft": 6.0}), ("esso-osaka", {}),
])
def test_generators_make_the_bodies_their_dimensions_describe(generator, dimensions):
    mesh = hydrobem.generate_mesh(generator, panels=200, **dimensions)
    assert set(dimensions) <= set(hydrobem.generator_dimensions(generator))
    assert mesh.panels.max() < len(mesh.vertices) and len(mesh) > 100
    z = mesh.vertices[:, 2]
    assert z.max() <= 1e-9  # the wetted part only
    if "draft" in dimensions:
        assert z.min() == pytest.approx(-dimensions["draft"], rel=1e-9)
    half = hydrobem.generate_mesh(generator, panels=200, symmetry=True, **dimensions)
    assert half.y_symmetry and len(half) < len(mesh)


def test_generated_hemisphere_volume_converges_to_two_thirds_pi_r_cubed():
    # The panelled volume approaches 2/3 pi R^3 from below as the panels refine (inscribed).
    exact = 2.0 / 3.0 * math.pi * 8.0
    errors = [exact - hydrobem.hydrostatics(hydrobem.generate_mesh("hemisphere", panels=n,
                                                                   radius=2.0))["volume"]
              for n in (100, 400)]
    assert 0 < errors[1] < errors[0] / 2 and errors[1] / exact < 0.02


@pytest.mark.parametrize("generator, dimensions, field", [
    ("sphere", {}, ""), ("barge", {"radius": 1.0}, "radius"),
    ("cylinder", {"radius": -1.0}, "radius"), ("tanker", {"draft": 0.0}, "draft"),
])
def test_bad_generator_input_is_an_input_error(generator, dimensions, field):
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.generate_mesh(generator, panels=100, **dimensions)
    if field:
        assert raised.value.field == field
    else:
        assert "sphere" in str(raised.value)
        with pytest.raises(hydrobem.InputError):
            hydrobem.generator_dimensions(generator)
