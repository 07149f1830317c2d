#include "timedomain/radiation_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/error.hpp"

namespace hydrobem::timedomain {
namespace {

constexpr double kAdmmTolerance = 1e-6;   // primal and dual residuals, relative
constexpr double kDroppedWeight = 1e-12;  // a term whose ||R_r|| is below this * the largest is dropped
constexpr int kPassivityGrid = 2000;      // frequencies of the dense passivity check

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  require_option(ok, "radiation." + field, value, rule);
}

// Modes coupled through the table's damping (the connected components of the pairs' graph).
std::vector<std::vector<int>> coupled_groups(const std::vector<ModePair>& pairs, int modes) {
  std::vector<int> group(static_cast<std::size_t>(modes), -1);
  std::vector<bool> active(static_cast<std::size_t>(modes), false);
  for (const ModePair& p : pairs) active[p.row] = active[p.col] = true;
  int count = 0;
  for (int start = 0; start < modes; ++start) {
    if (!active[start] || group[start] >= 0) continue;
    std::vector<int> stack{start};
    group[start] = count;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (const ModePair& p : pairs)
        for (auto [a, b] : {std::pair{p.row, p.col}, std::pair{p.col, p.row}})
          if (a == i && group[b] < 0) group[b] = count, stack.push_back(b);
    }
    ++count;
  }
  std::vector<std::vector<int>> groups(static_cast<std::size_t>(count));
  for (int i = 0; i < modes; ++i)
    if (group[i] >= 0) groups[static_cast<std::size_t>(group[i])].push_back(i);
  return groups;
}

// A term's pole and gain: phi(s) = (c / (s - p) + conj(c) / (s - conj(p))) / 2.
struct Pole {
  std::complex<double> pole, gain;
  std::complex<double> at(double w) const {
    const std::complex<double> s(0.0, w);
    return 0.5 * (gain / (s - pole) + std::conj(gain) / (s - std::conj(pole)));
  }
};

// Projection of a symmetric matrix on the positive semi-definite cone (Higham 1988, Linear
// Algebra Appl. 103, 103-118): negative eigenvalues set to zero.
Eigen::MatrixXd project_psd(const Eigen::MatrixXd& x) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (x + x.transpose()));
  return eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).asDiagonal() * eigen.eigenvectors().transpose();
}

double smallest_eigenvalue(const Eigen::MatrixXd& x) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (x + x.transpose()), Eigen::EigenvaluesOnly).eigenvalues()[0];
}

struct GroupFit {
  std::vector<Eigen::MatrixXd> weights;  // R_r, g x g
  Eigen::MatrixXd added_mass_infinite;   // g x g
};

