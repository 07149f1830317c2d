#include "timedomain/external_forces.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "core/error.hpp"

namespace hydrobem::timedomain {
namespace {

Vector6d point_force(const Vector6d& x, const Eigen::Vector3d& position, const Eigen::Vector3d& force) {
  Vector6d f;
  f.head<3>() = force;
  f.tail<3>() = (position - x.head<3>()).cross(force);
  return f;
}

void add_flow_drag(const SteadyFlowDrag& flow, const Vector6d& v, Vector6d& f) {
  const double psi = flow.direction_deg * std::numbers::pi / 180.0;
  const double u = flow.speed * std::cos(psi) - v[0];
  const double w = flow.speed * std::sin(psi) - v[1];
  f[0] += flow.coefficients[0] * u * std::abs(u);
  f[1] += flow.coefficients[1] * w * std::abs(w);
  f[5] += flow.coefficients[2] * w * std::abs(w);
}

}  // namespace

std::string to_string(Kinematics kinematics) { return kinematics == Kinematics::SmallAngle ? "small_angle" : "exact"; }

Kinematics kinematics_from_string(const std::string& text) {
  if (text == "small_angle") return Kinematics::SmallAngle;
  if (text == "exact") return Kinematics::Exact;
  throw InputError("", 0, "kinematics", "'" + text + "' is not one of: small_angle, exact");
}

Eigen::Vector3d body_point_position(const Vector6d& x, const Eigen::Vector3d& p, Kinematics kinematics) {
  const Eigen::Vector3d theta = x.tail<3>();
  if (kinematics == Kinematics::SmallAngle) return x.head<3>() + p + theta.cross(p);
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(theta[2], Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(theta[1], Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(theta[0], Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  return x.head<3>() + rotation * p;
}

void ExternalForces::validate() const {
  for (int i = 0; i < 6; ++i) {
    require_option(damping.linear[i] >= 0.0, "damping.linear[" + std::to_string(i + 1) + "]", damping.linear[i], "must be >= 0");
    require_option(damping.quadratic[i] >= 0.0, "damping.quadratic[" + std::to_string(i + 1) + "]", damping.quadratic[i], "must be >= 0");
  }
  require_option(springs.allFinite(), "springs.stiffness", springs.cwiseAbs().maxCoeff(), "must be finite");
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string field = "mooring[" + std::to_string(k + 1) + "]";
    require_option(lines[k].stiffness >= 0.0, field + ".stiffness", lines[k].stiffness, "must be >= 0 N/m");
    require_option(lines[k].pretension >= 0.0, field + ".pretension", lines[k].pretension, "must be >= 0 N");
    const double length = (lines[k].anchor - lines[k].fairlead).norm();
    require_option(length > 0.0, field + ".anchor", length, "the anchor must not coincide with the fairlead");
  }
  for (std::size_t k = 0; k < fenders.size(); ++k) {
    const std::string field = "fender[" + std::to_string(k + 1) + "]";
    require_option(std::abs(fenders[k].normal.norm() - 1.0) < 1e-6, field + ".normal", fenders[k].normal.norm(), "must be a unit vector");
    require_option(fenders[k].gap >= 0.0, field + ".gap", fenders[k].gap, "must be >= 0 m");
    require_option(fenders[k].stiffness >= 0.0, field + ".stiffness", fenders[k].stiffness, "must be >= 0");
    require_option(fenders[k].exponent >= 1.0, field + ".exponent", fenders[k].exponent, "must be >= 1");
  }
  for (const auto* flow : {&current, &wind})
    if (*flow) require_option((*flow)->speed >= 0.0, flow == &current ? "current.speed" : "wind.speed", (*flow)->speed, "must be >= 0 m/s");
}

std::vector<std::string> ExternalForces::channel_names() const {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < lines.size(); ++k)
    names.push_back(lines[k].name.empty() ? "line" + std::to_string(k + 1) + "_tension" : lines[k].name + "_tension");
  for (std::size_t k = 0; k < fenders.size(); ++k)
    names.push_back(fenders[k].name.empty() ? "fender" + std::to_string(k + 1) + "_force" : fenders[k].name + "_force");
  return names;
}

Vector6d ExternalForces::evaluate(const Vector6d& x, const Vector6d& v, double* channels) const {
  Vector6d f = -springs * x;
  for (int i = 0; i < 6; ++i) f[i] -= damping.linear[i] * v[i] + damping.quadratic[i] * v[i] * std::abs(v[i]);
  std::size_t channel = 0;
  for (const auto& line : lines) {
    const Eigen::Vector3d position = body_point_position(x, line.fairlead, kinematics);
    const Eigen::Vector3d to_anchor = line.anchor - position;
    const double length = to_anchor.norm();
    const double rest = (line.anchor - line.fairlead).norm();
    const double tension = std::max(0.0, line.pretension + line.stiffness * (length - rest));
    if (tension > 0.0 && length > 0.0) f += point_force(x, position, tension / length * to_anchor);
    if (channels) channels[channel++] = tension;
  }
  for (const auto& fender : fenders) {
    const Eigen::Vector3d position = body_point_position(x, fender.contact, kinematics);
    const double compression = -fender.normal.dot(position - fender.contact) - fender.gap;
    const double force = compression > 0.0 ? fender.stiffness * std::pow(compression, fender.exponent) : 0.0;
    if (force > 0.0) f += point_force(x, position, force * fender.normal);
    if (channels) channels[channel++] = force;
  }
  if (current) add_flow_drag(*current, v, f);
  if (wind) add_flow_drag(*wind, v, f);
  return f;
}

}  // namespace hydrobem::timedomain
