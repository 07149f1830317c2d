// The iterative solver on the compressed operators (panel/hierarchical_matrix.hpp, chosen by
// make_class_operators above SolverOptions::compressed_above unknowns; set to 0 here so that
// small cases take it) gives the dense LU's added mass, damping, exciting forces and Haskind
// forces within 1e-5 relative (issue 17), on Hulme's hemisphere (half mesh with lid, deep water),
// on WAMIT's cylinder in finite depth with its mesh lid, and in both frequency limits; its report
// gives the compression; the choice of the compressed operators and its options.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/frequency_solver.hpp"
#include "tests/panel/iterative_agreement.hpp"

namespace hydrobem::panel {
namespace {

using test::kAgreement;
using test::relative_difference;
const std::string kData = std::string(HYDROBEM_TEST_DATA) + "/wamit/";

SolverOptions compressed_iterative(SolverOptions options) {
  options.method = SolveMethod::Iterative;
  options.compressed_above = 0;
  return options;
}

void compare(const meshes::Mesh& mesh, SolverOptions options, const std::vector<double>& omegas,
             const std::vector<double>& headings, const std::string& what) {
  options.method = SolveMethod::Direct;
  const BoundarySurface surface = build_boundary_surface(mesh, options);
  const SolverOptions iterative = compressed_iterative(options);
  for (double omega : omegas) {
    const std::string at = what + " at omega " + std::to_string(omega);
    const FrequencyResult direct = solve_frequency(surface, omega, headings, options);
    const FrequencyResult solved = solve_frequency(surface, omega, headings, iterative);
    ASSERT_EQ(solved.solver.method, SolveMethod::Iterative) << at;
    EXPECT_LT(solved.solver.compression_ratio, 1.0) << at;  // the compressed operators
    test::expect_same_coefficients(solved, direct, at);
  }
}

TEST(CompressedIterativeSolver, EqualsTheDenseLuOnHulmesHemisphereAndInTheLimits) {
  meshes::HemisphereOptions o;
  o.panels = 1800;
  o.half = true;
  const meshes::Mesh half = meshes::generate_hemisphere(o);
  SolverOptions options;
  options.rho = 1000.0;
  options.g = 9.81;
  compare(half, options, {std::sqrt(0.5 * 9.81), std::sqrt(2.0 * 9.81)}, {0.0, 30.0},
          "Hulme's hemisphere");
  const BoundarySurface surface = build_boundary_surface(half, options);
  for (auto limit : {GreenFunctionChoice::Kind::ZeroFrequency, GreenFunctionChoice::Kind::InfiniteFrequency}) {
    options.method = SolveMethod::Direct;
    const Eigen::MatrixXd direct = limit_added_mass(surface, limit, options);
    const Eigen::MatrixXd solved = limit_added_mass(surface, limit, compressed_iterative(options));
    EXPECT_LT((solved - direct).cwiseAbs().maxCoeff() / direct.cwiseAbs().maxCoeff(), kAgreement);
  }
}

TEST(CompressedIterativeSolver, TheChoiceAndItsOptions) {
  SolverOptions options;
  options.method = SolveMethod::Iterative;
  EXPECT_FALSE(uses_compressed_operators(options, kCompressedSystemSize));
  EXPECT_TRUE(uses_compressed_operators(options, kCompressedSystemSize + 1));
  options.method = SolveMethod::Direct;
  EXPECT_FALSE(uses_compressed_operators(options, 100 * kCompressedSystemSize));
  options.method = SolveMethod::Auto;  // iterative above kIterativeSystemSizeDeep, then compressed
  EXPECT_TRUE(uses_compressed_operators(options, kIterativeSystemSizeDeep + 1));
  EXPECT_FALSE(uses_compressed_operators(options, kIterativeSystemSizeDeep));
  options.depth = 0.82;
  EXPECT_TRUE(uses_compressed_operators(options, kIterativeSystemSizeFiniteDepth + 1));
  SolverOptions bad;
  bad.compression_tolerance = 0.0;
  EXPECT_THROW(bad.validate(), InputError);
  bad = SolverOptions{};
  bad.compressed_above = -1;
  EXPECT_THROW(bad.validate(), InputError);
}

TEST(CompressedIterativeSolver, EqualsTheDenseLuOnWamitsCylinderInFiniteDepth) {
  const meshes::Mesh full = meshes::read_gdf(kData + "03_cylinder_R0.35_T0.63_h3/cyl.gdf");
  const meshes::Mesh quarter = meshes::reduce_to_symmetric_half(full, meshes::Symmetry{true, true});
  SolverOptions options;
  options.rho = 1.0;
  options.g = 9.81;
  options.depth = 3.0;
  compare(quarter, options, {4.0, 8.0}, {0.0}, "cylinder, h = 3 m");
}

}  // namespace
}  // namespace hydrobem::panel
