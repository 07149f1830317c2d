"""hydrobem from Python: meshes as numpy arrays, hydrostatics, the frequency-domain solve with its
results as an xarray Dataset in Capytaine's layout, readers of WAMIT and NetCDF tables into the
same Dataset, the time-domain stepper and the diagnosis of an experiment folder.

A thin layer over hydrobem's C++ libraries (the compiled part is hydrobem._hydrobem): the same
code as the command line runs, with the same conventions (docs/conventions.md: SI units, time
factor exp(+i omega t) in hydrobem, written as Capytaine's exp(-i omega t) in the Dataset,
headings in degrees as arguments and in radians as the Dataset's wave_direction).

    import hydrobem
    mesh = hydrobem.generate_mesh("cylinder", panels=300, radius=1.0, draft=2.0)
    ds = hydrobem.solve(mesh=mesh, omega=[0.5, 1.0, 1.5], headings=[0.0])

Errors are hydrobem.InputError (a ValueError with .file, .line, .field and .message) and
hydrobem.NumericalError; warnings are issued as hydrobem.HydrobemWarning.
"""

import json
import sys
import time
import warnings

import numpy as np

from . import _hydrobem
from ._hydrobem import (  # noqa: F401  (the public names)
    Error,
    InputError,
    Mesh,
    NumericalError,
    generate_mesh,
    generator_dimensions,
    hydrostatics,
    read_mesh,
)
from .dataset import to_xarray

__all__ = [
    "Error", "InputError", "NumericalError", "HydrobemWarning", "Mesh", "read_mesh",
    "generate_mesh", "generator_dimensions", "hydrostatics", "solve", "read_wamit",
    "read_netcdf", "simulate", "diagnose",
]


class HydrobemWarning(UserWarning):
    """What the command line prints as "warning: ..." (mesh quality, plausibility, failures)."""


def _warn(messages):
    for message in messages:
        warnings.warn(message, HydrobemWarning, stacklevel=3)


class _Progress:
    """The command line's progress line ("frequency 3 of 12, elapsed ..., remaining ...") on
    stderr, rewritten in place; only on a terminal and not when quiet, as `hydrobem solve` does."""

    def __init__(self, label, quiet):
        self.label = label
        self.enabled = not quiet and hasattr(sys.stderr, "isatty") and sys.stderr.isatty()
        self.start = time.monotonic()
        self.shown = False

    def __call__(self, done, total):
        if not self.enabled:
            return
        elapsed = time.monotonic() - self.start
        sys.stderr.write("\r" + _hydrobem.progress_text(self.label, done, total, elapsed) + "   ")
        sys.stderr.flush()
        self.shown = True

    def finish(self):
        if self.shown:
            sys.stderr.write("\n")


def _input_error(field, message):
    """An InputError raised here, with the attributes of those the libraries raise."""
    error = InputError(f"{field}: {message}")
    error.file, error.line, error.field, error.message = "", 0, field, message
    return error


def _array(value, name, shape=None):
    """A float array of `value` (None stays None); InputError naming `name` when it cannot be."""
    if value is None:
        return None
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise _input_error(name, f"must be numbers ({error})") from None
    if shape is not None and array.shape != shape:
        raise _input_error(name, f"must have shape {shape}, not {array.shape}")
    return array


# Keyword arguments of solve() that describe a run, as a run file's keys do; None = the run
# file's default. The arrays among them are checked here for their shape.
_ARRAYS = {"cog": ("mass.cog", None), "gyration_radii": ("mass.gyration_radii", None),
           "inertia": ("mass.inertia", (3, 3)),
           "external_damping": ("damping.external", (6, 6)),
           "external_stiffness": ("stiffness.external", (6, 6)),
           "quadratic_damping": ("damping.quadratic", (6,)),
           "field_points": ("field_points.points", None)}


