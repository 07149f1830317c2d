// Mean drift force (panel/mean_drift.hpp) on WAMIT's hemisphere (tests/data/wamit/
// 01_hemisphere_R1_deep_quarter: 100-panel quarter mesh, ISX = ISY = 1, IRR = 0, deep water,
// g = 9.80665, rho = 1 as the files are non-dimensional with ULEN = 1; free floating with
// mass = rho V, radii of gyration 0.4 about the origin, as its .frc) against WAMIT's .8
// (momentum, far field) and .9 (pressure, near field), and the identities that need no reference.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/frequency_solver.hpp"
#include "panel/mean_drift.hpp"
#include "rao/equations_of_motion.hpp"
#include "rao/rigid_body_mass.hpp"

namespace hydrobem::panel {
namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;
const std::string kCase = std::string(HYDROBEM_TEST_DATA) + "/wamit/01_hemisphere_R1_deep_quarter/";

// Mean drift of a WAMIT .8/.9 file, non-dimensional (F / (rho g A^2 L)): key (period rounded to
// 1e-4 s, mode 1..6), heading 0 only.
std::map<std::pair<long, int>, double> read_drift(const std::string& path) {
  std::map<std::pair<long, int>, double> out;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header (NUMHDR = 1)
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    double period, beta1, beta2, modulus, phase, re, im;
    int mode;
    if (!(fields >> period >> beta1 >> beta2 >> mode >> modulus >> phase >> re >> im)) continue;
    if (beta1 != 0.0) continue;
    out[{std::lround(period * 1e4), mode}] = re;
  }
  return out;
}

double lookup(const std::map<std::pair<long, int>, double>& table, double omega, int mode) {
  // WAMIT prints the period to 6 digits.
  for (const auto& [key, value] : table) {
    if (key.second == mode && std::abs(key.first * 1e-4 - 2.0 * kPi / omega) < 2e-4 * 2.0 * kPi / omega) {
      return value;
    }
  }
  ADD_FAILURE() << "no WAMIT drift at omega " << omega << " mode " << mode;
  return 0.0;
}

class HemisphereDrift : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new meshes::Mesh(meshes::read_gdf(kCase + "sphere.GDF"));
    options_.rho = 1.0;
    options_.g = kG;
    options_.remove_irregular_frequencies = false;  // as WAMIT's IRR = 0
    surface_ = new BoundarySurface(build_boundary_surface(*mesh_, options_));
    meshes::HydrostaticsOptions hs;
    hs.rho = 1.0;
    hs.g = kG;
    hydrostatics_ = new meshes::Hydrostatics(meshes::compute_hydrostatics(*mesh_, hs));
    mass_ = rao::rigid_body_mass_matrix(hydrostatics_->mass, Eigen::Vector3d::Zero(),
                                        0.4 * Eigen::Matrix3d::Identity());
  }
  static void TearDownTestSuite() {
    delete surface_;
    delete hydrostatics_;
    delete mesh_;
  }
  // The free-floating motions of the .frc (rao/equations_of_motion.hpp).
  static Eigen::MatrixXcd motions(const FrequencyResult& r, const std::vector<double>& headings) {
    rao::HydroDatabase db;
    db.rho = 1.0;
    db.g = kG;
    db.omega = {r.omega};
    db.heading_deg = headings;
    db.added_mass = {Eigen::MatrixXd(r.added_mass)};
    db.damping = {Eigen::MatrixXd(r.damping)};
    db.excitation = {r.excitation};
    db.restoring = Eigen::MatrixXd(hydrostatics_->restoring);
    db.mass = Eigen::MatrixXd(mass_);
    return rao::solve_rao(db, 0, rao::MotionModel{});
  }
  static inline meshes::Mesh* mesh_ = nullptr;
  static inline BoundarySurface* surface_ = nullptr;
  static inline meshes::Hydrostatics* hydrostatics_ = nullptr;
  static inline Matrix6d mass_ = Matrix6d::Zero();
  static inline SolverOptions options_;
};

