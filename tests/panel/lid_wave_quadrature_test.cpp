// The lid columns' wave integrals (panel/influence_matrices.cpp, lid_wave_rule) against a
// reference rule on the same integrals: adaptive subdivision at 1e-12 with up to 20 x 20 Gauss
// points per piece (green/panel_quadrature.hpp), for every row (body and lid collocation points)
// and every lid column within 5 panel sizes (where the assembly's Rankine integral is the exact
// one, as the reference's) of a 968-panel hemisphere at three wave numbers. The system entry of a
// lid column is K (2 S + W) (+ 4 pi on the diagonal; header of panel/influence_matrices.hpp), S
// the exact Rankine integral and W = int G_wave dS. Each rule's largest error relative to the
// entry is held to its measured level (x 1.2-1.6): the corrected centroid rule's 2.1e-4 (at
// d = 2 s, as on the body: unchanged), the 3 x 3 Gauss rule's 2.6e-5 on body rows beyond a panel
// size and 3.1e-6 on lid rows beyond two (where the lid row's own rule took 4 x 4 points and the
// log and distance terms: issue 19), a lid row's rule (its log and distance terms exactly, the
// rest by 4 x 4 Gauss points) 1.6e-5 within two sizes, and the adaptive rule's 1.7e-6 (body rows
// closer than a panel size). Where the adaptive rule used to
// take the Gauss rules' pieces (4 to 60 points), its error there was up to 8.6e-5.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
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

TEST(LidWaveQuadrature, EveryLidColumnMatchesAReferenceRule) {
  meshes::HemisphereOptions hemisphere;
  hemisphere.panels = 968;
  const BoundarySurface surface =
      build_boundary_surface(meshes::generate_hemisphere(hemisphere), SolverOptions{});
  const SymmetryGroup group(surface.symmetry);
  ASSERT_EQ(group.size(), 1);
  const auto nb = static_cast<Eigen::Index>(surface.body.count());
  const auto nl = static_cast<Eigen::Index>(surface.lid.count());
  ASSERT_GT(nl, 50);
  std::vector<Eigen::Index> rows, lid_columns;
  for (Eigen::Index k = 0; k < nb + nl; ++k) rows.push_back(k);
  for (Eigen::Index l = 0; l < nl; ++l) lid_columns.push_back(nb + l);
  green::PanelQuadratureOptions reference;
  reference.tolerance = 1e-12;
  reference.max_order = green::kMaxGaussOrder;
  enum Rule { kCentroid, kGauss, kLidRowGauss, kLidRow, kAdaptive };
  constexpr std::array<double, 5> kBound = {3e-4, 4e-5, 5e-6, 2.5e-5, 3e-6};
  constexpr std::array<const char*, 5> kName = {"centroid", "3 x 3 Gauss", "lid row's 3 x 3 Gauss",
                                                "lid row", "adaptive"};
  constexpr std::array<Rule, 5> kRules = {kCentroid, kGauss, kLidRowGauss, kLidRow, kAdaptive};
  std::array<int, 5> count{};
  for (const double K : {0.1, 1.0, 2.55}) {  // omega = 1.0, 3.1, 5.0 rad/s
    GreenFunctionChoice green;
    green.K = K;
    const InfluenceEntries entries(surface, group, green);
    Eigen::MatrixXcd system;
    entries.block(rows, lid_columns, 0, 0, &system, nullptr);
    std::array<double, 5> worst{};
    for (Eigen::Index l = 0; l < nl; ++l) {
      const auto lu = static_cast<std::size_t>(l);
      const green::FlatPanel& panel = surface.lid.flat[lu];
      const double size = surface.lid.size[lu];
      for (Eigen::Index a = 0; a < nb + nl; ++a) {
        if (a == nb + l) continue;  // the self-integral: tests/panel/lid_self_influence_test.cpp
        const Eigen::Vector3d& x = entries.points()[static_cast<std::size_t>(a)];
        const double d = (x - surface.lid.multipole[lu].centroid).norm();
        if (d >= 4.9 * panel.size) continue;
        const std::complex<double> wave = green::integrate_adaptive(
            surface.lid.corners[lu], x,
            [&](const Eigen::Vector3d& xi) {
              const double R = std::hypot(x.x() - xi.x(), x.y() - xi.y());
              return green::deep_water_wave_green(R, std::min(x.z() + xi.z(), 0.0), K);
            },
            reference);
        const std::complex<double> expected =
            K * (2.0 * green::rankine_potentials(panel, x).source + wave);
        const bool lid_row = a >= nb;
        const Rule rule = size < 0.5 * std::min(d, 1.0 / K) ? kCentroid
                          : size >= 1.5 / K                   ? kAdaptive
                          : lid_row && d > 2.0 * size         ? kLidRowGauss
                          : lid_row                           ? kLidRow
                          : d > size                          ? kGauss
                                                              : kAdaptive;
        worst[rule] = std::max(worst[rule], std::abs(system(a, l) - expected) / std::abs(expected));
        ++count[rule];
      }
    }
    for (Rule rule : kRules) {
      EXPECT_LE(worst[rule], kBound[rule]) << kName[rule] << " rule, K = " << K;
    }
  }
  for (Rule rule : kRules) EXPECT_GT(count[rule], 1000) << kName[rule];
}

}  // namespace
}  // namespace hydrobem::panel
