// Hydrostatics: exact on a box, converging at the observed order to the analytic hemisphere and
// cylinder (tests/data/analytic/README.md, section 3), and WAMIT's own numbers (.out volumes,
// .hst restoring coefficients) on the shared WAMIT meshes; the mass matrix, warnings and bad input.
#include "meshes/hydrostatics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "meshes/waterline.hpp"

namespace hydrobem::meshes {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kData = std::string(HYDROBEM_TEST_DATA) + "/wamit/";

// Rounding-level agreement for a body the panels describe exactly (a box).
constexpr double kExactRelative = 1e-12;

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// Reads a WAMIT .hst file (I J Cbar per line, after an optional header line): the 6x6 Cbar.
Matrix6 read_hst(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Matrix6 c = Matrix6::Zero();
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    int i = 0, j = 0;
    double value = 0.0;
    if (fields >> i >> j >> value) c(i - 1, j - 1) = value;
  }
  return c;
}

// WAMIT's normalisation of C (MANIFEST.md, ULEN = 1): divide by rho g.
Matrix6 normalised(const Matrix6& c, double rho, double g) { return c / (rho * g); }

// Observed order p of e ~ h^p between a coarse and a fine mesh.
double observed_order(double error_coarse, double error_fine, double h_coarse, double h_fine) {
  return std::log(error_coarse / error_fine) / std::log(h_coarse / h_fine);
}

// The panel size that sets the error of an axisymmetric body: the mean waterline edge length.
double waterline_step(const Mesh& mesh) {
  const Waterline w = extract_waterline(mesh);
  return w.loops.front().perimeter() / static_cast<double>(w.loops.front().points.size());
}

TEST(Hydrostatics, BoxIsExactToRounding) {
  const double l = 80.0, b = 10.0, t = 5.0, rho = 1000.0, g = 9.81;
  BargeOptions box;
  box.length = l;
  box.beam = b;
  box.draft = t;
  box.panels = 1000;
  HydrostaticsOptions options;
  options.rho = rho;
  options.g = g;
  options.mass.cog = Vec3(0.0, 0.0, -1.0);
  const Hydrostatics h = compute_hydrostatics(generate_barge(box), options);

  const double v = l * b * t;
  EXPECT_NEAR(h.volume, v, kExactRelative * v);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(h.volume_estimates[k], v, kExactRelative * v);
  EXPECT_LT(h.volume_spread, kExactRelative);
  EXPECT_NEAR(h.center_of_buoyancy.z(), -t / 2, kExactRelative * t);
  EXPECT_NEAR(h.waterplane_area, l * b, kExactRelative * l * b);
  const double c33 = rho * g * l * b;
  // analytic/README.md section 3 plus the gravity term -m g zG, m = rho V.
  const double c44 = rho * g * (l * b * b * b / 12 - v * t / 2) - rho * v * g * (-1.0);
  const double c55 = rho * g * (b * l * l * l / 12 - v * t / 2) - rho * v * g * (-1.0);
  EXPECT_NEAR(h.restoring(2, 2), c33, kExactRelative * c33);
  EXPECT_NEAR(h.restoring(3, 3), c44, kExactRelative * std::abs(c44));
  EXPECT_NEAR(h.restoring(4, 4), c55, kExactRelative * c55);
  EXPECT_NEAR(h.restoring(2, 3), 0.0, kExactRelative * c33 * l);
  EXPECT_NEAR(h.restoring(2, 4), 0.0, kExactRelative * c33 * l);
  EXPECT_NEAR(h.gm_transverse, -t / 2 + b * b / (12 * t) + 1.0, kExactRelative * l);
  EXPECT_NEAR(h.gm_longitudinal, -t / 2 + l * l / (12 * t) + 1.0, kExactRelative * l);
  EXPECT_DOUBLE_EQ(h.mass, rho * h.volume);
}

