"""hydrobem's results as xarray Datasets in Capytaine's layout.

The compiled module hands over the dataset that rao/capytaine_layout.hpp lays out, the very one
rao/netcdf_dataset.hpp writes to a .nc file: this only wraps it, as xarray.open_dataset would
decode that file (variables named in a "coordinates" attribute and those named after a dimension
become coordinates; the attribute itself is not kept). Nothing is computed here.
"""

import xarray as xr


def to_xarray(data):
    """xarray.Dataset of {"dimensions", "variables": [(name, dims, values, attrs)], "attributes"}."""
    coordinate_names = set(data["dimensions"])
    for _, _, _, attributes in data["variables"]:
        coordinate_names.update(attributes.get("coordinates", "").split())
    coordinates, variables = {}, {}
    for name, dims, values, attributes in data["variables"]:
        attributes = {k: v for k, v in attributes.items() if k != "coordinates"}
        target = coordinates if name in coordinate_names else variables
        target[name] = xr.Variable(dims, values, attributes)
    return xr.Dataset(variables, coords=coordinates, attrs=dict(data["attributes"]))
