// Connections between bodies (rao/body_connections.hpp) and held modes in the coupled equations
// of motion (rao/equations_of_motion.hpp).
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "core/error.hpp"
#include "rao/body_connections.hpp"
#include "rao/body_frame.hpp"
#include "rao/equations_of_motion.hpp"

namespace hydrobem::rao {
namespace {

const std::vector<BodyFrame> kFrames{{{-3.0, 1.0, -0.5}, 30.0}, {{4.0, -2.0, 0.0}, -75.0}};

// Two connections joining the same global point X = (0.5, 0.2, -1) of both bodies (each given
// in its body's coordinates), one along an axis and one in every direction.
std::vector<BodyConnection> connections_at_one_point() {
  const Eigen::Vector3d x(0.5, 0.2, -1.0);
  std::vector<BodyConnection> out(2);
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t b = 0; b < 2; ++b) {
      // Body coordinates p of X: X = X0 + R p.
      const Eigen::Matrix3d r = body_to_global_motion(kFrames[b]).topLeftCorner<3, 3>();
      (b == 0 ? out[c].point_a : out[c].point_b) = r.transpose() * (x - kFrames[b].origin);
    }
    out[c].stiffness = 2e5;
    out[c].damping = 3e3;
  }
  out[0].axis = Eigen::Vector3d(1.0, 2.0, -0.5);
  return out;
}

TEST(BodyConnections, MovingBothBodiesAsOneRigidBodyDoesNotStretchThem) {
  // A rigid motion xi_g of the pair about the global origin moves each body by
  // xi_b = T_b^{-1} xi_g (rao/body_frame.hpp); two points that coincide move alike, so a
  // connection between them carries no force: C_conn [T_a^-1; T_b^-1] xi_g = 0 for every xi_g.
  const ConnectionMatrices m = connection_matrices(connections_at_one_point(), kFrames);
  Eigen::MatrixXd rigid(12, 6);
  rigid.topRows(6) = body_to_global_motion(kFrames[0]).inverse();
  rigid.bottomRows(6) = body_to_global_motion(kFrames[1]).inverse();
  EXPECT_LE((m.stiffness * rigid).cwiseAbs().maxCoeff(), 1e-9 * m.stiffness.cwiseAbs().maxCoeff());
  EXPECT_LE((m.damping * rigid).cwiseAbs().maxCoeff(), 1e-9 * m.damping.cwiseAbs().maxCoeff());
}

TEST(BodyConnections, TheMatricesAreSymmetricAndPositiveSemiDefinite) {
  std::vector<BodyConnection> c = connections_at_one_point();
  c[1].point_b += Eigen::Vector3d(0.3, -1.0, 0.2);  // points apart: still passive
  const ConnectionMatrices m = connection_matrices(c, kFrames);
  EXPECT_LE((m.stiffness - m.stiffness.transpose()).cwiseAbs().maxCoeff(), 1e-9 * 2e5);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m.stiffness);
  EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * 2e5);
  EXPECT_GT(eig.eigenvalues().maxCoeff(), 2e5);  // it does resist something
}

TEST(BodyConnections, AnAxialSpringResistsOnlyItsAxis) {
  // Body b's surge along the global x axis (heading 0) stretches a spring along x by the surge;
  // sway does not: C(6 + 0, 6 + 0) = k, C(6 + 1, 6 + 1) = 0.
  BodyConnection c;
  c.axis = Eigen::Vector3d::UnitX();
  c.stiffness = 7e4;
  const std::vector<BodyFrame> frames{{{0, 0, 0}, 0.0}, {{5, 0, 0}, 0.0}};
  const ConnectionMatrices m = connection_matrices({c}, frames);
  EXPECT_DOUBLE_EQ(m.stiffness(6, 6), 7e4);
  EXPECT_DOUBLE_EQ(m.stiffness(0, 6), -7e4);
  EXPECT_DOUBLE_EQ(m.stiffness(7, 7), 0.0);
}

TEST(BodyConnections, BadConnectionsAreRefusedNamingTheField) {
  BodyConnection c;
  c.body_b = 0;
  EXPECT_THROW(c.validate(2), InputError);  // a body joined to itself
  c.body_b = 2;
  EXPECT_THROW(c.validate(2), InputError);  // no such body
  c.body_b = 1;
  c.stiffness = -1.0;
  try {
    c.validate(2);
    FAIL() << "a negative stiffness was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "stiffness");
  }
}

TEST(HeldModes, AHeldModeDoesNotMoveAndTheOthersSolveWithoutIt) {
  // Two modes coupled by the mass: with mode 2 held, mode 1 obeys its own equation
  // (-w^2 M11 + C11) xi1 = X1, whatever mode 2's mass, stiffness or force.
  HydroDatabase db;
  db.modes = 2;
  db.omega = {0.8};
  db.heading_deg = {0.0};
  db.added_mass = {Eigen::Matrix2d{{1.0, 0.4}, {0.4, 2.0}}};
  db.damping = {Eigen::Matrix2d::Zero()};
  db.excitation = {Eigen::MatrixXcd::Constant(2, 1, {3.0, 1.0})};
  db.restoring = Eigen::Matrix2d{{5.0, 0.0}, {0.0, 0.0}};
  db.mass = Eigen::Matrix2d{{2.0, 0.5}, {0.5, 0.0}};  // mode 2 has no mass of its own
  MotionModel model;
  model.fixed_modes = {false, true};
  const Eigen::MatrixXcd xi = solve_rao(db, 0, model);
  EXPECT_EQ(xi(1, 0), std::complex<double>(0.0, 0.0));
  const std::complex<double> expected = std::complex<double>(3.0, 1.0) / (-0.64 * 3.0 + 5.0);
  EXPECT_NEAR(std::abs(xi(0, 0) - expected), 0.0, 1e-12);
  model.fixed_modes = {true, true};
  EXPECT_THROW(solve_rao(db, 0, model), InputError);
}

}  // namespace
}  // namespace hydrobem::rao