TEST(Hydrostatics, HalfBoxGivesTheFullBody) {
  BargeOptions box;
  box.panels = 600;
  const Hydrostatics full = compute_hydrostatics(generate_barge(box), {});
  box.half = true;
  const Hydrostatics half = compute_hydrostatics(generate_barge(box), {});
  EXPECT_NEAR(half.volume, full.volume, kExactRelative * full.volume);
  EXPECT_NEAR(half.restoring(3, 3), full.restoring(3, 3), kExactRelative * full.restoring(4, 4));
  EXPECT_NEAR(half.center_of_buoyancy.y(), 0.0, kExactRelative);
}

TEST(Hydrostatics, ShiftedBoxHasTheWamitCouplingTerms) {
  // A box moved 3 m forward, with the COG 1 m aft of the origin: C35 = -rho g ∬x dA,
  // C46 = -rho g V xB + m g xG (WAMIT User Manual, section 3.1).
  const double l = 20.0, b = 4.0, t = 2.0, shift = 3.0, rho = 1025.0, g = 9.80665, mass = 1.2e5;
  BargeOptions box;
  box.length = l;
  box.beam = b;
  box.draft = t;
  box.panels = 800;
  Mesh mesh = generate_barge(box);
  for (Vec3& v : mesh.vertices) v.x() += shift;
  HydrostaticsOptions options;
  options.mass.mass = mass;
  options.mass.cog = Vec3(-1.0, 0.0, 0.5);
  const Hydrostatics h = compute_hydrostatics(mesh, options);
  const double v = l * b * t, awp = l * b;
  const double scale = rho * g * v * l;
  EXPECT_NEAR(h.center_of_buoyancy.x(), shift, kExactRelative * l);
  EXPECT_NEAR(h.center_of_flotation.x(), shift, kExactRelative * l);
  EXPECT_NEAR(h.restoring(2, 4), -rho * g * awp * shift, kExactRelative * scale);
  EXPECT_NEAR(h.restoring(4, 2), h.restoring(2, 4), 0.0);
  EXPECT_NEAR(h.restoring(3, 5), -rho * g * v * shift + mass * g * (-1.0), kExactRelative * scale);
  EXPECT_NEAR(h.restoring(5, 3), 0.0, 0.0);
  const double c55 = rho * g * (b * l * l * l / 12 + awp * shift * shift - v * t / 2) - mass * g * 0.5;
  EXPECT_NEAR(h.restoring(4, 4), c55, kExactRelative * scale);
  // GM about the centre of flotation does not depend on where the origin is.
  EXPECT_NEAR(h.gm_longitudinal, -t / 2 + l * l / (12 * t) - 0.5, kExactRelative * l);
}

TEST(Hydrostatics, AboutAReferencePointPositionsAreRelativeToIt) {
  // The same box (moved 3 m forward) about R = (1, 0.5, -2) with the COG given relative to R:
  // every WAMIT formula with x - xR, y - yR, zB - zR, zG - zR (WAMIT's body coordinates).
  const double l = 20.0, b = 4.0, t = 2.0, shift = 3.0, rho = 1025.0, g = 9.80665, mass = 1.2e5;
  const Vec3 r(1.0, 0.5, -2.0);
  BargeOptions box;
  box.length = l;
  box.beam = b;
  box.draft = t;
  box.panels = 800;
  Mesh mesh = generate_barge(box);
  for (Vec3& v : mesh.vertices) v.x() += shift;
  HydrostaticsOptions options;
  options.mass.mass = mass;
  options.mass.cog = Vec3(-1.0, 0.2, 0.5);  // relative to R
  options.reference = r;
  const Hydrostatics h = compute_hydrostatics(mesh, options);
  const double v = l * b * t, awp = l * b;
  const double scale = rho * g * v * l;
  const double xb = shift - r.x(), yb = -r.y(), zb = -t / 2 - r.z();  // COB relative to R
  EXPECT_NEAR(h.center_of_buoyancy.x(), xb, kExactRelative * l);
  EXPECT_NEAR(h.center_of_buoyancy.z(), zb, kExactRelative * l);
  EXPECT_NEAR(h.center_of_flotation.z(), -r.z(), 0.0);
  EXPECT_NEAR(h.restoring(2, 3), rho * g * awp * yb, kExactRelative * scale);
  EXPECT_NEAR(h.restoring(2, 4), -rho * g * awp * xb, kExactRelative * scale);
  const double c44 = rho * g * (l * b * b * b / 12 + awp * yb * yb + v * zb) - mass * g * 0.5;
  const double c55 = rho * g * (b * l * l * l / 12 + awp * xb * xb + v * zb) - mass * g * 0.5;
  EXPECT_NEAR(h.restoring(3, 3), c44, kExactRelative * scale);
  EXPECT_NEAR(h.restoring(4, 4), c55, kExactRelative * scale);
  EXPECT_NEAR(h.restoring(3, 4), -rho * g * awp * xb * yb, kExactRelative * scale);
  EXPECT_NEAR(h.restoring(3, 5), -rho * g * v * xb + mass * g * (-1.0), kExactRelative * scale);
  EXPECT_NEAR(h.restoring(4, 5), -rho * g * v * yb + mass * g * 0.2, kExactRelative * scale);
  EXPECT_NEAR(h.mass_matrix(0, 4), mass * 0.5, 1e-9 * mass);  // m zG about R
  // GM does not depend on the reference.
  EXPECT_NEAR(h.gm_longitudinal, -t / 2 + l * l / (12 * t) - (0.5 + r.z()), kExactRelative * l);
}

