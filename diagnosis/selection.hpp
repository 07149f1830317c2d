#pragma once
// The noise rule of the diagnosis (diagnosis/diagnosis.hpp): when the held-out evidence that a
// cause improves the model is stronger than fitting noise would give, the fit stayed inside the
// cause's physical range, and the extension explains some of the motion it improves. The rule
// does not know what is hidden in the data; it sees per-repeat and per-mode held-out errors and
// which fitted parameters ended at a bound.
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
//       still explain is noise by construction;
//   (d) no parameter of the fit on all repeats ended at a bound of its range (a factor within
//       1 % of 1/4 or 4, a misalignment within 1 % of 45 deg; diagnosis/cause_fit_setup.hpp): such a fit explains the data only by
//       leaving the cause's physical range (a gauge gain of 4 switches the wave response off), so
//       whatever it gains is not evidence for the cause. The outcome's summary names each such
//       parameter ("parameter gauge_gain = 3.99 at its bound 4");
//   (e) the extension explains some of the motion it improves: a candidate is rejected when in
//       every mode whose held-out NRMSE it lowers (by more than kLoweredModeFraction, 1 %, of the
//       model extended's, so that a coupled mode nudged by 1e-4 does not count) its held-out NRMSE
//       stays at or above kExplainsNothingNrmse = 0.95. NRMSE^2 = 1 - 2 a r + a^2 for a
//       prediction of rms a times the measured one and correlation r with it, so NRMSE >= 0.95
//       means the extension explains less than 1 - 0.95^2 = 9.75 % of that mode's measured
//       variance, and it holds for every prediction smaller than 5 % of the measured rms,
//       whatever its phase (NRMSE >= 1 - a). Predicting no motion at all scores exactly 1. Such a
//       gain comes from shrinking a wrong prediction, not from predicting the right motion: a
//       viscous roll damping of 9e17 N m s/rad switches roll off (NRMSE 6.8 -> 1.00), a heading
//       37 deg off leaves every mode it improves worse than no motion (roll 6.8 -> 2.2), and
//       any such fit would gain as much whether or not its cause is present. The true causes of
//       the detection tests bring the best mode they improve to 0.035-0.12 (docs/diagnosis.md,
//       sec. 3 (e)).
//       The summary names the modes ("explains none of the motion it improves (NRMSE >= 0.95:
//       roll 6.8 -> 1)");
//   (f) no mode is made worse beyond its noise: the score (the rms over modes of NRMSE) can buy one
//       mode's gain with another's ruin (a heading 10 deg off took heave from NRMSE 0.037 to 0.537
//       and pitch from 0.032 to 0.523 while roll's 2.3 fell, and passed (a)-(c)). Per mode j, with
//       d_ij the rise of its held-out NRMSE on repeat i, the candidate is rejected when the mean
//       rise exceeds that mode's noise floor (ForwardModel::noise_floor: the NRMSE noise alone
//       leaves, so a rise beyond it is not noise; at least kLoweredModeFraction of the mode's error)
//       and is significant by the one-sided paired t test of (b) at the same threshold. Each mode is
//       tested on its own, so a mode's noise decides what counts as worse in it, not the others'.
//       The summary names the modes ("makes heave worse beyond its noise: 0.037 -> 0.537, floor 0.03").
#include <map>
#include <string>
#include <vector>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/cause_fit_setup.hpp"
#include "experiments/experiment_folder.hpp"

namespace hydrobem::diagnosis {

// Student's t distribution with `dof` > 0 degrees of freedom: P(T <= t), from the regularised
// incomplete beta function, P(T <= t) = 1 - I_{dof/(dof+t^2)}(dof/2, 1/2) / 2 for t >= 0
// (Abramowitz & Stegun 1964, eq. 26.5.27; I by Lentz's continued fraction, Press et al. 2007,
// Numerical Recipes 3rd ed., sec. 6.4).
double student_t_cdf(double t, double dof);
// The p-quantile (0 < p < 1), by bisection of the above.
double student_t_quantile(double p, double dof);

// Rule (e): a mode whose held-out NRMSE is at least this explains less than 9.75 % of its
// measured variance (see above).
inline constexpr double kExplainsNothingNrmse = 0.95;
// Rule (e): a mode counts as improved when the candidate lowers its held-out NRMSE by more than
// this fraction of the model extended's (1 %, as the default least gain of rule (c)).
inline constexpr double kLoweredModeFraction = 0.01;

// A mode whose held-out error a candidate lowered without explaining its motion (rule (e)).
struct UnexplainedMode {
  Mode mode = Mode::Surge;
  double before = 0.0;  // held-out NRMSE of the model extended
  double after = 0.0;   // held-out NRMSE of the extension
};

// Rule (e) from the held-out NRMSE per mode (mean over the repeats) of the model extended
// (`base`) and of the extension (`extended`, the same modes): the modes it improves when every
// one of them is unexplained, in `extended`'s order; empty when it explains some of a mode it
// improves, or improves none (then rule (c) decides).
std::vector<UnexplainedMode> modes_explaining_nothing(const std::map<Mode, double>& base,
                                                      const std::map<Mode, double>& extended);

struct SelectionRule;

// A mode that a candidate makes worse beyond its noise (rule (f)).
struct WorsenedMode {
  Mode mode = Mode::Surge;
  double before = 0.0, after = 0.0;  // mean held-out NRMSE over the repeats
  double floor = 0.0;                // the mode's noise floor
  double t_statistic = 0.0;          // of the paired rise
};

// Rule (f): `base` and `extended` the held-out NRMSE per repeat and mode (repeats x modes, in
// `modes` order), `floors` per mode, `t_threshold` the one-sided t quantile of (b).
std::vector<WorsenedMode> modes_made_worse(const std::vector<std::vector<double>>& base,
                                           const std::vector<std::vector<double>>& extended, const std::vector<Mode>& modes,
                                           const std::vector<double>& floors, double t_threshold);

// The one-sided threshold of (b) for `repeats` repeats: Student's t at 1 - alpha / K.
double t_threshold(const SelectionRule& rule, int repeats);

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
  // "drop in 6 of 6 repeats, t = 12.3 > 4.0, gain 38 % > floor 1.0 %", and when (d), (e) or (f)
  // fails "; rejected: parameter gauge_gain = 3.99 at its bound 4" and "; rejected: explains
  // none of the motion it improves (NRMSE >= 0.95: roll 6.8 -> 1)"
  std::string summary;
};

// `base` and `extended`: held-out errors per repeat (same length >= 2); `null_gains`: g_s;
// `at_bound`: the fit's parameters at a bound (parameters_at_bound of the fit on all repeats);
// `explains_nothing`: modes_explaining_nothing of the candidate's held-out errors per mode;
// `worsened`: modes_made_worse of them.
SelectionOutcome select(const std::vector<double>& base, const std::vector<double>& extended,
                        const std::vector<double>& null_gains, const std::vector<ParameterAtBound>& at_bound,
                        const std::vector<UnexplainedMode>& explains_nothing, const SelectionRule& rule,
                        const std::vector<WorsenedMode>& worsened = {});

}  // namespace hydrobem::diagnosis
