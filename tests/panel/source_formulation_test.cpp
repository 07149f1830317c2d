// The source formulation (panel/source_formulation.hpp) on hemispheres (R = 1, deep water): its
// convergence to the potential formulation (potentials and, through central differences of the
// potential formulation's field potential, fluid velocities), its velocity against its own
// potential, its boundary conditions, and the lid that removes its irregular frequencies.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>

#include "core/error.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "panel/field_points.hpp"
#include "panel/frequency_solver.hpp"
#include "panel/incident_wave.hpp"
#include "panel/source_formulation.hpp"

namespace hydrobem::panel {
namespace {

using Complex = std::complex<double>;
constexpr double kG = 9.80665;
constexpr Complex kI(0.0, 1.0);
const std::string kCase = std::string(HYDROBEM_TEST_DATA) + "/wamit/01_hemisphere_R1_deep_quarter/";

// WAMIT's 100-panel quarter mesh at omega = 2 rad/s (K R = 0.41, below the first irregular
// frequency), 30-degree waves.
class HemisphereSources : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    options_.rho = 1025.0;
    options_.g = kG;
    options_.remove_irregular_frequencies = false;
    surface_ = new BoundarySurface(
        build_boundary_surface(meshes::read_gdf(kCase + "sphere.GDF"), options_));
    sources_ = new SourceSolution(solve_source_formulation(*surface_, kOmega, {kHeading}, options_));
  }
  static void TearDownTestSuite() {
    delete sources_;
    delete surface_;
  }
  static constexpr double kOmega = 2.0;
  static constexpr double kHeading = 30.0;
  static inline BoundarySurface* surface_ = nullptr;
  static inline SourceSolution* sources_ = nullptr;
  static inline SolverOptions options_;
};

TEST_F(HemisphereSources, VelocityIsTheGradientOfThePotential) {
  // Central differences of the source potential (step 1e-4 m, error ~1e-8) against the
  // velocity from the gradient kernels, at points around the body, for the radiation and the
  // scattering potentials.
  constexpr double kStep = 1e-4;
  constexpr double kGradientTolerance = 1e-5;
  const std::vector<Eigen::Vector3d> centres{{1.6, 0.4, -0.3}, {-0.5, 1.8, -0.8}};
  for (const Eigen::Vector3d& x : centres) {
    std::vector<Eigen::Vector3d> points{x};
    for (int d = 0; d < 3; ++d) {
      points.push_back(x + kStep * Eigen::Vector3d::Unit(d));
      points.push_back(x - kStep * Eigen::Vector3d::Unit(d));
    }
    const SourceField f = source_field(*surface_, *sources_, points, options_);
    for (int j = 0; j < 7; ++j) {  // six modes, then the scattering potential
      const Eigen::MatrixXcd& velocity = j < 6 ? f.velocity[static_cast<std::size_t>(j)] : f.scattered_velocity[0];
      const auto potential = [&](Eigen::Index i) { return j < 6 ? f.potential(i, j) : f.scattered_potential(i, 0); };
      const double scale = velocity.row(0).norm();
      for (int d = 0; d < 3; ++d) {
        const Complex difference = (potential(1 + 2 * d) - potential(2 + 2 * d)) / (2.0 * kStep);
        EXPECT_LT(std::abs(difference - velocity(0, d)), kGradientTolerance * scale)
            << "problem " << j + 1 << " direction " << d;
      }
    }
  }
}

