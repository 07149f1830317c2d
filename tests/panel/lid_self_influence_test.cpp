// A lid panel's influence on its own collocation point (panel/influence_matrices.cpp: the log of
// the deep-water wave Green function taken out exactly, the remainder by a short Duffy rule: 4
// points and 1 graded level, 1.1e-8 at worst)
// against a direct high-order rule on G_wave itself (green/panel_quadrature.hpp,
// integrate_singular with 10 points and 14 graded levels: below 1e-12 relative on these panels),
// for every lid panel of a hemisphere (squares and the cut cells at the waterline) at three
// wave numbers. The lid row's diagonal system entry is K (2 S_self + W) + 4 pi (header of
// panel/influence_matrices.hpp; S_self the Rankine self-integral, W = int G_wave dS).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "green/deep_water.hpp"
#include "green/panel_quadrature.hpp"
#include "green/rankine_panel.hpp"
#include "meshes/generators.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/influence_matrices.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {
namespace {

TEST(LidSelfInfluence, MatchesAHighOrderRuleOnTheWaveGreenFunction) {
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 400;
  const BoundarySurface surface =
      build_boundary_surface(meshes::generate_hemisphere(hemisphere), SolverOptions{});
  const SymmetryGroup group(surface.symmetry);
  ASSERT_EQ(group.size(), 1);
  ASSERT_GT(surface.lid.count(), 10u);
  const auto nb = static_cast<Eigen::Index>(surface.body.count());
  std::vector<Eigen::Index> lid_nodes;
  for (std::size_t l = 0; l < surface.lid.count(); ++l) lid_nodes.push_back(nb + static_cast<Eigen::Index>(l));
  for (const double K : {0.05, 1.0, 2.55}) {  // omega = 0.7, 3.1, 5.0 rad/s
    GreenFunctionChoice green;
    green.K = K;
    const InfluenceEntries entries(surface, group, green);
    Eigen::MatrixXcd system;
    entries.block(lid_nodes, lid_nodes, 0, 0, &system, nullptr);
    for (std::size_t l = 0; l < surface.lid.count(); ++l) {
      const green::FlatPanel& panel = surface.lid.flat[l];
      const Eigen::Vector3d x = surface.lid.centroid[l];
      const std::complex<double> wave =
          green::integrate_singular(panel, x, 10, 14, [&](const Eigen::Vector3d& xi) {
            return green::deep_water_wave_green((xi - x).norm(), 0.0, K);
          });
      const std::complex<double> integral = 2.0 * green::rankine_self_influence(panel).source + wave;
      const auto i = static_cast<Eigen::Index>(l);
      EXPECT_LE(std::abs(system(i, i) - (K * integral + 4.0 * std::numbers::pi)),
                2e-8 * K * std::abs(integral))
          << "lid panel " << l << ", K = " << K;
    }
  }
}

}  // namespace
}  // namespace hydrobem::panel
