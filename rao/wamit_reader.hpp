#pragma once
// Readers for WAMIT's numeric output files (v6 and v7 layouts), returning DIMENSIONAL SI tables.
//
//   prefix.1            PER I J Abar [Bbar]          radiation (required)
//   prefix.2            PER BETA I |X| phase Re Im   Haskind excitation
//   prefix.3            PER BETA I |X| phase Re Im   diffraction excitation (the total)
//   prefix.3fk/.3sc     same layout                  Froude-Krylov / scattering parts
//   prefix.4            PER BETA I |xi| phase Re Im  RAOs
//   prefix.8            PER BETA1 BETA2 I |F| phase Re Im   mean drift, momentum (far field)
//   prefix.9            same layout                  mean drift, pressure integration (near field)
//   prefix.7            same layout                  mean drift, control surface: read into the
//                                                    near-field table only when .9 is absent
//   prefix.hst          I J Cbar                     hydrostatic + gravitational restoring
//   prefix.mmx          WAMIT's mass summary         volumes, centres, mass matrix / rho
//
// WAMIT's conventions (data/wamit/MANIFEST.md): the first column is the wave PERIOD in s whatever
// IPERIN/IPERIO was; PER = -1 rows hold A(0), PER = 0 rows hold A(inf), both without Bbar; a
// header line is present only when NUMHDR = 1; pairs that are zero by symmetry may be left out
// of .1 (they read as 0). The complex columns Re, Im are used (|X| and phase are redundant).
// Scaling goes through rao/wamit_scaling.hpp. Periods of the excitation files are matched to the
// .1 periods to a relative 1e-5 (WAMIT v6 writes them as 0.157080E+03 in .3fk but 1.570796E+02 in
// .1). Mean drift: only the unidirectional rows (BETA1 = BETA2) are kept, as the real part (the
// mean force), in db.mean_drift_far_field (.8) and db.mean_drift_near_field (.9, else .7);
// bidirectional rows and WAMIT v7's I = -4..-6 rows (its second set of drift moments) are
// ignored; modes a file leaves out (.8 has only 1, 2 and 6) read as 0. The .1's largest mode index
// sets the mode count and may be at most 600 (hydrobem's limit). Any malformed line is an
// InputError naming file, line and column.
#include <filesystem>

#include "rao/hydro_database.hpp"
#include "rao/wamit_scaling.hpp"

namespace hydrobem::rao {

// Reads prefix.1 and whichever of the other files exist. The result is sorted by ascending
// omega; db.rho, db.g and db.length_scale are those of `s`; db.name is the prefix's file name.
HydroDatabase read_wamit_tables(const std::filesystem::path& prefix, const WamitScaling& s);

}  // namespace hydrobem::rao
