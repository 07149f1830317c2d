#include "diagnosis/report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/atomic_file.hpp"
#include "experiments/replay_workflow.hpp"
#include "experiments/spectral.hpp"
#include "rao/plots.hpp"

namespace hydrobem::diagnosis {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
constexpr std::size_t kMaxPlotPoints = 2000;  // per curve: a panel is ~300 px wide

Cause cause_of(const CandidateFit& fit) { return fit.effects.empty() ? Cause::None : fit.effects.back().cause; }

std::string cause_names(const std::vector<Effect>& effects) {
  std::string text;
  for (const Effect& e : effects) text += (text.empty() ? "" : " + ") + to_string(e.cause);
  return text.empty() ? "the plain model" : text;
}

nlohmann::json number_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

nlohmann::json errors_json(const ModeErrors& errors) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [mode, value] : errors) out[to_string(mode)] = number_or_null(value);
  return out;
}

nlohmann::json parameters_json(const CandidateFit& fit) {
  nlohmann::json out = nlohmann::json::object();
  for (const FittedParameter& p : fit.parameters) out[p.name] = number_or_null(p.value);
  return out;
}

nlohmann::json at_bound_json(const CandidateFit& fit) {
  nlohmann::json out = nlohmann::json::array();
  for (const ParameterAtBound& p : fit.at_bound) out.push_back({{"parameter", p.name}, {"value", p.value}, {"bound", p.bound}});
  return out;
}

nlohmann::json explains_nothing_json(const CandidateFit& fit) {
  nlohmann::json out = nlohmann::json::array();
  for (const UnexplainedMode& m : fit.explains_nothing)
    out.push_back({{"mode", to_string(m.mode)}, {"before", number_or_null(m.before)}, {"after", number_or_null(m.after)}});
  return out;
}

nlohmann::json worsened_json(const CandidateFit& fit) {
  nlohmann::json out = nlohmann::json::array();
  for (const WorsenedMode& m : fit.worsened)
    out.push_back({{"mode", to_string(m.mode)}, {"before", m.before}, {"after", m.after}, {"noise_floor", m.floor}});
  return out;
}

// candidates.csv's explains_nothing cell: the modes of rule (e), ';'-separated.
std::string explains_nothing_cell(const CandidateFit& fit) {
  std::string text;
  for (const UnexplainedMode& m : fit.explains_nothing) text += (text.empty() ? "" : ";") + to_string(m.mode);
  return text;
}

nlohmann::json uncertainty_json(const CandidateFit& fit) {
  nlohmann::json out = nlohmann::json::object();
  for (const FittedParameter& p : fit.parameters)
    if (std::isfinite(p.uncertainty)) out[p.name] = p.uncertainty;
  return out;
}

// The finding that names `cause` (the last one if several share it), or null.
const CandidateFit* finding_of(const Diagnosis& d, Cause cause) {
  const CandidateFit* found = nullptr;
  for (const CandidateFit& f : d.findings)
    if (cause_of(f) == cause) found = &f;
  return found;
}

std::string fixed(double value, int digits = 3) {
  if (!std::isfinite(value)) return "n/a";
  std::ostringstream s;
  s << std::setprecision(digits) << value;
  return s.str();
}

// The report's "significant" cell: yes, no, or no with the parameters at a bound (rule (d)) and
// the modes it improves without explaining them (rule (e)).
std::string significance_text(const CandidateFit& fit) {
  if (fit.significant) return "**yes**";
  std::vector<std::string> reasons;
  for (const ParameterAtBound& b : fit.at_bound) reasons.push_back(b.name + " at its bound " + fixed(b.bound));
  if (!fit.explains_nothing.empty()) {
    std::string unexplained = "explains nothing:";
    for (std::size_t i = 0; i < fit.explains_nothing.size(); ++i) {
      const UnexplainedMode& m = fit.explains_nothing[i];
      unexplained += (i == 0 ? " " : ", ") + to_string(m.mode) + " NRMSE " + fixed(m.before) + " -> " + fixed(m.after);
    }
    reasons.push_back(unexplained);
  }
  for (const WorsenedMode& m : fit.worsened)
    reasons.push_back("makes " + to_string(m.mode) + " worse: NRMSE " + fixed(m.before) + " -> " + fixed(m.after) + ", noise floor " +
                      fixed(m.floor));
  std::string text = "no";
  for (std::size_t i = 0; i < reasons.size(); ++i) text += (i == 0 ? " (" : "; ") + reasons[i];
  return reasons.empty() ? text : text + ")";
}