// The hemisphere of radius a (analytic/README.md section 3): V = 2/3 pi a^3, zB = -3a/8,
// C33 = rho g pi a^2, C44 = rho g (pi a^4 / 4 + V zB) = 0.
TEST(Hydrostatics, HemisphereConvergesAtSecondOrder) {
  const double a = 1.0;
  const double v_exact = 2.0 / 3.0 * kPi * a * a * a;
  double step[3], error_v[3], error_awp[3], error_zb[3];
  const std::size_t counts[3] = {400, 1600, 6400};
  for (int k = 0; k < 3; ++k) {
    HemisphereOptions o;
    o.radius = a;
    o.panels = counts[k];
    const Mesh mesh = generate_hemisphere(o);
    const Hydrostatics h = compute_hydrostatics(mesh, {});
    step[k] = waterline_step(mesh);
    error_v[k] = std::abs(h.volume - v_exact) / v_exact;
    error_awp[k] = std::abs(h.waterplane_area - kPi * a * a) / (kPi * a * a);
    error_zb[k] = std::abs(h.center_of_buoyancy.z() + 3.0 * a / 8.0) / a;
  }
  // Flat panels inscribed in a smooth surface: the error falls as h^2, h the waterline step.
  const double order_tolerance = 0.1;
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(observed_order(error_v[k], error_v[k + 1], step[k], step[k + 1]), 2.0, order_tolerance);
    EXPECT_NEAR(observed_order(error_awp[k], error_awp[k + 1], step[k], step[k + 1]), 2.0, order_tolerance);
    EXPECT_NEAR(observed_order(error_zb[k], error_zb[k + 1], step[k], step[k + 1]), 2.0, order_tolerance);
  }
  EXPECT_LT(error_v[2], 1e-3);
}

// The truncated cylinder of dataset 03: R = 0.35, T = 0.63 (analytic/README.md section 3).
TEST(Hydrostatics, CylinderConvergesAtSecondOrderToTheAnalyticValues) {
  const double r = 0.35, t = 0.63, rho = 1000.0, g = 9.81;
  const double v_exact = kPi * r * r * t;
  const double c44_exact = rho * g * (kPi * r * r * r * r / 4 - v_exact * t / 2);
  double step[3], error_v[3], error_c44[3];
  const std::size_t counts[3] = {500, 2000, 8000};
  for (int k = 0; k < 3; ++k) {
    CylinderOptions o;
    o.radius = r;
    o.draft = t;
    o.panels = counts[k];
    const Mesh mesh = generate_cylinder(o);
    HydrostaticsOptions options;
    options.rho = rho;
    options.g = g;
    const Hydrostatics h = compute_hydrostatics(mesh, options);
    step[k] = waterline_step(mesh);
    error_v[k] = std::abs(h.volume - v_exact) / v_exact;
    error_c44[k] = std::abs(h.restoring(3, 3) - c44_exact) / std::abs(c44_exact);
    EXPECT_NEAR(h.center_of_buoyancy.z(), -t / 2, kExactRelative);  // straight sides: exact
  }
  const double order_tolerance = 0.1;
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(observed_order(error_v[k], error_v[k + 1], step[k], step[k + 1]), 2.0, order_tolerance);
    EXPECT_NEAR(observed_order(error_c44[k], error_c44[k + 1], step[k], step[k + 1]), 2.0, order_tolerance);
  }
}

