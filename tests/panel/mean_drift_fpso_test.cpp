// Mean drift of WAMIT's FPSO (tests/data/wamit/07_fpso_ship_higherorder_deep: fpso_low.gdf, the
// low-order export of the hull, 1775 panels on the half y >= 0, ISY = 1; IRR = 0; deep water;
// g = 9.81, rho = 1 so that F / g is WAMIT's F / (rho g A^2 L) with L = 1) against WAMIT's
// HIGHER-order pressure integration fpso.9, at the head-seas drift peak T = 10.44 s (heave and
// pitch resonance), free floating as fpso.frc: mass rho V at (x_B, 0, VCG = -1 m), radii of
// gyration 16.3, 54, 54 m. One solve (headings 180, 140, 90) serves every test.
//
// The hull is box-like: flat bottom, vertical sides, sharp 90-degree bilge and transom edges.
// There the fluid velocity is singular (|grad phi| ~ r^(-1/3)), which pressure integration
// resolves only as h^(1/3) under refinement; the far field (momentum flux, surge, sway, yaw)
// does not see it. docs/validation.md has the refinement study: on the fixed hull the gap
// between near and far field shrinks by 2^(-1/3) per halving of the panel size, while the far
// field moves 0.1-3%. WAMIT's higher-order .9 is a pressure integration too and sits with our
// near field (sway 0.4%, yaw 2.5%), both far above our far field in long waves (beam-seas sway
// 89 against 56). So the near field is compared with .9 here, and the far field only through
// identities.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "meshes/gdf_io.hpp"
#include "meshes/hydrostatics.hpp"
#include "panel/frequency_solver.hpp"
#include "panel/mean_drift.hpp"
#include "rao/equations_of_motion.hpp"
#include "rao/rigid_body_mass.hpp"

namespace hydrobem::panel {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 10.44;  // s
const std::string kCase = std::string(HYDROBEM_TEST_DATA) + "/wamit/07_fpso_ship_higherorder_deep/";
const std::vector<double> kHeadings{180.0, 140.0, 90.0};

class FpsoDriftAtTheHeadSeasPeak : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const meshes::Mesh mesh = meshes::read_gdf(kCase + "fpso_low.gdf");
    options_.rho = 1.0;
    options_.g = kG;
    options_.remove_irregular_frequencies = false;  // as WAMIT's IRR = 0
    surface_ = new BoundarySurface(build_boundary_surface(mesh, options_));
    meshes::HydrostaticsOptions hs;
    hs.rho = 1.0;
    hs.g = kG;
    hs.integration = meshes::HydrostaticsIntegration::PanelCentroid;  // as WAMIT
    const double x_b = meshes::compute_hydrostatics(mesh, hs).center_of_buoyancy.x();
    hs.mass.cog = Eigen::Vector3d(x_b, 0.0, -1.0);
    const meshes::Hydrostatics statics = meshes::compute_hydrostatics(mesh, hs);
    mass_ = rao::rigid_body_mass_matrix(statics.mass, hs.mass.cog,
                                        Eigen::Vector3d(16.3, 54.0, 54.0).asDiagonal());
    const double omega = 2.0 * kPi / kPeriod;
    result_ = new FrequencyResult(solve_frequency(*surface_, omega, kHeadings, options_));
    rao::HydroDatabase db;
    db.rho = 1.0;
    db.g = kG;
    db.omega = {omega};
    db.heading_deg = kHeadings;
    db.added_mass = {Eigen::MatrixXd(result_->added_mass)};
    db.damping = {Eigen::MatrixXd(result_->damping)};
    db.excitation = {result_->excitation};
    db.restoring = Eigen::MatrixXd(statics.restoring);
    db.mass = Eigen::MatrixXd(mass_);
    motions_ = new Eigen::MatrixXcd(rao::solve_rao(db, 0, rao::MotionModel{}));
    drift_ = new MeanDrift(compute_mean_drift(*surface_, *result_, kHeadings, *motions_, mass_, options_));
  }
  static void TearDownTestSuite() {
    delete drift_;
    delete motions_;
    delete result_;
    delete surface_;
  }
  // fpso.9 at T = 10.44 s (mode I > 0 rows): F / (rho g A^2 L).
  static double wamit(int mode, double heading) {
    // mode: 1..6; columns 180, 140, 90 deg
    static const double table[6][3] = {{-2.556237e+01, -3.309270e+01, -4.557195e+00},
                                       {2.564637e-05, 1.953470e+01, 8.967937e+01},
                                       {1.783946e+00, 2.703970e+01, 7.058044e+00},
                                       {3.205627e-05, -6.393240e+01, -1.929267e+02},
                                       {-5.141137e+02, -7.975267e+02, -3.332145e+02},
                                       {-2.624497e-04, 1.810120e+03, 6.034231e+02}};
    const int column = heading == 180.0 ? 0 : (heading == 140.0 ? 1 : 2);
    return table[mode - 1][column];
  }
  static double ours(int mode, int heading_index) { return drift_->near_field(mode - 1, heading_index) / kG; }

  static inline BoundarySurface* surface_ = nullptr;
  static inline FrequencyResult* result_ = nullptr;
  static inline Eigen::MatrixXcd* motions_ = nullptr;
  static inline MeanDrift* drift_ = nullptr;
  static inline Matrix6d mass_ = Matrix6d::Zero();
  static inline SolverOptions options_;
};