// Numbers for TOML: enough digits to round-trip, always with a '.' or exponent (a float).
std::string toml_number(double value) {
  std::ostringstream s;
  s << std::setprecision(12) << value;
  const std::string text = s.str();
  return text.find_first_of(".eEn") == std::string::npos ? text + ".0" : text;
}

std::string toml_vector(const Eigen::VectorXd& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + toml_number(v[i]);
  return text + "]";
}

std::string toml_matrix(const Matrix6d& m) {
  std::string text = "[\n";
  for (int i = 0; i < 6; ++i) text += "  " + toml_vector(m.row(i).transpose()) + (i < 5 ? ",\n" : "\n");
  return text + "]";
}


double display_scale(Mode mode) { return is_rotation(mode) ? 180.0 / kPi : 1.0; }
std::string display_unit(Mode mode) { return is_rotation(mode) ? "deg" : "m"; }

std::vector<double> thinned(const Eigen::VectorXd& v, double scale) {
  const Eigen::Index stride = std::max<Eigen::Index>(1, (v.size() + kMaxPlotPoints - 1) / static_cast<Eigen::Index>(kMaxPlotPoints));
  std::vector<double> out;
  for (Eigen::Index k = 0; k < v.size(); k += stride) out.push_back(v[k] * scale);
  return out;
}

// The three responses of one run that the plots show, each as the misfit sees it.
struct RunResponses {
  std::string name;
  double step = 0.0;
  std::vector<Mode> modes;
  Eigen::MatrixXd measured, baseline, extended;  // samples x 6 (m, rad); only `modes` filled
};

RunResponses responses_of(const Diagnosis& d, const Experiment& e, const ShipModel& ship, const Run& run,
                          const DiagnosisOptions& options) {
  RunResponses r;
  r.name = run.record.file.stem().string();
  r.step = run.record.step;
  const ReplayResult plain = replay_extended(ship, e, run, {}, options);
  const ReplayResult extended = replay_extended(ship, e, run, d.extension, options);
  const Eigen::Index n = static_cast<Eigen::Index>(run.record.samples);
  r.measured = r.baseline = r.extended = Eigen::MatrixXd::Zero(n, 6);
  auto prepared = [&](const Eigen::VectorXd& x) { return options.misfit.detrend ? remove_linear_trend(x) : x; };
  for (int i = 0; i < 6; ++i) {
    if (!run.record.has(mode_at(i))) continue;
    r.modes.push_back(mode_at(i));
    r.measured.col(i) = prepared(run.record.motion(mode_at(i)));
    r.baseline.col(i) = prepared(plain.motions.col(i).head(n));
    r.extended.col(i) = prepared(extended.motions.col(i).head(n));
  }
  return r;
}

std::string extended_label(const Diagnosis& d) { return d.extension.empty() ? "extended (no finding: plain)" : "extended: " + cause_names(d.extension); }

void write_time_plot(const Diagnosis& d, const RunResponses& r, const fs::path& path, bool detrended) {
  rao::PlotFigure figure;
  figure.title = r.name + ": measured, plain and extended model" + (detrended ? " (linear trends removed)" : "");
  figure.columns = 2;
  Eigen::VectorXd t(r.measured.rows());
  for (Eigen::Index k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) * r.step;
  const std::vector<double> time = thinned(t, 1.0);
  for (Mode mode : r.modes) {
    const double s = display_scale(mode);
    const int i = index(mode);
    rao::PlotPanel panel;
    panel.title = to_string(mode);
    panel.x_label = "t (s)";
    panel.y_label = to_string(mode) + " (" + display_unit(mode) + ")";
    panel.curves.push_back({"measured", time, thinned(r.measured.col(i), s), false});
    panel.curves.push_back({"plain model", time, thinned(r.baseline.col(i), s), true});
    panel.curves.push_back({extended_label(d), time, thinned(r.extended.col(i), s), false});
    figure.panels.push_back(std::move(panel));
  }
  rao::write_svg(figure, path);
}