// The weighted least-squares fit on the semi-definite cone of one group (header), by ADMM on
// minimise sum_ij f_ij(x_ij) + sum_r I(Z_r >= 0) subject to R_r = Z_r. Per matrix entry (i <= j)
// the unknowns are x = (R_1,ij .. R_N,ij, A_inf,ij); f_ij is a quadratic with normal matrix Q_ij
// and right-hand side q_ij. The x-step solves (Q_ij + rho P) x = q_ij + rho P (z - u), P the
// identity on the R part, with one Cholesky factor per entry.
GroupFit fit_group(const std::vector<int>& modes, const std::vector<double>& omega, const std::vector<Eigen::MatrixXcd>& data,
                   const std::vector<Eigen::MatrixXd>& weight, const std::vector<Pole>& poles, int iterations) {
  const auto g = static_cast<int>(modes.size());
  const auto n_terms = static_cast<Eigen::Index>(poles.size());
  const Eigen::Index unknowns = n_terms + 1;
  std::vector<Eigen::VectorXcd> basis(omega.size(), Eigen::VectorXcd(unknowns));
  for (std::size_t k = 0; k < omega.size(); ++k) {
    for (Eigen::Index r = 0; r < n_terms; ++r) basis[k][r] = poles[static_cast<std::size_t>(r)].at(omega[k]);
    basis[k][n_terms] = std::complex<double>(0.0, omega[k]);  // i w A_inf
  }
  struct Entry {
    int i, j;
    Eigen::MatrixXd normal;
    Eigen::VectorXd rhs;
    Eigen::VectorXd x;
  };
  std::vector<Entry> entries;
  double rho = 0.0;
  for (int i = 0; i < g; ++i)
    for (int j = i; j < g; ++j) {
      Entry e{i, j, Eigen::MatrixXd::Zero(unknowns, unknowns), Eigen::VectorXd::Zero(unknowns), {}};
      for (std::size_t k = 0; k < omega.size(); ++k) {
        const double w = weight[k](i, j);
        // |b^T x - h|^2 = x^T Re(conj(b) b^T) x - 2 x^T Re(conj(b) h) + |h|^2
        e.normal += w * (basis[k].conjugate() * basis[k].transpose()).real();
        e.rhs += w * (basis[k].conjugate() * data[k](i, j)).real();
      }
      rho += e.normal.diagonal().head(n_terms).mean();
      entries.push_back(std::move(e));
    }
  rho /= static_cast<double>(entries.size());
  // Each factor is built computed (a default-constructed Eigen::LLT leaves its info unset, and
  // moving one reads it: undefined behaviour that UBSan reports).
  std::vector<Eigen::LLT<Eigen::MatrixXd>> factors;
  factors.reserve(entries.size());
  for (Entry& e : entries) {
    Eigen::MatrixXd m = e.normal;
    m.diagonal().head(n_terms).array() += rho;
    factors.emplace_back(m);
    e.x = Eigen::VectorXd::Zero(unknowns);
  }
  std::vector<Eigen::MatrixXd> z(static_cast<std::size_t>(n_terms), Eigen::MatrixXd::Zero(g, g)), u = z, x = z;
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t n = 0; n < entries.size(); ++n) {
      Entry& e = entries[n];
      Eigen::VectorXd rhs = e.rhs;
      for (Eigen::Index r = 0; r < n_terms; ++r) rhs[r] += rho * (z[static_cast<std::size_t>(r)](e.i, e.j) - u[static_cast<std::size_t>(r)](e.i, e.j));
      e.x = factors[n].solve(rhs);
      for (Eigen::Index r = 0; r < n_terms; ++r) x[static_cast<std::size_t>(r)](e.i, e.j) = x[static_cast<std::size_t>(r)](e.j, e.i) = e.x[r];
    }
    double primal = 0.0, dual = 0.0, size = 0.0;
    for (std::size_t r = 0; r < z.size(); ++r) {
      const Eigen::MatrixXd previous = z[r];
      z[r] = project_psd(x[r] + u[r]);
      u[r] += x[r] - z[r];
      primal += (x[r] - z[r]).squaredNorm();
      dual += (z[r] - previous).squaredNorm();
      size += z[r].squaredNorm();
    }
    if (it > 10 && primal <= kAdmmTolerance * kAdmmTolerance * size && dual <= kAdmmTolerance * kAdmmTolerance * size) break;
  }
  GroupFit fit;
  fit.weights = z;  // exactly semi-definite (the projection)
  fit.added_mass_infinite = Eigen::MatrixXd::Zero(g, g);
  // A_inf for the final, projected weights: the least-squares value with R fixed.
  for (Entry& e : entries) {
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < omega.size(); ++k) {
      std::complex<double> model = 0.0;
      for (Eigen::Index r = 0; r < n_terms; ++r) model += z[static_cast<std::size_t>(r)](e.i, e.j) * basis[k][r];
      const double w = weight[k](e.i, e.j);
      // residual (data - model) against the i w basis: Im part only
      num += w * omega[k] * (data[k](e.i, e.j) - model).imag();
      den += w * omega[k] * omega[k];
    }
    fit.added_mass_infinite(e.i, e.j) = fit.added_mass_infinite(e.j, e.i) = num / den;
  }
  return fit;
}

}  // namespace

void StateSpaceOptions::validate() const {
  require(terms_per_decade >= 2 && terms_per_decade <= 40, "terms_per_decade", terms_per_decade, "must lie in 2..40");
  require(term_damping > 0.0 && term_damping < 1.0, "term_damping", term_damping, "must lie in (0, 1)");
  require(lowest_rate_factor > 0.0 && lowest_rate_factor <= 1.0, "lowest_rate_factor", lowest_rate_factor, "must lie in (0, 1]");
  require(max_rate_factor >= 1.0, "max_rate_factor", max_rate_factor, "must be >= 1");
  require(iterations >= 10, "iterations", iterations, "must be >= 10");
  require(warn_damping_error > 0.0, "warn_damping_error", warn_damping_error, "must be > 0");
  require(warn_added_mass_error > 0.0, "warn_added_mass_error", warn_added_mass_error, "must be > 0");
}

