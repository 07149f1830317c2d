// `hydrobem solve` with [field_points] velocities = true: the field-point CSV gets the fluid
// velocity of the source formulation (panel/source_formulation.hpp), and it is the gradient of
// the potential behind the same file's pressure (potential formulation, p = -i w rho phi).
#include <array>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run/run_file.hpp"
#include "run/run_pipeline.hpp"
#include "tests/apps/cli_runner.hpp"

namespace hydrobem::test {
namespace {

std::vector<double> fields_of(const std::string& line) {
  std::vector<double> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field.empty() ? NAN : std::stod(field));
  return out;
}

TEST(FieldVelocityRun, VelocityColumnsAreTheGradientOfThePressurePotential) {
  // Seven points: a centre 2.5 m from the free hemisphere (400 panels, omega 2 rad/s, 30-degree
  // waves) and its +-1 mm neighbours. The central differences of phi = p / (-i w rho) from the
  // pressure columns against the velocity columns: two formulations of the same flow, differing
  // by the source formulation's first-order error (up to 0.54% at 400 panels: tests/panel/
  // source_formulation_test.cpp); we find 0.044% of the speed here.
  constexpr double kFormulationTolerance = 0.01;
  constexpr double kStep = 1e-3;
  constexpr double kOmega = 2.0, kRho = 1025.0;
  const std::array<double, 3> centre{2.0, 1.5, -0.4};
  std::ostringstream points;
  points << "[[" << centre[0] << ", " << centre[1] << ", " << centre[2] << "]";
  for (int d = 0; d < 3; ++d) {
    for (double sign : {1.0, -1.0}) {
      std::array<double, 3> x = centre;
      x[static_cast<std::size_t>(d)] += sign * kStep;
      points << ", [" << x[0] << ", " << x[1] << ", " << x[2] << "]";
    }
  }
  points << "]";
  const auto folder = scratch_folder();
  const auto path = folder / "velocity.toml";
  std::ofstream(path) << "[mesh]\ngenerator = \"hemisphere\"\npanels = 400\n"
                         "[environment]\nrho = 1025.0\n"
                         "[frequencies]\nunit = \"rad/s\"\nvalues = [2.0]\n"
                         "[headings]\nvalues = [30.0]\n"
                         "[mass]\ngyration_radii = [0.4, 0.4, 0.4]\n"
                         "[solver]\nlimits = false\n"
                         "[field_points]\nvelocities = true\npoints = "
                      << points.str() << "\n[output]\nformats = [\"csv\"]\n";
  const run::RunSpec spec = run::read_run_file(path);
  ASSERT_TRUE(spec.field_point_velocities);
  const run::RunResult result = run::run_case(spec);
  run::write_outputs(spec, result);
  std::ifstream csv((spec.output_folder / spec.output_prefix).string() + "_field_points.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",eta_total_re,eta_total_im,u_re,u_im,v_re,v_im,w_re,w_im"), std::string::npos) << header;
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(fields_of(line));
  ASSERT_EQ(rows.size(), 7u);
  const std::complex<double> factor(0.0, -kOmega * kRho);  // p = -i w rho phi
  const auto phi = [&](std::size_t row) { return std::complex<double>(rows[row][7], rows[row][8]) / factor; };
  std::array<std::complex<double>, 3> difference, velocity;
  for (std::size_t d = 0; d < 3; ++d) {
    difference[d] = (phi(1 + 2 * d) - phi(2 + 2 * d)) / (2.0 * kStep);
    velocity[d] = {rows[0][11 + 2 * d], rows[0][12 + 2 * d]};
  }
  double speed = 0.0;
  for (const auto& v : difference) speed += std::norm(v);
  speed = std::sqrt(speed);
  for (std::size_t d = 0; d < 3; ++d) {
    EXPECT_LT(std::abs(velocity[d] - difference[d]), kFormulationTolerance * speed) << "direction " << d;
  }
}

}  // namespace
}  // namespace hydrobem::test
