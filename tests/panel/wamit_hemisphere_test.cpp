// The same mesh and settings as WAMIT (tests/data/wamit/01_hemisphere_R1_deep_quarter: the
// 100-panel quarter hemisphere, ISX = ISY = 1, low order, IRR = 0, deep water, g = 9.80665,
// rho = 1 since the files are non-dimensional with ULEN = 1): added mass, damping and exciting
// force must agree with WAMIT's .1 and .3 within 1% away from the irregular frequencies, and,
// with irregular-frequency removal off, the heave spike at K R = 2.55 must show as in WAMIT.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/lid.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/frequency_sweep.hpp"
#include "rao/wamit_reader.hpp"
#include "tests/panel/wamit_comparison.hpp"

namespace hydrobem::panel {
namespace {

constexpr double kG = 9.80665;
const std::string kCase = std::string(HYDROBEM_TEST_DATA) + "/wamit/01_hemisphere_R1_deep_quarter/";
// Issue 4: "within 1% of WAMIT's .1/.3 away from irregular frequencies".
constexpr double kWamitTolerance = 0.01;

class WamitHemisphere : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rao::WamitScaling scaling;
    scaling.rho = 1.0;
    scaling.g = kG;
    wamit_ = new rao::HydroDatabase(rao::read_wamit_tables(kCase + "sphere", scaling));
    mesh_ = new meshes::Mesh(meshes::read_gdf(kCase + "sphere.GDF"));
    options_.rho = 1.0;
    options_.g = kG;
    options_.remove_irregular_frequencies = false;  // as WAMIT's IRR = 0
  }
  static void TearDownTestSuite() {
    delete wamit_;
    delete mesh_;
  }
  // Index of the WAMIT frequency closest to omega.
  static std::size_t wamit_index(double omega) { return wamit_comparison::nearest_frequency(*wamit_, omega); }
  static inline rao::HydroDatabase* wamit_ = nullptr;
  static inline meshes::Mesh* mesh_ = nullptr;
  static inline SolverOptions options_;
};

TEST_F(WamitHemisphere, AddedMassDampingAndExcitationMatchWamitAwayFromIrregularFrequencies) {
  const BoundarySurface surface = build_boundary_surface(*mesh_, options_);
  ASSERT_EQ(surface.body.count(), 100u);
  // K R from 0.1 to 2.0: below the first irregular frequency (heave, K R = 2.55).
  for (double omega : {1.0, 2.0, 3.0, 4.0}) {
    const std::size_t k = wamit_index(omega);
    const FrequencyResult r = solve_frequency(surface, wamit_->omega[k], {0.0}, options_);
    for (int i : {0, 2, 4}) {
      const double a_ref = wamit_->added_mass[k](i, i), b_ref = wamit_->damping[k](i, i);
      const double a_scale = wamit_->added_mass[k].diagonal().head(3).cwiseAbs().maxCoeff();
      EXPECT_NEAR(r.added_mass(i, i), a_ref, kWamitTolerance * a_scale) << "A" << i + 1 << i + 1 << " w " << omega;
      EXPECT_NEAR(r.damping(i, i), b_ref, kWamitTolerance * std::max(std::abs(b_ref), 1e-3 * a_scale * omega))
          << "B" << i + 1 << i + 1 << " w " << omega;
    }
    // Exciting force, modulus and phase (e^{iwt}, relative to the incident elevation at the
    // origin): surge and heave.
    for (int i : {0, 2}) {
      const std::complex<double> x_ref = wamit_->excitation[k](i, 0);
      EXPECT_LT(std::abs(r.excitation(i, 0) - x_ref), kWamitTolerance * std::abs(x_ref))
          << "X" << i + 1 << " w " << omega << ": " << r.excitation(i, 0) << " vs " << x_ref;
    }
  }
}

TEST_F(WamitHemisphere, WithoutLidTheHeaveSpikeAtTheIrregularFrequencyShowsAsInWamit) {
  // K R = 2.55 is the first irregular frequency of heave: omega = sqrt(2.55 g) ~ 5.0 rad/s.
  const double omega_irregular = std::sqrt(2.55 * kG);
  const std::size_t k = wamit_index(omega_irregular);
  const double omega = wamit_->omega[k];
  const FrequencyResult spiked = solve_frequency(build_boundary_surface(*mesh_, options_), omega, {0.0}, options_);
  SolverOptions with_lid = options_;
  with_lid.remove_irregular_frequencies = true;
  const FrequencyResult clean = solve_frequency(build_boundary_surface(*mesh_, with_lid), omega, {0.0}, with_lid);
  const double wamit_a33 = wamit_->added_mass[k](2, 2);
  // The spike: more than 2% away from the lid solution, on the same side as WAMIT's.
  constexpr double kSpike = 0.02;
  EXPECT_GT(std::abs(spiked.added_mass(2, 2) - clean.added_mass(2, 2)), kSpike * clean.added_mass(2, 2));
  EXPECT_GT(std::abs(wamit_a33 - clean.added_mass(2, 2)), kSpike * clean.added_mass(2, 2));
  EXPECT_GT((spiked.added_mass(2, 2) - clean.added_mass(2, 2)) * (wamit_a33 - clean.added_mass(2, 2)), 0.0);
}

