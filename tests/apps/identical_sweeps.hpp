#pragma once
// Two sweeps' results compared to the last bit (memcmp of every double), for the tests of a sweep
// spread over processes or resumed from a checkpoint.
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "panel/frequency_sweep.hpp"

namespace hydrobem::test {

template <class Matrix>
inline bool identical(const Matrix& a, const Matrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(typename Matrix::Scalar) * a.size()) == 0;
}

// With `potentials`, the potentials on the body too (a sweep that kept them).
inline void expect_identical(const panel::FrequencyResult& a, const panel::FrequencyResult& b,
                             bool potentials = true) {
  const std::string at = " at omega " + std::to_string(a.omega);
  EXPECT_EQ(std::memcmp(&a.omega, &b.omega, sizeof a.omega), 0) << at;
  EXPECT_TRUE(identical(a.added_mass, b.added_mass)) << "A" << at;
  EXPECT_TRUE(identical(a.damping, b.damping)) << "B" << at;
  EXPECT_TRUE(identical(a.excitation, b.excitation)) << "X" << at;
  EXPECT_TRUE(identical(a.froude_krylov, b.froude_krylov)) << "Froude-Krylov" << at;
  EXPECT_TRUE(identical(a.scattering, b.scattering)) << "scattering" << at;
  EXPECT_TRUE(identical(a.haskind, b.haskind)) << "Haskind" << at;
  if (!potentials) return;
  EXPECT_TRUE(identical(a.radiation_potential, b.radiation_potential)) << "phi_j" << at;
  ASSERT_EQ(a.diffraction_potential.size(), b.diffraction_potential.size()) << at;
  for (std::size_t c = 0; c < a.diffraction_potential.size(); ++c) {
    EXPECT_TRUE(identical(a.diffraction_potential[c], b.diffraction_potential[c])) << "phi_D" << at;
  }
}

// Every limit, solved frequency and failed frequency of `a` and `b`, to the bit (`potentials` as
// above).
inline void expect_identical(const panel::SweepResult& a, const panel::SweepResult& b,
                             bool potentials = true) {
  ASSERT_EQ(a.solved.size(), b.solved.size());
  for (std::size_t f = 0; f < a.solved.size(); ++f) {
    EXPECT_EQ(a.solved[f].solver.iterations, b.solved[f].solver.iterations);
    expect_identical(a.solved[f], b.solved[f], potentials);
  }
  ASSERT_EQ(a.failed.size(), b.failed.size());
  for (std::size_t f = 0; f < a.failed.size(); ++f) {
    EXPECT_EQ(a.failed[f].omega, b.failed[f].omega);
    EXPECT_EQ(a.failed[f].reason, b.failed[f].reason);
  }
  ASSERT_EQ(a.added_mass_zero.has_value(), b.added_mass_zero.has_value());
  if (a.added_mass_zero) {
    EXPECT_TRUE(identical(*a.added_mass_zero, *b.added_mass_zero));
  }
  ASSERT_EQ(a.added_mass_infinite.has_value(), b.added_mass_infinite.has_value());
  if (a.added_mass_infinite) {
    EXPECT_TRUE(identical(*a.added_mass_infinite, *b.added_mass_infinite));
  }
}

}  // namespace hydrobem::test