// WAMIT's one-point rule (HydrostaticsIntegration::PanelCentroid) reproduces its printed digits.
HydrostaticsOptions wamit_options(double rho, double g) {
  HydrostaticsOptions o;
  o.rho = rho;
  o.g = g;
  o.integration = HydrostaticsIntegration::PanelCentroid;
  return o;
}

// .hst values are printed with 7 significant digits; C44 of the hemisphere is a small difference
// of two large terms, so its tolerance is absolute at the level of the rounding of those terms.
constexpr double kHstRelative = 2e-6;

TEST(HydrostaticsWamit, QuarterHemisphereMatchesWamitVolumeAndHst) {
  const std::string dir = kData + "01_hemisphere_R1_deep_quarter/";
  const Hydrostatics h = compute_hydrostatics(read_gdf(dir + "sphere.GDF"), wamit_options(1025.0, 9.80665));
  // sphere.mmx: VOLX = VOLY = VOLZ = 2.07293, zB = -0.373589 (6 digits printed).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(h.volume_estimates[k], 2.07293, 5e-6);
  EXPECT_NEAR(h.center_of_buoyancy.z(), -0.373589, 5e-7);
  const Matrix6 c = normalised(h.restoring, 1025.0, 9.80665);
  const Matrix6 hst = read_hst(dir + "sphere.hst");
  EXPECT_NEAR(c(2, 2), 3.128583, kHstRelative * 3.128583);
  EXPECT_NEAR(c(3, 3), hst(3, 3), 2e-7);  // 1.357913e-3
  EXPECT_NEAR(c(4, 4), hst(4, 4), 2e-7);  // 1.398385e-3
  EXPECT_NEAR((c - hst).cwiseAbs().maxCoeff(), 0.0, 2e-7);
}

TEST(HydrostaticsWamit, CylinderMatchesWamitVolumeAndHstWithItsLidKeptApart) {
  const std::string dir = kData + "03_cylinder_R0.35_T0.63_h3/";
  const Mesh mesh = read_gdf(dir + "cyl.gdf");
  ASSERT_EQ(mesh.count(PanelKind::Lid), 336u);
  const Hydrostatics h = compute_hydrostatics(mesh, wamit_options(1000.0, 9.81));
  // cyl.out: VOLX, VOLY, VOLZ = 0.241761, 0.241761, 0.241762 (6 digits).
  EXPECT_NEAR(h.volume_estimates[0], 0.241761, 1e-6);
  EXPECT_NEAR(h.volume_estimates[1], 0.241761, 1e-6);
  EXPECT_NEAR(h.volume_estimates[2], 0.241762, 1e-6);
  EXPECT_EQ(h.wetted_panels, 1008u);
  const Matrix6 c = normalised(h.restoring, 1000.0, 9.81);
  const Matrix6 hst = read_hst(dir + "cyl.hst");
  EXPECT_NEAR(c(2, 2), 0.3837489, kHstRelative * 0.3837489);  // C33bar = 0.38375
  EXPECT_NEAR(c(3, 3), -0.06449211, kHstRelative * 0.06449211);  // C44bar = -0.0645
  EXPECT_NEAR((c - hst).cwiseAbs().maxCoeff(), 0.0, kHstRelative * 0.3837489);
}

