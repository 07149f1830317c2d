"""Shared fixtures of the Python tests (tests/python/, run by CTest: tests/python/CMakeLists.txt).

CTest sets PYTHONPATH to the build tree's package (build/python), HYDROBEM_BINARY to the
command line program the results are compared with, and HYDROBEM_TEST_DATA to tests/data.
"""

import json
import os
import pathlib
import subprocess

import pytest

DATA = pathlib.Path(os.environ.get("HYDROBEM_TEST_DATA",
                                   pathlib.Path(__file__).resolve().parents[1] / "data"))
BINARY = os.environ.get("HYDROBEM_BINARY", "hydrobem")


@pytest.fixture
def data():
    return DATA


def run_cli(*arguments, cwd=None, check=True):
    """`hydrobem ARGUMENTS` -> CompletedProcess (text); asserts exit 0 when `check`."""
    done = subprocess.run([BINARY, *map(str, arguments)], cwd=cwd, capture_output=True,
                          text=True, stdin=subprocess.DEVNULL)
    if check:
        assert done.returncode == 0, done.stderr
    return done


def cli_json(*arguments, cwd=None):
    """The JSON object `hydrobem ARGUMENTS --json` prints."""
    return json.loads(run_cli(*arguments, "--json", cwd=cwd).stdout)


def write_run_file(path, lines):
    """A run file of the given lines (line numbers matter to the error tests)."""
    path.write_text("\n".join(lines) + "\n")
    return path