TEST_F(HemisphereDrift, FixedBodyScatteringObeysTheOpticalTheorem) {
  // Energy conservation for a body that absorbs nothing: the flux of the scattered wave equals
  // the interference flux, Re H(beta) = (w K / 4 pi g) int |H|^2 dtheta (docs/theory.md). The
  // two sides come from different parts of the Kochin function (the forward value against the
  // integral over all directions). Tolerance: the 2 x 2 Gauss rule of the incident wave on the
  // 400 panels.
  constexpr double kEnergyTolerance = 0.01;
  for (double omega : {2.0, 3.0}) {
    const FrequencyResult r = solve_frequency(*surface_, omega, {0.0}, options_);
    const int angles = 180;
    const KochinSamples k = disturbance_kochin_function(*surface_, r, 0, 0.0,
                                                        Eigen::VectorXcd::Zero(6), options_, angles);
    double integral = 0.0;
    for (const auto& H : k.H) integral += std::norm(H) * 2.0 * kPi / angles;
    const double K = omega * omega / kG;
    const double flux = omega * K / (4.0 * kPi * kG) * integral;
    EXPECT_NEAR(k.H[0].real(), flux, kEnergyTolerance * flux) << "omega " << omega;
  }
}

TEST_F(HemisphereDrift, FarFieldSurgeDriftMatchesWamitMomentumMethod) {
  // WAMIT's .8 from the same mesh and motions (we find 0.1% or better). omega 2.5..4 rad/s
  // (K R 0.6..1.6) spans the rise and the peak of the drift curve, below the first surge
  // irregular frequency (K R = 3.9).
  constexpr double kWamitTolerance = 0.005;
  const auto wamit = read_drift(kCase + "sphere.8");
  for (double omega : {2.5, 3.0, 3.4, 4.0}) {
    const FrequencyResult r = solve_frequency(*surface_, omega, {0.0}, options_);
    const MeanDrift d = compute_mean_drift(*surface_, r, {0.0}, motions(r, {0.0}), mass_, options_);
    const double reference = lookup(wamit, omega, 1) * kG;  // rho = 1, L = 1
    EXPECT_NEAR(d.far_field(0, 0), reference, kWamitTolerance * std::abs(reference))
        << "omega " << omega;
    // Head seas on a body symmetric about y = 0: no sway force, no yaw moment.
    EXPECT_NEAR(d.far_field(1, 0), 0.0, 1e-9 * std::abs(reference));
    EXPECT_NEAR(d.far_field(5, 0), 0.0, 1e-9 * std::abs(reference));
  }
}

TEST_F(HemisphereDrift, NearFieldSurgeMatchesWamitMomentum) {
  // Surge against WAMIT's .8 (momentum: on this smooth body the converged reference, which our
  // far field matches within 0.1%); WAMIT's own .9 on this 400-panel mesh lies 17% (omega 2) and
  // 8% (omega 2.5) above its .8, ours 5.4% and 2.3% (the surface gradient's O(h^2) error on the
  // 400 panels).
  constexpr double kSurgeTolerance = 0.06;
  const auto momentum = read_drift(kCase + "sphere.8");
  for (double omega : {2.0, 2.5, 3.0}) {
    const FrequencyResult r = solve_frequency(*surface_, omega, {0.0}, options_);
    const MeanDrift d = compute_mean_drift(*surface_, r, {0.0}, motions(r, {0.0}), mass_, options_);
    const double surge = lookup(momentum, omega, 1) * kG;
    EXPECT_NEAR(d.near_field(0, 0), surge, kSurgeTolerance * std::abs(surge)) << "omega " << omega;
  }
}

