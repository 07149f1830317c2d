#include "diagnosis/fit.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace hydrobem::diagnosis {
namespace {

struct Layout {
  std::vector<Cause> causes;
  std::vector<Eigen::Index> offsets;
  Eigen::Index size = 0;
};

Layout layout_of(const std::vector<Effect>& effects) {
  Layout l;
  for (const Effect& e : effects) {
    l.causes.push_back(e.cause);
    l.offsets.push_back(l.size);
    l.size += static_cast<Eigen::Index>(cause_parameters(e.cause).size());
  }
  return l;
}

std::vector<Effect> effects_of(const Layout& l, const Eigen::VectorXd& u) {
  std::vector<Effect> effects;
  for (std::size_t i = 0; i < l.causes.size(); ++i) {
    const auto count = static_cast<Eigen::Index>(cause_parameters(l.causes[i]).size());
    effects.push_back(effect_from_fitted(l.causes[i], u.segment(l.offsets[i], count)));
  }
  return effects;
}

Eigen::VectorXd all_residuals(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects) {
  Eigen::Index total = 0;
  for (int r : runs) total += model.residual_count(r);
  Eigen::VectorXd out(total);
  Eigen::Index offset = 0;
  for (int r : runs) {
    model.residuals(r, effects, out, offset);
    offset += model.residual_count(r);
  }
  return out;
}

}  // namespace

double effects_cost(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects) {
  return all_residuals(model, runs, effects).squaredNorm();
}

double effective_samples(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& effects) {
  double total = 0.0;
  for (int r : runs) {
    Eigen::VectorXd residual(model.residual_count(r));
    model.residuals(r, effects, residual, 0);
    const auto n = static_cast<Eigen::Index>(model.samples_used(r));
    for (std::size_t j = 0; j < model.modes().size(); ++j) {
      const ComplexVector bins = real_fft(residual.segment(static_cast<Eigen::Index>(j) * n, n), n);
      double sum = 0.0, sum_square = 0.0;
      for (std::size_t k = 1; k < bins.size(); ++k) {
        const double p = std::norm(bins[k]);
        sum += p, sum_square += p * p;
      }
      total += sum_square > 0.0 ? std::min(2.0 * sum * sum / sum_square, static_cast<double>(n)) : static_cast<double>(n);
    }
  }
  return total;
}