TEST_F(HemisphereSources, NormalVelocityJustOutsideTheBodyIsTheImposedOne) {
  // The boundary conditions dphi_j/dn = n_j and dphi_S/dn = -dphi_I/dn hold at the collocation
  // points from the fluid side; 1e-4 panel sizes off the centroid along the normal the field
  // evaluation must reproduce them to the offset's order (1e-3 of the largest imposed value).
  constexpr double kBoundaryTolerance = 1e-3;
  const IncidentWave wave = IncidentWave::make(kOmega, kHeading, options_.depth, kG);
  for (std::size_t p : {0u, 37u, 74u, 99u}) {
    const Eigen::Vector3d n = surface_->body.normal[p];
    const Eigen::Vector3d x = surface_->body.centroid[p] + 1e-4 * surface_->body.size[p] * n;
    const SourceField f = source_field(*surface_, *sources_, {x}, options_);
    const double scale = surface_->mode_normal.row(static_cast<Eigen::Index>(p)).cwiseAbs().maxCoeff();
    for (int j = 0; j < 6; ++j) {
      const Complex vn = f.velocity[static_cast<std::size_t>(j)].row(0) * n.cast<Complex>();
      EXPECT_LT(std::abs(vn - surface_->mode_normal(static_cast<Eigen::Index>(p), j)), kBoundaryTolerance * scale)
          << "panel " << p << " mode " << j + 1;
    }
    const Complex incident = wave.gradient(surface_->body.centroid[p]).transpose() * n.cast<Complex>();
    const Complex scattered = f.scattered_velocity[0].row(0) * n.cast<Complex>();
    EXPECT_LT(std::abs(scattered + incident), kBoundaryTolerance * std::abs(incident)) << "panel " << p;
  }
}

TEST_F(HemisphereSources, MotionsAddTheirRadiatedVelocityToTheDiffractionVelocity) {
  // total = grad(phi_I + phi_S) + sum_j i w xi_j grad phi_j, and with the body held fixed the
  // two are the same field (exact algebra: round-off only).
  constexpr double kRoundOff = 1e-12;
  const std::vector<Eigen::Vector3d> points{{2.0, 0.5, -0.3}, {3.0, -1.0, 0.0}};
  const SourceField f = source_field(*surface_, *sources_, points, options_);
  Eigen::MatrixXcd xi(6, 1);
  xi << 0.3, 0.1 * kI, 0.8 - 0.2 * kI, 0.05, -0.1, 0.02 * kI;
  const FieldPointVelocities fixed = field_point_velocities(f, *sources_, points, Eigen::MatrixXcd::Zero(6, 1), options_);
  const FieldPointVelocities moving = field_point_velocities(f, *sources_, points, xi, options_);
  EXPECT_LT((fixed.total[0] - fixed.diffraction[0]).norm(), kRoundOff * fixed.diffraction[0].norm());
  Eigen::MatrixXcd radiated = Eigen::MatrixXcd::Zero(2, 3);
  for (int j = 0; j < 6; ++j) radiated += kI * kOmega * xi(j, 0) * f.velocity[static_cast<std::size_t>(j)];
  EXPECT_LT((moving.total[0] - moving.diffraction[0] - radiated).norm(), kRoundOff * radiated.norm());
  EXPECT_THROW(field_point_velocities(f, *sources_, points, Eigen::MatrixXcd::Zero(6, 2), options_), InputError);
}

TEST_F(HemisphereSources, RejectsAFieldPointAboveTheFreeSurfaceNamingIt) {
  try {
    source_field(*surface_, *sources_, {{2.0, 0.0, -0.5}, {2.0, 0.0, 0.1}}, options_);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field point 2"), std::string::npos) << e.what();
  }
}

// The same hemisphere at 400 and 1600 panels (half meshes), both formulations.
class RefinedHemispheres : public ::testing::Test {
 protected:
  static constexpr double kOmega = 2.0;
  static constexpr double kHeading = 30.0;
  static constexpr double kStep = 1e-3;  // central differences of the potential formulation (m)
  static inline const std::array<std::size_t, 2> kPanels{400, 1600};
  static inline const std::vector<Eigen::Vector3d> kPoints{{2.0, 0.5, -0.3}, {-1.5, 2.0, -0.6}, {3.0, -1.0, 0.0}};