// The amplitude spectrum (experiments/spectral.hpp) for omega_k in (0, omega_limit].
void amplitude_spectrum_below(const Eigen::VectorXd& x, double step, double omega_limit, std::vector<double>& omega,
                              std::vector<double>& amplitude) {
  const Eigen::Index n = x.size();
  const std::vector<double> all = amplitude_spectrum(x);
  omega.clear();
  amplitude.clear();
  for (Eigen::Index k = 1; k < static_cast<Eigen::Index>(all.size()); ++k) {
    const double w = bin_frequency(k, n, step);
    if (w > omega_limit) break;
    omega.push_back(w);
    amplitude.push_back(all[static_cast<std::size_t>(k)]);
  }
}

void write_spectrum_plot(const Diagnosis& d, const RunResponses& r, double omega_limit, const fs::path& path) {
  rao::PlotFigure figure;
  figure.title = r.name + ": amplitude spectra of measured, plain and extended model";
  figure.columns = 2;
  for (Mode mode : r.modes) {
    const double s = display_scale(mode);
    const int i = index(mode);
    rao::PlotPanel panel;
    panel.title = to_string(mode);
    panel.x_label = "omega (rad/s)";
    panel.y_label = "amplitude (" + display_unit(mode) + ")";
    auto curve = [&](const std::string& label, const Eigen::MatrixXd& m, bool dashed) {
      rao::PlotCurve c;
      c.label = label;
      c.dashed = dashed;
      amplitude_spectrum_below(m.col(i) * s, r.step, omega_limit, c.x, c.y);
      return c;
    };
    panel.curves.push_back(curve("measured", r.measured, false));
    panel.curves.push_back(curve("plain model", r.baseline, true));
    panel.curves.push_back(curve(extended_label(d), r.extended, false));
    figure.panels.push_back(std::move(panel));
  }
  rao::write_svg(figure, path);
}

void write_candidates_csv(const Diagnosis& d, const fs::path& path) {
  std::vector<Mode> modes;
  for (const auto& [mode, value] : d.baseline) modes.push_back(mode);
  write_file_atomically(path, [&](std::ostream& s) {
    s << "pass,base,cause,applicable,significant,held_out_error,aic,parameter,unit,value,uncertainty,at_bound,explains_nothing";
    for (Mode m : modes) s << ",error_after_" << to_string(m);
    s << '\n' << std::setprecision(8);
    for (std::size_t p = 0; p < d.passes.size(); ++p) {
      const DiagnosisPass& pass = d.passes[p];
      std::string base;
      for (const Effect& e : pass.base) base += (base.empty() ? "" : "+") + to_string(e.cause);
      for (const CandidateFit& fit : pass.candidates) {
        auto row = [&](const FittedParameter* parameter) {
          s << p + 1 << ',' << base << ',' << to_string(cause_of(fit)) << ',' << (fit.applicable ? "true" : "false") << ','
            << (fit.significant ? "true" : "false") << ',';
          if (fit.applicable) s << fit.held_out_error;
          s << ',';
          if (fit.applicable) s << fit.aic;
          s << ',';
          if (parameter) {
            s << parameter->name << ',' << parameter->unit << ',' << parameter->value << ',' << parameter->uncertainty << ',';
            for (const ParameterAtBound& b : fit.at_bound)
              if (b.name == parameter->name) s << b.bound;
          } else {
            s << ",,,,";
          }
          s << ',' << explains_nothing_cell(fit);
          for (Mode m : modes) {
            s << ',';
            if (const auto found = fit.error_after.find(m); found != fit.error_after.end()) s << found->second;
          }
          s << '\n';
        };
        if (fit.parameters.empty()) row(nullptr);
        for (const FittedParameter& parameter : fit.parameters) row(&parameter);
      }
    }
  });
}

std::string error_table(const std::vector<Mode>& modes, const std::vector<std::pair<std::string, const ModeErrors*>>& columns) {
  std::ostringstream s;
  s << "| mode |";
  for (const auto& [name, errors] : columns) s << ' ' << name << " |";
  s << "\n|---|";
  for (std::size_t c = 0; c < columns.size(); ++c) s << "---|";
  s << '\n';
  for (Mode m : modes) {
    s << "| " << to_string(m) << " |";
    for (const auto& [name, errors] : columns) {
      const auto found = errors->find(m);
      s << ' ' << (found == errors->end() ? "" : fixed(found->second)) << " |";
    }
    s << '\n';
  }
  return s.str();
}

