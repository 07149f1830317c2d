#include "timedomain/radiation_convolution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "core/error.hpp"

namespace hydrobem::timedomain {
namespace {

constexpr int kModes = 6;
constexpr int kPassivityGrid = 1000;  // frequencies of the dense passivity check

// diag(1 / sqrt(max_w |B_ii|)) over the table (0 for a mode without damping).
Eigen::VectorXd inverse_scale(const RetardationFunctions& memory) {
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(kModes);
  for (const Eigen::MatrixXd& b : memory.table_damping) beta = beta.cwiseMax(b.diagonal().cwiseAbs());
  return beta.unaryExpr([](double x) { return x > 0.0 ? 1.0 / std::sqrt(x) : 0.0; });
}

}  // namespace

Eigen::MatrixXcd RadiationConvolution::transfer(double omega) const {
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(kModes, kModes);
  for (Eigen::Index m = 0; m <= lags; ++m) {
    const double weight = m == 0 ? 0.5 * time_step : time_step;
    const std::complex<double> phase = std::polar(weight, -omega * time_step * static_cast<double>(m));
    for (std::size_t p = 0; p < pairs.size(); ++p) h(pairs[p].row, pairs[p].col) += kernel(2 * m, static_cast<Eigen::Index>(p)) * phase;
  }
  return h;
}

double largest_convolution_step(const RetardationFunctions& memory) { return std::numbers::pi / memory.table_omega_max; }

RadiationConvolution radiation_convolution(const RetardationFunctions& memory, double time_step) {
  if (memory.table_damping.empty()) throw NumericalError("the radiation memory carries no table B(w) to convolve");
  const double largest = largest_convolution_step(memory);
  if (!(time_step > 0.0 && time_step <= largest * (1.0 + 1e-12))) {
    std::ostringstream m;
    m << "value " << time_step << " s: the direct convolution needs 0 < time_step <= pi / w_N = " << largest
      << " s (the step grid's Nyquist frequency at or above the table's last frequency w_N = " << memory.table_omega_max
      << " rad/s, so that B(w) does not alias)";
    throw InputError("", 0, "simulation.time_step", m.str());
  }
  RadiationConvolution model;
  model.time_step = time_step;
  model.pairs = memory.pairs;
  // Symmetrised (radiation_state_space.cpp says why).
  model.added_mass_infinite = 0.5 * (memory.added_mass_infinite + memory.added_mass_infinite.transpose());
  model.memory_duration = memory.memory_duration;

  // The table's B on the semi-definite cone (header), in the scaled form S B S (a congruence).
  const Eigen::VectorXd s = inverse_scale(memory);
  RetardationFunctions passive = memory;
  for (Eigen::Index k = 0; k < passive.damping.rows(); ++k) {
    const double w = passive.omega[static_cast<std::size_t>(k)];
    if (w < memory.table_omega_min || w > memory.table_omega_max) continue;  // B(0) = 0 and the tail
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(kModes, kModes);
    for (std::size_t p = 0; p < passive.pairs.size(); ++p) b(passive.pairs[p].row, passive.pairs[p].col) = passive.damping(k, static_cast<Eigen::Index>(p));
    const Eigen::MatrixXd symmetric = s.asDiagonal() * (0.5 * (b + b.transpose())) * s.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(symmetric);
    if (eigen.eigenvalues().minCoeff() >= 0.0) continue;
    ++model.projected_frequencies;
    const Eigen::MatrixXd projected = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).asDiagonal() * eigen.eigenvectors().transpose();
    const Eigen::VectorXd unscale = s.unaryExpr([](double x) { return x > 0.0 ? 1.0 / x : 0.0; });
    // The antisymmetric part does no work (xdot' (B - B') xdot = 0) and is kept.
    const Eigen::MatrixXd result = unscale.asDiagonal() * projected * unscale.asDiagonal() + 0.5 * (b - b.transpose());
    for (std::size_t p = 0; p < passive.pairs.size(); ++p) passive.damping(k, static_cast<Eigen::Index>(p)) = result(passive.pairs[p].row, passive.pairs[p].col);
  }

