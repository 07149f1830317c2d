// The surface gradient of the near-field mean drift (panel/surface_gradient.hpp): the tangential
// gradient of the incident wave potential, sampled at the panel centroids, against its exact
// value, on WAMIT's hemisphere (smooth, 400 panels) and on WAMIT's FPSO hull (box-like: flat
// bottom, vertical sides, sharp bilge and transom edges; 3550 panels with elongated 9 m x 2.3 m
// bottom panels). No solve: each case takes well under a second.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/incident_wave.hpp"
#include "panel/surface_gradient.hpp"

namespace hydrobem::panel {
namespace {

const std::string kData = std::string(HYDROBEM_TEST_DATA) + "/wamit/";

SurfacePanels full_body_panels(const std::string& file) {
  const meshes::Mesh mesh = meshes::expand_symmetry(meshes::read_gdf(file));
  const std::vector<meshes::PanelGeometry> geometry = meshes::panel_geometry(mesh);
  SurfacePanels out;
  for (std::size_t p = 0; p < mesh.panel_count(); ++p) {
    out.corners.push_back(mesh.corners(p));
    out.centroid.push_back(geometry[p].centroid);
    out.normal.push_back(geometry[p].normal);
    out.size.push_back(geometry[p].size);
  }
  return out;
}

// Area-weighted RMS error of the fitted tangential gradient of phi_I over the panels whose
// normal passes `select`, relative to the RMS of the exact one.
template <class Select>
double relative_gradient_error(const SurfacePanels& p, const SurfaceGradient& gradient,
                               const IncidentWave& wave, Select select) {
  Eigen::VectorXcd phi(static_cast<Eigen::Index>(p.centroid.size()));
  for (std::size_t k = 0; k < p.centroid.size(); ++k) phi[static_cast<Eigen::Index>(k)] = wave.potential(p.centroid[k]);
  double error = 0.0, reference = 0.0;
  for (std::size_t k = 0; k < p.centroid.size(); ++k) {
    if (!select(p.normal[k])) continue;
    const Eigen::Vector3cd exact = wave.gradient(p.centroid[k]);
    const Eigen::Vector3cd n = p.normal[k].cast<std::complex<double>>();
    const Eigen::Vector3cd tangential = exact - n * n.dot(exact);
    error += (gradient.tangential(k, phi) - tangential).squaredNorm();
    reference += tangential.squaredNorm();
  }
  return std::sqrt(error / reference);
}

TEST(SurfaceGradient, ReproducesTheIncidentWaveOnTheHemisphere) {
  // omega = 2.5 rad/s (K R = 0.64), the frequencies of the drift tests. Measured 0.9%.
  constexpr double kTolerance = 0.02;
  const SurfacePanels p = full_body_panels(kData + "01_hemisphere_R1_deep_quarter/sphere.GDF");
  const SurfaceGradient gradient(p, 0.5, 9);
  const IncidentWave wave = IncidentWave::make(2.5, 0.0, std::numeric_limits<double>::infinity(), 9.80665);
  EXPECT_LT(relative_gradient_error(p, gradient, wave, [](const Eigen::Vector3d&) { return true; }), kTolerance);
}

TEST(SurfaceGradient, ReproducesTheIncidentWaveOnTheFpsoFacesWithoutMixingThem) {
  // Head seas at T = 10.44 s (the drift peak; 11 bottom panels per wave length along x):
  // measured 2.1% on the bottom and 0.5% on the sides. The fit over a fixed radius of 2 panel
  // sizes that this stencil replaced had 4.1% and 0.7% here, and at T = 6.53 s 20% on the bottom,
  // where it missed 31% of int |grad phi_I|^2 (now 12%, 7 panels per wave length: the
  // resolution limit of the mesh).
  constexpr double kBottomTolerance = 0.03;
  constexpr double kSideTolerance = 0.01;
  const SurfacePanels p = full_body_panels(kData + "07_fpso_ship_higherorder_deep/fpso_low.gdf");
  ASSERT_EQ(p.centroid.size(), 3550u);
  const SurfaceGradient gradient(p, 0.5, 9);
  const IncidentWave wave = IncidentWave::make(2.0 * 3.14159265358979323846 / 10.44, 180.0,
                                               std::numeric_limits<double>::infinity(), 9.81);
  EXPECT_LT(relative_gradient_error(p, gradient, wave, [](const Eigen::Vector3d& n) { return n.z() < -0.95; }),
            kBottomTolerance);
  EXPECT_LT(relative_gradient_error(p, gradient, wave, [](const Eigen::Vector3d& n) { return std::abs(n.z()) < 0.05; }),
            kSideTolerance);
  // Every stencil is compact and stays on its panel's side of the bilge: bottom panels fit only
  // bottom panels, side panels only side panels (the hull's faces meet at 90 degrees).
  for (std::size_t k = 0; k < p.centroid.size(); ++k) {
    ASSERT_GE(gradient.stencil(k).size(), 9u) << "panel " << k;
    ASSERT_LE(gradient.stencil(k).size(), 25u) << "panel " << k;
    const bool bottom = p.normal[k].z() < -0.95;
    for (std::size_t g : gradient.stencil(k)) ASSERT_EQ(p.normal[g].z() < -0.95, bottom) << "panel " << k;
  }
}

TEST(SurfaceGradient, RejectsAStencilTooSmallForAPlaneNamingTheField) {
  try {
    const SurfaceGradient gradient(SurfacePanels{}, 0.5, 2);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("min_stencil"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydrobem::panel