// How each finding enters the simulation file (see the header).
struct SimulationNotes {
  double heading_offset_deg = 0.0;
  double gauge_gain = 1.0;
  std::vector<std::string> comments;  // "[diagnosis]" lines
};

SimulationNotes simulation_notes(const Diagnosis& d) {
  SimulationNotes notes;
  for (const Effect& e : d.extension) {
    std::ostringstream line;
    line << to_string(e.cause) << ":";
    for (const CauseParameter& p : cause_parameters(e.cause)) line << ' ' << p.name << " = " << toml_number(e.parameter(p.name)) << " " << p.unit;
    switch (e.cause) {
      case Cause::ViscousRollDamping:
      case Cause::ViscousPitchDamping: line << " (in [damping])"; break;
      case Cause::InertiaError: line << " (in [body] mass_matrix)"; break;
      case Cause::GmError: line << " (in [springs], C44 and C55)"; break;
      case Cause::HorizontalRestoring: line << " (in [springs])"; break;
      case Cause::HeadingOffset:
        notes.heading_offset_deg += e.parameter("heading_offset_deg");
        line << " (added to waves.heading)";
        break;
      case Cause::WaveGaugeGain:
        notes.gauge_gain *= e.parameter("gauge_gain");
        line << " (the written gauge record is the measured one divided by this gain)";
        break;
      case Cause::GaugeTimeOffset: line << " (NOT applied: the ship feels the wave the gauge shows time_offset_s earlier)"; break;
      case Cause::FrequencyDependentHeading:
        line << " (NOT applied: each frequency comes from its Kelvin-wake direction; waves.heading is the nominal one)";
        break;
      case Cause::PassingShipSuction: line << " (NOT applied: the passing ship's suction force times this gain acts besides the waves)"; break;
      case Cause::SensorMisalignment: line << " (NOT applied: a property of the motion sensor, not of the ship)"; break;
      case Cause::None: break;
    }
    notes.comments.push_back(line.str());
  }
  return notes;
}

std::vector<fs::path> write_simulation(const Diagnosis& d, const Experiment& e, const ShipModel& ship, const DiagnosisOptions& options,
                                       const fs::path& folder) {
  const Run& run = e.runs.front();
  std::string gauge_name;
  const GaugeRecord gauge = gauge_of_run(e, run, options.gauge, gauge_name);
  const double nominal_heading = heading_of_run(run, options.heading_deg);
  const SimulationNotes notes = simulation_notes(d);
  const std::string name = run.record.file.stem().string();
  const fs::path record = folder / ("extended_" + name + "_gauge.csv");
  write_file_atomically(record, [&](std::ostream& s) {
    s << "# gauge " << gauge_name << " of " << run.record.file.string() << (notes.gauge_gain != 1.0 ? ", divided by the fitted gauge gain" : "")
      << "\nt_s,eta_m\n"
      << std::setprecision(10);
    for (Eigen::Index k = 0; k < gauge.elevation.size(); ++k)
      s << static_cast<double>(k) * gauge.step << ',' << gauge.elevation[k] / notes.gauge_gain << '\n';
  });

  const ShipModel extended = apply_to_model(ship, d.extension);
  const HydrodynamicModel& h = *extended.hydrodynamics;
  const double omega_max = h.table.omega.empty() ? kPi / gauge.step : h.table.omega.back();
  // Steps per record sample so that the stepper resolves the table's last frequency (40 steps a
  // period, as `hydrobem calibrate` chooses) and lands on every sample.
  const double wanted = std::min(gauge.step, 2.0 * kPi / (omega_max * 40.0));
  const double time_step = gauge.step / std::ceil(gauge.step / wanted - 1e-9);
  const fs::path simulation = folder / "extended_simulation.toml";
  write_file_atomically(simulation, [&](std::ostream& s) {
    s << "# Written by `hydrobem diagnose` from " << e.folder.string() << ": the extended model ("
      << cause_names(d.extension) << ") replaying " << name << " from gauge " << gauge_name << ".\n";
    s << "# [diagnosis]\n";
    if (notes.comments.empty()) s << "#   no finding: this is the plain model\n";
    for (const std::string& line : notes.comments) s << "#   " << line << "\n";
    s << "[tables]\nprefix = \"" << h.source << "\"\nrho = " << toml_number(h.table.rho) << "\ng = " << toml_number(h.table.g)
      << "\nlength = " << toml_number(h.table.length_scale) << "\n";
    if (std::isfinite(h.table.depth)) s << "depth = " << toml_number(h.table.depth) << "\n";
    s << "\n[body]\n# about the origin (m, kg m, kg m^2)\nmass_matrix = " << toml_matrix(extended.mass_matrix())
      << "\ncenter_of_gravity = " << toml_vector(extended.mass.center_of_gravity) << "\n";
    if (extended.restoring_vcg) s << "restoring_vcg = " << toml_number(*extended.restoring_vcg) << "\n";
    s << "\n[damping]\nlinear = " << toml_vector(extended.damping.linear) << "\nquadratic = " << toml_vector(extended.damping.quadratic) << "\n";
    if (!extended.springs.isZero()) s << "\n[springs]\nstiffness = " << toml_matrix(extended.springs) << "\n";
    s << "\n[simulation]\nduration = " << toml_number(static_cast<double>(gauge.elevation.size() - 1) * gauge.step)
      << "\ntime_step = " << toml_number(time_step) << "\n";
    s << "\n[waves]\ntype = \"record\"\nfile = \"" << record.filename().string() << "\"\ngauge = [" << toml_number(gauge.x) << ", "
      << toml_number(gauge.y) << "]\nheading = " << toml_number(nominal_heading + notes.heading_offset_deg) << "\n";
    s << "\n[output]\nfile = \"extended_" << name << "_motions.csv\"\nplots = \"extended_" << name << "\"\n";
  });
  return {simulation, record};
}