TEST(HydrostaticsWamit, SemiSubmersibleMatchesWamitWithLidPanelsKeptApart) {
  const std::string dir = kData + "09_IEA15MW_VolturnUS-S_semi_h200/";
  const Mesh mesh = read_gdf(dir + "IEA-15-240-RWT.gdf");
  ASSERT_EQ(mesh.count(PanelKind::Lid), 228u);
  const Hydrostatics h = compute_hydrostatics(mesh, wamit_options(1025.0, 9.80665));
  // .out: VOLX, VOLY, VOLZ = 20148.4, 20148.4, 20132.0; C(3,3) = 443.05, C(3,5) = -0.40123.
  EXPECT_NEAR(h.volume_estimates[0], 20148.4, 0.05);
  EXPECT_NEAR(h.volume_estimates[1], 20148.4, 0.05);
  EXPECT_NEAR(h.volume, 20132.0, 0.05);
  EXPECT_EQ(h.wetted_panels, 5076u);
  const Matrix6 c = normalised(h.restoring, 1025.0, 9.80665);
  const Matrix6 hst = read_hst(dir + "IEA-15-240-RWT-UMaineSemi.hst");
  EXPECT_NEAR(c(2, 2), 443.05, 0.005);
  for (const auto& [i, j] : {std::pair{2, 2}, {3, 3}, {4, 4}}) {
    EXPECT_NEAR(c(i, j), hst(i, j), kHstRelative * std::abs(hst(i, j))) << i + 1 << j + 1;
  }
  // C35 = -0.40 and C46 = -9.08 come from an x-asymmetry of the mesh at the 1e-5 level; they agree
  // to 0.03 (ours -0.413 and -9.110), small against the scale C33 x 100 m = 4.4e4 of such terms.
  const double coupling_tolerance = 1e-6 * c(2, 2) * 100.0;
  EXPECT_NEAR(c(2, 4), hst(2, 4), coupling_tolerance);
  EXPECT_NEAR(c(3, 5), hst(3, 5), coupling_tolerance);
  // The default exact rule gives the same volume and waterplane (linear integrands).
  const Hydrostatics exact = compute_hydrostatics(mesh, {});
  EXPECT_NEAR(exact.volume, h.volume, 1e-9 * h.volume);
  EXPECT_NEAR(exact.waterplane_area, h.waterplane_area, 1e-9 * h.waterplane_area);
}

TEST(HydrostaticsWamit, FpsoLowOrderMeshHasWamitsVolume) {
  // MANIFEST.md: WAMIT's low-order export of the FPSO has V = 97936 (against 97961 for the
  // higher-order geometry). VOLZ here: 97938.0, within 5e-5 of it.
  const Mesh mesh = read_gdf(kData + "07_fpso_ship_higherorder_deep/fpso_low.gdf");
  const Hydrostatics h = compute_hydrostatics(mesh, wamit_options(1025.0, 9.81));
  EXPECT_NEAR(h.volume, 97936.0, 5e-5 * 97936.0);
  EXPECT_LT(h.volume_spread, 2e-4);  // VOLX 97947.9: the export is not perfectly closed
  // fpso.hst (higher-order geometry): C33bar = 8316.73; the low-order mesh gives 8314.8.
  EXPECT_NEAR(h.restoring(2, 2) / (1025.0 * 9.81), 8316.73, 5e-4 * 8316.73);
}

TEST(MassMatrix, FromGyrationRadiiEqualsFromTheEquivalentInertia) {
  MassProperties radii;
  radii.mass = 214.15;
  radii.cog = Vec3(0.1, -0.02, -0.0115);
  radii.gyration_radii = Vec3(0.1705, 0.7947, 0.80);
  MassProperties inertia = radii;
  inertia.gyration_radii.reset();
  inertia.inertia = Eigen::Vector3d(214.15 * 0.1705 * 0.1705, 214.15 * 0.7947 * 0.7947,
                                    214.15 * 0.80 * 0.80).asDiagonal();
  const Matrix6 a = rigid_body_mass_matrix(radii, radii.mass);
  const Matrix6 b = rigid_body_mass_matrix(inertia, inertia.mass);
  EXPECT_NEAR((a - b).cwiseAbs().maxCoeff(), 0.0, 1e-12 * a.cwiseAbs().maxCoeff());
}