RadiationTerm::Factor RadiationTerm::factor() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (weights + weights.transpose()));
  const double largest = eigen.eigenvalues().cwiseAbs().maxCoeff();
  std::vector<Eigen::Index> kept;
  for (Eigen::Index c = 0; c < eigen.eigenvalues().size(); ++c)
    if (std::abs(eigen.eigenvalues()[c]) > kRankTolerance * largest) kept.push_back(c);
  Factor f{Eigen::MatrixXd(weights.rows(), static_cast<Eigen::Index>(kept.size())), Eigen::VectorXd(static_cast<Eigen::Index>(kept.size()))};
  for (std::size_t c = 0; c < kept.size(); ++c) {
    f.directions.col(static_cast<Eigen::Index>(c)) = eigen.eigenvectors().col(kept[c]);
    f.strengths[static_cast<Eigen::Index>(c)] = eigen.eigenvalues()[kept[c]];
  }
  return f;
}

std::size_t RadiationStateSpace::size() const {
  std::size_t states = 0;
  for (const RadiationTerm& t : terms) states += static_cast<std::size_t>(t.factor().strengths.size());
  return states;
}

Eigen::MatrixXcd RadiationStateSpace::transfer(double omega) const {
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(modes, modes);
  const std::complex<double> s(0.0, omega);
  for (const RadiationTerm& t : terms) {
    // (c / (s - p) + conj(c) / (s - conj(p))) / 2 = phi(s)
    const std::complex<double> phi = 0.5 * (t.gain / (s - t.pole) + std::conj(t.gain) / (s - std::conj(t.pole)));
    for (std::size_t a = 0; a < t.modes.size(); ++a)
      for (std::size_t b = 0; b < t.modes.size(); ++b)
        h(t.modes[a], t.modes[b]) += t.weights(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) * phi;
  }
  return h;
}

double RadiationStateSpace::fastest_pole() const {
  double fastest = 0.0;
  for (const RadiationTerm& t : terms) fastest = std::max(fastest, std::abs(t.pole));
  return fastest;
}

std::string RadiationStateSpace::brief_report() const {
  std::ostringstream report;
  report << size() << " radiation states (" << terms.size() << " band-pass terms in " << groups.size()
         << " mode groups), passive (min eigenvalue of the scaled B_fit(w) " << passivity_margin << "); B(w) error <= "
         << 100.0 * worst_damping_error << "% of the diagonal, A(w) error <= " << 100.0 * worst_added_mass_error << "%";
  return report.str();
}