def solve(run=None, *, mesh=None, omega=None, headings=None, depth=None, rho=None, g=None,
          mass=None, cog=None, gyration_radii=None, inertia=None, external_damping=None,
          external_stiffness=None, quadratic_damping=None, wave_amplitude=None, lid=None,
          lid_panel_size=None, limits=None, drift=None, method=None, symmetry=None,
          hydrostatics=None, field_points=None, field_velocities=None, prefix=None, formats=None,
          title=None, output=None, quiet=False, write=True):
    """The frequency-domain solve of `hydrobem solve`, as an xarray Dataset in Capytaine's layout
    (the variables, names and conventions of the .nc file the command line writes).

    Either `run`, a TOML run file or a WAMIT input set (case.pot, fnames.wam), solved and written
    as `hydrobem solve RUN [-o output]` does (write=False: nothing written); or Python objects,
    with the run file's meaning, units and defaults (run/run_file.hpp): `mesh` (hydrobem.Mesh),
    `omega` (rad/s), `headings` (deg, the propagation direction counter-clockwise from +x),
    `depth` (m, math.inf = deep, the default), rho (1025), g (9.80665), `mass` (kg, default
    rho V), `cog` (m), `gyration_radii` (m, about the COG) or `inertia` (3x3 kg m^2 about the
    COG), 6x6 `external_damping` and `external_stiffness`, 6 `quadratic_damping` with
    `wave_amplitude` (m, 1), `lid` (remove irregular frequencies, True), `lid_panel_size` (m, of
    a generated lid: twice the median body panel by default), `limits` (A(0), A(inf),
    True), `drift` (mean drift, False), `method` (the linear solver: "auto", the default,
    "direct" or "iterative"), `symmetry` (solve on the mesh's symmetry planes, True),
    `hydrostatics` ("exact" | "centroid"), `field_points` ((P, 3) m, z <= 0) and
    `field_velocities`; files only when `output` (a folder) is given: `formats` (default all of
    "wamit", "csv", "plots", "mesh", "netcdf") named `prefix` ("hydrobem"), with `title`.

    Progress is shown on a terminal unless `quiet`; Ctrl-C stops the solve between frequencies
    (KeyboardInterrupt, nothing written). Failed frequencies and the command line's warnings are
    HydrobemWarning; no frequency solved is a NumericalError, bad input an InputError.
    """
    objects = {key: value for key, value in locals().items()
               if key not in ("run", "output", "quiet", "write") and value is not None}
    progress = _Progress("frequency", quiet)
    try:
        if run is not None:
            if objects:
                raise _input_error("run", "a run file holds the whole run: give it without "
                                   + ", ".join(sorted(objects)))
            result = _hydrobem.solve_file(str(run), None if output is None else str(output),
                                          progress, write)
        else:
            for key in ("mesh", "omega", "headings"):
                if key not in objects:
                    raise _input_error("mesh" if key == "mesh" else
                                       "frequencies" if key == "omega" else "headings",
                                       "without a run file, mesh, omega and headings are needed")
            objects["omega"] = np.unique(_array(omega, "frequencies")).tolist()
            objects["headings"] = _array(headings, "headings").ravel().tolist()
            for key, (field, shape) in _ARRAYS.items():
                if key in objects:
                    objects[key] = _array(objects[key], field, shape)
            if output is not None:
                objects["output"] = str(output)
            result = _hydrobem.solve_objects(progress, **objects)
    finally:
        progress.finish()
    _warn(result["warnings"])
    _warn(f"omega = {omega_k} rad/s failed: {reason}" for omega_k, reason in result["failed"])
    _warn(f"RAO at {failure}" for failure in result["rao_failures"])
    return to_xarray(result["dataset"])


def read_wamit(prefix, *, rho=1025.0, g=9.80665, length=1.0):
    """WAMIT output tables prefix.1, .2, .3, .3fk, .3sc, .4, .8, .9, .hst, .mmx (those that exist)
    as the Dataset `solve` returns, made dimensional with rho, g and ULEN = `length`."""
    return to_xarray(_hydrobem.read_wamit_data(str(prefix), rho, g, length))


def read_netcdf(path):
    """A NetCDF file in Capytaine's layout (hydrobem's or Capytaine's) read by hydrobem's reader
    (rao/netcdf_dataset.hpp), as the Dataset `solve` returns."""
    return to_xarray(_hydrobem.read_netcdf_data(str(path)))


def simulate(file):
    """The time-domain stepper on a simulation file, as `hydrobem simulate FILE` runs it (its
    [output] CSV and plots written). Returns (series, summary): series an xarray Dataset of
    position and velocity (time, dof: m, rad and m/s, rad/s), the line and fender channels (time,
    channel: N) and, with [drift], drift_force (drift_time, dof: N, N m); summary the dict of
    `hydrobem simulate --json`."""
    import xarray as xr

    r = _hydrobem.simulate(str(file))
    _warn(r["warnings"])
    series = xr.Dataset(
        {
            "position": (("time", "dof"), r["position"], {"units": "m, rad"}),
            "velocity": (("time", "dof"), r["velocity"], {"units": "m/s, rad/s"}),
            "channels": (("time", "channel"), r["channels"], {"units": "N"}),
        },
        coords={"time": ("time", r["time"], {"units": "s"}), "dof": r["dofs"],
                "channel": list(r["channel_names"])})
    if "drift_force" in r:
        steps = r["drift_force"].shape[0]
        series["drift_force"] = (("drift_time", "dof"), r["drift_force"], {"units": "N, N m"})
        series.coords["drift_time"] = ("drift_time",
                                       r["drift_start"] + r["drift_step"] * np.arange(steps),
                                       {"units": "s"})
    return series, json.loads(r["summary"])


def diagnose(experiment, *, causes=None, max_causes=None, tables=None, gauge=None, heading=None,
             report=None, quiet=False):
    """`hydrobem diagnose EXPERIMENT/` on an experiment folder: the dict of its --json report
    (docs/diagnosis.md). `causes` (names), `max_causes`, `tables` (a WAMIT prefix instead of the
    experiment's), `gauge`, `heading` (deg) and `report` (a folder for report.md, the plots and
    the extended model) as the command line's options; progress on a terminal unless quiet (a
    Ctrl-C is raised when the diagnosis ends: it cannot be stopped half-way)."""
    progress = _Progress("diagnosis step", quiet)
    try:
        r = _hydrobem.diagnose(str(experiment), None if causes is None else list(causes),
                               max_causes, None if tables is None else str(tables), gauge,
                               heading, None if report is None else str(report), progress)
    finally:
        progress.finish()
    _warn(r["warnings"])
    return json.loads(r["report"])
