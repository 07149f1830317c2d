#include "timedomain/system_forces.hpp"

#include "core/error.hpp"

namespace hydrobem::timedomain {

SystemForces SystemForces::one_body(ExternalForces forces) {
  SystemForces system;
  system.bodies.push_back({"", std::move(forces), {0, 1, 2, 3, 4, 5}});
  return system;
}

bool SystemForces::is_one_body() const {
  return modes == 6 && bodies.size() == 1 && connections.empty() && bodies.front().modes == std::array<int, 6>{0, 1, 2, 3, 4, 5};
}

void SystemForces::validate() const {
  for (const Body& body : bodies) {
    body.forces.validate();
    for (int m : body.modes)
      if (m < -1 || m >= modes) throw InputError("", 0, "bodies", "body " + body.name + " names mode " + std::to_string(m) + " of " + std::to_string(modes));
  }
  for (const Connection& c : connections)
    if (c.stiffness.rows() != modes || c.stiffness.cols() != modes || c.damping.rows() != modes || c.damping.cols() != modes)
      throw InputError("", 0, "connections", "connection " + c.name + " has matrices of another size than the " + std::to_string(modes) + " modes");
}

std::size_t SystemForces::channel_count() const {
  std::size_t count = connections.size();
  for (const Body& body : bodies) count += body.forces.channel_count();
  return count;
}

std::vector<std::string> SystemForces::channel_names() const {
  std::vector<std::string> names;
  for (const Body& body : bodies)
    for (const std::string& name : body.forces.channel_names()) names.push_back(bodies.size() > 1 ? body.name + "." + name : name);
  for (const Connection& c : connections) names.push_back(c.name + "_power");
  return names;
}

void SystemForces::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& v,
                            Eigen::Ref<Eigen::VectorXd> f, double* channels) const {
  f.setZero();
  for (const Body& body : bodies) {
    Vector6d xb = Vector6d::Zero(), vb = Vector6d::Zero();
    for (int j = 0; j < 6; ++j)
      if (body.modes[static_cast<std::size_t>(j)] >= 0) xb[j] = x[body.modes[static_cast<std::size_t>(j)]], vb[j] = v[body.modes[static_cast<std::size_t>(j)]];
    const Vector6d fb = body.forces.evaluate(xb, vb, channels);
    if (channels) channels += body.forces.channel_count();
    for (int j = 0; j < 6; ++j)
      if (body.modes[static_cast<std::size_t>(j)] >= 0) f[body.modes[static_cast<std::size_t>(j)]] += fb[j];
  }
  for (const Connection& c : connections) {
    f.noalias() -= c.stiffness * x;
    f.noalias() -= c.damping * v;
    if (channels) *channels++ = v.dot(c.damping * v);
  }
}

Eigen::MatrixXd SystemForces::linear_stiffness() const {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(modes, modes);
  for (const Body& body : bodies)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (body.modes[static_cast<std::size_t>(i)] >= 0 && body.modes[static_cast<std::size_t>(j)] >= 0)
          k(body.modes[static_cast<std::size_t>(i)], body.modes[static_cast<std::size_t>(j)]) += body.forces.springs(i, j);
  for (const Connection& c : connections) k += c.stiffness;
  return k;
}

}  // namespace hydrobem::timedomain
