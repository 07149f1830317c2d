#pragma once
// A HydroDatabase as a NetCDF-4 dataset in Capytaine's layout, so that a Python user opens it with
// xarray (`xr.open_dataset`, then `capytaine.io.xarray.merge_complex_values`) and WEC-Sim's BEMIO
// (`readCAPYTAINE.m`) reads it; and a reader of such files (ours or Capytaine's).
//
// LAYOUT, units and sign conventions: rao/capytaine_layout.hpp (the same dataset in memory).
//
// Files are written to "<path>.tmp<pid>" and renamed over `path`, so an interrupted write never
// leaves a half-written dataset (the idea of core/atomic_file.hpp).
#include <filesystem>
#include <string>

#include "rao/capytaine_layout.hpp"
#include "rao/hydro_database.hpp"

namespace hydrobem::rao {

// Writes `db` to `path` (NetCDF-4/HDF5 format, as xarray writes by default). Throws InputError
// when the database's tables do not match its frequencies, headings and modes, or when the file
// cannot be written.
void write_netcdf(const HydroDatabase& db, const std::filesystem::path& path,
                  const NetcdfOptions& options = {});

// Reads a dataset in Capytaine's layout (written by write_netcdf or by Capytaine itself, whatever
// the order of its dimensions). Requires omega, rho, g, water_depth, radiating_dof,
// influenced_dof, added_mass and radiation_damping; the rest is read when present. Throws
// InputError naming the file and the variable that is missing or malformed.
HydroDatabase read_netcdf(const std::filesystem::path& path);

}  // namespace hydrobem::rao
