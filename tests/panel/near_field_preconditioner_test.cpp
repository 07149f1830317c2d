// The near-field preconditioner (panel/near_field_preconditioner.hpp): UMFPACK's LU of a complex
// unsymmetric sparse matrix applied to a block equals the dense LU's solution of the same
// matrix; a singular one is a NumericalError; the near-field pattern keeps the diagonal, is
// symmetric, sparse, and grows with the factor.
#include <gtest/gtest.h>

#include <complex>

#include <Eigen/LU>

#include "core/error.hpp"
#include "meshes/generators.hpp"
#include "panel/near_field_pattern.hpp"
#include "panel/near_field_preconditioner.hpp"

namespace hydrobem::panel {
namespace {

using Complex = std::complex<double>;

// A tridiagonal complex unsymmetric matrix with a corner entry.
SparseMatrixXcd sample_matrix(int n) {
  std::vector<Eigen::Triplet<Complex, int>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, Complex(4.0 + 0.1 * i, 1.0));
    if (i + 1 < n) t.emplace_back(i, i + 1, Complex(-1.0, 0.5));
    if (i > 0) t.emplace_back(i, i - 1, Complex(0.3, -2.0));
  }
  t.emplace_back(0, n - 1, Complex(0.7, 0.7));
  SparseMatrixXcd m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

TEST(NearFieldPreconditioner, AppliesTheInverseOfTheSparseMatrixToABlock) {
  const SparseMatrixXcd m = sample_matrix(40);
  const NearFieldPreconditioner preconditioner(m);
  const Eigen::MatrixXcd x = Eigen::MatrixXcd::Random(40, 3);
  Eigen::MatrixXcd y;
  preconditioner.apply(x, y);
  const Eigen::MatrixXcd exact = Eigen::MatrixXcd(m).partialPivLu().solve(x);
  EXPECT_LT((y - exact).norm() / exact.norm(), 1e-13);
  EXPECT_LT((Eigen::MatrixXcd(m) * y - x).norm() / x.norm(), 1e-13);
}

TEST(NearFieldPreconditioner, ASingularMatrixIsANumericalError) {
  SparseMatrixXcd m = sample_matrix(10);
  // Row 3 = row 2: structurally fine, numerically singular.
  Eigen::MatrixXcd dense(m);
  dense.row(3) = dense.row(2);
  m = dense.sparseView();
  EXPECT_THROW(NearFieldPreconditioner{m}, NumericalError);
}

TEST(NearFieldPattern, KeepsTheDiagonalAndTheWholeLidIsSymmetricAndGrowsWithTheFactor) {
  meshes::HemisphereOptions o;
  o.panels = 1000;
  o.half = true;
  SolverOptions options;
  const BoundarySurface surface = build_boundary_surface(meshes::generate_hemisphere(o), options);
  ASSERT_GT(surface.lid.count(), 0u);
  const auto n = static_cast<Eigen::Index>(surface.unknowns());
  const auto nb = static_cast<Eigen::Index>(surface.body.count());
  std::vector<Eigen::Index> lid_rows;
  for (Eigen::Index i = nb; i < n; ++i) lid_rows.push_back(i);
  // Factor 0: a body column keeps its diagonal, a lid column every lid row.
  const auto diagonal = near_field_pattern(surface, 0.0);
  for (Eigen::Index j = 0; j < n; ++j) {
    ASSERT_EQ(diagonal[static_cast<std::size_t>(j)], j < nb ? std::vector<Eigen::Index>{j} : lid_rows);
  }
  // Without the lid (the limits' systems) only the body panels, the diagonal at factor 0.
  const auto body_only = near_field_pattern(surface, 0.0, false);
  ASSERT_EQ(body_only.size(), static_cast<std::size_t>(nb));
  for (Eigen::Index j = 0; j < nb; ++j) {
    ASSERT_EQ(body_only[static_cast<std::size_t>(j)], std::vector<Eigen::Index>{j});
  }
  const auto near = near_field_pattern(surface, 1.0);
  const auto wider = near_field_pattern(surface, 2.0);
  std::size_t entries = 0, wider_entries = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto& rows = near[static_cast<std::size_t>(j)];
    ASSERT_TRUE(std::binary_search(rows.begin(), rows.end(), j));
    for (Eigen::Index i : rows) {  // (i, j) near <=> (j, i) near
      const auto& back = near[static_cast<std::size_t>(i)];
      ASSERT_TRUE(std::binary_search(back.begin(), back.end(), j)) << i << " " << j;
    }
    entries += rows.size();
    wider_entries += wider[static_cast<std::size_t>(j)].size();
  }
  EXPECT_GT(entries, 5u * static_cast<std::size_t>(n));  // neighbours, not just the diagonal
  EXPECT_LT(entries, static_cast<std::size_t>(n * n) / 4);  // still sparse
  EXPECT_GT(wider_entries, entries);
}

}  // namespace
}  // namespace hydrobem::panel