TEST_F(HemisphereDrift, PitchMomentAboutTheCentreVanishesAsOnEverySphere) {
  // Every pressure on a sphere acts through its centre, and turning the sphere about its centre
  // changes nothing: the mean pitch moment of the free hemisphere about its centre is exactly 0.
  // What is left is the discretisation: with the waterline normal extrapolated to the waterline
  // (panel/mean_drift.cpp) we find 0.4% and 0.3% of R |F_x| at omega 3 and 4 on these 400
  // panels (0.00099 and 0.0020, F / rho g A^2 R), falling as h^2. With the panels' own normals
  // it was 24% and 21%; WAMIT's .9 on the same mesh has 24% and 27% (0.049 and 0.10): the same
  // artefact, a waterline force tilted with the top row of panels.
  constexpr double kPitchTolerance = 0.01;
  const auto pressure = read_drift(kCase + "sphere.9");
  for (double omega : {3.0, 4.0}) {
    const FrequencyResult r = solve_frequency(*surface_, omega, {0.0}, options_);
    const MeanDrift d = compute_mean_drift(*surface_, r, {0.0}, motions(r, {0.0}), mass_, options_);
    const double radius = 1.0;
    EXPECT_LT(std::abs(d.near_field(4, 0)), kPitchTolerance * radius * std::abs(d.near_field(0, 0)))
        << "omega " << omega;
    EXPECT_GT(std::abs(lookup(pressure, omega, 5)), 0.2 * radius * std::abs(lookup(pressure, omega, 1)))
        << "WAMIT's artefact, omega " << omega;
  }
}

TEST_F(HemisphereDrift, NearFieldHeaveIsConvergedOnTheWamitMesh) {
  // The heave drift has no far-field counterpart; its check is refinement. WAMIT's 400-panel mesh
  // against a 1600-panel hemisphere: we find 0.16%, 2.8% and 2.9% at omega 2, 3, 4 (0.4825,
  // 0.6385, -0.4343 on 400 panels; 3600 panels: 0.4816, 0.6174, -0.4199). With the panels' own
  // normals at the waterline the same meshes gave 0.4948, 0.8633, -0.2037 and 0.4876, 0.7279,
  // -0.3154 (first-order drift: a vertical waterline force from the top row's tilt), and WAMIT's
  // .9 on the 400 panels is 0.4952, 0.8918, -0.2297: its agreement with our former 400-panel
  // values (0.07% at omega 2, 3.2% at omega 3) was that shared artefact.
  constexpr double kRefinementTolerance = 0.04;
  meshes::HemisphereOptions fine;
  fine.panels = 1600;
  fine.half = true;
  const meshes::Mesh fine_mesh = meshes::generate_hemisphere(fine);
  const BoundarySurface fine_surface = build_boundary_surface(fine_mesh, options_);
  meshes::HydrostaticsOptions hs;
  hs.rho = 1.0;
  hs.g = kG;
  const meshes::Hydrostatics fine_statics = meshes::compute_hydrostatics(fine_mesh, hs);
  const Matrix6d fine_mass = rao::rigid_body_mass_matrix(fine_statics.mass, Eigen::Vector3d::Zero(),
                                                         0.4 * Eigen::Matrix3d::Identity());
  for (double omega : {2.0, 3.0, 4.0}) {
    const FrequencyResult r = solve_frequency(*surface_, omega, {0.0}, options_);
    const double coarse = compute_mean_drift(*surface_, r, {0.0}, motions(r, {0.0}), mass_, options_).near_field(2, 0);
    const FrequencyResult rf = solve_frequency(fine_surface, omega, {0.0}, options_);
    rao::HydroDatabase db;
    db.rho = 1.0;
    db.g = kG;
    db.omega = {omega};
    db.heading_deg = {0.0};
    db.added_mass = {Eigen::MatrixXd(rf.added_mass)};
    db.damping = {Eigen::MatrixXd(rf.damping)};
    db.excitation = {rf.excitation};
    db.restoring = Eigen::MatrixXd(fine_statics.restoring);
    db.mass = Eigen::MatrixXd(fine_mass);
    const double refined = compute_mean_drift(fine_surface, rf, {0.0}, rao::solve_rao(db, 0, rao::MotionModel{}),
                                              fine_mass, options_).near_field(2, 0);
    EXPECT_NEAR(coarse, refined, kRefinementTolerance * std::abs(refined)) << "omega " << omega;
  }
}