// `lid_panel_size` ([solver] lid_panel_size) sizes the generated lid: lids of about half and
// twice the default size (twice the median body panel, 0.37 m on this mesh) have more and fewer
// panels, and each removes the heave spike at K R = 2.55 alike: A33 within 1 % of the default
// lid's (the spike is more than 2 %; the lid's own discretisation error at the irregular
// frequency is what the 1 % allows: 0.1-0.2 % was measured between lids of 1, 2 and 4 median
// sizes on the peers' 968-panel hemisphere, bench/RESULTS.md). A mesh that has its own lid is
// refused a size.
TEST_F(WamitHemisphere, AGeneratedLidOfHalfOrTwiceTheDefaultSizeRemovesTheSpikeAlike) {
  const double omega = wamit_->omega[wamit_index(std::sqrt(2.55 * kG))];
  SolverOptions with_lid = options_;
  with_lid.remove_irregular_frequencies = true;
  const BoundarySurface default_lid = build_boundary_surface(*mesh_, with_lid);
  const double a33 = solve_frequency(default_lid, omega, {0.0}, with_lid).added_mass(2, 2);
  std::vector<std::size_t> counts;  // of the 0.16 m and the 0.64 m lids' panels
  for (double size : {0.16, 0.64}) {
    SCOPED_TRACE("lid panel size " + std::to_string(size) + " m");
    SolverOptions sized = with_lid;
    sized.lid_panel_size = size;
    const BoundarySurface surface = build_boundary_surface(*mesh_, sized);
    // The generated lid is the meshes library's for that size (a quarter of it, as the body).
    meshes::LidOptions lid_options;
    lid_options.panel_size = size;
    const meshes::Mesh full_lid = meshes::add_lid(meshes::expand_symmetry(*mesh_), lid_options);
    EXPECT_EQ(surface.lid.count() * surface.symmetry.copies(), full_lid.count(meshes::PanelKind::Lid));
    counts.push_back(surface.lid.count());
    const double sized_a33 = solve_frequency(surface, omega, {0.0}, sized).added_mass(2, 2);
    EXPECT_NEAR(sized_a33, a33, 0.01 * a33);
  }
  EXPECT_GT(counts[0], default_lid.lid.count());
  EXPECT_GT(default_lid.lid.count(), counts[1]);

  SolverOptions sized = with_lid;
  sized.lid_panel_size = 0.3;
  meshes::LidOptions lid_options;
  lid_options.panel_size = 0.3;
  const meshes::Mesh own_lid = meshes::add_lid(meshes::expand_symmetry(*mesh_), lid_options);
  try {
    build_boundary_surface(own_lid, sized);
    FAIL() << "a lid panel size for a mesh with its own lid";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "lid_panel_size");
    EXPECT_NE(e.message().find("generated lid only"), std::string::npos) << e.what();
  }
}

TEST_F(WamitHemisphere, QuarterMeshWithSymmetryEqualsTheExpandedFullMesh) {
  // Issue 4: "the symmetric half-mesh run equals the full-mesh run to 1e-8".
  constexpr double kSymmetryTolerance = 1e-8;
  const BoundarySurface quarter = build_boundary_surface(*mesh_, options_);
  SolverOptions full_options = options_;
  full_options.use_symmetry = false;
  const BoundarySurface full = build_boundary_surface(*mesh_, full_options);
  ASSERT_EQ(full.body.count(), 400u);
  const double omega = 2.0;
  const FrequencyResult a = solve_frequency(quarter, omega, {0.0, 30.0}, options_);
  const FrequencyResult b = solve_frequency(full, omega, {0.0, 30.0}, full_options);
  const double scale_a = b.added_mass.cwiseAbs().maxCoeff();
  EXPECT_LT((a.added_mass - b.added_mass).cwiseAbs().maxCoeff(), kSymmetryTolerance * scale_a);
  EXPECT_LT((a.damping - b.damping).cwiseAbs().maxCoeff(), kSymmetryTolerance * scale_a * omega);
  const double scale_x = b.excitation.cwiseAbs().maxCoeff();
  EXPECT_LT((a.excitation - b.excitation).cwiseAbs().maxCoeff(), kSymmetryTolerance * scale_x);
  EXPECT_LT((a.haskind - b.haskind).cwiseAbs().maxCoeff(), kSymmetryTolerance * scale_x);
}

}  // namespace
}  // namespace hydrobem::panel