std::vector<Eigen::MatrixXd> fit_weights(const RetardationFunctions& memory, const std::optional<FitBody>& body, double cap) {
  std::vector<double> omega;
  for (double w : memory.omega)
    if (w >= memory.table_omega_min && w <= memory.table_omega_max) omega.push_back(w);
  const std::size_t n = omega.size();
  if (n != memory.table_damping.size() || n != memory.table_added_mass.size())
    throw NumericalError("the radiation memory carries no table A(w), B(w) to weight (internal: " + std::to_string(n) + " vs " +
                         std::to_string(memory.table_damping.size()) + ")");
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(memory.modes);
  for (const Eigen::MatrixXd& b : memory.table_damping) beta = beta.cwiseMax(b.diagonal().cwiseAbs());
  // The weights' sensitivities (header): e_kij^2, before the cap.
  std::vector<Eigen::MatrixXd> sensitivity(n, Eigen::MatrixXd::Zero(memory.modes, memory.modes));
  if (body && body->excitation.size() == n) {
    const std::complex<double> i_unit(0.0, 1.0);
    std::vector<Eigen::MatrixXcd> inverse(n), response(n);
    Eigen::VectorXd peak = Eigen::VectorXd::Zero(memory.modes);
    for (std::size_t k = 0; k < n; ++k) {
      const double w = omega[k];
      const Eigen::MatrixXcd z = (body->stiffness - w * w * (body->mass + memory.table_added_mass[k])).cast<std::complex<double>>() +
                                 i_unit * w * (memory.table_damping[k] + body->damping).cast<std::complex<double>>();
      inverse[k] = z.inverse();
      response[k] = inverse[k] * body->excitation[k];
      peak = peak.cwiseMax(response[k].cwiseAbs().rowwise().maxCoeff());
    }
    const double noise = kNoiseResponse * peak.maxCoeff();
    for (std::size_t k = 0; k < n; ++k)
      for (Eigen::Index h = 0; h < response[k].cols(); ++h)
        for (int m = 0; m < memory.modes; ++m) {
          const double xi_m = std::abs(response[k](m, h));
          if (!(xi_m >= 0.05 * peak[m]) || xi_m == 0.0 || peak[m] < noise) continue;
          for (int i = 0; i < memory.modes; ++i)
            for (int j = 0; j < memory.modes; ++j) {
              const double e = omega[k] * std::sqrt(beta[i] * beta[j]) *
                               (std::abs(inverse[k](m, i)) * std::abs(response[k](j, h)) +
                                std::abs(inverse[k](m, j)) * std::abs(response[k](i, h))) / xi_m;
              sensitivity[k](i, j) = std::max(sensitivity[k](i, j), e * e);
            }
        }
  } else if (body) {
    // s_ki = beta_i w / |Z_ii(w)|, the diagonal sensitivity, and e_kij^2 = s_ki s_kj.
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::VectorXd s(memory.modes);
      for (int i = 0; i < memory.modes; ++i) {
        const double w = omega[k];
        const std::complex<double> z(body->stiffness(i, i) - w * w * (body->mass(i, i) + memory.table_added_mass[k](i, i)),
                                     w * (memory.table_damping[k](i, i) + body->damping(i, i)));
        s[i] = beta[i] * w / std::max(std::abs(z), std::numeric_limits<double>::min());
      }
      sensitivity[k] = s * s.transpose();
    }
  }

  for (Eigen::MatrixXd& s : sensitivity) s = (1.0 + s.cwiseMin(cap).array()).matrix();
  return sensitivity;
}

