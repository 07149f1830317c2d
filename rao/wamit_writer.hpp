#pragma once
// Writers for WAMIT's numeric output files, in WAMIT's own layout, so that the tools that read
// WAMIT (OpenFAST HydroDyn, WEC-Sim BEMIO, BEMRosetta) load ours as they load WAMIT's:
//
//   .1   PER I J Abar Bbar   (PER = -1: A(0), PER = 0: A(inf), Abar only), rows I-major
//   .2 .3 .3fk .3sc .4   PER BETA I |X| phase(deg) Re Im, per period, per heading, per mode
//   .8 .9  PER BETA BETA I |F| phase Re Im: unidirectional mean drift (far field: modes 1, 2, 6;
//          near field: all modes), Im = 0
//   .hst I J Cbar, all pairs;  .mmx WAMIT's summary layout with MASS(I,J)/RHO
//
// The first column is the PERIOD 2 pi / omega (s); frequencies are written in ascending omega
// (the database's order), after the PER = -1 and PER = 0 rows. Numbers use WAMIT's ES14.6 E-format
// by default (7 significant digits); read(write(read(f))) reproduces read(f) exactly because the
// scaled values are rewritten with the digits they were read with. Every file is written
// atomically (core/atomic_file.hpp). Scaling: rao/wamit_scaling.hpp with db.rho, db.g and
// db.length_scale.
#include <filesystem>

#include "rao/hydro_database.hpp"

namespace hydrobem::rao {

// Which of the tables present are written: a WAMIT .frc's switches IOPTN(1-4), (8), (9)
// (WAMIT User Manual v7, sec. 4.3), all on by default.
struct WamitFileSwitches {
  bool radiation = true;         // .1 (IOPTN(1))
  bool haskind = true;           // .2 (IOPTN(2))
  bool diffraction = true;       // .3, .3fk, .3sc (IOPTN(3))
  bool motions = true;           // .4 (IOPTN(4))
  bool far_field_drift = true;   // .8 (IOPTN(8), momentum)
  bool near_field_drift = true;  // .9 (IOPTN(9), pressure)
};

struct WamitWriteOptions {
  // First line "WAMIT Numeric Output -- Filename ..." as WAMIT writes with NUMHDR = 1. Off by
  // default, as WAMIT's default NUMHDR = 0 (HydroDyn does not accept header lines).
  bool header = false;
  // Write (I,J) pairs of .1 that are exactly zero at every frequency (WAMIT leaves them out in
  // symmetric runs; readers default them to 0).
  bool symmetric_zeros = false;
  // Significant digits of every real number: 7 is WAMIT's ES14.6; 17 keeps every bit of a double.
  int significant_digits = 7;
  WamitFileSwitches files;

  // Throws InputError naming the field when significant_digits is outside 1..17.
  void validate() const;
};

// Writes prefix.1 and, when present in `db` (and not switched off in `options`), prefix.3
// (excitation), .2 (haskind), .3fk, .3sc,
// .4 (rao), .8 (mean_drift_far_field), .9 (mean_drift_near_field), .hst (restoring) and .mmx (mass). Throws InputError when a file cannot be written or
// when `db` is inconsistent (sizes that do not match its modes, headings or frequencies).
void write_wamit_tables(const HydroDatabase& db, const std::filesystem::path& prefix,
                        const WamitWriteOptions& options);

}  // namespace hydrobem::rao