void write_markdown(const Diagnosis& d, const Experiment& e, const std::vector<fs::path>& plots, const fs::path& path) {
  std::vector<Mode> modes;
  for (const auto& [mode, value] : d.baseline) modes.push_back(mode);
  write_file_atomically(path, [&](std::ostream& s) {
    s << "# Diagnosis of " << e.name << "\n\n"
      << "Experiment `" << e.folder.string() << "`, " << e.runs.size() << " repeat(s). Metric: " << d.metric
      << " of each measured motion (rms of simulated - measured over rms of measured: 0 is perfect, 1 is as bad as predicting "
         "zero), leaving out the first " << fixed(d.skipped_start) << " s of each record (the start-up of a replay from rest). "
         "Held-out errors are leave-one-repeat-out: each repeat scored by the parameters fitted on the others.\n\n";

    s << "## Named cause: `" << to_string(d.cause) << "`\n\n";
    if (const CandidateFit* f = finding_of(d, d.cause)) {
      for (const FittedParameter& p : f->parameters) s << "- " << parameter_text(p) << "\n";
      s << "- evidence: " << f->evidence << "\n\n";
    } else {
      s << "No extension improved the held-out error beyond what fitting noise explains.\n\n";
    }
    if (!d.alternatives.empty()) {
      s << "Not distinguishable from it on the held-out repeats (alternatives):";
      for (std::size_t i = 0; i < d.alternatives.size(); ++i) s << (i == 0 ? " `" : ", `") << to_string(d.alternatives[i]) << '`';
      s << ". Each explains the records about as well; telling them apart needs other tests (e.g. a decay test).\n\n";
    }
    if (!d.revisits.empty()) {
      s << "Every finding tested again against the final model without it:\n\n";
      for (const Revisit& r : d.revisits)
        s << "- `" << to_string(r.cause) << "`: " << (r.kept ? "kept" : "dropped") << " (" << r.evidence << ")\n";
      s << "\n";
    }
    const ModeErrors& after = d.findings.empty() ? d.baseline : d.findings.back().error_after;
    s << "Gain, plain model -> extended model (" << cause_names(d.extension) << "):\n\n"
      << error_table(modes, {{"baseline", &d.baseline}, {"extended (held out)", &after}}) << "\n";

    s << "## Findings\n\n";
    if (d.findings.empty()) s << "None.\n";
    for (std::size_t i = 0; i < d.findings.size(); ++i) {
      const CandidateFit& f = d.findings[i];
      s << i + 1 << ". `" << to_string(cause_of(f)) << "` (model: " << cause_names(f.effects) << "), held-out error "
        << fixed(f.held_out_error) << ": " << f.evidence << "\n";
    }
    s << "\n## Baseline: the plain model on every repeat\n\n"
      << error_table(modes, {{d.metric, &d.baseline}, {"noise floor", &d.noise_floor}})
      << "\nThe noise floor is the error an exactly right model would leave from the records' noise alone (the motion "
         "sensor's white noise, and the gauge's within the wave band driven through the stated model).\n";

    for (std::size_t p = 0; p < d.passes.size(); ++p) {
      const DiagnosisPass& pass = d.passes[p];
      s << "## Candidates, pass " << p + 1 << " (on " << cause_names(pass.base) << ", held-out error per mode:";
      for (const auto& [mode, value] : pass.base_error) s << ' ' << to_string(mode) << ' ' << fixed(value);
      s << ")\n\n| cause | parameters (± one standard error) | held-out error |";
      for (Mode m : modes) s << ' ' << to_string(m) << " |";
      s << " AIC | significant |\n|---|---|---|";
      for (std::size_t m = 0; m < modes.size(); ++m) s << "---|";
      s << "---|---|\n";
      for (const CandidateFit& fit : pass.candidates) {
        s << "| `" << to_string(cause_of(fit)) << "` | ";
        if (!fit.applicable) {
          s << "not applicable | |";
          for (std::size_t m = 0; m < modes.size(); ++m) s << " |";
          s << " | no |\n";
          continue;
        }
        for (std::size_t k = 0; k < fit.parameters.size(); ++k) s << (k ? "; " : "") << parameter_text(fit.parameters[k]);
        s << " | " << fixed(fit.held_out_error) << " |";
        for (Mode m : modes) {
          const auto found = fit.error_after.find(m);
          s << ' ' << (found == fit.error_after.end() ? "" : fixed(found->second)) << " |";
        }
        s << ' ' << fixed(fit.aic, 4) << " | " << significance_text(fit) << " |\n";
      }
      s << "\nEvidence:\n\n";
      for (const CandidateFit& fit : pass.candidates) s << "- `" << to_string(cause_of(fit)) << "`: " << fit.evidence << "\n";
      s << "\n";
    }

    s << "## Selection rule\n\n"
         "Each candidate's parameters are fitted to the measured motions of the training repeats; the repeat left out scores "
         "the fit (leave one repeat out). With d_i the drop of repeat i's held-out error from the model being extended to "
         "the candidate, a candidate is significant only when (a) d_i > 0 in more than two thirds of the repeats, (b) the "
         "one-sided t statistic of the d_i exceeds Student's quantile at 1 - alpha / K (Bonferroni over the K candidates of "
         "the pass), (c) the relative gain exceeds what the same fit reaches on null experiments whose residuals have "
         "randomised Fourier phases, so that what it explains there is noise, (d) no fitted parameter ended at a bound "
         "of its range (a factor within 1 % of 1/4 or 4, a misalignment within 1 % of 45 deg: the data were explained "
         "only by leaving the cause's physical range), and (e) in at least one mode whose held-out NRMSE it lowers (by more than 1 %) it brings that NRMSE "
         "below 0.95, i.e. explains more than 9.75 % of the measured variance (predicting no motion scores 1: a gain "
         "made only by shrinking a wrong prediction is no evidence for the cause), and (f) it makes no mode worse beyond "
         "that mode's noise floor (a significant mean rise larger than the floor: one mode's gain never buys another's "
         "ruin) (diagnosis/selection.hpp; "
         "each evidence line above gives the numbers). AIC is relative to "
         "the model extended (negative = better). The named cause is the best-supported significant candidate; a second "
         "pass fits the remaining causes on top of it. See docs/diagnosis.md.\n\n";

    s << "## Extended model\n\n`extended_simulation.toml` (`hydrobem simulate extended_simulation.toml`) replays the first "
         "repeat with the extended model; its commented `[diagnosis]` block lists the causes the file format cannot state.\n\n";
    s << "## Plots\n\n";
    for (const fs::path& plot : plots) s << "- [" << plot.filename().string() << "](" << plot.filename().string() << ")\n";
    if (!d.warnings.empty()) {
      s << "\n## Warnings\n\n";
      for (const std::string& w : d.warnings) s << "- " << w << "\n";
    }
  });
}

}  // namespace

