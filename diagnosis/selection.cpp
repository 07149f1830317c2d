#include "diagnosis/selection.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace hydrobem::diagnosis {
namespace {

// The continued fraction of I_x(a, b) by the modified Lentz method (Numerical Recipes, sec. 6.4).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300, epsilon = 1e-15;
  auto guard = [](double v) { return std::abs(v) < tiny ? tiny : v; };
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 / guard(1.0 - qab * x / qap), h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 / guard(1.0 + aa * d), c = guard(1.0 + aa / c), h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 / guard(1.0 + aa * d), c = guard(1.0 + aa / c);
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < epsilon) break;
  }
  return h;
}

// The regularised incomplete beta function I_x(a, b).
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  return x < (a + 1.0) / (a + b + 2.0) ? front * beta_continued_fraction(a, b, x) / a
                                       : 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

std::string percent(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * v << " %";
  return s.str();
}

}  // namespace

double student_t_cdf(double t, double dof) {
  HYDROBEM_VERIFY(dof > 0.0, "degrees of freedom " << dof);
  const double tail = 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double dof) {
  HYDROBEM_VERIFY(p > 0.0 && p < 1.0, "probability " << p);
  if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<UnexplainedMode> modes_explaining_nothing(const std::map<Mode, double>& base,
                                                      const std::map<Mode, double>& extended) {
  std::vector<UnexplainedMode> improved;
  for (const auto& [mode, after] : extended) {
    const auto found = base.find(mode);
    HYDROBEM_VERIFY(found != base.end(), "no held-out error of the model extended in " << to_string(mode));
    const double before = found->second;
    if (!(after < (1.0 - kLoweredModeFraction) * before)) continue;
    if (after < kExplainsNothingNrmse) return {};  // it explains some of a mode it improves
    improved.push_back({mode, before, after});
  }
  return improved;
}

double t_threshold(const SelectionRule& rule, int repeats) {
  return student_t_quantile(1.0 - rule.significance / std::max(rule.candidates, 1), static_cast<double>(repeats) - 1.0);
}

std::vector<WorsenedMode> modes_made_worse(const std::vector<std::vector<double>>& base,
                                           const std::vector<std::vector<double>>& extended, const std::vector<Mode>& modes,
                                           const std::vector<double>& floors, double t_threshold) {
  HYDROBEM_VERIFY(base.size() == extended.size() && base.size() >= 2, "held-out errors of " << base.size() << " and "
                                                                                             << extended.size() << " repeats");
  const double n = static_cast<double>(base.size());
  std::vector<WorsenedMode> out;
  for (std::size_t j = 0; j < modes.size(); ++j) {
    double before = 0.0, after = 0.0, rise = 0.0;
    for (std::size_t i = 0; i < base.size(); ++i) {
      before += base[i][j] / n, after += extended[i][j] / n;
      rise += (extended[i][j] - base[i][j]) / n;
    }
    const double floor = floors[j];
    if (!(rise > std::max(floor, kLoweredModeFraction * before))) continue;
    double variance = 0.0;
    for (std::size_t i = 0; i < base.size(); ++i) variance += std::pow(extended[i][j] - base[i][j] - rise, 2) / (n - 1.0);
    const double standard_error = std::sqrt(variance / n);
    const double t = standard_error > 0.0 ? rise / standard_error : std::numeric_limits<double>::infinity();
    if (t > t_threshold) out.push_back({modes[j], before, after, floor, t});
  }
  return out;
}

SelectionOutcome select(const std::vector<double>& base, const std::vector<double>& extended,
                        const std::vector<double>& null_gains, const std::vector<ParameterAtBound>& at_bound,
                        const std::vector<UnexplainedMode>& explains_nothing, const SelectionRule& rule,
                        const std::vector<WorsenedMode>& worsened) {
  HYDROBEM_VERIFY(base.size() == extended.size() && base.size() >= 2, "held-out errors of " << base.size() << " and "
                                                                                             << extended.size() << " repeats");
  SelectionOutcome out;
  out.repeats = static_cast<int>(base.size());
  const double n = static_cast<double>(base.size());
  double base_mean = 0.0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const double d = base[i] - extended[i];
    out.mean_drop += d / n;
    base_mean += base[i] / n;
    out.wins += d > 0.0 ? 1 : 0;
  }
  double variance = 0.0;
  for (std::size_t i = 0; i < base.size(); ++i) variance += std::pow(base[i] - extended[i] - out.mean_drop, 2) / (n - 1.0);
  const double standard_error = std::sqrt(variance / n);
  out.t_statistic = standard_error > 0.0 ? out.mean_drop / standard_error
                                         : (out.mean_drop > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
  out.t_threshold = t_threshold(rule, out.repeats);
  out.relative_gain = base_mean > 0.0 ? out.mean_drop / base_mean : 0.0;
  out.floor = rule.minimum_relative_gain;
  for (double g : null_gains) out.floor = std::max(out.floor, 2.0 * g);
  const bool majority = 3 * out.wins > 2 * out.repeats;
  out.significant = majority && out.t_statistic > out.t_threshold && out.relative_gain > out.floor && at_bound.empty() &&
                    explains_nothing.empty() && worsened.empty();
  std::ostringstream s;
  s << std::setprecision(3) << "drop in " << out.wins << " of " << out.repeats << " repeats, t = " << out.t_statistic
    << (out.t_statistic > out.t_threshold ? " > " : " <= ") << out.t_threshold << ", gain " << percent(out.relative_gain)
    << (out.relative_gain > out.floor ? " > " : " <= ") << "floor " << percent(out.floor);
  for (std::size_t i = 0; i < at_bound.size(); ++i)
    s << (i == 0 ? "; rejected: " : ", ") << "parameter " << at_bound[i].name << " = " << at_bound[i].value << " at its bound "
      << at_bound[i].bound;
  if (!explains_nothing.empty()) {
    s << (at_bound.empty() ? "; rejected: " : "; ") << "explains none of the motion it improves (NRMSE >= " << kExplainsNothingNrmse
      << ':';
    for (std::size_t i = 0; i < explains_nothing.size(); ++i)
      s << (i == 0 ? " " : ", ") << to_string(explains_nothing[i].mode) << ' ' << explains_nothing[i].before << " -> "
        << explains_nothing[i].after;
    s << ')';
  }
  for (std::size_t i = 0; i < worsened.size(); ++i)
    s << (i == 0 ? (at_bound.empty() && explains_nothing.empty() ? "; rejected: " : "; ") : ", ") << "makes "
      << to_string(worsened[i].mode) << " worse beyond its noise: " << worsened[i].before << " -> " << worsened[i].after
      << ", floor " << worsened[i].floor;
  out.summary = s.str();
  return out;
}

}  // namespace hydrobem::diagnosis