  struct Level {
    FieldPointPotentials potential;  // at kPoints and their +-kStep neighbours (7 per point)
    SourceField sources;              // at kPoints
    SourceSolution solution;
  };
  static std::vector<Eigen::Vector3d> stencil() {
    std::vector<Eigen::Vector3d> out;
    for (const Eigen::Vector3d& x : kPoints) {
      out.push_back(x);
      for (int d = 0; d < 3; ++d) {
        // At z = 0 a one-sided difference downward (no field above the free surface).
        const bool one_sided = d == 2 && x.z() == 0.0;
        out.push_back(one_sided ? x : Eigen::Vector3d(x + kStep * Eigen::Vector3d::Unit(d)));
        out.push_back(x - kStep * Eigen::Vector3d::Unit(d));
      }
    }
    return out;
  }
  static void SetUpTestSuite() {
    options_.g = kG;
    options_.remove_irregular_frequencies = false;
    for (std::size_t panels : kPanels) {
      meshes::HemisphereOptions hemisphere;
      hemisphere.panels = panels;
      hemisphere.half = true;
      const BoundarySurface surface = build_boundary_surface(meshes::generate_hemisphere(hemisphere), options_);
      const FrequencyResult potential = solve_frequency(surface, kOmega, {kHeading}, options_);
      SourceSolution solution = solve_source_formulation(surface, kOmega, {kHeading}, options_);
      levels_.push_back({field_point_potentials(surface, potential, {kHeading}, stencil(), options_),
                         source_field(surface, solution, kPoints, options_), solution});
    }
  }
  static void TearDownTestSuite() { levels_.clear(); }
  static inline std::vector<Level> levels_;
  static inline SolverOptions options_;
};

TEST_F(RefinedHemispheres, SourcePotentialsConvergeToThePotentialFormulationAtFirstOrder) {
  // Two discretisations of the same radiation problem. The potential formulation's field values
  // move by 0.6% from 400 to 1600 panels, the source formulation's by 1.6%: their difference is
  // the source formulation's first-order collocation error (we find 4.8% and 2.4% in surge, 2.0%
  // and 1.0% in heave), halving as the panel size halves.
  constexpr double kFineMeshTolerance = 0.03;
  std::array<std::array<double, 2>, 2> worst{};  // [mesh][surge, heave]
  for (std::size_t m = 0; m < 2; ++m) {
    for (int k = 0; k < 2; ++k) {
      const int j = k == 0 ? 0 : 2;
      for (Eigen::Index i = 0; i < 2; ++i) {
        const Complex a = levels_[m].potential.radiation(7 * i, j), b = levels_[m].sources.potential(i, j);
        worst[m][k] = std::max(worst[m][k], std::abs(a - b) / std::abs(a));
      }
    }
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(worst[1][k], kFineMeshTolerance) << (k == 0 ? "surge" : "heave");
    EXPECT_NEAR(worst[0][k] / worst[1][k], 2.0, 0.4) << (k == 0 ? "surge" : "heave");
  }
}

TEST_F(RefinedHemispheres, FluidVelocitiesConvergeToTheGradientOfThePotentialFormulation) {
  // The fluid velocity with the body moving (all six modes, amplitudes of the order of a free
  // hemisphere's RAOs) from the source formulation against central differences (step 1e-3 m,
  // error ~1e-6; one-sided in z on the free surface, error ~1e-3 of the vertical velocity) of the
  // potential formulation's total potential phi_D + sum_j i w xi_j phi_j. The difference is the
  // source formulation's first-order error: we find 0.54% and 0.28% (worst component over the
  // three points, relative to the point's speed) at 400 and 1600 panels, ratio 1.92.
  constexpr double kFineMeshTolerance = 0.005;
  constexpr double kOrderTolerance = 0.4;
  Eigen::MatrixXcd xi(6, 1);
  xi << 0.3 - 0.1 * kI, 0.15 * kI, 0.9 - 0.3 * kI, 0.05, -0.1 + 0.05 * kI, 0.02 * kI;
  std::array<double, 2> worst{};
  for (std::size_t m = 0; m < 2; ++m) {
    const Level& level = levels_[m];
    const FieldPointVelocities v = field_point_velocities(level.sources, level.solution, kPoints, xi, options_);
    const auto total_potential = [&](Eigen::Index row) {
      Complex phi = level.potential.diffraction(row, 0);
      for (int j = 0; j < 6; ++j) phi += kI * kOmega * xi(j, 0) * level.potential.radiation(row, j);
      return phi;
    };
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(kPoints.size()); ++i) {
      const Eigen::Vector3d& x = kPoints[static_cast<std::size_t>(i)];
      Eigen::Vector3cd difference;
      for (int d = 0; d < 3; ++d) {
        const bool one_sided = d == 2 && x.z() == 0.0;
        const Complex plus = total_potential(7 * i + 1 + 2 * d);
        const Complex minus = total_potential(7 * i + 2 + 2 * d);
        difference[d] = (plus - minus) / (one_sided ? kStep : 2.0 * kStep);
      }
      const Eigen::Vector3cd ours = v.total[0].row(i).transpose();
      worst[m] = std::max(worst[m], (ours - difference).cwiseAbs().maxCoeff() / difference.norm());
    }
  }
  EXPECT_LT(worst[1], kFineMeshTolerance);
  EXPECT_NEAR(worst[0] / worst[1], 2.0, kOrderTolerance);
}