std::string parameter_text(const FittedParameter& p) {
  std::string text = p.name + " = " + fixed(p.value, 4);
  if (std::isfinite(p.uncertainty)) text += " ± " + fixed(p.uncertainty, 2);
  text += " " + p.unit;
  // The suction gain beside the slender-body theory's value (1: the theory's force as it stands).
  if (p.name == "suction_gain") text += " (slender-body theory: 1)";
  return text;
}

nlohmann::json to_json(const Diagnosis& d) {
  nlohmann::json findings = nlohmann::json::array();
  for (const CandidateFit& f : d.findings)
    findings.push_back({{"cause", to_string(cause_of(f))},
                        {"parameters", parameters_json(f)},
                        {"uncertainty", uncertainty_json(f)},
                        {"error_after", errors_json(f.error_after)},
                        {"evidence", f.evidence}});
  nlohmann::json candidates = nlohmann::json::array();
  for (std::size_t p = 0; p < d.passes.size(); ++p) {
    nlohmann::json base = nlohmann::json::array();
    for (const Effect& e : d.passes[p].base) base.push_back(to_string(e.cause));
    for (const CandidateFit& fit : d.passes[p].candidates) {
      nlohmann::json units = nlohmann::json::object();
      for (const FittedParameter& parameter : fit.parameters) units[parameter.name] = parameter.unit;
      candidates.push_back({{"pass", p + 1},
                            {"base", base},
                            {"cause", to_string(cause_of(fit))},
                            {"parameters", parameters_json(fit)},
                            {"uncertainty", uncertainty_json(fit)},
                            {"units", units},
                            {"error_after", errors_json(fit.error_after)},
                            {"held_out_error", fit.applicable ? number_or_null(fit.held_out_error) : nullptr},
                            {"aic", fit.applicable ? number_or_null(fit.aic) : nullptr},
                            {"significant", fit.significant},
                            {"applicable", fit.applicable},
                            {"at_bound", at_bound_json(fit)},
                            {"explains_nothing", explains_nothing_json(fit)},
                            {"worsened", worsened_json(fit)},
                            {"evidence", fit.evidence}});
    }
  }
  nlohmann::json alternatives = nlohmann::json::array();
  for (Cause c : d.alternatives) alternatives.push_back(to_string(c));
  nlohmann::json revisits = nlohmann::json::array();
  for (const Revisit& r : d.revisits) revisits.push_back({{"cause", to_string(r.cause)}, {"kept", r.kept}, {"evidence", r.evidence}});
  return {{"baseline", {{"error", errors_json(d.baseline)}, {"metric", d.metric}, {"noise_floor", errors_json(d.noise_floor)}}},
          {"findings", findings},
          {"cause", to_string(d.cause)},
          {"alternatives", alternatives},
          {"revisits", revisits},
          {"skipped_start_s", d.skipped_start},
          {"candidates", candidates},
          {"warnings", d.warnings}};
}