  model.lags = static_cast<Eigen::Index>(std::floor(memory.memory_duration / time_step + 1e-9));
  const Eigen::Index samples = 2 * (model.lags + 1) + 1;
  model.kernel = Eigen::MatrixXd::Zero(samples, static_cast<Eigen::Index>(model.pairs.size()));
  for (Eigen::Index m = 0; m < samples; ++m) model.kernel.row(m) = passive.at(0.5 * time_step * static_cast<double>(m)).transpose();

  // The dense check of the discrete kernel's passivity, first table frequency to Nyquist.
  model.passivity_margin = std::numeric_limits<double>::infinity();
  const double first = memory.table_omega_min, last = std::numbers::pi / time_step;
  for (int k = 0; k <= kPassivityGrid; ++k) {
    const double w = first * std::pow(last / first, static_cast<double>(k) / kPassivityGrid);
    const Eigen::MatrixXd b = model.transfer(w).real();
    const Eigen::MatrixXd scaled = s.asDiagonal() * (0.5 * (b + b.transpose())) * s.asDiagonal();
    model.passivity_margin = std::min(model.passivity_margin, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled, Eigen::EigenvaluesOnly).eigenvalues()[0]);
  }
  return model;
}

ConvolutionMemory::ConvolutionMemory(const RadiationConvolution& model)
    : model_(model), history_(static_cast<std::size_t>(model.lags + 1), Eigen::Matrix<double, 6, 1>::Zero()) {
  for (const ModePair& p : model.pairs) rows_.push_back(p.row), cols_.push_back(p.col);
  for (auto& s : sum_) s.setZero();
}

Eigen::Matrix<double, 6, 1> ConvolutionMemory::sample(Eigen::Index m, const Eigen::Matrix<double, 6, 1>& v) const {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  const double* k = model_.kernel.data();
  const Eigen::Index stride = model_.kernel.rows();  // column-major: K(m, p) at m + p * stride
  for (std::size_t p = 0; p < rows_.size(); ++p) out[rows_[p]] += k[m + static_cast<Eigen::Index>(p) * stride] * v[cols_[p]];
  return out;
}

Eigen::Matrix<double, 6, 1> ConvolutionMemory::lag_sum(Eigen::Index offset) const {
  // P_c(n) = sum_{l=1}^{min(n, lags)} w_l K((l + c) dt) xdot_{n-l}, w_n = 1/2 (the trapezoid's first node).
  const auto n = static_cast<Eigen::Index>(step_);
  const Eigen::Index last = std::min(n, model_.lags);
  const std::size_t size = history_.size();
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
  for (Eigen::Index l = 1; l <= last; ++l) {
    const Eigen::Matrix<double, 6, 1>& v = history_[(head_ + static_cast<std::size_t>(l)) % size];
    const Eigen::Matrix<double, 6, 1> term = sample(2 * l + offset, v);
    sum += l == n ? 0.5 * term : term;
  }
  return sum;
}

void ConvolutionMemory::begin_step(const Eigen::Matrix<double, 6, 1>& velocity) {
  ++step_;
  const std::size_t size = history_.size();
  // P_0(n) = P_1(n - 1) + w K(dt) xdot_{n-1}, w = 1/2 when n - 1 = 0 (the first node).
  if (step_ >= 1) sum_[0] = sum_[2] + (step_ == 1 ? 0.5 : 1.0) * sample(2, previous_velocity_);
  head_ = (head_ + size - 1) % size;
  history_[head_] = velocity;
  previous_velocity_ = velocity;
  sum_[1] = lag_sum(1);
  sum_[2] = lag_sum(2);
}

Eigen::Matrix<double, 6, 1> ConvolutionMemory::force(int half_steps, const Eigen::Matrix<double, 6, 1>& stage_velocity) const {
  HYDROBEM_VERIFY(half_steps >= 0 && half_steps <= 2 && step_ >= 0, "stage " << half_steps << " at step " << step_);
  const double dt = model_.time_step, c = 0.5 * half_steps;
  const Eigen::Matrix<double, 6, 1>& v_n = history_[head_];
  const Eigen::Matrix<double, 6, 1> last = sample(half_steps, v_n);  // K(c dt) xdot_n
  Eigen::Matrix<double, 6, 1> mu = dt * sum_[half_steps];
  if (step_ >= 1) mu += 0.5 * dt * last;
  if (half_steps > 0) mu += 0.5 * c * dt * (last + sample(0, stage_velocity));
  return mu;
}

}  // namespace hydrobem::timedomain
