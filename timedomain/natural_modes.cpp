#include "timedomain/natural_modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/error.hpp"

namespace hydrobem::timedomain {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kTolerance = 1e-10;  // relative change of w

// A table matrix at w, linear between the samples (w within the table).
Eigen::MatrixXd interpolate(const RetardationFunctions& memory, const std::vector<Eigen::MatrixXd>& values, double w) {
  std::vector<double> omega;
  for (double x : memory.omega)
    if (x >= memory.table_omega_min && x <= memory.table_omega_max) omega.push_back(x);
  const auto upper = std::upper_bound(omega.begin(), omega.end(), w);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(upper - omega.begin()), 1, omega.size() - 1);
  const double s = (w - omega[k - 1]) / (omega[k] - omega[k - 1]);
  return (1.0 - s) * values[k - 1] + s * values[k];
}

// The modal h(w) = phi' (B + i w (A - A_inf)) phi and its slope on the table's segment at w.
std::pair<std::complex<double>, std::complex<double>> modal_transfer(const RetardationFunctions& memory, const Eigen::VectorXd& phi, double w) {
  const auto h = [&](double x) {
    const Eigen::MatrixXd a = interpolate(memory, memory.table_added_mass, x) - memory.added_mass_infinite;
    const Eigen::MatrixXd b = interpolate(memory, memory.table_damping, x);
    return std::complex<double>(phi.dot(b * phi), x * phi.dot(a * phi));
  };
  const double step = 1e-6 * w;
  return {h(w), (h(w + step) - h(w - step)) / (2.0 * step)};
}

std::complex<double> decay_root(const RetardationFunctions& memory, const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness,
                                const Eigen::VectorXd& phi, double omega_n) {
  const double m_inf = phi.dot((mass + memory.added_mass_infinite) * phi), c = phi.dot(stiffness * phi);
  std::complex<double> lambda(0.0, omega_n);
  for (int it = 0; it < kMaxIterations; ++it) {
    const double w = lambda.imag();
    if (w < memory.table_omega_min || w > memory.table_omega_max)
      throw NumericalError("the free-decay root's frequency " + std::to_string(w) + " rad/s lies outside the table");
    const auto [h, slope] = modal_transfer(memory, phi, w);
    const std::complex<double> h_eff = h - std::complex<double>(0.0, lambda.real()) * slope;
    // m_inf lambda^2 + h_eff lambda + c = 0: the root in the upper half plane.
    const std::complex<double> root = std::sqrt(h_eff * h_eff - 4.0 * m_inf * c);
    std::complex<double> next = (-h_eff + root) / (2.0 * m_inf);
    if (next.imag() < 0.0) next = (-h_eff - root) / (2.0 * m_inf);
    const bool converged = std::abs(next - lambda) <= kTolerance * std::abs(next);
    lambda = next;
    if (converged) return lambda;
  }
  throw NumericalError("the free-decay root did not converge in " + std::to_string(kMaxIterations) + " iterations");
}

}  // namespace

NaturalMode natural_mode(const RetardationFunctions& memory, const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness, int mode) {
  if (mode < 0 || mode > 5) throw InputError("", 0, "mode", "must lie in 0..5, not " + std::to_string(mode));
  NaturalMode result;
  result.mode = mode;
  const Eigen::MatrixXd c = 0.5 * (stiffness + stiffness.transpose());
  if (!(c(mode, mode) > 0.0)) throw NumericalError("mode " + std::to_string(mode + 1) + " has no restoring: no natural frequency");
  // Start from the 1-DOF estimate with the table's middle added mass.
  const Eigen::MatrixXd& a_mid = memory.table_added_mass[memory.table_added_mass.size() / 2];
  double w = std::sqrt(c(mode, mode) / (mass(mode, mode) + a_mid(mode, mode)));
  for (int it = 1; it <= kMaxIterations; ++it) {
    if (w < memory.table_omega_min || w > memory.table_omega_max) {
      std::ostringstream m;
      m << "the natural frequency of mode " << mode + 1 << " (" << w << " rad/s) lies outside the table (" << memory.table_omega_min
        << ".." << memory.table_omega_max << " rad/s)";
      throw NumericalError(m.str());
    }
    const Eigen::MatrixXd a = interpolate(memory, memory.table_added_mass, w);
    const Eigen::MatrixXd inertia = mass + 0.5 * (a + a.transpose());
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(c, 0.5 * (inertia + inertia.transpose()));
    Eigen::Index best = 0;
    double best_share = -1.0;
    for (Eigen::Index e = 0; e < eigen.eigenvalues().size(); ++e) {
      const Eigen::VectorXd phi = eigen.eigenvectors().col(e);
      const double share = std::abs(phi[mode] * (inertia * phi)[mode]) / phi.dot(inertia * phi);
      if (share > best_share && eigen.eigenvalues()[e] > 0.0) best_share = share, best = e;
    }
    const double next = std::sqrt(eigen.eigenvalues()[best]);
    result.shape = eigen.eigenvectors().col(best) / eigen.eigenvectors()(mode, best);
    result.iterations = it;
    const bool converged = std::abs(next - w) <= kTolerance * w;
    w = next;
    if (converged) {
      result.omega = w;
      result.period = 2.0 * std::numbers::pi / w;
      const Eigen::MatrixXd a_n = interpolate(memory, memory.table_added_mass, w);
      const Eigen::MatrixXd b_n = interpolate(memory, memory.table_damping, w);
      const Eigen::VectorXd& phi = result.shape;
      result.damping_ratio = phi.dot(b_n * phi) / (2.0 * w * phi.dot((mass + a_n) * phi));
      result.decay_root = decay_root(memory, mass, c, phi, w);
      result.decay_omega = std::abs(result.decay_root);
      result.decay_damping_ratio = -result.decay_root.real() / result.decay_omega;
      return result;
    }
  }
  throw NumericalError("the natural frequency of mode " + std::to_string(mode + 1) + " did not converge in " +
                       std::to_string(kMaxIterations) + " iterations");
}

}  // namespace hydrobem::timedomain
