// The Rankine parts kept for a sweep (panel/influence_matrices.hpp, RankineInfluences) must give
// every frequency's matrices bit for bit as the assembly computes them itself, in deep and in
// finite depth, with symmetry classes and lid columns; they are refused for another surface, another
// symmetry or a limit; and a sweep keeps them only when it has two frequencies or more on the dense LU and the
// memory holds them (panel/frequency_sweep.hpp, keeps_rankine_parts).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "meshes/generators.hpp"
#include "meshes/tanker_hull.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/frequency_sweep.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {
namespace {

void expect_identical(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(std::complex<double>) * a.size()), 0) << what;
}

// A half hull with a lid: two symmetry classes, several tiles and a partial last one, lid columns.
BoundarySurface half_hull() {
  SolverOptions options;
  options.g = 9.81;
  return build_boundary_surface(meshes::esso_osaka(300, /*half=*/true).mesh, options);
}

TEST(RankineInfluences, GiveEveryFrequencysMatricesBitForBitInDeepAndFiniteDepth) {
  const BoundarySurface surface = half_hull();
  ASSERT_GT(surface.lid.count(), 0u);
  const SymmetryGroup group(surface.symmetry);
  ASSERT_EQ(group.size(), 2);
  std::vector<Eigen::MatrixXd> multipliers;
  multipliers.push_back(surface.mode_normal.leftCols(3));  // any real columns will do
  multipliers.push_back(surface.mode_normal.rightCols(2));
  const RankineInfluences rankine(surface, group);
  for (const double depth : {std::numeric_limits<double>::infinity(), 30.0}) {
    for (const double K : {0.05, 0.4, 2.0}) {  // the hull is 33 m long: K L = 1.7 to 66
      GreenFunctionChoice green;
      green.K = K;
      green.depth = depth;
      const auto computed = assemble_influence_matrices(surface, group, green, multipliers);
      const auto kept = assemble_influence_matrices(surface, group, green, multipliers, rankine);
      ASSERT_EQ(kept.size(), computed.size());
      const std::string at = " at K = " + std::to_string(K) + ", depth " + std::to_string(depth);
      for (std::size_t c = 0; c < kept.size(); ++c) {
        expect_identical(kept[c].system, computed[c].system, "system" + at);
        expect_identical(kept[c].source_product, computed[c].source_product, "S n" + at);
      }
    }
  }
}

TEST(RankineInfluences, AreRefusedForAnotherSurfaceOrSymmetryAndForTheLimits) {
  const BoundarySurface surface = half_hull(), other = half_hull();
  const SymmetryGroup group(surface.symmetry);
  const std::vector<Eigen::MatrixXd> multipliers(2, surface.mode_normal.leftCols(1));
  const RankineInfluences rankine(surface, group);
  GreenFunctionChoice green;
  green.K = 0.4;
  EXPECT_THROW(assemble_influence_matrices(other, group, green, multipliers, rankine),
               Error);
  // The same number of images, mirrored about the other plane.
  meshes::Symmetry about_x;
  about_x.x_plane = true;
  const SymmetryGroup other_group(about_x);
  ASSERT_EQ(other_group.size(), group.size());
  EXPECT_THROW(assemble_influence_matrices(surface, other_group, green, multipliers, rankine),
               Error);
  green.kind = GreenFunctionChoice::Kind::ZeroFrequency;
  EXPECT_THROW(assemble_influence_matrices(surface, group, green, multipliers, rankine),
               Error);
}

TEST(RankineInfluences, AreKeptForTwoDenseFrequenciesOrMoreWhenTheMemoryHoldsThem) {
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 400;
  SolverOptions options;
  const BoundarySurface surface = build_boundary_surface(meshes::generate_hemisphere(hemisphere), options);
  const SymmetryGroup group(surface.symmetry);
  EXPECT_TRUE(keeps_rankine_parts(surface, options, 2, 2));
  EXPECT_FALSE(keeps_rankine_parts(surface, options, 1, 1)) << "one frequency: nothing to share";
  // Room for the two frequencies' matrices, not for the kept parts beside them.
  SolverOptions tight = options;
  tight.memory_limit_bytes = 2.0 * influence_memory_bytes(surface, group) +
                             0.5 * RankineInfluences::memory_bytes(surface, group);
  EXPECT_FALSE(keeps_rankine_parts(surface, tight, 10, 2));
  tight.memory_limit_bytes += RankineInfluences::memory_bytes(surface, group);
  EXPECT_TRUE(keeps_rankine_parts(surface, tight, 10, 2));
  SolverOptions iterative = options;
  iterative.method = SolveMethod::Iterative;
  EXPECT_FALSE(keeps_rankine_parts(surface, iterative, 10, 2)) << "GMRES samples its entries";
}

}  // namespace
}  // namespace hydrobem::panel
