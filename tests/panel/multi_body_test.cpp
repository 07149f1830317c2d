// Several bodies in one boundary (panel/boundary_surface.hpp): one system per frequency for all
// their panels, 6 modes per body (WAMIT's numbering 6b + j), every mode about the global origin.
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "meshes/generators.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/frequency_solver.hpp"

namespace hydrobem::panel {
namespace {

using Kind = GreenFunctionChoice::Kind;

meshes::Mesh hemisphere(const Eigen::Vector3d& at, std::size_t panels = 200) {
  meshes::HemisphereOptions o;
  o.panels = panels;
  meshes::TransformOptions move;
  move.translation = at;
  return meshes::transform(meshes::generate_hemisphere(o), move);
}

meshes::Mesh cylinder(const Eigen::Vector3d& at) {
  meshes::CylinderOptions o;
  o.radius = 0.6;
  o.draft = 0.8;
  o.panels = 240;
  meshes::TransformOptions move;
  move.translation = at;
  return meshes::transform(meshes::generate_cylinder(o), move);
}

// Both bodies' panels in one mesh: one rigid body made of the two.
meshes::Mesh joined(const meshes::Mesh& a, const meshes::Mesh& b) {
  meshes::Mesh out = a;
  const int offset = static_cast<int>(a.vertices.size());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (meshes::Panel p : b.panels) {
    for (int& v : p.vertex) v += offset;
    out.panels.push_back(p);
  }
  return out;
}

SolverOptions no_lid() {
  SolverOptions o;
  o.remove_irregular_frequencies = false;
  o.use_symmetry = false;
  return o;
}

double largest(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(MultiBody, TwoIdenticalBodiesFarApartHaveEachTheSingleBodyLimits) {
  // Two hemispheres R = 1 a distance d = 20 apart. At infinite frequency (phi = 0 on z = 0) a
  // moving body is a dipole far away and the interaction decays as (R/d)^3 = 1.25e-4. At zero
  // frequency (dphi/dz = 0 on z = 0) heave is not: the body moves the volume flux Awp, a source
  // on the wall, phi ~ Awp / (2 pi r), so the heave-heave interaction is rho Awp^2 / (2 pi d)
  // (80.5 kg here) and decays as 1/d, and its gradient couples heave to the other body's surge
  // as 1/d^2; the entries without heave decay as a dipole's.
  const double d = 20.0;
  const SolverOptions options = no_lid();
  const BoundarySurface one = build_boundary_surface(hemisphere({0, 0, 0}), options);
  const BoundarySurface two = build_boundary_surface(
      std::vector<meshes::Mesh>{hemisphere({0, 0, 0}), hemisphere({d, 0, 0})}, options);
  ASSERT_EQ(two.modes(), 12);
  ASSERT_EQ(two.bodies(), 2u);
  for (Kind limit : {Kind::ZeroFrequency, Kind::InfiniteFrequency}) {
    SCOPED_TRACE(limit == Kind::ZeroFrequency ? "A(0)" : "A(inf)");
    const Eigen::MatrixXd a = limit_added_mass(one, limit, options);
    const Eigen::MatrixXd b = limit_added_mass(two, limit, options);
    const double scale = largest(a);
    // Body 1 at the origin: its whole block. Body 2 at x = d: its modes are about the global
    // origin, so its translations compare directly.
    EXPECT_LE(largest(b.topLeftCorner(6, 6) - a), 1e-3 * scale);
    EXPECT_LE(largest(b.block(6, 6, 3, 3) - a.topLeftCorner(3, 3)), 1e-3 * scale);
    Eigen::MatrixXd interaction = b.block(0, 6, 3, 3);
    if (limit == Kind::ZeroFrequency) {
      const double awp = 3.14159265358979323846;  // pi R^2
      const double source = options.rho * awp * awp / (2.0 * 3.14159265358979323846 * d);
      EXPECT_NEAR(interaction(2, 2), source, 0.05 * source);
      interaction.row(2).setZero();
      interaction.col(2).setZero();
    }
    EXPECT_LE(largest(interaction), 1e-3 * scale);
  }
}

TEST(MultiBody, TwoBodiesMeshedAsOneGiveTheSumOfTheirSeparateModes) {
  // A hemisphere and a cylinder 2.5 m apart, solved as one rigid body and as two: the joined
  // body's mode j is both bodies' mode j at once (all about the global origin), so
  // A_one(i, j) = sum_ab A_two(6a + i, 6b + j) and X_one(i) = X_two(i) + X_two(6 + i).
  const SolverOptions options = no_lid();
  const meshes::Mesh a = hemisphere({0, 0, 0}), b = cylinder({1.2, 2.2, 0});
  const BoundarySurface one = build_boundary_surface(joined(a, b), options);
  const BoundarySurface two = build_boundary_surface(std::vector<meshes::Mesh>{a, b}, options);
  const FrequencyResult r1 = solve_frequency(one, 1.8, {30.0}, options);
  const FrequencyResult r2 = solve_frequency(two, 1.8, {30.0}, options);
  Eigen::MatrixXd sum_a = Eigen::MatrixXd::Zero(6, 6), sum_b = sum_a;
  for (int p = 0; p < 2; ++p) {
    for (int q = 0; q < 2; ++q) {
      sum_a += r2.added_mass.block(6 * p, 6 * q, 6, 6);
      sum_b += r2.damping.block(6 * p, 6 * q, 6, 6);
    }
  }
  EXPECT_LE(largest(sum_a - r1.added_mass), 1e-8 * largest(r1.added_mass));
  EXPECT_LE(largest(sum_b - r1.damping), 1e-8 * largest(r1.damping));
  const Eigen::MatrixXcd x = r2.excitation.topRows(6) + r2.excitation.bottomRows(6);
  EXPECT_LE((x - r1.excitation).cwiseAbs().maxCoeff(), 1e-8 * r1.excitation.cwiseAbs().maxCoeff());
  // Reciprocity across the bodies: A_ab = A_ba^T no worse than within one body.
  const auto asymmetry = [](const Eigen::MatrixXd& m) { return largest(m - m.transpose()); };
  const double within = std::max(asymmetry(r2.added_mass.topLeftCorner(6, 6)),
                                 asymmetry(r2.added_mass.bottomRightCorner(6, 6)));
  const double across =
      largest(r2.added_mass.block(0, 6, 6, 6) - r2.added_mass.block(6, 0, 6, 6).transpose());
  EXPECT_LE(across, std::max(2.0 * within, 1e-3 * largest(r2.added_mass.block(0, 6, 6, 6))))
      << "within " << within;
}

TEST(MultiBody, TheDriftIsRefusedForSeveralBodies) {
  const SolverOptions options = no_lid();
  const BoundarySurface two = build_boundary_surface(
      std::vector<meshes::Mesh>{hemisphere({0, 0, 0}, 100), hemisphere({5, 0, 0}, 100)}, options);
  EXPECT_THROW(require_one_body(two, "the mean drift"), InputError);
}

}  // namespace
}  // namespace hydrobem::panel
