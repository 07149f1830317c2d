// The parametric tanker and the esso-osaka preset: main dimensions and block coefficient, the
// paper's panel counts, and the displacement of the seed's model in fresh water.
#include "meshes/tanker_hull.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/mesh_quality.hpp"
#include "meshes/mesh_topology.hpp"
#include "meshes/waterline.hpp"

namespace hydrobem::meshes {
namespace {

TEST(TankerHull, HasItsMainDimensionsAndConvergesToTheRequestedBlockCoefficient) {
  TankerOptions o;
  o.length = 200.0;
  o.beam = 32.0;
  o.draft = 12.0;
  o.block_coefficient = 0.80;
  o.bilge_radius = 2.5;
  double previous_error = 1.0;
  for (std::size_t target : {1000u, 4000u}) {
    o.panels = target;
    const Mesh mesh = generate_tanker(o);
    EXPECT_NEAR(static_cast<double>(mesh.panel_count()), target, 0.02 * target);
    Vec3 lo = mesh.vertices.front(), hi = lo;
    for (const Vec3& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    EXPECT_DOUBLE_EQ(hi.x() - lo.x(), 200.0);
    EXPECT_NEAR(hi.y() - lo.y(), 32.0, 1e-9);
    EXPECT_DOUBLE_EQ(-lo.z(), 12.0);
    EXPECT_DOUBLE_EQ(hi.z(), 0.0);
    const double cb = compute_hydrostatics(mesh, {}).volume / (200.0 * 32.0 * 12.0);
    const double error = std::abs(cb - 0.80);
    EXPECT_LT(error, 0.01) << target;   // flat panels under-fill the curved ends and bilge
    EXPECT_LT(error, previous_error);   // and the error falls as the mesh is refined
    previous_error = error;
    EXPECT_EQ(EdgeTable(mesh).inconsistent_edges(), 0u);
    EXPECT_EQ(extract_waterline(mesh).loops.size(), 1u);
  }
}

TEST(TankerHull, UnreachableBlockCoefficientIsAnInputErrorNamingIt) {
  TankerOptions o;
  o.block_coefficient = 0.999;  // above the midship coefficient 0.993
  try {
    generate_tanker(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "block coefficient");
  }
  o = {};
  o.bilge_radius = 0.5;  // more than the draft
  EXPECT_THROW(generate_tanker(o), InputError);
}

// The paper's Figure 8 uses 1000 to 6748 panels.
TEST(EssoOsaka, MeshesAtThePapersPanelCountsWithinTwoPercent) {
  for (std::size_t target : {1000u, 2000u, 4000u, 6748u}) {
    const EssoOsakaModel model = esso_osaka(target);
    EXPECT_NEAR(static_cast<double>(model.mesh.panel_count()), target, 0.02 * target);
    const EssoOsakaModel half = esso_osaka(target, true);
    EXPECT_EQ(2 * half.mesh.panel_count(), model.mesh.panel_count());
    EXPECT_TRUE(half.mesh.symmetry.y_plane);
  }
}

TEST(EssoOsaka, DisplacesTheModelsMassInFreshWaterAtItsSolvedDraft) {
  // The draft is solved on the mesh itself, to 1e-10 relative; the test allows 1e-6.
  const double tolerance = 1e-6;
  for (std::size_t target : {1000u, 6748u}) {
    const EssoOsakaModel model = esso_osaka(target);
    HydrostaticsOptions fresh;
    fresh.rho = model.rho;
    fresh.mass = model.mass;
    const Hydrostatics h = compute_hydrostatics(model.mesh, fresh);
    EXPECT_NEAR(model.rho * h.volume, 214.15, tolerance * 214.15);
    EXPECT_DOUBLE_EQ(model.rho, 1000.0);
    EXPECT_TRUE(h.warnings.empty()) << h.warnings.front();
    // The continuous form with Cb = 0.83 has T = 0.21415 / (0.83 L B) = 0.13850 m; the panels
    // lose a little volume, so the solved draft is slightly deeper, and below the 0.23 m maximum.
    EXPECT_GT(model.hull.draft, 0.1385);
    EXPECT_LT(model.hull.draft, 0.1420);
    const double cb = h.volume / (3.45 * 0.54 * model.hull.draft);
    EXPECT_NEAR(cb, 0.83, 0.02);
    EXPECT_GT(h.gm_transverse, 0.0);
    EXPECT_DOUBLE_EQ(model.mass.cog.z(), kEssoOsakaKG - model.hull.draft);
    // It floats level: the COG is above the centre of buoyancy, so C46 = -rho g V xB + m g xG = 0.
    EXPECT_NEAR(model.mass.cog.x(), h.center_of_buoyancy.x(), 1e-12);
    EXPECT_NEAR(h.restoring(3, 5), 0.0, 1e-9 * h.restoring(2, 2));
  }
}

// Even panels: the default grid squeezes the bottom panels next to the knife-edge stems (aspect
// ratio 29.7 at 6748 panels, 57.7 at 25,000); splitting each station's own girth keeps them
// within 6, without triangles, at the same count and displacement.
TEST(EssoOsaka, EvenPanelsKeepABoundedAspectRatioAtTheStems) {
  const EssoOsakaModel clustered = esso_osaka(6748, true);
  EXPECT_GT(assess_quality(clustered.mesh).worst_aspect_ratio, 20.0);
  const EssoOsakaModel even = esso_osaka(6748, true, true);
  EXPECT_TRUE(even.hull.even_panels);
  EXPECT_EQ(even.mesh.panel_count(), clustered.mesh.panel_count());
  const QualityReport quality = assess_quality(even.mesh);
  EXPECT_LT(quality.worst_aspect_ratio, 6.0);
  EXPECT_EQ(quality.high_aspect_panels, 0u);
  EXPECT_EQ(quality.triangles, 0u);
  EXPECT_EQ(EdgeTable(even.mesh).inconsistent_edges(), 0u);
  HydrostaticsOptions fresh;
  fresh.rho = even.rho;
  EXPECT_NEAR(even.rho * compute_hydrostatics(even.mesh, fresh).volume, 214.15, 1e-6 * 214.15);
  // Equal girth pieces amidships: the panels' longest edges vary little (the clustered grid's
  // stations near the stems are several times shorter than amidships).
  double shortest = 1e9, longest = 0.0;
  for (const PanelGeometry& g : panel_geometry(even.mesh)) {
    if (std::abs(g.centroid.x()) > 0.8) continue;  // the parallel middle body, |x| <= 0.8 m
    shortest = std::min(shortest, std::sqrt(g.area));
    longest = std::max(longest, std::sqrt(g.area));
  }
  EXPECT_LT(longest / shortest, 1.2);
}

}  // namespace
}  // namespace hydrobem::meshes