TEST_F(HemisphereDrift, FixedBodyFarAndNearFieldDriftAgree) {
  // Momentum conservation: the two are the same force computed on the far control surface and
  // on the body. Issue 4: "within ~2%" (we find 0.14%, 0.55% and 1.1% at these frequencies with
  // the compact-stencil surface gradient; 0.4%, 0.9% and 1.8% with the old fixed-radius fit).
  constexpr double kMomentumTolerance = 0.02;
  for (double omega : {2.0, 2.5, 3.0}) {
    const FrequencyResult r = solve_frequency(*surface_, omega, {0.0}, options_);
    const MeanDrift d =
        compute_mean_drift(*surface_, r, {0.0}, Eigen::MatrixXcd::Zero(6, 1), mass_, options_);
    EXPECT_NEAR(d.near_field(0, 0), d.far_field(0, 0), kMomentumTolerance * d.far_field(0, 0))
        << "omega " << omega;
  }
}

TEST_F(HemisphereDrift, YawMomentOfAnOffsetBodyIsTheMomentOfItsDriftForce) {
  // The hemisphere moved to (x0, y0): in head seas the drift force stays on the line y = y0, so
  // about the origin M_z = -y0 F_x, F_y = 0, in both methods (the far field through dH/dtheta,
  // the near field through the moment arms). Tolerances: the far field is exact up to the
  // theta rule; the near field's waterline and gradient terms are translation invariant too.
  constexpr double kFarTolerance = 1e-6;
  constexpr double kNearTolerance = 1e-3;
  meshes::TransformOptions move;
  move.translation = Eigen::Vector3d(0.3, 0.5, 0.0);
  const meshes::Mesh moved = meshes::transform(*mesh_, move);
  const BoundarySurface surface = build_boundary_surface(moved, options_);
  ASSERT_EQ(surface.body.count(), 400u);
  const FrequencyResult r = solve_frequency(surface, 2.5, {0.0}, options_);
  const MeanDrift d =
      compute_mean_drift(surface, r, {0.0}, Eigen::MatrixXcd::Zero(6, 1), mass_, options_);
  const double y0 = move.translation.y();
  EXPECT_NEAR(d.far_field(5, 0), -y0 * d.far_field(0, 0), kFarTolerance * y0 * d.far_field(0, 0));
  EXPECT_NEAR(d.far_field(1, 0), 0.0, kFarTolerance * d.far_field(0, 0));
  EXPECT_NEAR(d.near_field(5, 0), -y0 * d.near_field(0, 0), kNearTolerance * y0 * d.near_field(0, 0));
  EXPECT_NEAR(d.near_field(1, 0), 0.0, kNearTolerance * d.near_field(0, 0));
}

// The bilinear cross product of complex amplitudes (Eigen's cross() conjugates complex results).
Eigen::Vector3cd cross(const Eigen::Vector3cd& a, const Eigen::Vector3cd& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}

