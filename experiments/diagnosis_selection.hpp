#pragma once
// The noise rule of the diagnosis (experiments/diagnosis.hpp): when the held-out evidence that a
// cause improves the model is stronger than fitting noise would give. The rule does not know what
// is hidden in the data; it sees per-repeat held-out errors only.
//
// With n repeats, e_b(i) the held-out error of the model being extended on repeat i and e_c(i)
// that of the extension (each fitted without repeat i), d_i = e_b(i) - e_c(i). A candidate is
// significant when all of
//   (a) d_i > 0 in more than two thirds of the repeats (a clear majority);
//   (b) the one-sided t statistic mean(d) / (sd(d) / sqrt(n)) exceeds Student's t quantile of
//       n - 1 degrees of freedom at 1 - alpha / K (Bonferroni over the K candidates of the pass;
//       alpha = `significance`);
//   (c) the relative gain mean(d) / mean(e_b) exceeds the floor max(minimum_relative_gain,
//       2 max_s g_s), g_s the in-sample relative gain the same fit reaches on a null experiment s:
//       the measurement replaced by the model's prediction plus its residual with randomised
//       Fourier phases (Theiler et al. 1992, Physica D 58, 77-94; the same phases for every mode
//       of a run, Prichard & Theiler 1994, Phys. Rev. Lett. 73, 951), so that what the fit can
//       still explain is noise by construction.
#include <string>
#include <vector>

namespace hydrobem::experiments {

// Student's t distribution with `dof` > 0 degrees of freedom: P(T <= t), from the regularised
// incomplete beta function, P(T <= t) = 1 - I_{dof/(dof+t^2)}(dof/2, 1/2) / 2 for t >= 0
// (Abramowitz & Stegun 1964, eq. 26.5.27; I by Lentz's continued fraction, Press et al. 2007,
// Numerical Recipes 3rd ed., sec. 6.4).
double student_t_cdf(double t, double dof);
// The p-quantile (0 < p < 1), by bisection of the above.
double student_t_quantile(double p, double dof);

struct SelectionRule {
  double significance = 0.05;          // alpha before the Bonferroni correction
  double minimum_relative_gain = 0.01; // the floor's least value
  int candidates = 1;                  // K of the pass
};

struct SelectionOutcome {
  int wins = 0, repeats = 0;
  double mean_drop = 0.0, t_statistic = 0.0, t_threshold = 0.0;
  double relative_gain = 0.0, floor = 0.0;
  bool significant = false;
  std::string summary;  // "drop in 6 of 6 repeats, t = 12.3 > 4.0, gain 38 % > floor 1.0 %"
};

// `base` and `extended`: held-out errors per repeat (same length >= 2); `null_gains`: g_s.
SelectionOutcome select(const std::vector<double>& base, const std::vector<double>& extended,
                        const std::vector<double>& null_gains, const SelectionRule& rule);

}  // namespace hydrobem::experiments
