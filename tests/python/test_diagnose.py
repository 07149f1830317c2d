"""diagnose(): the --json report of `hydrobem diagnose` on an experiment folder made by
`hydrobem synthesize` (the exact frequency-domain synthesizer, which shares no code with the
diagnosis), and bad input."""

import json

import pytest

import hydrobem

from conftest import run_cli

CAUSES = ["viscous_roll_damping", "heading_offset"]


@pytest.fixture(scope="module")
def experiment(tmp_path_factory):
    """The FPSO of tests/data/wamit/07 (tests/experiments/fpso_experiment.hpp's model) with roll
    damping hidden: 2 repeats of 200 s at 2 Hz in a JONSWAP sea."""
    from conftest import DATA
    folder = tmp_path_factory.mktemp("diagnose")
    spec = folder / "spec.toml"
    spec.write_text(f"""name = "python"
[model]
tables = "{DATA / 'wamit' / '07_fpso_ship_higherorder_deep' / 'fpso'}"
water_depth_m = "infinite"
density_kg_m3 = 1025.0
gravity_m_s2 = 9.80665
mass_kg = 92004000.0
cog_m = [0.0, 0.0, -1.0]
gyration_radii_m = [16.3, 54.0, 54.0]
length_m = 200.0
beam_m = 44.0
draft_m = 12.0
[[gauges]]
name = "S1"
x_m = 0.0
y_m = -80.0
[waves]
kind = "spectrum"
spectrum = "jonswap"
heading_deg = 140.0
significant_height_m = 3.0
peak_period_s = 11.0
[[effects]]
cause = "viscous_roll_damping"
b44_linear = 2.0e8
[noise]
gauge_fraction = 0.03
motion_fraction = 0.03
[output]
folder = "experiment"
method = "exact_frequency"
repeats = 2
duration_s = 200.0
sample_rate_hz = 2.0
seed = 1
""")
    run_cli("synthesize", spec, cwd=folder)
    return folder / "experiment"


def test_report_is_the_command_lines_json(experiment, tmp_path):
    ours = hydrobem.diagnose(experiment, causes=CAUSES, max_causes=1, report=tmp_path / "report",
                             quiet=True)
    theirs = json.loads(run_cli("diagnose", experiment, "--json", "-", "--causes", ",".join(CAUSES),
                                "--max-causes", 1, "--quiet").stdout)
    assert ours == theirs
    assert ours["baseline"]["metric"] == "nrmse"
    assert {c["cause"] for c in ours["candidates"]} == set(CAUSES)
    assert json.loads((tmp_path / "report" / "diagnosis.json").read_text()) == ours


def test_bad_options_and_a_missing_folder_are_input_errors(experiment, tmp_path):
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.diagnose(experiment, causes=["bad_weather"])
    assert raised.value.field == "causes"
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.diagnose(experiment, max_causes=0)
    assert "max_causes" in raised.value.field
    with pytest.raises(hydrobem.InputError) as raised:
        hydrobem.diagnose(tmp_path / "no-such-experiment")
    assert "no-such-experiment" in str(raised.value)


def test_an_error_in_progress_comes_out_after_the_diagnosis_without_crashing(experiment):
    # The progress is reported from worker threads; the callback's error is raised at the end.
    from hydrobem import _hydrobem

    def fail(done, total):
        raise RuntimeError("stop")

    with pytest.raises(RuntimeError, match="stop"):
        _hydrobem.diagnose(str(experiment), CAUSES, 1, None, None, None, None, fail)
