"""simulate(): the time series and the summary of `hydrobem simulate --json`, and bad input."""

import numpy as np
import pytest

import hydrobem

from conftest import cli_json

def simulation_file(folder, data, cog_z=-0.4, name="regular"):
    """tests/data/timedomain/cylinder_regular.toml, shortened, with absolute paths into `folder`."""
    text = (data / "timedomain" / "cylinder_regular.toml").read_text()
    prefix = data / "wamit" / "03_cylinder_R0.35_T0.63_h3" / "cyl"
    text = text.replace('prefix = "../wamit/03_cylinder_R0.35_T0.63_h3/cyl"', f'prefix = "{prefix}"')
    text = text.replace("duration = 40.0", "duration = 10.0")
    text = text.replace("center_of_gravity = [0.0, 0.0, -0.4]",
                        f"center_of_gravity = [0.0, 0.0, {cog_z}]")
    text = text.replace('file = "cylinder_regular_out.csv"', f'file = "{name}.csv"\nplots = "{name}"')
    path = folder / f"{name}.toml"
    path.write_text(text)
    return path


def test_series_and_summary_are_the_command_lines(tmp_path, data):
    path = simulation_file(tmp_path, data)
    series, summary = hydrobem.simulate(path)
    reference = cli_json("simulate", path)
    assert set(summary) == set(reference)
    for key, value in reference.items():
        if key != "wall_time_s":
            assert summary[key] == pytest.approx(value, rel=1e-12) if isinstance(value, float) \
                else summary[key] == value, key
    # The CSV the run wrote (10 digits) holds the same series.
    table = np.loadtxt(tmp_path / "regular.csv", delimiter=",", skiprows=1)
    np.testing.assert_allclose(series.time, table[:, 0], rtol=1e-9)
    np.testing.assert_allclose(series.position, table[:, 1:7], rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(series.velocity, table[:, 7:13], rtol=1e-8, atol=1e-12)
    assert list(series.channel.values) == \
        (tmp_path / "regular.csv").read_text().splitlines()[0].split(",")[13:]
    np.testing.assert_allclose(series.channels, table[:, 13:], rtol=1e-8)
    assert list(series.dof.values) == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    np.testing.assert_allclose(np.abs(series.position).max("time"), summary["largest_motion"])
    assert summary["plots"] and all((tmp_path / p).exists() for p in summary["plots"])


def test_bad_simulation_files_are_errors_naming_file_line_and_key(tmp_path, data):
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.simulate(data / "timedomain" / "unknown_key.toml")
    assert raised.value.field == "simulation.time_stpe" and raised.value.line == 11
    assert raised.value.file.endswith("unknown_key.toml")
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.simulate(tmp_path / "none.toml")
    assert "none.toml" in raised.value.file
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.simulate(data / "timedomain" / "cylinder_decay_bad_step.toml")
    assert raised.value.field == "simulation.time_step"


def test_an_unstable_body_is_a_numerical_error(tmp_path, data):
    # The COG 1 m above the waterline of a 0.35 m cylinder: negative roll and pitch stiffness.
    with pytest.raises(hydrobem.NumericalError) as raised:
        hydrobem.simulate(simulation_file(tmp_path, data, cog_z=1.0, name="unstable"))
    assert isinstance(raised.value, ArithmeticError)
    assert not (tmp_path / "unstable.csv").exists()
