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

constexpr int kPassivityGrid = 1000;  // frequencies of the dense passivity check

// diag(1 / sqrt(max_w |B_ii|)) over the table (0 for a mode without damping).
Eigen::VectorXd inverse_scale(const RetardationFunctions& memory) {
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(memory.modes);
  for (const Eigen::MatrixXd& b : memory.table_damping) beta = beta.cwiseMax(b.diagonal().cwiseAbs());
  return beta.unaryExpr([](double x) { return x > 0.0 ? 1.0 / std::sqrt(x) : 0.0; });
}

}  // namespace

Eigen::MatrixXcd RadiationConvolution::transfer(double omega) const {
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(modes, modes);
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
  model.modes = memory.modes;
  model.pairs = memory.pairs;
  // Symmetrised (radiation_state_space.cpp says why).
  model.added_mass_infinite = 0.5 * (memory.added_mass_infinite + memory.added_mass_infinite.transpose());
  model.memory_duration = memory.memory_duration;

  // The table's B on the semi-definite cone (header), in the scaled form S B S (a congruence).
  const Eigen::VectorXd s = inverse_scale(memory);
  RetardationFunctions passive = memory;
  for (Eigen::Index k = 0; k < passive.damping.rows(); ++k) {
    const double w = passive.omega[static_cast<std::size_t>(k)];
    // Every row, the power-law tail's too: its entries decay each with its own exponent, so that
    // above the table B can lose the semi-definiteness of its last row (the FPSO's -0.05 at
    // 6.1 rad/s, where the table ends at 6.0). B(0) = 0 is.
    if (w <= 0.0) continue;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(memory.modes, memory.modes);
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

  // B above the step grid's Nyquist frequency pi / dt is left out: the samples K(m dt) of the
  // whole B would fold it onto the frequencies below (the discrete transfer's aliases
  // B(2 pi m / dt +- w)); for our tanker at dt = 0.1 s the power-law tail above 31 rad/s added
  // 1.3e6 kg m^2/s, 2.4 % of B_44 at its roll resonance, to every frequency. Cut there (B falls
  // linearly to zero over the grid's last step, 2 %, beyond it), the samples' cosine series
  // reproduces B below pi / dt but for the memory's truncation.
  const double nyquist = std::numbers::pi / time_step;
  for (Eigen::Index k = 0; k < passive.damping.rows(); ++k)
    if (passive.omega[static_cast<std::size_t>(k)] > nyquist) passive.damping.row(k).setZero();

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
    : model_(model), history_(static_cast<std::size_t>(model.modes), Eigen::VectorXd::Zero(2 * (model.lags + 1))) {
  for (const ModePair& p : model.pairs) rows_.push_back(p.row), cols_.push_back(p.col);
  for (int c = 0; c < 2; ++c)
    for (std::size_t p = 0; p < rows_.size(); ++p) {
      // K((2 l + c + 1) dt / 2), l = 0 .. lags: every other sample from c + 1.
      const auto column = model.kernel.col(static_cast<Eigen::Index>(p));
      Eigen::VectorXd k(model.lags + 1);
      for (Eigen::Index l = 0; l <= model.lags; ++l) k[l] = column[2 * l + c + 1];
      shifted_[c].push_back(std::move(k));
    }
  velocity_ = Eigen::VectorXd::Zero(model.modes);
  for (auto& s : sum_) s = Eigen::VectorXd::Zero(model.modes);
}

void ConvolutionMemory::add_sample(Eigen::Index m, double scale, const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> out) const {
  const double* k = model_.kernel.data();
  const Eigen::Index stride = model_.kernel.rows();  // column-major: K(m, p) at m + p * stride
  for (std::size_t p = 0; p < rows_.size(); ++p) out[rows_[p]] += scale * k[m + static_cast<Eigen::Index>(p) * stride] * v[cols_[p]];
}

void ConvolutionMemory::lag_sum(int offset, Eigen::VectorXd& sum) const {
  // P_c(n) = sum_{l=1}^{min(n, lags)} w_l K((l + c) dt) xdot_{n-l}, w_n = 1/2 (the trapezoid's first node).
  const auto n = static_cast<Eigen::Index>(step_);
  const Eigen::Index last = std::min(n, model_.lags);
  sum.setZero();
  if (last < 1) return;
  const std::vector<Eigen::VectorXd>& kernel = shifted_[offset - 1];
  for (std::size_t p = 0; p < rows_.size(); ++p) {
    // Entry l of k is K((2 l + offset) dt / 2); entry l of the window at head_ is xdot_{n-l}.
    const Eigen::VectorXd& k = kernel[p];
    const Eigen::VectorXd& v = history_[static_cast<std::size_t>(cols_[p])];
    double value = k.segment(1, last).dot(v.segment(head_ + 1, last));
    if (last == n) value -= 0.5 * k[last] * v[head_ + last];
    sum[rows_[p]] += value;
  }
}

void ConvolutionMemory::begin_step(const Eigen::Ref<const Eigen::VectorXd>& velocity) {
  ++step_;
  // P_0(n) = P_1(n - 1) + w K(dt) xdot_{n-1}, w = 1/2 when n - 1 = 0 (the first node).
  if (step_ >= 1) {
    sum_[0] = sum_[2];
    add_sample(2, step_ == 1 ? 0.5 : 1.0, velocity_, sum_[0]);
  }
  const Eigen::Index length = model_.lags + 1;
  head_ = (head_ + length - 1) % length;
  for (int j = 0; j < model_.modes; ++j) history_[static_cast<std::size_t>(j)][head_] = history_[static_cast<std::size_t>(j)][head_ + length] = velocity[j];
  velocity_ = velocity;
  lag_sum(1, sum_[1]);
  lag_sum(2, sum_[2]);
}

void ConvolutionMemory::force(int half_steps, const Eigen::Ref<const Eigen::VectorXd>& stage_velocity, Eigen::Ref<Eigen::VectorXd> mu) const {
  HYDROBEM_VERIFY(half_steps >= 0 && half_steps <= 2 && step_ >= 0, "stage " << half_steps << " at step " << step_);
  const double dt = model_.time_step, c = 0.5 * half_steps;
  // mu = dt P_c + (dt / 2) K(c dt) xdot_n (n >= 1) + (c dt / 2) (K(c dt) xdot_n + K(0) xdot_stage).
  mu = dt * sum_[half_steps];
  const double last = (step_ >= 1 ? 0.5 * dt : 0.0) + 0.5 * c * dt;  // the weight of K(c dt) xdot_n
  if (last > 0.0) add_sample(half_steps, last, velocity_, mu);
  if (half_steps > 0) add_sample(0, 0.5 * c * dt, stage_velocity, mu);
}

}  // namespace hydrobem::timedomain

namespace hydrobem::timedomain {

Eigen::MatrixXd fitted_added_mass_infinite(const RadiationConvolution& model, const RetardationFunctions& memory,
                                           const std::vector<Eigen::MatrixXd>& weights) {
  std::vector<double> omega;
  for (double w : memory.omega)
    if (w >= memory.table_omega_min && w <= memory.table_omega_max) omega.push_back(w);
  HYDROBEM_VERIFY(omega.size() == memory.table_added_mass.size() && weights.size() == omega.size(),
                  omega.size() << " frequencies, " << memory.table_added_mass.size() << " tables, " << weights.size() << " weights");
  // Frequencies whose period fits in the memory (retardation.hpp's Kramers-Kronig check): below
  // them the truncated K cannot rebuild A.
  const double resolved = 2.0 * std::numbers::pi / model.memory_duration;
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(model.modes, model.modes), total = sum;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    if (omega[k] < resolved) continue;
    const Eigen::MatrixXd h = model.transfer(omega[k]).imag() / omega[k];
    // Ogilvie (1964) on the model: A_inf = A(w) - Im H(iw) / w, symmetrised.
    const Eigen::MatrixXd estimate = 0.5 * (memory.table_added_mass[k] + memory.table_added_mass[k].transpose() - h - h.transpose());
    // The sensitivity alone, e_kij^2 = W_kij - 1: no floor where the response does not depend on A.
    const Eigen::MatrixXd w = (0.5 * (weights[k] + weights[k].transpose()).array() - 1.0).cwiseMax(0.0).matrix();
    sum += w.cwiseProduct(estimate);
    total += w;
  }
  Eigen::MatrixXd fitted = model.added_mass_infinite;
  for (const ModePair& p : model.pairs)
    if (total(p.row, p.col) > 0.0) fitted(p.row, p.col) = fitted(p.col, p.row) = sum(p.row, p.col) / total(p.row, p.col);
  return fitted;
}

}  // namespace hydrobem::timedomain