EffectsFit fit_effects(const ForwardModel& model, const std::vector<int>& runs, const std::vector<Effect>& start, bool grid_start,
                       FitOutput output) {
  HYDROBEM_VERIFY(!start.empty(), "no effect to fit");
  const Layout layout = layout_of(start);
  Eigen::VectorXd u(layout.size), scale(layout.size);
  for (std::size_t i = 0; i < start.size(); ++i) {
    const Eigen::VectorXd ui = fitted_from_effect(start[i]);
    u.segment(layout.offsets[i], ui.size()) = ui;
    scale.segment(layout.offsets[i], ui.size()) = cause_fit_setup(start[i].cause, model).scale;
  }
  const ResidualFunction residuals = [&](const Eigen::VectorXd& p) { return all_residuals(model, runs, effects_of(layout, p)); };
  if (grid_start) {
    // Parameter by parameter, each grid tried at the best values of the parameters before it.
    const CauseFitSetup setup = cause_fit_setup(start.back().cause, model);
    const Eigen::Index first = layout.offsets.back();
    const std::vector<Transform> t = transforms(start.back().cause);
    // A u^2 parameter at exactly 0 has no gradient: it starts from its grid's first value.
    for (std::size_t p = 0; p < setup.grids.size(); ++p)
      if (t[p] == Transform::Square && u[first + static_cast<Eigen::Index>(p)] == 0.0 && !setup.grids[p].empty())
        u[first + static_cast<Eigen::Index>(p)] = setup.grids[p].front();
    double best = residuals(u).squaredNorm();
    for (std::size_t p = 0; p < setup.grids.size(); ++p) {
      const Eigen::Index at = first + static_cast<Eigen::Index>(p);
      Eigen::VectorXd trial = u;
      for (double g : setup.grids[p]) {
        trial[at] = g;
        const double cost = residuals(trial).squaredNorm();
        if (cost < best) best = cost, u[at] = g;
      }
    }
  }
  // The parameters held (CauseFitSetup::fitted false) stay at their start values: the fit moves
  // the free ones only, v = u[free]. With `grid_start`, a cause whose setup names a first stage
  // (viscous damping: b_1 before b_1 and b_2 together, which only fix their combination B_eq and
  // make a long valley) is fitted in that stage first, from where the whole fit starts.
  std::vector<Eigen::Index> free, first_stage;
  for (std::size_t i = 0; i < start.size(); ++i) {
    const CauseFitSetup setup = cause_fit_setup(start[i].cause, model);
    const bool staged = grid_start && i + 1 == start.size() && !setup.first_stage.empty();
    for (std::size_t j = 0; j < setup.fitted.size(); ++j) {
      if (!setup.fitted[j]) continue;
      free.push_back(layout.offsets[i] + static_cast<Eigen::Index>(j));
      if (!staged || setup.first_stage[j]) first_stage.push_back(free.back());
    }
  }
  HYDROBEM_VERIFY(!free.empty(), "no parameter to fit");
  NonlinearFitOptions options;
  options.max_iterations = 40;
  options.tolerance = 1e-7;
  options.difference_step = 1e-4;
  // LM over the variables `which`, the others held at u's values; u takes the result.
  auto fit_over = [&](const std::vector<Eigen::Index>& which, bool covariance) {
    const Eigen::VectorXd held = u;
    auto expand = [&](const Eigen::VectorXd& v) {
      Eigen::VectorXd full = held;
      for (std::size_t k = 0; k < which.size(); ++k) full[which[k]] = v[static_cast<Eigen::Index>(k)];
      return full;
    };
    Eigen::VectorXd v(static_cast<Eigen::Index>(which.size())), v_scale(v.size());
    for (std::size_t k = 0; k < which.size(); ++k)
      v[static_cast<Eigen::Index>(k)] = u[which[k]], v_scale[static_cast<Eigen::Index>(k)] = scale[which[k]];
    const ResidualFunction free_residuals = [&](const Eigen::VectorXd& p) { return residuals(expand(p)); };
    options.covariance = covariance;
    const LeastSquaresFit fit = fit_nonlinear_least_squares(free_residuals, v, v_scale, options);
    u = expand(fit.parameters);
    return fit;
  };
  if (first_stage.size() < free.size()) fit_over(first_stage, false);
  const LeastSquaresFit fit = fit_over(free, output == FitOutput::WithUncertainty);
  const Eigen::VectorXd fitted = u;

  EffectsFit out;
  out.effects = effects_of(layout, fitted);
  out.converged = fit.converged;
  out.cost = fit.cost;
  for (int r : runs) out.residual_count += static_cast<double>(model.residual_count(r));
  if (output == FitOutput::ParametersOnly) return out;
  out.effective_samples = effective_samples(model, runs, out.effects);
  const double inflation = std::sqrt(out.residual_count / std::max(out.effective_samples, 1.0));
  Eigen::VectorXd u_errors = Eigen::VectorXd::Zero(layout.size);  // 0 for the parameters held
  for (std::size_t k = 0; k < free.size(); ++k) u_errors[free[k]] = fit.standard_errors[static_cast<Eigen::Index>(k)];
  out.standard_errors.resize(layout.size);
  for (std::size_t i = 0; i < start.size(); ++i) {
    const std::vector<Transform> t = transforms(layout.causes[i]);
    for (std::size_t j = 0; j < t.size(); ++j) {
      const Eigen::Index at = layout.offsets[i] + static_cast<Eigen::Index>(j);
      out.standard_errors[at] = inflation * u_errors[at] * std::abs(slope(t[j], fitted[at]));
    }
  }
  return out;
}

}  // namespace hydrobem::diagnosis
