#pragma once
// The external forces on a system of bodies (timedomain/cummins_stepper.hpp): each body's own
// (external_forces.hpp: springs, damping, moorings, fenders, current, wind) on its six modes, and
// the linear connections between bodies, a spring and a damper between a point of one body and a
// point of another as WEC-Sim's PTO (rao/body_connections.hpp gives their 6N x 6N matrices):
//
//   F = sum_b P_b' F_b(P_b x, P_b v) - sum_c (C_c x + B_c v),
//
// P_b picking body b's six modes out of the system's (a held body's are zero). A connection's
// channel is the power its damper absorbs, v' B_c v (W): c (e . d_dot)^2 >= 0 for a damper of
// constant c along e (rao/body_connections.hpp), so its mean over whole periods of a regular wave
// is the frequency domain's 0.5 w^2 c |e . (d_1 - d_2)|^2.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "timedomain/external_forces.hpp"

namespace hydrobem::timedomain {

struct SystemForces {
  struct Body {
    std::string name;  // prefixes its channels when there are several bodies
    ExternalForces forces;
    std::array<int, 6> modes{0, 1, 2, 3, 4, 5};  // the system's index of the body's mode j; -1: held
  };
  struct Connection {
    std::string name;           // its channel: "<name>_power"
    Eigen::MatrixXd stiffness;  // C_c, modes x modes of the system
    Eigen::MatrixXd damping;    // B_c
  };
  Eigen::Index modes = 6;
  std::vector<Body> bodies;
  std::vector<Connection> connections;

  // One body's forces on its six modes.
  static SystemForces one_body(ExternalForces forces);
  // One body on modes 0..5, no connection: the stepper's fixed-size path.
  bool is_one_body() const;
  // Each body's validate(), then the sizes: InputError naming the field.
  void validate() const;
  // Line tensions then fender forces (N) of each body in order, then each connection's power (W).
  std::size_t channel_count() const;
  std::vector<std::string> channel_names() const;
  // f = F(x, v) (modes each). When `channels` is not null it receives channel_count() values.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& v,
                Eigen::Ref<Eigen::VectorXd> f, double* channels) const;
  // The linear stiffness of the springs and connections (for the energy): modes x modes.
  Eigen::MatrixXd linear_stiffness() const;
};

}  // namespace hydrobem::timedomain
