// The plausibility guards (rao/plausibility.hpp): WAMIT's own databases of the shared hemisphere
// and cylinder cases pass every guard; each guard fires on a database corrupted on purpose, with
// its numbers, and stays quiet for a corruption smaller than its tolerance.
#include "rao/plausibility.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "rao/wamit_reader.hpp"

namespace hydrobem::rao {
namespace {

namespace fs = std::filesystem;
const fs::path kWamit = fs::path(HYDROBEM_TEST_DATA) / "wamit";
const WamitScaling kScaling{1025.0, 9.81, 1.0};

HydroDatabase hemisphere() {
  return read_wamit_tables(kWamit / "01_hemisphere_R1_deep_quarter" / "sphere", kScaling);
}

// R = 1 hemisphere about its waterplane centre: every wetted point at distance 1, draft 1. Its
// reference volume is the waterplane's A_wp^{3/2} = pi^{3/2} m^3 (more than V = 2 pi / 3 m^3).
const double kReferenceVolume = std::pow(std::numbers::pi, 1.5);

BodyScale hemisphere_scale() {
  BodyScale s;
  s.radius = 1.0;
  s.draft = 1.0;
  s.lid = true;  // the whole sweep is checked
  return s;
}

TEST(Plausibility, WamitHemisphereAndCylinderPassEveryGuard) {
  const HydroDatabase sphere = hemisphere();
  ASSERT_GT(sphere.frequency_count(), 100u);
  EXPECT_TRUE(check_plausibility(sphere, hemisphere_scale()).empty());

  const HydroDatabase cylinder =
      read_wamit_tables(kWamit / "03_cylinder_R0.35_T0.63_h3" / "cyl", kScaling);
  ASSERT_GT(cylinder.frequency_count(), 10u);
  BodyScale s;
  s.radius = std::hypot(0.35, 0.63);
  s.draft = 0.63;
  s.lid = true;
  EXPECT_TRUE(check_plausibility(cylinder, s).empty());
}

TEST(Plausibility, WamitFpsoAndSemiPassEveryGuard) {
  // Radius and draft from their .gdf files (largest vertex distance from the origin, deepest
  // vertex); volumes from WAMIT's fpso.out and the VolturnUS-S report (Allen et al. 2020,
  // NREL/TP-5000-76773: 20206 m^3); the .mmx is not in tests/data for these two.
  HydroDatabase fpso =
      read_wamit_tables(kWamit / "07_fpso_ship_higherorder_deep" / "fpso", kScaling);
  ASSERT_GT(fpso.frequency_count(), 10u);
  fpso.displaced_volumes = Eigen::Vector3d::Constant(97960.8);
  BodyScale f;
  f.radius = 100.896;
  f.draft = 12.0;
  f.lid = true;  // the whole sweep is checked
  EXPECT_TRUE(check_plausibility(fpso, f).empty());

  HydroDatabase semi = read_wamit_tables(
      kWamit / "09_IEA15MW_VolturnUS-S_semi_h200" / "IEA-15-240-RWT-UMaineSemi", kScaling);
  ASSERT_GT(semi.frequency_count(), 10u);
  semi.displaced_volumes = Eigen::Vector3d::Constant(20206.0);
  BodyScale s;
  s.radius = 61.351;
  s.draft = 20.0;
  s.lid = true;
  EXPECT_TRUE(check_plausibility(semi, s).empty());
}

TEST(Plausibility, AddedMassFarBeyondTheBodysScaleStopsTheRun) {
  HydroDatabase db = hemisphere();
  db.added_mass[7](2, 2) *= 1e3;  // a body placed or scaled wrongly
  try {
    check_plausibility(db, hemisphere_scale());
    FAIL() << "an added mass 1000 times the hemisphere's was accepted";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("A33"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no file was written"), std::string::npos) << e.what();
  }
  HydroDatabase negative = hemisphere();
  negative.added_mass_infinite->coeffRef(0, 0) = -2.0 * negative.rho * kReferenceVolume;
  EXPECT_THROW(check_plausibility(negative, hemisphere_scale()), NumericalError);
  // Three times the hemisphere's own heave added mass is inside the bound (10 rho V_ref).
  HydroDatabase large = hemisphere();
  large.added_mass[7](2, 2) *= 3.0;
  EXPECT_NO_THROW(check_plausibility(large, hemisphere_scale()));
}

TEST(Plausibility, ClearlyNegativeDampingAtAResolvedFrequencyIsAWarningWithItsNumbers) {
  HydroDatabase db = hemisphere();
  const std::size_t k = 20;
  const double omega = db.omega[k];
  const double scale = omega * db.rho * kReferenceVolume;
  db.damping[k](2, 2) = -0.1 * scale;
  const auto warnings = check_plausibility(db, hemisphere_scale());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].check, "negative_damping");
  EXPECT_EQ(warnings[0].mode, 3);
  EXPECT_EQ(warnings[0].frequencies, 1u);
  EXPECT_DOUBLE_EQ(warnings[0].omega, omega);
  EXPECT_DOUBLE_EQ(warnings[0].value, -0.1 * scale);
  // WAMIT's panelled waterplane (its C33) is 0.6% smaller than pi: 1% tolerance.
  EXPECT_NEAR(warnings[0].limit, kNegativeDampingTolerance * scale, 1e-2 * warnings[0].limit);
  EXPECT_NE(warnings[0].message.find("B33"), std::string::npos) << warnings[0].message;
  // Slightly negative (mesh noise) passes; above the resolved frequency it is not checked.
  db.damping[k](2, 2) = -0.005 * scale;
  EXPECT_TRUE(check_plausibility(db, hemisphere_scale()).empty());
  db.damping[k](2, 2) = -0.1 * scale;
  BodyScale coarse = hemisphere_scale();
  coarse.resolved_omega = 0.5 * omega;
  EXPECT_TRUE(check_plausibility(db, coarse).empty());
}

TEST(Plausibility, HaskindDisagreeingWithTheDirectExcitationIsAWarning) {
  HydroDatabase db = hemisphere();
  db.haskind = db.excitation;  // WAMIT's case has no .2: agreement by construction
  EXPECT_TRUE(check_plausibility(db, hemisphere_scale()).empty());
  const std::size_t k = 30;
  db.haskind[k].row(2) *= 1.05;  // 5%: within what a mesh explains
  EXPECT_TRUE(check_plausibility(db, hemisphere_scale()).empty());
  db.haskind[k].row(2) *= 1.3 / 1.05;
  const auto warnings = check_plausibility(db, hemisphere_scale());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].check, "haskind");
  EXPECT_EQ(warnings[0].mode, 3);
  EXPECT_DOUBLE_EQ(warnings[0].omega, db.omega[k]);
  ASSERT_TRUE(warnings[0].heading_deg.has_value());
  EXPECT_NEAR(warnings[0].value, 0.3 * std::abs(db.excitation[k](2, 0)),
              1e-9 * std::abs(db.excitation[k](2, 0)));
  // Wrong at most frequencies: the mesh, not one frequency, is at fault, and the run stops.
  HydroDatabase everywhere = db;
  for (std::size_t f = 0; f < everywhere.frequency_count(); ++f) everywhere.haskind[f] *= 1.3;
  EXPECT_THROW(check_plausibility(everywhere, hemisphere_scale()), NumericalError);
  // Without a lid the frequencies above the first irregular frequency are left out.
  BodyScale no_lid = hemisphere_scale();
  no_lid.lid = false;
  const double bound = irregular_frequency_bound(std::numbers::pi, db.g);
  EXPECT_EQ(check_plausibility(db, no_lid).empty(), db.omega[k] > bound);
}

TEST(Plausibility, IrregularFrequencyBoundLiesBelowAVerticalCylindersExactValue) {
  // Vertical cylinder radius a, draft T: first interior Dirichlet mode J0(k r) sinh(k (z + T)),
  // K = omega^2 / g = k coth(k T), k = j01 / a (John 1950).
  const double g = 9.81, j01 = 2.404825557695773;
  for (const auto [a, draft] : {std::pair{1.0, 0.5}, std::pair{0.35, 0.63}, std::pair{5.0, 20.0}}) {
    const double k = j01 / a;
    const double exact = std::sqrt(g * k / std::tanh(k * draft));
    const double bound = irregular_frequency_bound(std::numbers::pi * a * a, g);
    EXPECT_LE(bound, exact);
    EXPECT_GT(bound, 0.7 * exact) << "the bound is too loose to be of use";
  }
  EXPECT_TRUE(std::isinf(irregular_frequency_bound(0.0, g)));
}

}  // namespace
}  // namespace hydrobem::rao