TEST_F(FpsoDriftAtTheHeadSeasPeak, NearFieldSwayAndYawMatchWamitPressureIntegration) {
  // Measured: sway 0.4% (beam seas) and 1.3% (140 deg); yaw 2.5% and 5.6%.
  constexpr double kSwayTolerance = 0.02;
  constexpr double kObliqueTolerance = 0.08;
  EXPECT_NEAR(ours(2, 2), wamit(2, 90.0), kSwayTolerance * wamit(2, 90.0));
  EXPECT_NEAR(ours(2, 1), wamit(2, 140.0), kObliqueTolerance * wamit(2, 140.0));
  EXPECT_NEAR(ours(6, 2), wamit(6, 90.0), kObliqueTolerance * wamit(6, 90.0));
  EXPECT_NEAR(ours(6, 1), wamit(6, 140.0), kObliqueTolerance * wamit(6, 140.0));
}

TEST_F(FpsoDriftAtTheHeadSeasPeak, NearFieldSurgeAndHeaveInHeadSeasMatchWamitPressureIntegration) {
  // The drift peak, a cancellation of the waterline term (-55.5) against the velocity term (+5.9)
  // and the motion terms (moved pressure, rotation, hydrostatic: +20.3):
  // measured surge 14.7% (head seas) and 13.8% (140 deg) above WAMIT, head-seas heave 4.5% (a
  // set-down of 1.8 out of -59 velocity and +59 motion terms). Before the fix of the
  // first-order displacement X = xi + alpha x x (Eigen's cross() conjugated it) the surge was
  // -57.7 and the heave -70.5.
  constexpr double kSurgeTolerance = 0.2;
  constexpr double kHeaveTolerance = 0.1;
  EXPECT_NEAR(ours(1, 0), wamit(1, 180.0), kSurgeTolerance * std::abs(wamit(1, 180.0)));
  EXPECT_NEAR(ours(1, 1), wamit(1, 140.0), kSurgeTolerance * std::abs(wamit(1, 140.0)));
  EXPECT_NEAR(ours(3, 0), wamit(3, 180.0), kHeaveTolerance * std::abs(wamit(3, 180.0)));
  // Head seas on a hull symmetric about y = 0: no sway, roll or yaw.
  for (int mode : {2, 4, 6}) EXPECT_NEAR(ours(mode, 0), 0.0, 1e-6 * std::abs(ours(5, 0))) << "mode " << mode;
}

