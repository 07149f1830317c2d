"""`cmake --install` puts a package that imports and runs from the install tree alone."""

import os
import pathlib
import subprocess
import sys


def test_installed_package_imports_from_the_prefix(tmp_path):
    build = os.environ.get("HYDROBEM_BUILD_DIR",
                           pathlib.Path(__file__).resolve().parents[2] / "build")
    cmake = os.environ.get("CMAKE_COMMAND", "cmake")
    done = subprocess.run([cmake, "--install", str(build), "--prefix", str(tmp_path)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    site = tmp_path / "lib" / "python3" / "dist-packages"
    environment = dict(os.environ, PYTHONPATH=str(site))
    script = ("import hydrobem; print(hydrobem.__file__); "
              "print(len(hydrobem.generate_mesh('barge', panels=100)))")
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         env=environment, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    where, panels = run.stdout.split()
    assert pathlib.Path(where).is_relative_to(site) and int(panels) >= 100
