// The causes of a diagnosis: names, parameters, validation, and what each does to the ship model
// and to the sensors.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "diagnosis/cause.hpp"
#include "tests/diagnosis/fpso_ship.hpp"

namespace hydrobem::diagnosis {
namespace {

TEST(Cause, NamesRoundTripAndUnknownNamesAreRefusedWithTheKnownOnes) {
  for (Cause c : all_causes()) EXPECT_EQ(cause_from_string(to_string(c)), c);
  EXPECT_EQ(cause_from_string("none"), Cause::None);
  EXPECT_EQ(all_causes().size(), 11u);
  try {
    cause_from_string("rolling");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("viscous_roll_damping"), std::string::npos) << error.what();
  }
}

TEST(Cause, EffectFillsLeftOutParametersWithTheirNeutralValues) {
  const Effect e{Cause::InertiaError, {{"roll_inertia_factor", 1.2}}};
  EXPECT_DOUBLE_EQ(e.parameter("pitch_inertia_factor"), 1.0);
  EXPECT_EQ(e.values(), Eigen::Vector2d(1.2, 1.0));
  EXPECT_THROW(e.parameter("gm_change_m"), InputError);
  const Effect back = Effect::from_values(Cause::InertiaError, e.values());
  EXPECT_DOUBLE_EQ(back.parameter("roll_inertia_factor"), 1.2);
}

TEST(Cause, ValidateRefusesUnphysicalValuesNamingTheParameter) {
  auto message = [](const Effect& e) {
    try {
      e.validate();
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(message({Cause::ViscousRollDamping, {{"b44_linear", -1.0}}}).find("b44_linear"), std::string::npos);
  EXPECT_NE(message({Cause::WaveGaugeGain, {{"gauge_gain", 0.0}}}).find("gauge_gain"), std::string::npos);
  EXPECT_NE(message({Cause::HeadingOffset, {{"heading", 3.0}}}).find("heading"), std::string::npos);
  EXPECT_NE(message({Cause::GmError, {{"gm_change_m", std::nan("")}}}).find("finite"), std::string::npos);
  EXPECT_EQ(message({Cause::GmError, {{"gm_change_m", -0.3}}}), "");
}

TEST(Cause, ModelCausesChangeDampingInertiaRestoringAndSprings) {
  const ShipModel ship = testing::fpso_ship();
  const double m = ship.mass.mass, g = ship.hydrodynamics->table.g;
  const ShipModel changed = apply_to_model(ship, {Effect{Cause::ViscousRollDamping, {{"b44_linear", 1e8}, {"b44_quadratic", 2e9}}},
                                                  Effect{Cause::InertiaError, {{"roll_inertia_factor", 1.44}}},
                                                  Effect{Cause::GmError, {{"gm_change_m", 0.5}}},
                                                  Effect{Cause::HorizontalRestoring, {{"c22_n_per_m", 3e5}}}});
  EXPECT_DOUBLE_EQ(changed.damping.linear[3], ship.damping.linear[3] + 1e8);
  EXPECT_DOUBLE_EQ(changed.damping.quadratic[3], ship.damping.quadratic[3] + 2e9);
  EXPECT_NEAR(changed.mass.gyration_radii[0], 1.2 * ship.mass.gyration_radii[0], 1e-12);
  EXPECT_DOUBLE_EQ(changed.mass.gyration_radii[1], ship.mass.gyration_radii[1]);
  EXPECT_NEAR(changed.restoring()(3, 3) + changed.springs(3, 3) - ship.restoring()(3, 3), m * g * 0.5, 1e-6 * m * g);
  EXPECT_NEAR(changed.springs(4, 4), m * g * 0.5, 1e-6 * m * g);
  EXPECT_DOUBLE_EQ(changed.springs(1, 1), 3e5);
  // Causes acting elsewhere leave the model alone.
  const ShipModel same = apply_to_model(ship, {Effect{Cause::HeadingOffset, {{"heading_offset_deg", 10.0}}}});
  EXPECT_EQ(same.springs, ship.springs);
  EXPECT_EQ(same.damping.linear, ship.damping.linear);
}

TEST(Cause, MisalignedSensorTurnsTheHorizontalPairsOnly) {
  Eigen::MatrixXd motions(1, 6);
  motions << 1.0, 0.0, 0.3, 0.02, 0.0, 0.1;
  apply_to_sensors(motions, {Effect{Cause::SensorMisalignment, {{"misalignment_deg", 90.0}}}});
  // Axes turned 90 deg CCW: the ship's +x reads as the sensor's -y, roll leaks fully into pitch.
  EXPECT_NEAR(motions(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(motions(0, 1), -1.0, 1e-15);
  EXPECT_NEAR(motions(0, 3), 0.0, 1e-15);
  EXPECT_NEAR(motions(0, 4), -0.02, 1e-15);
  EXPECT_DOUBLE_EQ(motions(0, 2), 0.3);
  EXPECT_DOUBLE_EQ(motions(0, 5), 0.1);
}

}  // namespace
}  // namespace hydrobem::diagnosis
