#include "panel/far_field.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <numeric>
#include <vector>

#include "core/error.hpp"

namespace hydrobem::panel {
namespace {
using Complex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr Complex kI(0.0, 1.0);

// The sums of every column of `potentials` (column k: the potential of mode modes[k]). On a panel
// (image) phi, n_j and n are constant and dE/dn = E (K n_z + i K d.n), so its part of H_j is
//     sum_q w_q (phi dE_q/dn - E_q n_j) = (phi (K n_z + i K d.n) - n_j) sum_q w_q E_q:
// one sum of E over the panel's quadrature points serves every mode.
Eigen::VectorXcd kochin_sums(const BoundarySurface& surface, const SymmetryGroup& group,
                             const Eigen::MatrixXcd& potentials, const std::vector<int>& modes,
                             double K, double theta) {
  const std::size_t count = modes.size();
  std::vector<int> classes(count);
  for (std::size_t k = 0; k < count; ++k) classes[k] = group.mode_class(modes[k]);
  const Eigen::Vector3d direction(std::cos(theta), std::sin(theta), 0.0);
  Eigen::VectorXcd H = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(count));
  for (std::size_t p = 0; p < surface.body.count(); ++p) {
    const Eigen::Index row = static_cast<Eigen::Index>(p);
    // phi and n_j are constant on a panel; E varies on it (2 x 2 Gauss rule).
    const QuadraturePoint* points = surface.body.points(p, 2);
    for (int m = 0; m < group.size(); ++m) {
      const Eigen::Vector3d n = group.reflect(surface.body.normal[p], m);
      Complex E_sum(0.0, 0.0);
      for (int q = 0; q < 4; ++q) {
        const Eigen::Vector3d x = group.reflect(points[q].point, m);
        E_sum += points[q].weight * std::exp(K * x.z() + kI * K * direction.dot(x));
      }
      const Complex dE_dn_over_E = K * n.z() + kI * K * direction.dot(n);
      for (std::size_t k = 0; k < count; ++k) {
        const Eigen::Index col = static_cast<Eigen::Index>(k);
        const double sign = group.character(classes[k], m);  // phi and n_j on image m
        H[col] += sign * (potentials(row, col) * dE_dn_over_E -
                          surface.mode_normal(row, modes[k])) * E_sum;
      }
    }
  }
  return H;
}

}  // namespace

Complex radiation_kochin_function(const BoundarySurface& surface, const SymmetryGroup& group,
                                  const Eigen::VectorXcd& phi, int mode, double K, double theta) {
  return kochin_sums(surface, group, phi, {mode}, K, theta)[0];
}

Eigen::VectorXcd radiation_kochin_functions(const BoundarySurface& surface,
                                            const SymmetryGroup& group,
                                            const Eigen::MatrixXcd& potentials, double K,
                                            double theta) {
  std::vector<int> modes(static_cast<std::size_t>(potentials.cols()));
  std::iota(modes.begin(), modes.end(), 0);
  return kochin_sums(surface, group, potentials, modes, K, theta);
}

Eigen::VectorXd far_field_damping(const BoundarySurface& surface, const SymmetryGroup& group,
                                  const Eigen::MatrixXcd& potentials, double omega, double rho,
                                  double g, int angles) {
  const double K = omega * omega / g;
  Eigen::MatrixXd flux(potentials.cols(), angles);  // |H_j(theta_a)|^2
#pragma omp parallel for schedule(dynamic, 1)
  for (int a = 0; a < angles; ++a) {
    const double theta = 2.0 * kPi * a / angles;
    flux.col(a) = radiation_kochin_functions(surface, group, potentials, K, theta).cwiseAbs2();
  }
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(potentials.cols());
  for (int a = 0; a < angles; ++a) sum += flux.col(a);
  return omega * rho * K / (4.0 * kPi) * sum * (2.0 * kPi / angles);
}

Eigen::VectorXd far_field_damping(const BoundarySurface& surface, const FrequencyResult& result,
                                  const SolverOptions& options) {
  HYDROBEM_VERIFY(!std::isfinite(options.depth),
                  "the energy-flux check is for deep water, not depth " << options.depth);
  return far_field_damping(surface, SymmetryGroup(surface.symmetry), result.radiation_potential,
                           result.omega, options.rho, options.g);
}

}  // namespace hydrobem::panel
