#pragma once
// A HydroDatabase laid out as Capytaine's xarray Dataset, in memory: the dimensions, variables
// (numbers or strings, row-major over their dimensions) and attributes that rao/netcdf_dataset.hpp
// writes to a NetCDF-4 file and python/ hands to xarray, so that both carry exactly the same
// names, values and conventions.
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
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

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

// A text or number attribute of a variable or of the whole dataset.
struct DatasetAttribute {
  std::string name;
  std::variant<std::string, double> value;
};

struct DatasetDimension {
  std::string name;
  std::size_t length = 0;
};

// A variable over `dims` (none: a scalar): `numbers` or, when `text`, `strings`, row-major.
struct DatasetVariable {
  std::string name;
  std::vector<std::string> dims;
  bool text = false;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<DatasetAttribute> attributes;
};

struct CapytaineDataset {
  std::vector<DatasetDimension> dimensions;  // in the order the variables first use them
  std::vector<DatasetVariable> variables;    // in Capytaine's order (coordinates first)
  std::vector<DatasetAttribute> attributes;  // global
};

// The dataset of `db`. Throws InputError (naming `file`, the output it is meant for, when given)
// when the database's tables do not match its frequencies, headings and modes, or when the
// options are invalid.
CapytaineDataset capytaine_dataset(const HydroDatabase& db, const NetcdfOptions& options = {},
                                   const std::string& file = "");

// Capytaine's label of a 0-based mode: "Surge" ... "Yaw", then "mode_7", "mode_8", ...
std::string dof_label(std::size_t mode);
// For the database's modes: with several bodies (db.bodies) "NAME__Surge" ..., Capytaine's names
// of a Multibody's dofs (the body's name, two underscores, the dof's name); else dof_label(mode).
std::string dof_label(std::size_t mode, const HydroDatabase& db);
// Its inverse, case-insensitive (BEMIO lowers the labels too); nullopt when unknown.
std::optional<std::size_t> mode_of_label(const std::string& label);
// With "NAME__Dof" labels too: NAME is looked up in `bodies` (the names in order of first
// appearance), which is extended with a name not met before; mode 6 (body index) + dof.
std::optional<std::size_t> mode_of_label(const std::string& label, std::vector<std::string>& bodies);

}  // namespace hydrobem::rao