std::vector<fs::path> write_report(const Diagnosis& d, const Experiment& e, const ShipModel& ship, const fs::path& folder,
                                   const DiagnosisOptions& options) {
  fs::create_directories(folder);
  std::vector<fs::path> files;
  const fs::path json = folder / "diagnosis.json";
  write_file_atomically(json, [&](std::ostream& s) { s << to_json(d).dump(2) << '\n'; });
  files.push_back(json);
  const fs::path csv = folder / "candidates.csv";
  write_candidates_csv(d, csv);
  files.push_back(csv);

  std::vector<fs::path> plots;
  const rao::HydroDatabase& table = ship.hydrodynamics->table;
  for (const Run& run : e.runs) {
    const RunResponses r = responses_of(d, e, ship, run, options);
    const double nyquist = kPi / r.step;
    const double omega_limit = table.omega.empty() ? nyquist : std::min(nyquist, 1.2 * table.omega.back());
    plots.push_back(folder / ("diagnosis_" + r.name + ".svg"));
    write_time_plot(d, r, plots.back(), options.misfit.detrend);
    plots.push_back(folder / ("diagnosis_" + r.name + "_spectra.svg"));
    write_spectrum_plot(d, r, omega_limit, plots.back());
  }
  files.insert(files.end(), plots.begin(), plots.end());
  if (!e.runs.empty())
    for (const fs::path& f : write_simulation(d, e, ship, options, folder)) files.push_back(f);
  const fs::path markdown = folder / "report.md";
  write_markdown(d, e, plots, markdown);
  files.insert(files.begin(), markdown);
  return files;
}

}  // namespace hydrobem::diagnosis