TEST(MassMatrix, HasWamitsCouplingEntriesAndTheParallelAxisTerms) {
  MassProperties p;
  const double m = 1000.0, x = 2.0, y = -1.0, z = 0.5;
  p.cog = Vec3(x, y, z);
  p.gyration_radii = Vec3(1.0, 2.0, 3.0);
  const Matrix6 mm = rigid_body_mass_matrix(p, m);
  EXPECT_DOUBLE_EQ(mm(0, 4), m * z);
  EXPECT_DOUBLE_EQ(mm(0, 5), -m * y);
  EXPECT_DOUBLE_EQ(mm(1, 3), -m * z);
  EXPECT_DOUBLE_EQ(mm(1, 5), m * x);
  EXPECT_DOUBLE_EQ(mm(2, 3), m * y);
  EXPECT_DOUBLE_EQ(mm(2, 4), -m * x);
  EXPECT_NEAR((mm - mm.transpose()).cwiseAbs().maxCoeff(), 0.0, 0.0);
  EXPECT_DOUBLE_EQ(mm(3, 3), m * (1.0 + y * y + z * z));
  EXPECT_DOUBLE_EQ(mm(4, 4), m * (4.0 + x * x + z * z));
  EXPECT_DOUBLE_EQ(mm(3, 4), -m * x * y);
}

TEST(Hydrostatics, WarnsWithBothNumbersWhenMassAndDisplacementDisagreeByMoreThanOnePercent) {
  BargeOptions box;
  box.panels = 500;
  HydrostaticsOptions options;
  options.rho = 1000.0;
  const double displaced = 1000.0 * 80 * 10 * 5;
  options.mass.mass = 1.02 * displaced;
  const Hydrostatics h = compute_hydrostatics(generate_barge(box), options);
  bool found = false;
  for (const std::string& w : h.warnings) {
    if (w.find("4.08e+06 kg") != std::string::npos && w.find("4e+06 kg") != std::string::npos &&
        w.find("1 % threshold") != std::string::npos) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << (h.warnings.empty() ? "no warning" : h.warnings.front());
  options.mass.mass = 1.005 * displaced;
  for (const std::string& w : compute_hydrostatics(generate_barge(box), options).warnings) {
    EXPECT_EQ(w.find("threshold"), std::string::npos) << w;
  }
}

TEST(Hydrostatics, MeshEntirelyAboveTheWaterlineIsAnInputError) {
  BargeOptions box;
  box.panels = 200;
  Mesh mesh = generate_barge(box);
  for (Vec3& v : mesh.vertices) v.z() += 6.0;
  EXPECT_THROW(compute_hydrostatics(mesh, {}), InputError);
  Mesh empty;
  EXPECT_THROW(compute_hydrostatics(empty, {}), InputError);
}

TEST(Hydrostatics, PanelsAboveTheWaterlineAreCutAwayWithAWarning) {
  BargeOptions box;
  box.panels = 400;
  box.draft = 6.0;
  Mesh mesh = generate_barge(box);
  for (Vec3& v : mesh.vertices) v.z() += 1.0;  // now 1 m of freeboard, 5 m draft
  const Hydrostatics h = compute_hydrostatics(mesh, {});
  EXPECT_NEAR(h.volume, 80.0 * 10.0 * 5.0, kExactRelative * 4000.0);
  ASSERT_FALSE(h.warnings.empty());
  EXPECT_NE(h.warnings.front().find("above the waterline"), std::string::npos);
}

void expect_input_error_naming(const HydrostaticsOptions& options, const std::string& field) {
  try {
    options.validate();
    FAIL() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(Hydrostatics, BadOptionsAreInputErrorsNamingTheField) {
  HydrostaticsOptions o;
  o.mass.mass = -5.0;
  expect_input_error_naming(o, "mass");
  o = {};
  o.mass.gyration_radii = Vec3(0.2, -0.1, 0.3);
  expect_input_error_naming(o, "gyration radius r55 (pitch)");
  o = {};
  o.rho = 0.0;
  expect_input_error_naming(o, "rho");
  o = {};
  o.g = std::nan("");
  expect_input_error_naming(o, "g");
  o = {};
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
  j(0, 1) = 0.5;
  o.mass.inertia = j;
  expect_input_error_naming(o, "inertia");
}

}  // namespace
}  // namespace hydrobem::meshes
