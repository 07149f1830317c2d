#pragma once
// What `hydrobem diagnose` hands a user and a script: the diagnosis (diagnosis/diagnosis.hpp)
// as JSON, and a report folder.
//
// JSON (spec/measured-data.md, "What a diagnosis reports"), the spec's keys exactly:
//   {"baseline": {"error": {mode: NRMSE}, "metric": "nrmse"},
//    "findings": [{"cause", "parameters": {name: value}, "uncertainty": {name: one standard
//                  error}, "error_after": {mode: held-out NRMSE}, "evidence"}],
//    "cause": "viscous_roll_damping" | ... | "none"}
// plus keys a script reading the spec's form never meets (extra keys are allowed):
//   "candidates": every candidate fit of every pass, [{"pass" (1 = on the plain model),
//                 "base" [causes fixed in that pass], "cause", "parameters", "uncertainty",
//                 "units" {name: unit}, "error_after", "held_out_error", "aic", "significant",
//                 "applicable", "at_bound" [{"parameter", "value", "bound"}: fitted parameters
//                 at a bound of their range, which rejects the candidate], "explains_nothing"
//                 [{"mode", "before", "after"}: the held-out NRMSE of every mode the candidate
//                 improves when none of them falls below 0.95, which rejects it too], "evidence"}]
//   "skipped_start_s": s left out of the errors at each record's start
//   "warnings":   [text]
// Parameter values are SI with the units of diagnosis/cause.hpp (angles in deg as there);
// a non-finite uncertainty (not estimable) is left out of "uncertainty", any other non-finite
// number is written as null, and so are an inapplicable candidate's held-out error and AIC.
//
// The report folder (every file atomically, core/atomic_file.hpp):
//   report.md                    baseline error per mode; every candidate of every pass with its
//                                parameters +- one standard error, held-out error, AIC and
//                                whether it passed the selection rule (or which parameter
//                                ended at its bound, which modes it improves without
//                                explaining them); the named cause, the gain
//                                (baseline -> extended, per mode); how causes were selected
//   diagnosis.json               to_json above
//   candidates.csv               one row per candidate and parameter (long form; at_bound: the
//                                bound the parameter ended at, empty when inside its range;
//                                explains_nothing: the candidate's modes of rule (e), ';'-separated)
//   diagnosis_<run>.svg          per run and measured mode: measured, plain-model and extended
//                                responses (m, deg), each with its linear trend removed when the
//                                misfit removes it (DiagnosisOptions::misfit.detrend)
//   diagnosis_<run>_spectra.svg  their single-sided amplitude spectra 2 |Y_k| / N (m, deg;
//                                amplitude_spectrum of experiments/spectral.hpp)
//                                against omega (rad/s), experiments/spectral.hpp's DFT
//   extended_simulation.toml     the extended model as a `hydrobem simulate` file
//                                (timedomain/simulation_file.hpp) replaying the first run from
//   extended_<run>_gauge.csv     its gauge record (t_s, eta_m). Model causes are in [damping]
//                                (viscous), [body] (inertia) and [springs] (GM as C44, C55;
//                                horizontal restoring);
//                                heading_offset goes into waves.heading; wave_gauge_gain divides
//                                the written record (the true elevation is the reading / gain).
//                                The others act on what the format cannot state (the time axis
//                                of the gauge, per-frequency headings, the passing ship's
//                                suction, the motion sensor's axes): a commented "[diagnosis]"
//                                block at the top of the file lists them with their values.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "diagnosis/experiments_types.hpp"
#include "diagnosis/diagnosis.hpp"

namespace hydrobem::diagnosis {

nlohmann::json to_json(const Diagnosis& diagnosis);

// "b44_linear = 1.2e8 ± 3e6 N m s/rad"; the suction gain with the slender-body theory's value beside it.
std::string parameter_text(const FittedParameter& parameter);

// Writes the report folder above (created if absent); returns the files written. `options` must
// be those the diagnosis ran with (gauge, heading, replay and misfit settings of the plots).
std::vector<std::filesystem::path> write_report(const Diagnosis& diagnosis, const Experiment& experiment,
                                                const ShipModel& ship, const std::filesystem::path& folder,
                                                const DiagnosisOptions& options = {});

}  // namespace hydrobem::diagnosis
