#pragma once
// Linear connections between bodies: a spring and a damper between a point of one body and a
// point of another, as WEC-Sim's translational PTO joins a float to its spar (WEC-Sim User
// Manual, "Constraint and PTO Features": a linear spring-damper, F = -k d - c d', along the PTO's
// axis). They enter the coupled equations of motion (rao/equations_of_motion.hpp) as external
// stiffness and damping matrices of all 6 x NBODY modes.
//
// Modes as the database holds them after rao/body_frame.hpp: body b's modes 6b .. 6b + 5 are the
// translation u_b of its origin and its rotation theta_b, in its own axes (R_b = R_z(heading_b)).
// A point p of body b (its own coordinates) moves, in global axes, by
//     d_b = R_b (u_b + theta_b x p) = J_b xi_b,   J_b = R_b [ I  -S(p) ],  S(p) q = p x q.
// The connection stretches by d = d_b - d_a; the spring pulls b by f_b = -K d and a by f_a = +K d,
// K = k e e^T along a unit axis e (global axes), or K = k I in every direction (a ball joint that
// resists translation only). By virtual work the generalised forces are J^T f, so
//     C_conn = G^T K G,  B_conn = G^T (c e e^T or c I) G,   G = [ ... -J_a ... J_b ... ]  (3 x 6N),
// symmetric and positive semi-definite. The spring has no pretension (zero load in the mean
// position), so it adds no geometric stiffness.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rao/body_frame.hpp"

namespace hydrobem::rao {

struct BodyConnection {
  std::size_t body_a = 0;  // 0-based body indices, a != b
  std::size_t body_b = 1;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  // m, in body a's own coordinates
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();  // m, in body b's own coordinates
  std::optional<Eigen::Vector3d> axis;  // global axes; normalised; empty: every direction
  double stiffness = 0.0;  // k (N/m), >= 0
  double damping = 0.0;    // c (N s/m), >= 0

  // Throws InputError naming the field: bodies out of range or equal, a zero axis, negative or
  // non-finite k or c.
  void validate(std::size_t bodies) const;
};

struct ConnectionMatrices {
  Eigen::MatrixXd stiffness;  // 6N x 6N (N/m, N, N m)
  Eigen::MatrixXd damping;    // 6N x 6N (N s/m, ...)
};

// The sums over `connections` of C_conn and B_conn above, for the bodies placed by `frames`
// (one per body). Zero matrices when there is no connection.
ConnectionMatrices connection_matrices(const std::vector<BodyConnection>& connections,
                                       const std::vector<BodyFrame>& frames);

}  // namespace hydrobem::rao