RadiationStateSpace fit_radiation_state_space(const RetardationFunctions& memory, const StateSpaceOptions& options,
                                              const std::optional<FitBody>& body) {
  options.validate();
  RadiationStateSpace model;
  model.modes = memory.modes;
  model.added_mass_infinite = Eigen::MatrixXd::Zero(memory.modes, memory.modes);
  model.groups = coupled_groups(memory.pairs, memory.modes);
  std::vector<double> omega;
  for (double w : memory.omega)
    if (w >= memory.table_omega_min && w <= memory.table_omega_max) omega.push_back(w);
  const std::size_t n = omega.size();
  if (n != memory.table_damping.size() || n != memory.table_added_mass.size())
    throw NumericalError("the radiation memory carries no table A(w), B(w) to fit (internal: " + std::to_string(n) + " vs " +
                         std::to_string(memory.table_damping.size()) + ")");

  // beta_i = max_w |B_ii|, the scale of mode i; the same for A.
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(memory.modes), alpha = beta;
  for (std::size_t k = 0; k < n; ++k) {
    beta = beta.cwiseMax(memory.table_damping[k].diagonal().cwiseAbs());
    alpha = alpha.cwiseMax(memory.table_added_mass[k].diagonal().cwiseAbs());
  }
  const std::vector<Eigen::MatrixXd> weights = fit_weights(memory, body, kMaxSensitivity);

  // The poles: a geometric grid from lowest_rate_factor w_1 to max_rate_factor w_N.
  const double w_low = options.lowest_rate_factor * memory.table_omega_min;
  const double w_high = options.max_rate_factor * memory.table_omega_max;
  const int count = std::max(2, static_cast<int>(std::ceil(options.terms_per_decade * std::log10(w_high / w_low))) + 1);
  std::vector<double> w0(static_cast<std::size_t>(count));
  for (int r = 0; r < count; ++r) w0[static_cast<std::size_t>(r)] = w_low * std::pow(w_high / w_low, static_cast<double>(r) / (count - 1));
  const double zeta = options.term_damping;
  std::vector<Pole> poles;
  for (double w : w0) {
    const std::complex<double> p = w * std::complex<double>(-zeta, std::sqrt(1.0 - zeta * zeta));
    poles.push_back({p, 4.0 * zeta * w * p / (p - std::conj(p))});  // band-pass (header)
  }

  // beta-scaled Frobenius norm of a term's weights, so that terms of different groups compare.
  const auto scaled_norm = [&beta](const RadiationTerm& t) {
    double sum = 0.0;
    for (std::size_t a = 0; a < t.modes.size(); ++a)
      for (std::size_t b = 0; b < t.modes.size(); ++b) {
        const double scale = beta[t.modes[a]] * beta[t.modes[b]];
        if (scale > 0.0) sum += std::pow(t.weights(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)), 2) / scale;
      }
    return std::sqrt(sum);
  };
  std::vector<RadiationTerm> terms;
  for (const std::vector<int>& modes : model.groups) {
    const auto g = static_cast<Eigen::Index>(modes.size());
    std::vector<Eigen::MatrixXcd> data(n, Eigen::MatrixXcd(g, g));
    std::vector<Eigen::MatrixXd> weight(n, Eigen::MatrixXd(g, g));
    for (std::size_t k = 0; k < n; ++k)
      for (Eigen::Index a = 0; a < g; ++a)
        for (Eigen::Index b = 0; b < g; ++b) {
          const int i = modes[static_cast<std::size_t>(a)], j = modes[static_cast<std::size_t>(b)];
          // The symmetric part of B + i w A (the model is symmetric).
          const double bij = 0.5 * (memory.table_damping[k](i, j) + memory.table_damping[k](j, i));
          const double aij = 0.5 * (memory.table_added_mass[k](i, j) + memory.table_added_mass[k](j, i));
          // Fitted in the scaled form S H S, S = diag(1/sqrt(beta_i)) (congruence keeps R_r >= 0), so
          // that every entry's error counts relative to its diagonals and the ADMM's penalty suits all.
          data[k](a, b) = std::complex<double>(bij, omega[k] * aij) / std::sqrt(beta[i] * beta[j]);
          weight[k](a, b) = weights[k](i, j);
        }
    const GroupFit fit = fit_group(modes, omega, data, weight, poles, options.iterations);
    Eigen::VectorXd unscale(g);
    for (Eigen::Index a = 0; a < g; ++a) unscale[a] = std::sqrt(beta[modes[static_cast<std::size_t>(a)]]);
    const Eigen::MatrixXd a_inf = unscale.asDiagonal() * fit.added_mass_infinite * unscale.asDiagonal();
    for (Eigen::Index a = 0; a < g; ++a)
      for (Eigen::Index b = 0; b < g; ++b)
        model.added_mass_infinite(modes[static_cast<std::size_t>(a)], modes[static_cast<std::size_t>(b)]) = a_inf(a, b);
    for (std::size_t r = 0; r < poles.size(); ++r)
      terms.push_back({poles[r].pole, poles[r].gain, modes, unscale.asDiagonal() * fit.weights[r] * unscale.asDiagonal()});
  }
  // Drop the terms the fit left (near) zero.
  double largest = 0.0;
  for (const RadiationTerm& t : terms) largest = std::max(largest, scaled_norm(t));
  for (RadiationTerm& t : terms)
    if (scaled_norm(t) > kDroppedWeight * largest) model.terms.push_back(std::move(t));
  // Modes no group covers keep the table's (or Ogilvie's) A_inf, symmetrised: A_inf is symmetric
  // (Green's theorem; Newman 1977, Marine Hydrodynamics, sec. 4.17), the table's off-group entries
  // are its noise (~1e-8 of the diagonal), and a symmetric M + A_inf keeps the stepper's energy bound.
  for (int i = 0; i < memory.modes; ++i)
    for (int j = 0; j < memory.modes; ++j) {
      const bool fitted = std::any_of(model.groups.begin(), model.groups.end(), [&](const std::vector<int>& m) {
        return std::find(m.begin(), m.end(), i) != m.end() && std::find(m.begin(), m.end(), j) != m.end();
      });
      if (!fitted) model.added_mass_infinite(i, j) = 0.5 * (memory.added_mass_infinite(i, j) + memory.added_mass_infinite(j, i));
    }

  // Quality against the table, at its frequencies.
  const Eigen::VectorXd inverse_sqrt_beta =
      beta.unaryExpr([](double b) { return b > 0.0 ? 1.0 / std::sqrt(b) : 0.0; });
  model.table_passivity_margin = std::numeric_limits<double>::infinity();
  std::vector<double> damping_error(memory.pairs.size(), 0.0), added_mass_error(memory.pairs.size(), 0.0);
  std::vector<double> not_passive;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::MatrixXd scaled_table = inverse_sqrt_beta.asDiagonal() * memory.table_damping[k] * inverse_sqrt_beta.asDiagonal();
    const double table_margin = smallest_eigenvalue(scaled_table);
    model.table_passivity_margin = std::min(model.table_passivity_margin, table_margin);
    const bool passive_here = table_margin >= -options.warn_damping_error;
    if (!passive_here) not_passive.push_back(omega[k]);
    const Eigen::MatrixXcd h = model.transfer(omega[k]);
    for (std::size_t p = 0; p < memory.pairs.size(); ++p) {
      const auto [i, j] = memory.pairs[p];
      const double a_fit = model.added_mass_infinite(i, j) + h(i, j).imag() / omega[k];
      const double b_scale = std::sqrt(std::max(beta[i] * beta[j], std::numeric_limits<double>::min()));
      const double a_scale = std::sqrt(std::max(alpha[i] * alpha[j], std::numeric_limits<double>::min()));
      if (passive_here) damping_error[p] = std::max(damping_error[p], std::abs(h(i, j).real() - memory.table_damping[k](i, j)) / b_scale);
      added_mass_error[p] = std::max(added_mass_error[p], std::abs(a_fit - memory.table_added_mass[k](i, j)) / a_scale);
    }
  }
  for (std::size_t p = 0; p < memory.pairs.size(); ++p) {
    model.fits.push_back({memory.pairs[p], damping_error[p], added_mass_error[p]});
    model.worst_damping_error = std::max(model.worst_damping_error, damping_error[p]);
    model.worst_added_mass_error = std::max(model.worst_added_mass_error, added_mass_error[p]);
    const auto [i, j] = memory.pairs[p];
    if (damping_error[p] > options.warn_damping_error || added_mass_error[p] > options.warn_added_mass_error) {
      std::ostringstream w;
      w << "passive fit of H_" << i + 1 << j + 1 << " misses the table's B(w) by " << 100.0 * damping_error[p]
        << "% of sqrt(max|B_ii| max|B_jj|) (tolerance " << 100.0 * options.warn_damping_error << "%) and A(w) by "
        << 100.0 * added_mass_error[p] << "% of sqrt(max|A_ii| max|A_jj|) (tolerance " << 100.0 * options.warn_added_mass_error << "%)";
      model.warnings.push_back(w.str());
    }
  }
  if (!not_passive.empty()) {
    std::ostringstream w;
    w << "the table's B(w) is not positive semi-definite at " << not_passive.size() << " of its " << n
      << " frequencies (first " << not_passive.front() << " rad/s; smallest eigenvalue of diag(1/sqrt(max|B_ii|)) B diag(...) = "
      << model.table_passivity_margin << "), likely irregular frequencies or numerical noise: the passive model does not follow it there";
    model.warnings.push_back(w.str());
  }
  for (int i = 0; i < memory.modes; ++i) {
    const double table_value = memory.added_mass_infinite(i, i);
    if (alpha[i] > 0.0 && std::abs(model.added_mass_infinite(i, i) - table_value) > options.warn_added_mass_error * alpha[i]) {
      std::ostringstream w;
      w << "the fitted A_inf," << i + 1 << i + 1 << " = " << model.added_mass_infinite(i, i) << " differs from the "
        << (memory.added_mass_infinite.isApprox(memory.added_mass_infinite_ogilvie) ? "Ogilvie" : "table's") << " value "
        << table_value << " by " << 100.0 * std::abs(model.added_mass_infinite(i, i) - table_value) / alpha[i]
        << "% of max|A_" << i + 1 << i + 1 << "| (tolerance " << 100.0 * options.warn_added_mass_error << "%)";
      model.warnings.push_back(w.str());
    }
  }
  // The construction's check: B_fit(w) >= 0 on a dense grid far beyond the table.
  model.passivity_margin = std::numeric_limits<double>::infinity();
  const double first = 1e-3 * memory.table_omega_min, last = 1e3 * memory.table_omega_max;
  for (int k = 0; k <= kPassivityGrid; ++k) {
    const double w = first * std::pow(last / first, static_cast<double>(k) / kPassivityGrid);
    const Eigen::MatrixXd b = model.transfer(w).real();
    model.passivity_margin = std::min(model.passivity_margin, smallest_eigenvalue(inverse_sqrt_beta.asDiagonal() * b * inverse_sqrt_beta.asDiagonal()));
  }
  return model;
}

}  // namespace hydrobem::timedomain
