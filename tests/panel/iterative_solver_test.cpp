// The iterative solver (GMRES on the class operator, near-field UMFPACK preconditioner:
// panel/class_system_solver.hpp) gives the dense LU's added mass, damping and exciting forces
// within kAgreement, on the shared WAMIT cases (hemisphere with and without lid, cylinder in
// finite depth with its mesh lid, the FPSO) and on Hulme's hemisphere (half mesh with lid), with
// the symmetry planes; the limits A(0), A(inf) likewise; its report says what it did; and a
// frequency whose systems do not converge is a failed frequency of the sweep, with the reason.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "meshes/mesh_operations.hpp"
#include "meshes/tanker_hull.hpp"
#include "panel/frequency_sweep.hpp"
#include "tests/panel/iterative_agreement.hpp"

namespace hydrobem::panel {
namespace {

using test::kAgreement;
using test::relative_difference;
const std::string kData = std::string(HYDROBEM_TEST_DATA) + "/wamit/";

void expect_equal_results(const FrequencyResult& iterative, const FrequencyResult& direct,
                          const std::string& what) {
  EXPECT_EQ(iterative.solver.method, SolveMethod::Iterative) << what;
  EXPECT_EQ(direct.solver.method, SolveMethod::Direct) << what;
  test::expect_same_coefficients(iterative, direct, what);
}

// Solves `mesh` at each omega both ways and compares.
void compare_methods(const meshes::Mesh& mesh, SolverOptions options,
                     const std::vector<double>& omegas, const std::vector<double>& headings,
                     const std::string& what) {
  options.method = SolveMethod::Direct;
  const BoundarySurface surface = build_boundary_surface(mesh, options);
  SolverOptions iterative = options;
  iterative.method = SolveMethod::Iterative;
  for (double omega : omegas) {
    const FrequencyResult direct = solve_frequency(surface, omega, headings, options);
    const FrequencyResult solved = solve_frequency(surface, omega, headings, iterative);
    expect_equal_results(solved, direct, what + " at omega " + std::to_string(omega));
    const SymmetryGroup group(surface.symmetry);
    ASSERT_EQ(solved.solver.iterations.size(), static_cast<std::size_t>(group.size()));
    for (int it : solved.solver.iterations) {
      EXPECT_GT(it, 0);
      EXPECT_LT(it, iterative.iterative_max_iterations);
    }
    EXPECT_LE(solved.solver.max_residual, iterative.iterative_tolerance);
    EXPECT_GT(solved.solver.max_residual, 0.0);
  }
}

TEST(IterativeSolver, EqualsTheDenseLuOnWamitsHemisphereWithAndWithoutTheLid) {
  const meshes::Mesh quarter = meshes::read_gdf(kData + "01_hemisphere_R1_deep_quarter/sphere.GDF");
  ASSERT_TRUE(quarter.symmetry.x_plane && quarter.symmetry.y_plane);
  SolverOptions options;
  options.rho = 1.0;
  options.remove_irregular_frequencies = false;  // WAMIT's IRR = 0
  compare_methods(quarter, options, {1.0, 3.0}, {0.0, 45.0}, "hemisphere, no lid");
  options.remove_irregular_frequencies = true;
  compare_methods(quarter, options, {2.0, 5.0}, {0.0, 45.0}, "hemisphere, lid");
}

TEST(IterativeSolver, EqualsTheDenseLuOnWamitsCylinderInFiniteDepthWithItsMeshLid) {
  const meshes::Mesh full = meshes::read_gdf(kData + "03_cylinder_R0.35_T0.63_h3/cyl.gdf");
  ASSERT_GT(full.count(meshes::PanelKind::Lid), 0u);
  const meshes::Mesh quarter = meshes::reduce_to_symmetric_half(full, meshes::Symmetry{true, true});
  SolverOptions options;
  options.rho = 1.0;
  options.g = 9.81;
  options.depth = 3.0;
  compare_methods(quarter, options, {4.0, 8.0}, {0.0}, "cylinder, h = 3 m");
}

TEST(IterativeSolver, EqualsTheDenseLuOnWamitsFpso) {
  const meshes::Mesh half = meshes::read_gdf(kData + "07_fpso_ship_higherorder_deep/fpso_low.gdf");
  SolverOptions options;
  options.rho = 1025.0;
  options.g = 9.81;
  compare_methods(half, options, {0.6}, {180.0, 135.0}, "FPSO");
}

TEST(IterativeSolver, EqualsTheDenseLuOnHulmesHemisphereAndInTheLimits) {
  meshes::HemisphereOptions o;
  o.panels = 1800;  // as HulmeHemisphere
  o.half = true;
  const meshes::Mesh half = meshes::generate_hemisphere(o);
  SolverOptions options;
  options.rho = 1000.0;
  options.g = 9.81;
  // K a = 0.5 and 2 (a = 1 m).
  compare_methods(half, options, {std::sqrt(0.5 * 9.81), std::sqrt(2.0 * 9.81)}, {0.0},
                  "Hulme's hemisphere");
  const BoundarySurface surface = build_boundary_surface(half, options);
  SolverOptions iterative = options;
  iterative.method = SolveMethod::Iterative;
  options.method = SolveMethod::Direct;
  for (auto limit : {GreenFunctionChoice::Kind::ZeroFrequency, GreenFunctionChoice::Kind::InfiniteFrequency}) {
    const Eigen::MatrixXd direct = limit_added_mass(surface, limit, options);
    const Eigen::MatrixXd solved = limit_added_mass(surface, limit, iterative);
    EXPECT_LT((solved - direct).cwiseAbs().maxCoeff() / direct.cwiseAbs().maxCoeff(), kAgreement);
  }
}

// Short waves over a long lid: the 1000-panel Esso Osaka hull (port half, lid of 89 panels) in
// the tank's 0.82 m of water at 2.6 Hz (K = 27.2 /m, K h = 22, K L = 94). The lid rows' wave
// kernel oscillates over the whole lid, and GMRES took 140 and 96 steps per class to 1e-8 while
// the preconditioner held only the lid's near pairs; with the whole lid block
// (panel/near_field_pattern.hpp) 46 and 50. The bound of 70 steps fails with the old pattern.
TEST(IterativeSolver, ConvergesOnTheHullAtHighKhWithTheWholeLidInThePreconditioner) {
  SolverOptions options;
  options.g = 9.81;
  options.rho = 1000.0;
  options.depth = 0.82;
  options.method = SolveMethod::Direct;
  const BoundarySurface surface = build_boundary_surface(meshes::esso_osaka(1000, true).mesh, options);
  ASSERT_GT(surface.lid.count(), 50u);
  const double omega = 2.0 * std::numbers::pi * 2.6;
  const std::vector<double> headings = {240.0, 250.0, 260.0};
  const FrequencyResult direct = solve_frequency(surface, omega, headings, options);
  SolverOptions iterative = options;
  iterative.method = SolveMethod::Iterative;
  const FrequencyResult solved = solve_frequency(surface, omega, headings, iterative);
  expect_equal_results(solved, direct, "Esso Osaka at 2.6 Hz, K h = 22");
  ASSERT_EQ(solved.solver.iterations.size(), 2u);
  for (int it : solved.solver.iterations) EXPECT_LE(it, 70);
}

TEST(IterativeSolver, ReportsItsOperatorAndASweepStartsEachFrequencyFromTheOneBefore) {
  const meshes::Mesh quarter = meshes::read_gdf(kData + "01_hemisphere_R1_deep_quarter/sphere.GDF");
  SolverOptions options;
  options.method = SolveMethod::Iterative;
  options.concurrent_frequencies = 2;  // a warm-start chain's frequencies in order all the same
  const BoundarySurface surface = build_boundary_surface(quarter, options);
  const auto n = static_cast<double>(surface.unknowns());
  SweepRequest request;
  request.omega = {2.0, 2.0001};  // nearly the same frequency: the start is almost the solution
  request.headings_deg = {0.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  const SweepResult sweep = solve_sweep(surface, request, options);
  ASSERT_EQ(sweep.solved.size(), 2u);
  const SolverReport& first = sweep.solved[0].solver;
  const SolverReport& second = sweep.solved[1].solver;
  EXPECT_DOUBLE_EQ(first.compression_ratio, 1.0);
  EXPECT_DOUBLE_EQ(first.operator_memory_bytes, 4.0 * n * n * 16.0);  // 4 classes, dense
  for (std::size_t c = 0; c < first.iterations.size(); ++c) {
    EXPECT_LT(second.iterations[c], first.iterations[c]) << "class " << c;
  }
}

TEST(IterativeSolver, AFrequencyThatDoesNotConvergeIsAFailedFrequencyWithItsReason) {
  const meshes::Mesh quarter = meshes::read_gdf(kData + "01_hemisphere_R1_deep_quarter/sphere.GDF");
  SolverOptions options;
  options.method = SolveMethod::Iterative;
  options.iterative_tolerance = 1e-14;
  options.iterative_max_iterations = 2;
  const BoundarySurface surface = build_boundary_surface(quarter, options);
  SweepRequest request;
  request.omega = {2.0};
  request.headings_deg = {0.0};
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  const SweepResult sweep = solve_sweep(surface, request, options);
  EXPECT_TRUE(sweep.solved.empty());
  ASSERT_EQ(sweep.failed.size(), 1u);
  EXPECT_DOUBLE_EQ(sweep.failed[0].omega, 2.0);
  EXPECT_NE(sweep.failed[0].reason.find("did not converge"), std::string::npos) << sweep.failed[0].reason;
  EXPECT_NE(sweep.failed[0].reason.find("after 2 GMRES iterations"), std::string::npos);
}

// The automatic method (SolveMethod::Auto) where GMRES cannot converge (at most 2 steps to 1e-14
// here; in practice a frequency beyond the mesh's resolution): the frequency is solved by the
// dense LU instead, and gives what the direct method gives (the right-hand sides of the class
// that fell back come from the operator's assembly: within 1e-9 of the direct run's largest
// entry), and says so in its report and in the sweep; the explicit iterative method still fails
// (above); without the memory for the dense matrices the automatic one fails as well.
TEST(IterativeSolver, TheAutomaticMethodSolvesAFrequencyWhoseGmresDoesNotConvergeByTheDenseLu) {
  const meshes::Mesh quarter = meshes::read_gdf(kData + "01_hemisphere_R1_deep_quarter/sphere.GDF");
  SolverOptions options;
  options.rho = 1.0;
  options.g = 1.0;
  options.method = SolveMethod::Auto;
  options.iterative_above_deep = 0;  // Auto takes GMRES at this size
  options.iterative_tolerance = 1e-14;
  options.iterative_max_iterations = 2;
  const BoundarySurface surface = build_boundary_surface(quarter, options);
  SolverOptions direct_options = options;
  direct_options.method = SolveMethod::Direct;
  const std::vector<double> headings{0.0, 45.0};
  const FrequencyResult direct = solve_frequency(surface, 1.5, headings, direct_options);
  for (long compressed_above : {0L, 1000000L}) {  // on compressed and on dense operators
    options.compressed_above = compressed_above;
    const std::string what = "compressed above " + std::to_string(compressed_above);
    const FrequencyResult solved = solve_frequency(surface, 1.5, headings, options);
    EXPECT_TRUE(solved.solver.direct_fallback) << what;
    EXPECT_EQ(solved.solver.method, SolveMethod::Direct) << what;
    ASSERT_FALSE(solved.solver.iterations.empty()) << what;  // the class that did not converge
    EXPECT_EQ(solved.solver.iterations.front(), 2) << what;
    EXPECT_GT(solved.solver.max_residual, options.iterative_tolerance) << what;
    const auto real = [](const Eigen::MatrixXd& m) { return m.cast<std::complex<double>>().eval(); };
    EXPECT_LT(relative_difference(real(solved.added_mass), real(direct.added_mass)), 1e-9) << what;
    EXPECT_LT(relative_difference(real(solved.damping), real(direct.damping)), 1e-9) << what;
    EXPECT_LT(relative_difference(solved.excitation, direct.excitation), 1e-9) << what;
    const Eigen::MatrixXd a0 = limit_added_mass(surface, GreenFunctionChoice::Kind::ZeroFrequency, options);
    const Eigen::MatrixXd a0_direct =
        limit_added_mass(surface, GreenFunctionChoice::Kind::ZeroFrequency, direct_options);
    EXPECT_LT((a0 - a0_direct).cwiseAbs().maxCoeff() / a0_direct.cwiseAbs().maxCoeff(), 1e-9) << what;
  }
  SweepRequest request;
  request.omega = {1.5};
  request.headings_deg = headings;
  request.zero_frequency_limit = request.infinite_frequency_limit = false;
  const SweepResult sweep = solve_sweep(surface, request, options);
  ASSERT_EQ(sweep.solved.size(), 1u);
  EXPECT_TRUE(sweep.failed.empty());
  EXPECT_TRUE(sweep.solved.front().solver.direct_fallback);
  options.compressed_above = 0;
  options.memory_limit_bytes = 1.0;  // no room for the dense matrices
  try {
    solve_frequency(surface, 1.5, headings, options);
    FAIL() << "no error without the memory for the dense fallback";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
}

TEST(SolverOptions, MethodNamesAndTheAutomaticChoice) {
  for (SolveMethod m : {SolveMethod::Direct, SolveMethod::Iterative, SolveMethod::Auto}) {
    EXPECT_EQ(solve_method_from_string(to_string(m)), m);
  }
  try {
    solve_method_from_string("lu");
    FAIL() << "no error for 'lu'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "method");
    EXPECT_NE(std::string(e.what()).find("direct, iterative, auto"), std::string::npos);
  }
  SolverOptions options;
  EXPECT_EQ(options.method, SolveMethod::Auto);
  EXPECT_FALSE(solves_iteratively(options, kIterativeSystemSizeDeep));  // deep water
  EXPECT_TRUE(solves_iteratively(options, kIterativeSystemSizeDeep + 1));
  options.depth = 0.82;  // finite depth: GMRES from fewer unknowns
  EXPECT_LT(kIterativeSystemSizeFiniteDepth, kIterativeSystemSizeDeep);
  EXPECT_FALSE(solves_iteratively(options, kIterativeSystemSizeFiniteDepth));
  EXPECT_TRUE(solves_iteratively(options, kIterativeSystemSizeFiniteDepth + 1));
  options.method = SolveMethod::Direct;
  EXPECT_FALSE(solves_iteratively(options, 100 * kIterativeSystemSizeDeep));
  for (long SolverOptions::*bound :
       {&SolverOptions::iterative_above_deep, &SolverOptions::iterative_above_finite_depth}) {
    SolverOptions bad;
    bad.*bound = -1;
    EXPECT_THROW(bad.validate(), InputError);
  }
  options.method = SolveMethod::Iterative;
  EXPECT_TRUE(solves_iteratively(options, 10));
  options.iterative_tolerance = 0.5;
  EXPECT_THROW(options.validate(), InputError);
}

}  // namespace
}  // namespace hydrobem::panel
