// rao/axisymmetric_headings.hpp on the shared WAMIT tables: the axisymmetric ones are accepted and
// turned, a ship is refused naming the entry that is not axisymmetric. (Against our own solver at
// other headings: tests/panel/axisymmetric_headings_test.cpp.)
#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "rao/axisymmetric_headings.hpp"
#include "rao/wamit_reader.hpp"

namespace hydrobem::rao {
namespace {

const std::filesystem::path kData = HYDROBEM_TEST_DATA;

TEST(AxisymmetricHeadings, TurnsTheSharedCylinderTableAndLeavesHeadingZeroAsItWas) {
  const HydroDatabase table = read_wamit_tables(kData / "wamit/03_cylinder_R0.35_T0.63_h3/cyl", {1000.0, 9.81, 1.0});
  ASSERT_EQ(table.heading_deg, std::vector<double>{0.0});
  const HydroDatabase turned = with_axisymmetric_headings(table, {0.0, 90.0, 180.0}, "cyl");
  ASSERT_EQ(turned.excitation.size(), table.excitation.size());
  EXPECT_TRUE(turned.rao.empty());
  for (std::size_t k = 0; k < table.excitation.size(); k += 50) {
    const Eigen::VectorXcd x = table.excitation[k].col(0);
    const Eigen::MatrixXcd& y = turned.excitation[k];
    const double scale = x.cwiseAbs().maxCoeff();
    EXPECT_LT((y.col(0) - x).cwiseAbs().maxCoeff(), 1e-12 * scale);
    // From +y (90 deg): surge's force is now sway's, pitch's moment is minus roll's.
    EXPECT_LT(std::abs(y(1, 1) - x[0]), 1e-12 * scale);
    EXPECT_LT(std::abs(y(0, 1)), 1e-12 * scale + std::abs(x[1]));
    EXPECT_LT(std::abs(y(3, 1) + x[4]), 1e-12 * scale);
    EXPECT_LT(std::abs(y(2, 1) - x[2]), 1e-12 * scale);
    // From -x (180 deg): the horizontal force and the moment change sign, heave does not.
    EXPECT_LT(std::abs(y(0, 2) + x[0]), 1e-12 * scale);
    EXPECT_LT(std::abs(y(4, 2) + x[4]), 1e-12 * scale);
    EXPECT_LT(std::abs(y(2, 2) - x[2]), 1e-12 * scale);
  }
}

TEST(AxisymmetricHeadings, AcceptsTheQuarterHemisphereDespiteItsNoisyRollAndPitch) {
  const HydroDatabase table = read_wamit_tables(kData / "wamit/01_hemisphere_R1_deep_quarter/sphere", {1025.0, 9.81, 1.0});
  EXPECT_NO_THROW(with_axisymmetric_headings(table, {0.0, 45.0}, "sphere"));
}

TEST(AxisymmetricHeadings, RefusesAShipNamingTheEntry) {
  const HydroDatabase table = read_wamit_tables(kData / "wamit/07_fpso_ship_higherorder_deep/fpso", {1025.0, 9.81, 1.0});
  try {
    with_axisymmetric_headings(table, {0.0, 45.0}, "fpso");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "fpso");
    EXPECT_EQ(error.field(), "A");
    EXPECT_NE(error.message().find("A_11 - A_22"), std::string::npos) << error.what();
    EXPECT_NE(error.message().find("not axisymmetric"), std::string::npos) << error.what();
  }
}

TEST(AxisymmetricHeadings, RefusesAHeadingThatIsNotFinite) {
  const HydroDatabase table = read_wamit_tables(kData / "wamit/03_cylinder_R0.35_T0.63_h3/cyl", {1000.0, 9.81, 1.0});
  EXPECT_THROW(with_axisymmetric_headings(table, {0.0, std::nan("")}, "cyl"), InputError);
}

}  // namespace
}  // namespace hydrobem::rao
