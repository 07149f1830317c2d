// Which radiation model the stepper uses, and why: the direct-convolution fallback where the
// state-space fit's RAO misses the table's by more than 1 % / 2 deg (radiation_model_choice.hpp).
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "timedomain/simulation_file.hpp"
#include "timedomain/simulation_run.hpp"

namespace hydrobem::timedomain {
namespace {

const std::filesystem::path kFiles = std::filesystem::path(HYDROBEM_TEST_DATA) / "timedomain";

double largest_motion(const SimulationResult& result) {
  double largest = 0.0;
  for (const auto& x : result.position) largest = std::max(largest, x.cwiseAbs().maxCoeff());
  return largest;
}

TEST(RadiationModelChoice, SemiSubmersibleFallsBackToTheConvolutionAndSaysWhy) {
  const SimulationFile sim = read_simulation_file(kFiles / "semi_fallback.toml");
  ASSERT_EQ(sim.radiation_model, RadiationModelKind::Automatic);
  const SimulationRun run = run_simulation(sim);
  EXPECT_EQ(run.radiation.used, RadiationModelKind::Convolution);
  EXPECT_FALSE(run.radiation.state_space.accurate()) << run.radiation.state_space.describe();
  ASSERT_TRUE(run.radiation.convolution_evaluated);
  // The convolution is the closer of the two (within 1 % / 2 deg or not: the table's own
  // Kramers-Kronig error bounds any causal model).
  EXPECT_LT(std::max(run.radiation.convolution.amplitude / kRaoAmplitudeTolerance, run.radiation.convolution.phase_deg / kRaoPhaseToleranceDeg),
            std::max(run.radiation.state_space.amplitude / kRaoAmplitudeTolerance, run.radiation.state_space.phase_deg / kRaoPhaseToleranceDeg));
  EXPECT_NE(run.radiation.reason.find("direct convolution"), std::string::npos) << run.radiation.reason;
  EXPECT_NE(run.radiation.reason.find("beyond 1 % / 2 deg"), std::string::npos) << run.radiation.reason;
  EXPECT_TRUE(run.body.radiation.empty());
  EXPECT_FALSE(run.body.convolution.empty());
  EXPECT_EQ(run.body.convolution.lags, static_cast<Eigen::Index>(run.memory.memory_duration / sim.stepper.time_step + 1e-9));
  // 1 m waves at 0.4 rad/s: heave and pitch of the order of the wave, nothing runs away.
  EXPECT_GT(largest_motion(run.result), 0.1);
  EXPECT_LT(largest_motion(run.result), 5.0);
}

TEST(RadiationModelChoice, TheModelAskedForIsUsedWhateverItsAccuracy) {
  SimulationFile sim = read_simulation_file(kFiles / "semi_fallback.toml");
  sim.stepper.duration = 20.0;
  sim.radiation_model = RadiationModelKind::StateSpace;
  const SimulationRun fitted = run_simulation(sim);
  EXPECT_EQ(fitted.radiation.used, RadiationModelKind::StateSpace);
  EXPECT_FALSE(fitted.radiation.convolution_evaluated);
  EXPECT_FALSE(fitted.body.radiation.empty());
  EXPECT_TRUE(fitted.body.convolution.empty());
  EXPECT_TRUE(std::any_of(fitted.warnings.begin(), fitted.warnings.end(),
                          [](const std::string& w) { return w.find("differs from the table's RAO beyond 1 % / 2 deg") != std::string::npos; }));
  sim.radiation_model = RadiationModelKind::Convolution;
  const SimulationRun convolved = run_simulation(sim);
  EXPECT_EQ(convolved.radiation.used, RadiationModelKind::Convolution);
  EXPECT_TRUE(convolved.fit.empty());  // not fitted
  EXPECT_NE(convolved.radiation.reason.find("as asked"), std::string::npos) << convolved.radiation.reason;
}

TEST(RadiationModelChoice, AConvolutionBuiltForAnotherStepIsRefused) {
  SimulationFile sim = read_simulation_file(kFiles / "semi_fallback.toml");
  sim.stepper.duration = 20.0;
  sim.radiation_model = RadiationModelKind::Convolution;
  SimulationRun run = run_simulation(sim);
  StepperOptions options = sim.stepper;
  options.time_step = 0.05;
  try {
    simulate(run.body, sim.external, nullptr, options);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "simulation.time_step");
    EXPECT_NE(error.message().find("built for time_step 0.1"), std::string::npos) << error.what();
  }
}

TEST(RadiationModelChoice, AConvolutionStepThatAliasesTheTableIsRefusedNamingTheFile) {
  SimulationFile sim = read_simulation_file(kFiles / "semi_fallback.toml");
  sim.radiation_model = RadiationModelKind::Convolution;
  sim.stepper.time_step = 0.7;  // the table ends at 5 rad/s: pi / 5 = 0.628 s
  try {
    run_simulation(sim);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), sim.path.string());
    EXPECT_EQ(error.field(), "simulation.time_step");
    EXPECT_NE(error.message().find("pi / w_N = 0.628"), std::string::npos) << error.what();
  }
}

TEST(RadiationModelChoice, AnUnknownModelIsRefusedNamingTheKey) {
  try {
    radiation_model_kind_from_string("prony");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "radiation.model");
    EXPECT_NE(error.message().find("automatic, state_space, convolution"), std::string::npos);
  }
}

}  // namespace
}  // namespace hydrobem::timedomain
