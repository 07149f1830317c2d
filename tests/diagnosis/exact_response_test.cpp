// The exact synthesizer's true ship (diagnosis/exact_response.hpp) against reference data: its
// RAO at the table's own frequencies and headings equals WAMIT's .4 of the FPSO of
// tests/data/wamit/07, computed by WAMIT with the .frc's mass properties, and the RAO of
// rao/equations_of_motion.hpp; its mass matrix; its interpolation at the ends of the table.
#include <cmath>
#include <complex>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "diagnosis/exact_response.hpp"
#include "rao/equations_of_motion.hpp"
#include "rao/frc_motion_model.hpp"
#include "rao/wamit_inputs.hpp"
#include "rao/wamit_reader.hpp"

namespace hydrobem::diagnosis {
namespace {

const std::filesystem::path kFpso = std::filesystem::path(HYDROBEM_TEST_DATA) / "wamit" / "07_fpso_ship_higherorder_deep" / "fpso";

// WAMIT's run: g = 9.81; IALTFRC = 1, so the mass is rho V with V = VOLZ = 97960.8 m^3 and the COG
// above the centre of buoyancy x_B = 0.788631 m at the .frc's VCG = -1 m (both from WAMIT's
// fpso.out, as tests/rao/fpso_rao_test.cpp states them); the .frc's radii of gyration
// (16.3, 54, 54) m are about the ORIGIN (WAMIT's XPRDCT), so about the COG r^2 - (distance of the
// axis)^2: roll (y_g^2 + z_g^2), pitch (x_g^2 + z_g^2), yaw (x_g^2 + y_g^2).
constexpr double kRho = 1025.0, kVolume = 97960.8, kXb = 0.788631, kVcg = -1.0;
const Eigen::Vector3d kCenterOfBuoyancy(kXb, 0.0, -5.922808);
// Against WAMIT's .4, per mode relative to its peak, up to 1 rad/s (T > 6.3 s, the waves the
// FPSO answers): measured at most 1.4e-3 (pitch at 0.96 rad/s; the tables and the .4 are printed
// to 7 digits, the mass from VOLZ). Above it, near WAMIT's irregular frequencies of this IRR = 0
// run (1.06 rad/s: heave 1.6 % of its peak), the .4 departs from its own tables' equation of
// motion, by the same amount for rao/equations_of_motion.hpp's RAOs.
constexpr double kWamitTolerance = 2e-3, kWamitBand = 1.0;
// Against rao/equations_of_motion.hpp (another implementation of the same equation) on the same
// mass matrix, at every frequency and heading: to rounding.
constexpr double kRaoTolerance = 1e-9;

experiments::MassProperties frc_mass() {
  experiments::MassProperties m;
  m.mass = kRho * kVolume;
  m.center_of_gravity = Eigen::Vector3d(kXb, 0.0, kVcg);
  m.gyration_radii = Eigen::Vector3d(std::sqrt(16.3 * 16.3 - kVcg * kVcg), std::sqrt(54.0 * 54.0 - kXb * kXb - kVcg * kVcg),
                                     std::sqrt(54.0 * 54.0 - kXb * kXb));
  return m;
}

TEST(ExactResponse, RaoAtTheTablesFrequenciesEqualsWamitsOwnRaoOfTheFpso) {
  const rao::HydroDatabase wamit = rao::read_wamit_tables(kFpso, rao::WamitScaling{kRho, 9.81, 1.0});
  ASSERT_EQ(wamit.rao.size(), wamit.omega.size());
  const TableInterpolation table(wamit, kFpso.string());
  // WAMIT's mass matrix: its inertia about the origin is m r_ij |r_ij| with no product of inertia,
  // where the parallel-axis theorem puts I_46 = -m x_g z_g (the next test).
  const rao::MotionModel frc =
      rao::motion_model_from_frc(rao::read_force_control(kFpso.string() + ".frc", rao::FrcLayout::GyrationRadii), kRho, kVolume, kCenterOfBuoyancy);
  RigidBody body;
  body.mass = frc.mass;
  body.restoring = wamit.restoring->topLeftCorner(6, 6);
  rao::HydroDatabase reference = wamit;
  ASSERT_TRUE(rao::compute_raos(reference, frc).all_converged());
  for (int j = 0; j < 6; ++j) {
    double peak = 0.0, worst = 0.0, worst_rao = 0.0;
    for (const auto& xi : wamit.rao) peak = std::max(peak, xi.row(j).cwiseAbs().maxCoeff());
    for (std::size_t k = 0; k < wamit.omega.size(); ++k)
      for (std::size_t h = 0; h < wamit.heading_deg.size(); ++h) {
        const auto column = static_cast<Eigen::Index>(h);
        const Vector6cd ours = exact_rao(table, body, wamit.omega[k], wamit.heading_deg[h]);
        if (wamit.omega[k] <= kWamitBand) worst = std::max(worst, std::abs(ours[j] - wamit.rao[k](j, column)) / peak);
        worst_rao = std::max(worst_rao, std::abs(ours[j] - reference.rao[k](j, column)) / peak);
      }
    EXPECT_LT(worst, kWamitTolerance) << "mode " << j + 1 << " against WAMIT's .4 (peak " << peak << ")";
    EXPECT_LT(worst_rao, kRaoTolerance) << "mode " << j + 1 << " against rao/equations_of_motion.hpp";
  }
}

// The mass matrix: WAMIT's entries (rao/rigid_body_mass.hpp states them) M15 = m z_g,
// M24 = -m z_g, M26 = m x_g, M35 = -m x_g, the inertia about the origin m (r_G^2 + distance^2),
// and the parallel-axis product I_46 = -m x_g z_g that WAMIT's radii about the origin leave out.
TEST(ExactResponse, MassMatrixHasWamitsCouplingsAndTheParallelAxisInertia) {
  const experiments::MassProperties m = frc_mass();
  const Matrix6d mass = mass_matrix(m);
  const rao::MotionModel frc =
      rao::motion_model_from_frc(rao::read_force_control(kFpso.string() + ".frc", rao::FrcLayout::GyrationRadii), kRho, kVolume, kCenterOfBuoyancy);
  EXPECT_DOUBLE_EQ(mass(0, 4), m.mass * kVcg);
  EXPECT_DOUBLE_EQ(mass(1, 3), -m.mass * kVcg);
  EXPECT_DOUBLE_EQ(mass(1, 5), m.mass * kXb);
  EXPECT_DOUBLE_EQ(mass(2, 4), -m.mass * kXb);
  EXPECT_DOUBLE_EQ(mass(3, 5), -m.mass * kXb * kVcg);
  Matrix6d without_product = mass;
  without_product(3, 5) = without_product(5, 3) = 0.0;
  EXPECT_NEAR((without_product - frc.mass).cwiseAbs().maxCoeff(), 0.0, 1e-9 * mass(4, 4));
  EXPECT_NEAR((mass - mass.transpose()).norm(), 0.0, 1e-9 * mass.norm());
}

// Between the table's frequencies linear; below the first, B falls linearly to 0 at w = 0 and A
// to the table's A(0); above the last, and at a heading outside the table, refused.
TEST(ExactResponse, InterpolatesLinearlyAndRefusesToExtrapolate) {
  rao::HydroDatabase wamit = rao::read_wamit_tables(kFpso, rao::WamitScaling{kRho, 9.81, 1.0});
  ASSERT_TRUE(wamit.added_mass_zero.has_value());
  const TableInterpolation table(wamit, kFpso.string());
  const double w0 = wamit.omega[10], w1 = wamit.omega[11];
  EXPECT_NEAR((table.damping(0.25 * w0 + 0.75 * w1) - (0.25 * wamit.damping[10] + 0.75 * wamit.damping[11])).norm(), 0.0, 1e-9 * wamit.damping[11].norm());
  const Vector6cd x = table.excitation(w0, 135.0), x0 = wamit.excitation[10].col(13), x1 = wamit.excitation[10].col(14);
  ASSERT_DOUBLE_EQ(wamit.heading_deg[13], 130.0);
  EXPECT_NEAR((x - 0.5 * (x0 + x1)).norm(), 0.0, 1e-9 * x0.norm());
  const double first = wamit.omega.front();
  EXPECT_NEAR((table.damping(0.5 * first) - 0.5 * wamit.damping.front()).norm(), 0.0, 1e-9 * wamit.damping.front().norm());
  EXPECT_NEAR((table.added_mass(0.0) - *wamit.added_mass_zero).norm(), 0.0, 1e-9 * wamit.added_mass_zero->norm());
  EXPECT_THROW(table.damping(1.01 * wamit.omega.back()), InputError);
  EXPECT_THROW(table.excitation(0.5 * first, 90.0), InputError);
  EXPECT_THROW(table.excitation(w0, 200.0), InputError);  // the FPSO's table holds 0..180 deg
  EXPECT_NO_THROW(table.excitation(w0, -360.0 + 90.0));   // a whole turn away from 90
}

}  // namespace
}  // namespace hydrobem::diagnosis
