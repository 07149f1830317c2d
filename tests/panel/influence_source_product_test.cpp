// The assembly that keeps only S times the radiation normals (panel/influence_matrices.hpp) must
// give the product of the stored S with them and the very same system matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "meshes/tanker_hull.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {
namespace {

// Both are sums of the same entries in different orders: round-off of a sum of Nb terms,
// relative to the largest entry of the product.
constexpr double kProductTolerance = 1e-13;

TEST(InfluenceSourceProduct, EqualsTheStoredSourceMatrixTimesTheMultipliersAndLeavesTheSystemAlone) {
  // A half hull with a lid: two symmetry classes, several tiles, a partial last tile, lid columns.
  const meshes::EssoOsakaModel model = meshes::esso_osaka(300, /*half=*/true);
  SolverOptions options;
  options.g = 9.81;
  const BoundarySurface surface = build_boundary_surface(model.mesh, options);
  ASSERT_GT(surface.lid.count(), 0u);
  const SymmetryGroup group(surface.symmetry);
  ASSERT_EQ(group.size(), 2);
  GreenFunctionChoice green;
  green.K = std::pow(2.0 * 3.14159265358979 * 1.0, 2) / options.g;  // 1 Hz: K L = 14
  std::vector<Eigen::MatrixXd> multipliers;
  multipliers.push_back(surface.mode_normal.leftCols(3));  // any real columns will do
  multipliers.push_back(surface.mode_normal.rightCols(2));

  const auto stored = assemble_influence_matrices(surface, group, green);
  const auto products = assemble_influence_matrices(surface, group, green, multipliers);
  for (int c = 0; c < group.size(); ++c) {
    const auto k = static_cast<std::size_t>(c);
    EXPECT_EQ(products[k].source.size(), 0);
    EXPECT_TRUE(products[k].system == stored[k].system) << "class " << c;
    const Eigen::MatrixXcd expected = stored[k].source * multipliers[k].cast<std::complex<double>>();
    ASSERT_EQ(products[k].source_product.rows(), expected.rows());
    ASSERT_EQ(products[k].source_product.cols(), expected.cols());
    EXPECT_LT((products[k].source_product - expected).cwiseAbs().maxCoeff(),
              kProductTolerance * expected.cwiseAbs().maxCoeff())
        << "class " << c;
  }
}

TEST(InfluenceSourceProduct, OneMultiplierMatrixPerSymmetryClassIsRequired) {
  const meshes::EssoOsakaModel model = meshes::esso_osaka(300, /*half=*/true);
  SolverOptions options;
  const BoundarySurface surface = build_boundary_surface(model.mesh, options);
  const SymmetryGroup group(surface.symmetry);
  GreenFunctionChoice green;
  green.K = 1.0;
  EXPECT_THROW(assemble_influence_matrices(surface, group, green,
                                           std::vector<Eigen::MatrixXd>{surface.mode_normal}),
               Error);
}

}  // namespace
}  // namespace hydrobem::panel
