#include "rao/body_connections.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "core/error.hpp"

namespace hydrobem::rao {
namespace {

// J_b = R_b [ I  -S(p) ]: the motion of point p of the body in global axes (header).
Eigen::Matrix<double, 3, 6> point_motion(const BodyFrame& frame, const Eigen::Vector3d& p) {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(frame.heading_deg * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  Eigen::Matrix3d cross;  // S(p)
  cross << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
  Eigen::Matrix<double, 3, 6> j;
  j.leftCols<3>() = r;
  j.rightCols<3>() = -r * cross;
  return j;
}

}  // namespace

void BodyConnection::validate(std::size_t bodies) const {
  if (body_a >= bodies || body_b >= bodies) {
    throw InputError("", 0, "bodies",
                     "body " + std::to_string((body_a >= bodies ? body_a : body_b) + 1) +
                         " does not exist (the run has " + std::to_string(bodies) + ")");
  }
  if (body_a == body_b) throw InputError("", 0, "bodies", "a connection joins two different bodies");
  if (!point_a.allFinite() || !point_b.allFinite()) {
    throw InputError("", 0, "points", "every coordinate must be finite");
  }
  if (axis && !(axis->allFinite() && axis->norm() > 0.0)) {
    throw InputError("", 0, "axis", "must be a finite, non-zero vector");
  }
  if (!(stiffness >= 0.0 && std::isfinite(stiffness))) {
    throw InputError("", 0, "stiffness", "must be finite and >= 0 N/m");
  }
  if (!(damping >= 0.0 && std::isfinite(damping))) {
    throw InputError("", 0, "damping", "must be finite and >= 0 N s/m");
  }
}

ConnectionMatrices connection_matrices(const std::vector<BodyConnection>& connections,
                                       const std::vector<BodyFrame>& frames) {
  const auto n = static_cast<Eigen::Index>(6 * frames.size());
  ConnectionMatrices out{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  for (const BodyConnection& c : connections) {
    c.validate(frames.size());
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(3, n);
    g.middleCols<6>(static_cast<Eigen::Index>(6 * c.body_a)) = -point_motion(frames[c.body_a], c.point_a);
    g.middleCols<6>(static_cast<Eigen::Index>(6 * c.body_b)) += point_motion(frames[c.body_b], c.point_b);
    Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();
    if (c.axis) {
      const Eigen::Vector3d e = c.axis->normalized();
      direction = e * e.transpose();
    }
    const Eigen::MatrixXd shape = g.transpose() * direction * g;
    out.stiffness += c.stiffness * shape;
    out.damping += c.damping * shape;
  }
  return out;
}

}  // namespace hydrobem::rao
