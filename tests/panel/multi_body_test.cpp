// Several bodies in one boundary (panel/boundary_surface.hpp): one system per frequency for all
// their panels, 6 modes per body (WAMIT's numbering 6b + j), every mode about the global origin.
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "meshes/generators.hpp"
#include "meshes/mesh_operations.hpp"
#include "panel/boundary_surface.hpp"
#include "panel/far_field.hpp"
#include "panel/frequency_solver.hpp"
#include "tests/panel/placed_bodies.hpp"

namespace hydrobem::panel {
namespace {

using Kind = GreenFunctionChoice::Kind;

meshes::Mesh hemisphere(const Eigen::Vector3d& at, std::size_t panels = 200) {
  return test::hemisphere_at(at, panels);
}
meshes::Mesh cylinder(const Eigen::Vector3d& at) { return test::cylinder_at(at); }
using test::no_lid;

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
  const BoundarySurface one = build_boundary_surface(meshes::join({a, b}), options);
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

TEST(MultiBody, HaskindAndEnergyFluxHoldForEachBody) {
  // Two hemispheres 3 R apart (deep water): each body's excitation by Haskind's relation (from
  // its radiation potentials, solved with the other body present) and its damping from the
  // radiated energy flux agree with the direct values as well as for one body alone.
  const SolverOptions options = no_lid();
  const BoundarySurface one = build_boundary_surface(hemisphere({0, 0, 0}), options);
  const BoundarySurface two = build_boundary_surface(
      std::vector<meshes::Mesh>{hemisphere({-1.5, 0, 0}), hemisphere({1.5, 0, 0})}, options);
  const double omega = 1.5;
  const FrequencyResult r1 = solve_frequency(one, omega, {0.0, 60.0}, options);
  const FrequencyResult r2 = solve_frequency(two, omega, {0.0, 60.0}, options);
  const auto haskind_error = [](const FrequencyResult& r, int mode) {
    return (r.haskind.row(mode) - r.excitation.row(mode)).cwiseAbs().maxCoeff() /
           r.excitation.row(mode).cwiseAbs().maxCoeff();
  };
  const auto flux_error = [&](const BoundarySurface& surface, const FrequencyResult& r, int mode) {
    const double far = far_field_damping(surface, r, options)[mode];
    return std::abs(far - r.damping(mode, mode)) / r.damping(mode, mode);
  };
  for (int j : {0, 2}) {  // surge and heave of each body
    const double h1 = haskind_error(r1, j), f1 = flux_error(one, r1, j);
    for (int body = 0; body < 2; ++body) {
      SCOPED_TRACE("body " + std::to_string(body + 1) + ", mode " + std::to_string(j + 1));
      EXPECT_LE(haskind_error(r2, 6 * body + j), std::max(2.0 * h1, 0.01)) << "one body: " << h1;
      EXPECT_LE(flux_error(two, r2, 6 * body + j), std::max(2.0 * f1, 0.01)) << "one body: " << f1;
    }
  }
}

TEST(MultiBody, TheInteractionAtFiniteFrequencyFallsLikeTheRingWavesItTravelsOn) {
  // Far apart, each body sees the other's radiated ring wave, whose amplitude falls as
  // (k d)^(-1/2) (Newman 1977, "Marine Hydrodynamics", sec. 6.17: the far field of a source).
  // So the heave force on body 2 due to body 1's heave, the complex impedance
  // Z_{2,1} = A - i B / w of modes 9 and 3, falls as (k d)^(-1/2); body 1's own impedance
  // differs from the single body's by the wave body 2 scatters back, which travels d twice:
  // (k d)^(-1). Slopes of log |.| against log d over d = 10 .. 40 R (k d = 4 .. 16 at w = 2
  // rad/s): -1/2 and -1, within 0.1.
  const SolverOptions options = no_lid();
  const double omega = 2.0;
  const auto impedance = [&](const FrequencyResult& r, int i, int j) {
    return std::complex<double>(r.added_mass(i, j), -r.damping(i, j) / omega);
  };
  const std::complex<double> alone =
      impedance(solve_frequency(build_boundary_surface(hemisphere({0, 0, 0}), options), omega, {0.0}, options), 2, 2);
  std::vector<double> log_d, log_cross, log_self;
  for (double d : {10.0, 20.0, 40.0}) {
    const auto two = build_boundary_surface(
        std::vector<meshes::Mesh>{hemisphere({0, 0, 0}), hemisphere({d, 0, 0})}, options);
    const FrequencyResult r = solve_frequency(two, omega, {0.0}, options);
    log_d.push_back(std::log(d));
    log_cross.push_back(std::log(std::abs(impedance(r, 8, 2))));
    log_self.push_back(std::log(std::abs(impedance(r, 2, 2) - alone)));
  }
  for (std::size_t i = 1; i < log_d.size(); ++i) {
    SCOPED_TRACE("between d = " + std::to_string(std::exp(log_d[i - 1])) + " and " +
                 std::to_string(std::exp(log_d[i])));
    const double span = log_d[i] - log_d[i - 1];
    EXPECT_NEAR((log_cross[i] - log_cross[i - 1]) / span, -0.5, 0.1);
    EXPECT_NEAR((log_self[i] - log_self[i - 1]) / span, -1.0, 0.1);
  }
}

TEST(MultiBody, ASymmetryPlaneSharedByEveryBodyGivesTheExpandedSolution) {
  // Two half hemispheres (y >= 0) on the x axis: y = 0 is a symmetry plane of each, so the
  // solver keeps it for both (two classes) and must give what the expanded meshes give.
  SolverOptions with = no_lid();
  with.use_symmetry = true;
  const SolverOptions without = no_lid();
  const auto half = [](double x) {
    meshes::HemisphereOptions o;
    o.panels = 200;
    o.half = true;
    meshes::TransformOptions move;
    move.translation = {x, 0.0, 0.0};
    return meshes::transform(meshes::generate_hemisphere(o), move);
  };
  const std::vector<meshes::Mesh> bodies{half(-1.5), half(1.5)};
  const BoundarySurface kept = build_boundary_surface(bodies, with);
  const BoundarySurface expanded = build_boundary_surface(bodies, without);
  ASSERT_TRUE(kept.symmetry.y_plane);
  ASSERT_EQ(2 * kept.body.count(), expanded.body.count());
  const FrequencyResult a = solve_frequency(kept, 1.2, {30.0}, with);
  const FrequencyResult b = solve_frequency(expanded, 1.2, {30.0}, without);
  EXPECT_LE(largest(a.added_mass - b.added_mass), 1e-6 * largest(b.added_mass));
  EXPECT_LE(largest(a.damping - b.damping), 1e-6 * largest(b.damping));
  EXPECT_LE((a.excitation - b.excitation).cwiseAbs().maxCoeff(),
            1e-6 * b.excitation.cwiseAbs().maxCoeff());
}

TEST(MultiBody, ABodyAndItsMirrorImageMovingAsMirrorImagesAreOneBodyBesideAWall) {
  // A wall at y = 0 (no flux through it) is the symmetry plane of a body and its mirror image
  // moving as mirror images (Newman 1977, sec. 4.4, the method of images). Solved as two bodies,
  // the wall problem's coefficients are A_wall = A_aa + A_ab S, S = diag(1, -1, 1, -1, 1, -1)
  // the mirror image of a motion. The single-body solver's own symmetry plane y = 0, given the
  // body alone as the stored "half" (the plane shifted to the wall, away from the body), solves
  // the pair as one body: its symmetric modes (surge, heave, pitch) move both bodies as mirror
  // images, so there A_one = 2 A_wall (both bodies' forces).
  const SolverOptions two_options = no_lid();
  SolverOptions one_options = no_lid();
  one_options.use_symmetry = true;
  const meshes::Mesh body = hemisphere({0.5, 1.6, 0});
  const meshes::Mesh image = test::mirror_across_y0(body);
  meshes::Mesh beside_wall = body;
  beside_wall.symmetry.y_plane = true;
  const BoundarySurface two = build_boundary_surface(std::vector<meshes::Mesh>{body, image}, two_options);
  const BoundarySurface one = build_boundary_surface(beside_wall, one_options);
  ASSERT_TRUE(one.symmetry.y_plane);
  const double omega = 1.4;
  const FrequencyResult r2 = solve_frequency(two, omega, {45.0}, two_options);
  const FrequencyResult r1 = solve_frequency(one, omega, {45.0}, one_options);
  const Eigen::Matrix<double, 6, 6> mirror =
      Eigen::Matrix<double, 6, 1>(1, -1, 1, -1, 1, -1).asDiagonal();
  const Eigen::MatrixXd wall_a = r2.added_mass.topLeftCorner(6, 6) + r2.added_mass.block(0, 6, 6, 6) * mirror;
  const Eigen::MatrixXd wall_b = r2.damping.topLeftCorner(6, 6) + r2.damping.block(0, 6, 6, 6) * mirror;
  for (int i : {0, 2, 4}) {
    for (int j : {0, 2, 4}) {
      SCOPED_TRACE("A(" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")");
      EXPECT_NEAR(r1.added_mass(i, j), 2.0 * wall_a(i, j), 1e-6 * largest(r1.added_mass));
      EXPECT_NEAR(r1.damping(i, j), 2.0 * wall_b(i, j), 1e-6 * largest(r1.damping));
    }
  }
  // The wall changes the body's coefficients (the image is 3.2 m away): not a trivial identity.
  const FrequencyResult alone = solve_frequency(build_boundary_surface(body, two_options), omega, {45.0}, two_options);
  EXPECT_GT(std::abs(wall_a(2, 2) - alone.added_mass(2, 2)), 1e-3 * alone.added_mass(2, 2));
}

}  // namespace
}  // namespace hydrobem::panel
