"""Opens a hydrobem NetCDF dataset with xarray, as a Python user would, and reads it the way
WEC-Sim's BEMIO (readCAPYTAINE.m) does: the variables BEMIO requires, the dimension names it
looks up, and the complex encoding (a `complex` dimension labelled re, im; Capytaine's e^{-iwt}).
Also reads hydrobem's mean-drift variables when present. Prints one JSON object with the values
the C++ tests compare against their database.
Usage: python3 read_like_bemio.py FILE.nc"""
import json
import sys

import xarray as xr

BEMIO_REQUIRED = ["complex", "body_name", "g", "rho", "water_depth", "influenced_dof",
                  "radiating_dof", "omega", "wave_direction", "added_mass", "radiation_damping",
                  "diffraction_force", "Froude_Krylov_force"]

ds = xr.open_dataset(sys.argv[1])
missing = [v for v in BEMIO_REQUIRED if v not in ds.variables]
complex_labels = [str(c) for c in ds["complex"].values]
# Capytaine's separate_complex_values layout: (complex, omega, wave_direction, influenced_dof).
force = ds["diffraction_force"] + ds["Froude_Krylov_force"]
excitation = force.sel(complex="re") + 1j * force.sel(complex="im")
heave = excitation.sel(influenced_dof="Heave").isel(wave_direction=0)
# hydrobem's mean drift (rao/netcdf_dataset.hpp): real, (omega, wave_direction, influenced_dof).
drift = {}
for name in ("mean_drift_far_field", "mean_drift_near_field"):
    if name in ds.variables:
        d = ds[name].isel(wave_direction=0)
        drift[name] = {
            "dims": list(ds[name].dims),
            "surge": [float(x) for x in d.sel(influenced_dof="Surge").values],
            "heave": [float(x) for x in d.sel(influenced_dof="Heave").values],
        }
print(json.dumps({
    "drift": drift,
    "missing": missing,
    "complex": complex_labels,
    "added_mass_dims": list(ds["added_mass"].dims),
    "dofs": [str(d).lower() for d in ds["radiating_dof"].values],
    "omega": [float(w) for w in ds["omega"].values],
    "a33": [float(a) for a in ds["added_mass"].sel(radiating_dof="Heave", influenced_dof="Heave").values],
    "b11": [float(b) for b in ds["radiation_damping"].sel(radiating_dof="Surge", influenced_dof="Surge").values],
    "x3_re": [float(x.real) for x in heave.values],
    "x3_im": [float(x.imag) for x in heave.values],
    "rho": float(ds["rho"]),
    "water_depth": str(float(ds["water_depth"])),  # "inf" in deep water
}))
