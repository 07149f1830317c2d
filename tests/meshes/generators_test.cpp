// The mesh generators: panel counts within 2 % of the target at several sizes, closed and
// outward-facing wetted surfaces open only at the waterline, near-square panels, half meshes.
#include "meshes/generators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/mesh_operations.hpp"
#include "meshes/mesh_topology.hpp"
#include "meshes/waterline.hpp"

namespace hydrobem::meshes {
namespace {

// The brief's tolerance on the panel count.
constexpr double kCountTolerance = 0.02;

void expect_count_near(const Mesh& mesh, std::size_t target) {
  const double error = std::abs(static_cast<double>(mesh.panel_count()) - target) / target;
  EXPECT_LE(error, kCountTolerance) << mesh.name << ": " << mesh.panel_count() << " for " << target;
}

// Closed except at the waterline: every boundary edge lies on z = 0, the normals agree across
// every edge and point out of the body (positive volume), and nothing is above z = 0.
void expect_wetted_surface(const Mesh& mesh) {
  const EdgeTable edges(mesh);
  EXPECT_EQ(edges.inconsistent_edges(), 0u) << mesh.name;
  for (const auto& [a, b] : edges.boundary_edges()) {
    EXPECT_EQ(mesh.vertices[a].z(), 0.0) << mesh.name;
    EXPECT_EQ(mesh.vertices[b].z(), 0.0) << mesh.name;
  }
  for (const Vec3& v : mesh.vertices) EXPECT_LE(v.z(), 0.0);
  EXPECT_GT(compute_hydrostatics(mesh, {}).volume, 0.0) << mesh.name;
  EXPECT_EQ(extract_waterline(mesh).loops.size(), 1u) << mesh.name;
  for (const PanelGeometry& g : panel_geometry(mesh)) EXPECT_GT(g.area, 0.0) << mesh.name;
}

// Largest ratio of the longer to the shorter side over the quadrilateral panels.
double worst_quad_aspect(const Mesh& mesh) {
  double worst = 1.0;
  for (std::size_t i = 0; i < mesh.panel_count(); ++i) {
    if (mesh.panels[i].is_triangle()) continue;
    const auto c = mesh.corners(i);
    double lo = 1e300, hi = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double side = (c[(k + 1) % 4] - c[k]).norm();
      lo = std::min(lo, side);
      hi = std::max(hi, side);
    }
    worst = std::max(worst, hi / lo);
  }
  return worst;
}

TEST(Generators, HemisphereAndCylinderHitTargetCountsAndAreClosedOutwardSurfaces) {
  const auto hemisphere = [](std::size_t panels) {
    HemisphereOptions o;
    o.panels = panels;
    return generate_hemisphere(o);
  };
  const auto cylinder = [](std::size_t panels) {
    CylinderOptions o;
    o.radius = 0.35;
    o.draft = 0.63;
    o.panels = panels;
    return generate_cylinder(o);
  };
  const std::pair<std::function<Mesh(std::size_t)>, std::vector<std::size_t>> bodies[] = {
      {hemisphere, {100, 400, 1000, 2500, 6748}}, {cylinder, {300, 1000, 2000, 5000}}};
  for (const auto& [generate, targets] : bodies) {
    for (std::size_t target : targets) {
      const Mesh mesh = generate(target);
      expect_count_near(mesh, target);
      expect_wetted_surface(mesh);
    }
  }
}

TEST(Generators, BargeHitsTargetCountsWithNearSquarePanels) {
  for (std::size_t target : {200u, 1000u, 3000u, 10000u}) {
    BargeOptions o;
    o.panels = target;
    const Mesh mesh = generate_barge(o);
    expect_count_near(mesh, target);
    expect_wetted_surface(mesh);
    if (target >= 1000) {
      EXPECT_LT(worst_quad_aspect(mesh), 1.6) << target;
    }
  }
}

TEST(Generators, WigleyHitsTargetCountsAndHasTheWigleyVolume) {
  // V = L B T ∫∫ (1 - xi^2)(1 - zeta^2) over the half ranges = (4/9) L B T.
  const double exact = 4.0 / 9.0 * 1.0 * 0.1 * 0.0625;
  for (std::size_t target : {400u, 1000u, 4000u}) {
    WigleyOptions o;
    o.panels = target;
    const Mesh mesh = generate_wigley(o);
    expect_count_near(mesh, target);
    expect_wetted_surface(mesh);
    // Second-order convergence: about 0.6 % at 1000 panels; stated bound 3 / (panels / 100).
    const double volume = compute_hydrostatics(mesh, {}).volume;
    EXPECT_NEAR(volume, exact, exact * 3.0 / (target / 100.0)) << target;
  }
}

TEST(Generators, HalfMeshesHaveHalfThePanelsAndTheFullBodysHydrostatics) {
  HemisphereOptions o;
  o.panels = 1600;
  const Mesh full = generate_hemisphere(o);
  o.half = true;
  const Mesh half = generate_hemisphere(o);
  EXPECT_TRUE(half.symmetry.y_plane);
  EXPECT_FALSE(full.symmetry.y_plane);
  EXPECT_EQ(2 * half.panel_count(), full.panel_count());
  for (const Vec3& v : half.vertices) EXPECT_GE(v.y(), 0.0);
  const Hydrostatics a = compute_hydrostatics(full, {}), b = compute_hydrostatics(half, {});
  EXPECT_NEAR(a.volume, b.volume, 1e-12 * a.volume);
  EXPECT_NEAR(a.restoring(3, 3), b.restoring(3, 3), 1e-9 * a.restoring(2, 2));
  // meshio's expansion of the half gives the full generator's panel count.
  EXPECT_EQ(expand_symmetry(half).panel_count(), full.panel_count());
}

TEST(Generators, BadParametersAreInputErrorsNamingTheField) {
  HemisphereOptions h;
  h.radius = -1.0;
  try {
    generate_hemisphere(h);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "radius");
  }
  CylinderOptions c;
  c.panels = 3;
  EXPECT_THROW(generate_cylinder(c), InputError);
  BargeOptions b;
  b.draft = std::nan("");
  EXPECT_THROW(generate_barge(b), InputError);
  EXPECT_THROW(generator_kind_from_string("sphere"), InputError);
  for (GeneratorKind kind : {GeneratorKind::Hemisphere, GeneratorKind::Cylinder,
                             GeneratorKind::Barge, GeneratorKind::Wigley, GeneratorKind::Tanker,
                             GeneratorKind::EssoOsaka}) {
    EXPECT_EQ(generator_kind_from_string(to_string(kind)), kind);
  }
}

}  // namespace
}  // namespace hydrobem::meshes