TEST_F(HemisphereDrift, RotationAndHydrostaticTermsEqualPinksterInertiaFormForAFreeBody) {
  // Two derivations of the same second-order load. Ours turns the first-order HYDRODYNAMIC load
  // X + (w^2 A - i w B) xi with the body and integrates the hydrostatic pressure on the moved
  // surface (panel/mean_drift.hpp); Pinkster's turns the inertia load -w^2 M xi and adds what
  // the equation of motion leaves over: with d = x_b - x_g, m = rho V, means (1/2) Re{a b*},
  //   F: (1/2) Re{alpha x F_M*} - rho g int_W X3^(2) dA e_z
  //   M: (1/2) Re{xi x F_M* + alpha x M_M*} + rho g V [(H d) x e_z - alpha x ((alpha x d) x e_z)]
  //      - rho g int_W X3^(2) (x x e_z) dA.
  // Oblique waves (30 deg) move all five modes of the hemisphere. The waterplane and volume
  // integrals here come from meshes/hydrostatics.hpp, ours from the panels' Gauss points: the
  // tolerance is their difference on the warped quads, on the scale of the rotation term.
  constexpr double kRouteTolerance = 2e-3;
  const double omega = 2.5, beta = 30.0;
  const FrequencyResult r = solve_frequency(*surface_, omega, {beta}, options_);
  const Eigen::MatrixXcd xi = motions(r, {beta});
  const MeanDrift d = compute_mean_drift(*surface_, r, {beta}, xi, mass_, options_);
  const Eigen::Matrix<std::complex<double>, 6, 1> x6 = xi.col(0);
  const Eigen::Matrix<std::complex<double>, 6, 1> inertia = -omega * omega * mass_.cast<std::complex<double>>() * x6;
  const Eigen::Vector3cd t = x6.head<3>(), a = x6.tail<3>();
  const Eigen::Vector3cd F = inertia.head<3>().conjugate(), M = inertia.tail<3>().conjugate();
  const auto mean = [&](int i, int j) { return 0.5 * (a[i] * std::conj(a[j])).real(); };
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // Pinkster's second-order rotation, averaged
  H << -0.5 * (mean(1, 1) + mean(2, 2)), 0.0, 0.0,
       mean(0, 1), -0.5 * (mean(0, 0) + mean(2, 2)), 0.0,
       mean(0, 2), mean(1, 2), -0.5 * (mean(0, 0) + mean(1, 1));
  const meshes::WaterplaneMoments& w = hydrostatics_->waterplane;
  const double rg = options_.rho * options_.g, V = hydrostatics_->volume;
  const Eigen::Vector3d dv = hydrostatics_->center_of_buoyancy;  // x_g = 0
  const Eigen::Vector3cd ez(0.0, 0.0, 1.0), dc = dv.cast<std::complex<double>>();
  Eigen::Matrix<double, 6, 1> expected;
  expected.head<3>() = 0.5 * cross(a, F).real() -
                       rg * (H(2, 0) * w.first_x + H(2, 1) * w.first_y) * Eigen::Vector3d::UnitZ();
  expected.tail<3>() = 0.5 * (cross(t, F) + cross(a, M)).real() +
                       rg * V * (H * dv).cross(Eigen::Vector3d::UnitZ()) -
                       rg * V * 0.5 * cross(a, cross(cross(a.conjugate(), dc), ez)).real() -
                       rg * Eigen::Vector3d(H(2, 0) * w.second_xy + H(2, 1) * w.second_yy,
                                            -H(2, 0) * w.second_xx - H(2, 1) * w.second_xy, 0.0);
  const Eigen::Matrix<double, 6, 1> ours = d.terms.rotation.col(0) + d.terms.hydrostatic.col(0);
  const double force_scale = d.terms.rotation.col(0).head<3>().cwiseAbs().maxCoeff();
  const double moment_scale = d.terms.rotation.col(0).tail<3>().cwiseAbs().maxCoeff();
  ASSERT_GT(a.norm(), 0.0);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(ours[i], expected[i], kRouteTolerance * (i < 3 ? force_scale : moment_scale)) << "mode " << i + 1;
  }
  // The terms add up to the near field.
  const Eigen::MatrixXd sum = d.terms.velocity_squared + d.terms.waterline + d.terms.moved_pressure +
                              d.terms.rotation + d.terms.hydrostatic;
  EXPECT_LT((sum - d.near_field).cwiseAbs().maxCoeff(), 1e-12 * d.near_field.cwiseAbs().maxCoeff());
}

