#pragma once
// Diagnosis: what the plain model gets wrong on an experiment's repeats, which cause
// (diagnosis/cause.hpp) explains it, the extended model and the gain (issue 8).
//
// 1. Baseline: the stated model replays every repeat from its gauge record (frequency domain,
//    experiments/replay.hpp); misfit per mode and repeat (experiments/misfit.hpp, NRMSE).
// 2. Candidates: each cause's parameters fitted (Levenberg-Marquardt, experiments/least_squares.hpp)
//    to the measured motions of the training repeats; held-out error by leave-one-repeat-out.
// 3. Selection: a cause is a finding only when its held-out gain beats what fitting noise gives
//    none of its fitted parameters ended at a bound of its range, and it explains some of the
//    motion it improves (the rule is stated in diagnosis/selection.hpp and in the
//    report's evidence); the best one is `cause`.
//    A second pass fits every remaining cause on top of the first finding (two causes at once).
// 4. Revisit: every finding of the final model is tested again against the model without it
//    (refitted without it, held out the same way); one the others make redundant is dropped.
//    With several findings, their parameters are reported as the final joint fit holds them.
//    `cause` is then the finding best supported alone (lowest held-out error of the first pass);
//    `alternatives` the first pass's significant candidates that the held-out repeats cannot tell
//    apart from it (paired one-sided t test of their difference below the threshold of (b)).
// The report's JSON form is spec/measured-data.md's (baseline, findings, cause).
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/cause.hpp"
#include "diagnosis/cause_fit_setup.hpp"
#include "diagnosis/selection.hpp"
#include "experiments/experiment_folder.hpp"
#include "experiments/misfit.hpp"
#include "experiments/replay.hpp"
#include "experiments/ship_model.hpp"

namespace hydrobem::diagnosis {

struct DiagnosisOptions {
  std::vector<Cause> candidates = all_causes();  // the causes to try
  int max_causes = 2;                 // passes: 1 = single causes only
  std::optional<std::string> gauge;   // default: the first gauge of each record with a position
  std::optional<double> heading_deg;  // default: each run's heading_deg
  FrequencyDomainReplayOptions replay;
  MisfitOptions misfit;               // detrend on by default (a free ship drifts)
  // When misfit.skip_start is 0: leave out each record's start, where the replay (at rest before
  // the record) and the ship (in waves before it) differ: four times the longest e-folding decay
  // time 2 (M + A)_jj / B_jj of heave, roll and pitch at their natural frequencies (radiation,
  // linear and linearised quadratic damping; the start's transient is then down to e^-4 = 2 % of
  // its amplitude), at most 40 % of the shortest record. A lightly damped roll (1.3 % of critical
  // at 12.7 s: 2 (M + A) / B = 155 s) needs records of 1800 s to be scored on its steady state:
  // scored on its transient, the replay's own start-up ringing reads as missing damping.
  bool skip_start_up = true;
  // The noise rule (diagnosis/selection.hpp):
  double significance = 0.05;          // one-sided, before the Bonferroni correction
  double minimum_relative_gain = 0.01; // least relative held-out gain a finding must bring
  int null_experiments = 2;            // phase-randomised surrogates per candidate (the floor)
  unsigned long long seed = 1;         // of the surrogates' phases
  void validate() const;              // InputError naming the field, its value and the rule
};

// Per mode (only the modes the records measured), e.g. NRMSE.
using ModeErrors = std::map<Mode, double>;

struct FittedParameter {
  std::string name, unit;
  double value = 0.0;
  double uncertainty = 0.0;  // one standard error
};

struct CandidateFit {
  std::vector<Effect> effects;                 // the finding's causes (one, or the earlier finding + this one)
  std::vector<FittedParameter> parameters;     // of the last effect (fitted on every repeat)
  ModeErrors error_after;                      // held-out, per mode
  double held_out_error = 0.0;                 // held-out score over all modes and repeats
  double aic = 0.0;                            // relative to the model it extends
  bool significant = false;                    // passed the noise rule
  std::vector<ParameterAtBound> at_bound;      // fitted parameters at a bound: rejected by rule (d)
  std::vector<UnexplainedMode> explains_nothing;  // every mode it improves left unexplained: rejected by rule (e)
  std::vector<WorsenedMode> worsened;          // modes made worse beyond their noise: rejected by rule (f)
  std::vector<double> held_out_by_repeat;      // held-out score per repeat
  bool applicable = true;                      // false: the experiment lacks what the cause needs
  std::string evidence;                        // one line, for the report
};

struct DiagnosisPass {
  std::vector<Effect> base;                    // fixed causes of this pass (empty in the first)
  ModeErrors base_error;                       // held-out error of `base`
  std::vector<CandidateFit> candidates;        // every candidate tried, best first
};

// A finding tested again in the final model (step 4).
struct Revisit {
  Cause cause = Cause::None;
  bool kept = true;
  std::string evidence;  // "without it: held-out 0.21 -> 0.35; drop in 5 of 5 repeats, t = ..."
};

struct Diagnosis {
  ModeErrors baseline;                         // plain model, every repeat
  ModeErrors noise_floor;                      // per mode, mean over the repeats (ForwardModel::noise_floor)
  std::string metric = "nrmse";
  double skipped_start = 0.0;                  // s left out at each record's start (skip_start_up)
  std::vector<DiagnosisPass> passes;
  std::vector<CandidateFit> findings;          // accepted, in the order found
  Cause cause = Cause::None;                   // the single best-supported finding
  std::vector<Cause> alternatives;             // not distinguishable from `cause` on the held-out repeats
  std::vector<Revisit> revisits;               // step 4, one per finding when there were several
  std::vector<Effect> extension;               // every kept finding's effect (the extended model)
  std::vector<std::string> warnings;
};

// Progress: (steps done, steps in all, the candidate just evaluated) for a terminal; never prints.
// Called from the thread that finished the step, one call at a time.
using DiagnosisProgress = std::function<void(int done, int total, const std::string& what)>;

Diagnosis diagnose(const Experiment& experiment, const ShipModel& ship, const DiagnosisOptions& options = {},
                   const DiagnosisProgress& progress = {});

// The motions the extended model predicts for one run, as its sensors would read them (samples x
// 6 on the record's grid, m and rad): for the report's plots and for replays of the extended model.
ReplayResult replay_extended(const ShipModel& ship, const Experiment& experiment, const Run& run,
                             const std::vector<Effect>& extension, const DiagnosisOptions& options = {});

}  // namespace hydrobem::diagnosis