TEST_F(FpsoDriftAtTheHeadSeasPeak, WamitsTwoMomentRowsDifferByTheFirstOrderForceOnTheMovedOrigin) {
  // fpso.9 gives each drift moment twice, as mode I = 4..6 and I = -4..-6. Their difference is
  // (1/2) Re{xi x F1*}, F1 = -w^2 (M xi)_{1..3} the first-order force on the free body (its
  // inertia load): the moment about the fixed origin (I > 0, what compute_mean_drift returns)
  // against the moment about the body's own moving origin (I < 0), M_moved = M_fixed - xi x F1.
  // The other candidate, axes turning with the body ((1/2) Re{alpha x M1*}), is 1.9 in beam-seas
  // roll against WAMIT's -36.1. With our RAOs we find beam-seas roll -35.77 (WAMIT -36.09),
  // head-seas pitch -5.72 (-5.63), 140-degree roll, pitch, yaw 5.19, -4.74, -2.62 (5.38, -4.11,
  // -2.71), beam-seas pitch and yaw -0.68, 1.23 (-1.73, 1.26): within 0.04 of the largest.
  constexpr double kRouteTolerance = 0.04;
  // fpso.9 at T = 10.44 s, Re of modes 4..6 and -4..-6 (headings 180, 140, 90).
  const double fixed_origin[3][3] = {{3.172840e-05, -5.141137e+02, -2.624406e-04},
                                     {-6.393237e+01, -7.975267e+02, 1.810120e+03},
                                     {-1.929267e+02, -3.332145e+02, 6.034231e+02}};
  const double moving_origin[3][3] = {{3.039874e-05, -5.084865e+02, -2.644546e-04},
                                      {-6.931240e+01, -7.934136e+02, 1.812825e+03},
                                      {-1.568327e+02, -3.314848e+02, 6.021625e+02}};
  const double omega = result_->omega;
  const double scale = std::abs(fixed_origin[2][0] - moving_origin[2][0]);
  for (int h = 0; h < 3; ++h) {
    const Eigen::Matrix<std::complex<double>, 6, 1> xi = motions_->col(h);
    const Eigen::Vector3cd F = -omega * omega * (mass_.cast<std::complex<double>>() * xi).head<3>();
    const Eigen::Vector3cd t = xi.head<3>(), Fc = F.conjugate();
    const Eigen::Vector3cd arm(t.y() * Fc.z() - t.z() * Fc.y(), t.z() * Fc.x() - t.x() * Fc.z(),
                               t.x() * Fc.y() - t.y() * Fc.x());
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(0.5 * arm[i].real() / kG, fixed_origin[h][i] - moving_origin[h][i], kRouteTolerance * scale)
          << "heading " << kHeadings[static_cast<std::size_t>(h)] << " mode " << i + 4;
    }
  }
}

TEST_F(FpsoDriftAtTheHeadSeasPeak, FreeHullObeysTheOpticalTheoremAndTheFarFieldIsAnOutgoingFlux) {
  // A free body absorbs no energy: Re H(beta) = (w K / 4 pi g) int |H|^2 (docs/theory.md), so
  // the far-field force is -(rho K^2 / 8 pi) int |H|^2 (e_theta - e_beta) dtheta: in head seas
  // negative, in beam seas positive. The two sides come from different parts of the Kochin
  // function (the forward value against all directions); measured 0.01%, 0.84% and 0.16% at
  // 180, 140 and 90 deg (the 2 x 2 Gauss rule of the incident wave on the panels).
  constexpr double kEnergyTolerance = 0.01;
  const double omega = result_->omega, K = omega * omega / kG;
  for (std::size_t h = 0; h < kHeadings.size(); ++h) {
    const int angles = 360;
    const KochinSamples k = disturbance_kochin_function(*surface_, *result_, static_cast<int>(h), kHeadings[h],
                                                        motions_->col(static_cast<Eigen::Index>(h)), options_, angles);
    double integral = 0.0;
    for (const auto& H : k.H) integral += std::norm(H) * 2.0 * kPi / angles;
    const double flux = omega * K / (4.0 * kPi * kG) * integral;
    // theta = 1 degree steps: the forward value H(beta) is a sample.
    const std::complex<double> forward = k.H[static_cast<std::size_t>(std::lround(kHeadings[h]))];
    EXPECT_NEAR(forward.real(), flux, kEnergyTolerance * flux) << "beta " << kHeadings[h];
  }
  EXPECT_LT(drift_->far_field(0, 0), 0.0);
  EXPECT_GT(drift_->far_field(1, 2), 0.0);
}

}  // namespace
}  // namespace hydrobem::panel
