// Plausibility of a placed body (meshes/placement_checks.hpp): a hull put too high, a lid that
// is not in the free surface, a stated mass that does not float the body.
#include "meshes/placement_checks.hpp"

#include <gtest/gtest.h>

#include "meshes/generators.hpp"
#include "meshes/lid.hpp"
#include "meshes/mesh_operations.hpp"

namespace hydrobem::meshes {
namespace {

Mesh box_with_lid() {
  BargeOptions box;
  box.length = 4.0;
  box.beam = 2.0;
  box.draft = 1.0;
  box.panels = 200;
  LidOptions lid;
  lid.panel_size = 0.5;
  return add_lid(generate_barge(box), lid);
}

TEST(PlacementChecks, AWettedSurfaceWithItsLidInTheFreeSurfacePasses) {
  EXPECT_FALSE(wetted_surface_problem(box_with_lid(), true).has_value());
}

TEST(PlacementChecks, PanelsAboveTheFreeSurfaceAreCountedWithTheHighestVertex) {
  TransformOptions up;
  up.translation = Vec3(0.0, 0.0, 0.25);
  const Mesh placed = place_body(box_with_lid(), up);
  const auto problem = wetted_surface_problem(placed, false);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("reach above the free surface"), std::string::npos) << *problem;
  EXPECT_NE(problem->find("z = 0.25 m"), std::string::npos) << *problem;
}

TEST(PlacementChecks, AnExpectedLidOutsideTheFreeSurfaceIsAProblem) {
  TransformOptions down;
  down.translation = Vec3(0.0, 0.0, -0.25);
  const Mesh placed = place_body(box_with_lid(), down);
  EXPECT_EQ(placed.count(PanelKind::Lid), 0u);  // the lid is now an interior surface
  EXPECT_FALSE(wetted_surface_problem(placed, false).has_value());
  const auto problem = wetted_surface_problem(placed, true);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("lid"), std::string::npos) << *problem;
}

TEST(PlacementChecks, AMassFarFromRhoVIsNoEquilibrium) {
  Hydrostatics h;
  h.rho = 1000.0;
  h.volume = 8.0;
  h.mass = 8000.0 * 1.04;  // within 5 %
  EXPECT_FALSE(equilibrium_problem(h).has_value());
  h.mass = 8000.0 * 1.3;
  const auto problem = equilibrium_problem(h);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("30 %"), std::string::npos) << *problem;
}

}  // namespace
}  // namespace hydrobem::meshes