TEST(SourceFormulationLid, RemovesTheSpikeAtTheFirstIrregularFrequency) {
  // WAMIT's quarter hemisphere at omega = 5.0 rad/s (K R = 2.55, the first irregular frequency,
  // where WAMIT's own IRR = 0 heave shows its spike; tests/panel/wamit_hemisphere_test.cpp).
  // Reference: the potential formulation with its lid. Without the lid the source formulation's
  // heave potential at a field point is off by 95% and its scattered potential by 28%; with the
  // lid (21 stored lid panels) we find 5.0% and 1.4%, its first-order error on 400 panels. At
  // omega = 2 (K R = 0.41) the lid changes nothing but the discretisation (0.3%).
  constexpr double kSpike = 0.5;
  constexpr double kWithLid = 0.08;
  constexpr double kAwayFromSpike = 0.01;
  const meshes::Mesh mesh = meshes::read_gdf(kCase + "sphere.GDF");
  SolverOptions off;
  off.g = kG;
  off.remove_irregular_frequencies = false;
  SolverOptions on = off;
  on.remove_irregular_frequencies = true;
  const BoundarySurface without_lid = build_boundary_surface(mesh, off);
  const BoundarySurface with_lid = build_boundary_surface(mesh, on);
  ASSERT_GT(with_lid.lid.count(), 0u);
  const std::vector<Eigen::Vector3d> points{{2.0, 0.5, -0.3}};
  const auto field = [&](const BoundarySurface& s, const SolverOptions& o, double omega) {
    return source_field(s, solve_source_formulation(s, omega, {0.0}, o), points, o);
  };
  {
    const double omega = 5.0;
    const FieldPointPotentials reference =
        field_point_potentials(with_lid, solve_frequency(with_lid, omega, {0.0}, on), {0.0}, points, on);
    const Complex scattered =
        reference.diffraction(0, 0) - IncidentWave::make(omega, 0.0, on.depth, kG).potential(points[0]);
    const SourceField a = field(without_lid, off, omega), b = field(with_lid, on, omega);
    const auto error = [](Complex x, Complex reference) { return std::abs(x - reference) / std::abs(reference); };
    EXPECT_GT(error(a.potential(0, 2), reference.radiation(0, 2)), kSpike);
    EXPECT_LT(error(b.potential(0, 2), reference.radiation(0, 2)), kWithLid);
    EXPECT_LT(error(b.scattered_potential(0, 0), scattered), kWithLid);
  }
  {
    const double omega = 2.0;
    const SourceField a = field(without_lid, off, omega), b = field(with_lid, on, omega);
    for (int j : {0, 2}) {
      EXPECT_LT(std::abs(a.potential(0, j) - b.potential(0, j)), kAwayFromSpike * std::abs(a.potential(0, j)))
          << "mode " << j + 1;
    }
  }
}

}  // namespace
}  // namespace hydrobem::panel