TEST(MeanDriftOptions, RejectsTooFewAnglesNamingTheField) {
  MeanDriftOptions options;
  options.far_field_angles = 4;
  try {
    options.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("far_field_angles"), std::string::npos) << e.what();
  }
}

TEST(FpsoDrift, SurgeInHeadSeasAndSwayInBeamSeasMatchWamitHigherOrder) {
  // tests/data/wamit/07_fpso_ship_higherorder_deep: WAMIT's own low-order export of the hull
  // (fpso_low.gdf, 1775 panels on the half y >= 0, ISY = 1) against WAMIT's HIGHER-order .9;
  // free floating as its .frc (mass rho V, VCG -1 m, radii of gyration 16.3, 54, 54 m), g = 9.81,
  // IRR = 0. At T = 6.53 s (omega 0.962, the reflection plateau of both curves) we find, head
  // seas surge: far field -8%, near field +3.5%; beam seas sway: far -4.6%, near +0.1%. The
  // drift peak (T = 10.44 s) is tests/panel/mean_drift_fpso_test.cpp. Issue 4: "within 10%".
  constexpr double kHigherOrderTolerance = 0.10;
  constexpr double kRho = 1025.0, kGravity = 9.81;
  const std::string dir = std::string(HYDROBEM_TEST_DATA) + "/wamit/07_fpso_ship_higherorder_deep/";
  const meshes::Mesh mesh = meshes::read_gdf(dir + "fpso_low.gdf");
  SolverOptions options;
  options.rho = kRho;
  options.g = kGravity;
  options.remove_irregular_frequencies = false;  // as WAMIT's IRR = 0
  const BoundarySurface surface = build_boundary_surface(mesh, options);
  const Eigen::Vector3d cog(0.0, 0.0, -1.0);
  meshes::HydrostaticsOptions hs;
  hs.rho = kRho;
  hs.g = kGravity;
  hs.mass.cog = cog;
  const meshes::Hydrostatics statics = meshes::compute_hydrostatics(mesh, hs);
  const Matrix6d mass = rao::rigid_body_mass_matrix(statics.mass, cog,
                                                    Eigen::Vector3d(16.3, 54.0, 54.0).asDiagonal());
  const double period = 6.53;
  const double omega = 2.0 * kPi / period;
  const std::vector<double> headings{180.0, 90.0};
  const FrequencyResult r = solve_frequency(surface, omega, headings, options);
  rao::HydroDatabase db;
  db.rho = kRho;
  db.g = kGravity;
  db.omega = {omega};
  db.heading_deg = headings;
  db.added_mass = {Eigen::MatrixXd(r.added_mass)};
  db.damping = {Eigen::MatrixXd(r.damping)};
  db.excitation = {r.excitation};
  db.restoring = Eigen::MatrixXd(statics.restoring);
  db.mass = Eigen::MatrixXd(mass);
  const MeanDrift d = compute_mean_drift(surface, r, headings, rao::solve_rao(db, 0, rao::MotionModel{}),
                                         mass, options);
  // fpso.9 at PER = 6.53: F / (rho g A^2 L), L = 1.
  const double scale = kRho * kGravity;
  const double surge_head = -1.125358e+01 * scale, sway_beam = 8.967688e+01 * scale;
  EXPECT_NEAR(d.far_field(0, 0), surge_head, kHigherOrderTolerance * std::abs(surge_head));
  EXPECT_NEAR(d.near_field(0, 0), surge_head, kHigherOrderTolerance * std::abs(surge_head));
  EXPECT_NEAR(d.far_field(1, 1), sway_beam, kHigherOrderTolerance * sway_beam);
  EXPECT_NEAR(d.near_field(1, 1), sway_beam, kHigherOrderTolerance * sway_beam);
}

}  // namespace
}  // namespace hydrobem::panel
