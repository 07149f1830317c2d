#pragma once
// A HydroDatabase as a NetCDF-4 dataset in Capytaine's layout, so that a Python user opens it with
// xarray (`xr.open_dataset`, then `capytaine.io.xarray.merge_complex_values`) and WEC-Sim's BEMIO
// (`readCAPYTAINE.m`) reads it; and a reader of such files (ours or Capytaine's).
//
// LAYOUT (Capytaine's capytaine/io/xarray.py: assemble_dataset, hydrostatics_dataset and
// separate_complex_values; names, dimension order and units as Capytaine writes them):
//   dimensions  omega (Nf), wave_direction (Nh), radiating_dof and influenced_dof (the modes, 6
//               for a rigid body), complex (2)
//   coordinates omega (rad/s), period (s, along omega), wave_direction (RADIANS), radiating_dof and
//               influenced_dof (strings "Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw", then
//               "mode_7", ... for generalised modes; for several bodies "NAME__Surge", ...,
//               Capytaine's names of a Multibody's dofs, and body_name "a+b", its name),
//               complex (strings "re", "im"); scalars rho (kg/m^3), g (m/s^2), water_depth
//               (m, inf for deep water as Capytaine stores it) and body_name (string)
//   added_mass, radiation_damping   (omega, radiating_dof, influenced_dof)          SI
//   diffraction_force, Froude_Krylov_force, excitation_force
//                                   (complex, omega, wave_direction, influenced_dof) N/m, N m/m
//   hydrostatic_stiffness, inertia_matrix (influenced_dof, radiating_dof)             SI
//   element [.., j, i] of added_mass is A_ij of hydrobem and WAMIT: the force in mode i due to
//   motion in mode j (Capytaine: influenced_dof i, radiating_dof j).
// Capytaine's "diffraction_force" is the SCATTERING part only; hydrobem's `excitation` (the total)
// is "excitation_force" = Froude_Krylov_force + diffraction_force. BEMIO reads the two parts and
// adds them, so when only one part is known the other is written as excitation minus the known
// part, with the attribute `derived_from` naming the difference (for neither part see
// NetcdfOptions::bemio_placeholders); the reader ignores such variables, so a round trip gives
// back exactly what was written.
//
// Variables Capytaine has no name for (hydrobem's own, with clear names, same conventions):
//   zero_frequency_added_mass, infinite_frequency_added_mass (radiating_dof, influenced_dof)
//   Haskind_excitation_force (complex, omega, wave_direction, influenced_dof)
//   RAO (complex, omega, wave_direction, radiating_dof), as capytaine.post_pro.rao orders it
//   mean_drift_far_field, mean_drift_near_field (omega, wave_direction, influenced_dof): the
//     unidirectional mean drift force per unit wave amplitude squared (N/m^2, N m/m^2), real
//     (no complex dimension: a mean force), of HydroDatabase's tables of the same names (far
//     field: momentum conservation, WAMIT .8, surge, sway and yaw only; near field: pressure
//     integration, WAMIT .9); attributes `method` and `units_per_mode` say so. Capytaine's
//     assemble_dataset writes no drift variable (its mean-drift code computes one from a
//     dataset's Kochin functions) and BEMIO's readCAPYTAINE reads none: these names are
//     hydrobem's, after the tables they hold (BEMIO calls them md_mc and md_pi).
//   center_of_mass, center_of_buoyancy (xyz), displaced_volumes (xyz: WAMIT's VOLX, VOLY, VOLZ)
//   global attribute length_scale (WAMIT's ULEN) and hydrobem_name.
// The reader also accepts Capytaine files holding omega = 0 or omega = inf entries (Capytaine
// >= 2.1): their added mass becomes A(0) / A(inf).
//
// SIGN CONVENTION. hydrobem (like WAMIT) uses the time factor e^{+iwt}; Capytaine uses e^{-iwt}
// (Capytaine's documentation, "Conventions"): the same physical signal Re{X e^{iwt}} =
// Re{conj(X) e^{-iwt}}. Every complex value (forces, RAOs) is therefore written as its complex
// CONJUGATE and conjugated again when read. The two programs that cross this boundary agree:
// BEMIO's readCAPYTAINE.m takes fk_im = -Im and sc_im = -Im, and Capytaine's export_wamit.py
// writes Re, -Im to WAMIT's .2/.3. Real coefficients (A, B, C, M) are the same in both.
// Headings: hydrobem's beta in degrees -> Capytaine's wave_direction in radians (both are the
// propagation direction counter-clockwise from +x).
//
// Files are written to "<path>.tmp<pid>" and renamed over `path`, so an interrupted write never
// leaves a half-written dataset (the idea of core/atomic_file.hpp).
#include <filesystem>
#include <string>

#include "rao/hydro_database.hpp"

namespace hydrobem::rao {

struct NetcdfOptions {
  // Capytaine's body_name; empty = the database's name, or "body" when that is empty too.
  // '+' is not allowed: Capytaine and BEMIO read "a+b" as the bodies a and b joined.
  std::string body_name;
  // Adds Capytaine's `period` coordinate (2 pi / omega) along the omega dimension.
  bool include_period = true;
  // When only the total excitation is known (e.g. tables read from a WAMIT .3 file), BEMIO would
  // refuse the file for want of the two parts: write diffraction_force = excitation_force and
  // Froude_Krylov_force = 0, both marked `derived_from` (so their sum, all BEMIO uses for the
  // excitation, is right, and the reader ignores them).
  bool bemio_placeholders = true;

  // Throws InputError naming the field, its value and the rule broken.
  void validate() const;
};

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
