// rao/axisymmetric_headings.hpp against our own solver: the excitation of a generated vertical
// cylinder (its origin on the axis, at the waterline) solved at heading 0 and turned to 45 and
// 130 deg is the one solved at those headings, up to the mesh's own departure from axisymmetry.
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "meshes/generators.hpp"
#include "panel/frequency_sweep.hpp"
#include "rao/axisymmetric_headings.hpp"

namespace hydrobem::panel {
namespace {

TEST(AxisymmetricHeadings, TurningHeadingZeroGivesWhatTheSolverGivesAtOtherHeadings) {
  meshes::CylinderOptions cylinder;
  cylinder.radius = 1.0;
  cylinder.draft = 1.0;
  cylinder.panels = 300;
  SolverOptions options;
  const BoundarySurface surface = build_boundary_surface(meshes::generate_cylinder(cylinder), options);
  SweepRequest request;
  request.omega = {1.0, 2.5};  // k R = 0.10, 0.64
  request.headings_deg = {0.0, 45.0, 130.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  const SweepResult solved = solve_sweep(surface, request, options);
  ASSERT_EQ(solved.solved.size(), request.omega.size());
  rao::HydroDatabase table;  // heading 0 only, as the shared hemisphere and cylinder tables
  table.heading_deg = {0.0};
  for (const FrequencyResult& f : solved.solved) {
    table.omega.push_back(f.omega);
    table.added_mass.push_back(f.added_mass);
    table.damping.push_back(f.damping);
    table.excitation.push_back(f.excitation.leftCols(1));
  }
  const rao::HydroDatabase turned = rao::with_axisymmetric_headings(table, request.headings_deg, "cylinder");
  ASSERT_EQ(turned.heading_deg, request.headings_deg);
  // The 300-panel mesh's azimuthal divisions are not a symmetry of 45 or 130 deg: its X at those
  // headings departs from the turned one by the discretisation (measured: at most 1.3e-4 of max|X|).
  constexpr double kTolerance = 5e-4;
  for (std::size_t k = 0; k < solved.solved.size(); ++k) {
    const Eigen::MatrixXcd& direct = solved.solved[k].excitation;
    const double force = direct.topRows(3).cwiseAbs().maxCoeff(), moment = direct.middleRows(3, 3).cwiseAbs().maxCoeff();
    for (Eigen::Index h = 0; h < direct.cols(); ++h)
      for (int m = 0; m < 6; ++m)
        EXPECT_LT(std::abs(turned.excitation[k](m, h) - direct(m, h)), kTolerance * (m < 3 ? force : moment))
            << "mode " << m + 1 << " heading " << request.headings_deg[static_cast<std::size_t>(h)] << " w " << request.omega[k]
            << ": turned " << turned.excitation[k](m, h) << ", solved " << direct(m, h);
    // The signs of DESIGN.md's axes: at 45 deg sway follows surge and roll opposes pitch.
    EXPECT_GT(std::abs(turned.excitation[k](1, 1)), 0.1 * force);
    EXPECT_GT(std::abs(turned.excitation[k](3, 1)), 0.1 * moment);
  }
}

}  // namespace
}  // namespace hydrobem::panel
