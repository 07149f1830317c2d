// The tiled assembly of the influence matrices (panel/influence_matrices.hpp): tiles (I, J) and
// (J, I) are built together and reciprocal entries share their deep-water wave terms, so the
// result must not depend on where a panel falls in the tiles. Renumbering the panels of a half
// hull with a lid (two symmetry classes, more unknowns than one tile, a partial last tile) must
// renumber the rows and columns of every matrix and change nothing else.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meshes/tanker_hull.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {
namespace {

// The wave terms a shared entry takes differ from its own only by rounding in the two centroid
// formulas (below 1e-10 of the panel size, influence_matrices.cpp): relative to the largest entry.
constexpr double kRenumberingTolerance = 1e-9;

// The same surface with its body panels in reverse order (the lid as it was).
BoundarySurface reversed_body(const BoundarySurface& s) {
  BoundarySurface out;
  out.symmetry = s.symmetry;
  for (std::size_t k = s.body.count(); k-- > 0;) out.body.add(s.body.corners[k]);
  for (std::size_t k = 0; k < s.lid.count(); ++k) out.lid.add(s.lid.corners[k]);
  out.mode_normal = s.mode_normal.colwise().reverse();
  return out;
}

TEST(InfluenceAssembly, RenumberingThePanelsRenumbersTheMatricesAndNothingElse) {
  const meshes::EssoOsakaModel model = meshes::esso_osaka(300, /*half=*/true);
  SolverOptions options;
  options.g = 9.81;
  const BoundarySurface surface = build_boundary_surface(model.mesh, options);
  const BoundarySurface reversed = reversed_body(surface);
  const SymmetryGroup group(surface.symmetry);
  GreenFunctionChoice green;
  green.K = std::pow(2.0 * 3.14159265358979 * 1.0, 2) / options.g;  // 1 Hz: K L = 14
  const auto a = assemble_influence_matrices(surface, group, green);
  const auto b = assemble_influence_matrices(reversed, group, green);

  const Eigen::Index nb = static_cast<Eigen::Index>(surface.body.count());
  const Eigen::Index n = static_cast<Eigen::Index>(surface.unknowns());
  ASSERT_GT(n, 64);  // several tiles of 32
  ASSERT_EQ(a.size(), 2u);
  // Node k of `surface` is node renumber(k) of `reversed`.
  auto renumber = [nb](Eigen::Index k) { return k < nb ? nb - 1 - k : k; };
  for (std::size_t c = 0; c < a.size(); ++c) {
    const double scale = a[c].system.cwiseAbs().maxCoeff();
    double worst = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(a[c].system(i, j) - b[c].system(renumber(i), renumber(j))));
        if (j < nb) {
          worst = std::max(worst, std::abs(a[c].source(i, j) - b[c].source(renumber(i), renumber(j))));
        }
      }
    }
    EXPECT_LE(worst, kRenumberingTolerance * scale) << "class " << c;
  }
}

}  // namespace
}  // namespace hydrobem::panel
