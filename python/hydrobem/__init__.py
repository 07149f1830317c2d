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
import math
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


def solve(run=None, *, mesh=None, omega=None, headings=None, depth=math.inf, rho=1025.0,
          g=9.80665, mass=None, cog=None, gyration_radii=None, inertia=None,
          external_damping=None, external_stiffness=None, quadratic_damping=None,
          wave_amplitude=1.0, lid=True, limits=True, drift=False, symmetry=True,
          hydrostatics="exact", field_points=None, field_velocities=False, output=None,
          prefix="hydrobem", formats=None, title="", quiet=False, write=True):
    """The frequency-domain solve of `hydrobem solve`, as an xarray Dataset in Capytaine's layout
    (the variables, names and conventions of the .nc file the command line writes).

    Either `run`, a TOML run file or a WAMIT input set (case.pot, fnames.wam), solved and written
    as `hydrobem solve RUN [-o output]` does (write=False: nothing written); or Python objects,
    with the run file's meaning and units: `mesh` (hydrobem.Mesh), `omega` (rad/s), `headings`
    (deg, the propagation direction counter-clockwise from +x), `depth` (m, math.inf = deep),
    rho, g, `mass` (kg, default rho V), `cog` (m), `gyration_radii` (m, about the COG) or
    `inertia` (3x3 kg m^2 about the COG), 6x6 `external_damping` and `external_stiffness`,
    6 `quadratic_damping` with `wave_amplitude` (m), `lid` (remove irregular frequencies),
    `limits` (A(0), A(inf)), `drift` (mean drift), `symmetry` (solve on the mesh's symmetry
    planes), `hydrostatics` ("exact" | "centroid"), `field_points` ((P, 3) m, z <= 0) and
    `field_velocities`; files only when `output` (a folder) is given: `formats` (default all of
    "wamit", "csv", "plots", "mesh", "netcdf") named `prefix`.*.

    Progress is shown on a terminal unless `quiet`; Ctrl-C stops the solve between frequencies
    (KeyboardInterrupt, nothing written). Failed frequencies and the command line's warnings are
    HydrobemWarning; no frequency solved is a NumericalError, bad input an InputError.
    """
    progress = _Progress("frequency", quiet)
    try:
        if run is not None:
            if mesh is not None or omega is not None or headings is not None:
                raise _input_error("run", "give a run file or mesh, omega and headings, not both")
            result = _hydrobem.solve_file(str(run), None if output is None else str(output),
                                          progress, write)
        else:
            if mesh is None or omega is None or headings is None:
                raise _input_error("mesh", "without a run file, mesh, omega and headings are needed")
            objects = dict(
                mesh=mesh, omega=np.unique(_array(omega, "frequencies")).tolist(),
                headings=_array(headings, "headings").ravel().tolist(), depth=float(depth),
                rho=rho, g=g, mass=mass, cog=_array(cog, "mass.cog"),
                gyration_radii=_array(gyration_radii, "mass.gyration_radii"),
                inertia=_array(inertia, "mass.inertia", (3, 3)),
                external_damping=_array(external_damping, "damping.external", (6, 6)),
                external_stiffness=_array(external_stiffness, "stiffness.external", (6, 6)),
                quadratic_damping=_array(quadratic_damping, "damping.quadratic", (6,)),
                wave_amplitude=wave_amplitude, lid=lid, limits=limits, drift=drift,
                symmetry=symmetry, hydrostatics=hydrostatics,
                field_points=_array(field_points, "field_points.points"),
                field_velocities=field_velocities,
                output=None if output is None else str(output), prefix=prefix, formats=formats,
                title=title)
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


_DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]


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
        coords={"time": ("time", r["time"], {"units": "s"}), "dof": _DOFS,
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
    the extended model) as the command line's options; progress on a terminal unless quiet."""
    progress = _Progress("diagnosis step", quiet)
    try:
        r = _hydrobem.diagnose(str(experiment), None if causes is None else list(causes),
                               max_causes, None if tables is None else str(tables), gauge,
                               heading, None if report is None else str(report), progress)
    finally:
        progress.finish()
    _warn(r["warnings"])
    return json.loads(r["report"])
