#pragma once
// Pieces shared by the writers of WAMIT's text files: rao/wamit_writer.cpp (the numeric files
// .1 .2 .3 .4 .8 .9 .hst .mmx) and rao/wamit_out_writer.cpp (the .out report). Internal to rao/:
// the check that a database's tables fit together, the (I,J) pairs of the radiation tables that
// are written, the wave period, and Fortran-style fixed-width numbers.
#include <Eigen/Core>
#include <string>

#include "rao/hydro_database.hpp"

namespace hydrobem::rao::wamit_text {

// Throws InputError naming the table when a table of `db` does not match its modes, headings
// and frequencies, or when a frequency is not finite and > 0.
void require_consistent(const HydroDatabase& db);

// The (I,J) pairs of A and B to write: WAMIT leaves out of .1 and .out the pairs that are zero
// by symmetry, i.e. exactly zero at every frequency and in both limits; `all_pairs` keeps them.
using PairMask = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;
PairMask radiation_pairs(const HydroDatabase& db, bool all_pairs);

// Wave period T = 2 pi / omega (s), WAMIT's first column.
double wave_period(double omega);

// Fortran E format with `digits` significant digits, right-aligned in `width` characters:
// e_format(x, 14, 7) is WAMIT's ES14.6 (d.ddddddE+XX).
std::string e_format(double value, int width, int digits);

// Fortran I format: `value` right-aligned in `width` characters.
std::string i_format(long long value, int width);

}  // namespace hydrobem::rao::wamit_text
