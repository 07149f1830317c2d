#include "experiments/replay_workflow.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "rao/plots.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

double display_scale(Mode mode) { return is_rotation(mode) ? 180.0 / kPi : 1.0; }

std::string stem(const std::filesystem::path& file) { return file.stem().string(); }

}  // namespace

std::string to_string(ReplayMethod method) { return method == ReplayMethod::TimeDomain ? "time" : "frequency"; }

ReplayMethod replay_method_from_string(const std::string& text) {
  if (text == "time") return ReplayMethod::TimeDomain;
  if (text == "frequency") return ReplayMethod::FrequencyDomain;
  throw InputError("", 0, "method", "'" + text + "' is not one of: time, frequency");
}

void ReplayWorkflowOptions::validate() const {
  if (!(heading_spread_deg >= 0.0 && heading_spread_deg < 180.0))
    throw InputError("", 0, "heading_spread_deg", "must be in [0, 180), is " + std::to_string(heading_spread_deg));
  for (const FrequencyBand& b : misfit.bands) {
    require_option(b.omega_min >= 0.0, "misfit.bands.omega_min", b.omega_min, "must be >= 0 rad/s");
    require_option(b.omega_max > b.omega_min, "misfit.bands.omega_max", b.omega_max, "must exceed the band's omega_min");
  }
  time_domain.validate();
  frequency_domain.validate();
}

GaugeRecord gauge_of_run(const Experiment& e, const Run& run, const std::optional<std::string>& gauge, std::string& name) {
  const Record& r = run.record;
  if (gauge) {
    name = *gauge;
  } else {
    name.clear();
    for (const Gauge& g : e.gauges)
      if (r.gauges.count(g.name)) {
        name = g.name;
        break;
      }
    if (name.empty()) throw InputError(r.file.string(), 1, "gauges", "no column of a gauge with a [[gauges]] position (<name>_m)");
  }
  const Gauge& position = e.gauge(name);
  return GaugeRecord{r.gauge(name), r.step, position.x, position.y};
}

double heading_of_run(const Run& run, const std::optional<double>& heading_deg) {
  if (heading_deg) return *heading_deg;
  if (!run.heading_deg)
    throw InputError(run.record.file.string(), 0, "runs.heading_deg", "the run has no heading_deg in experiment.toml: give one (--heading)");
  return *run.heading_deg;
}

RunReplay replay_run(const ShipModel& ship, const Experiment& e, const Run& run, const ReplayWorkflowOptions& options) {
  options.validate();
  RunReplay out;
  out.file = run.record.file;
  const GaugeRecord gauge = gauge_of_run(e, run, options.gauge, out.gauge);
  out.heading_deg = heading_of_run(run, options.heading_deg);
  auto replay_at = [&](double heading) {
    return options.method == ReplayMethod::TimeDomain ? replay_time_domain(ship, gauge, heading, options.time_domain)
                                                       : replay_frequency_domain(ship, gauge, heading, options.frequency_domain);
  };
  auto misfits_of = [&](const ReplayResult& replay) {
    std::vector<ModeMisfit> misfits;
    for (int mode = 0; mode < 6; ++mode)
      if (run.record.has(mode_at(mode)))
        misfits.push_back({mode_at(mode), compare_motion(run.record.motion(mode_at(mode)), replay.motions.col(mode), gauge.step, options.misfit)});
    return misfits;
  };
  out.replay = replay_at(out.heading_deg);
  out.misfits = misfits_of(out.replay);
  if (options.heading_spread_deg > 0.0)
    for (double heading : {out.heading_deg - options.heading_spread_deg, out.heading_deg + options.heading_spread_deg}) {
      HeadingReplay h{heading, replay_at(heading), {}};
      h.misfits = misfits_of(h.replay);
      out.spread.push_back(std::move(h));
    }
  return out;
}

std::vector<std::filesystem::path> write_replays(const std::vector<RunReplay>& replays, const Experiment& e, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> files;
  const std::filesystem::path table = folder / "misfit.csv";
  // The bands of the first misfit (every misfit of one workflow has the same).
  std::vector<FrequencyBand> bands;
  for (const RunReplay& r : replays)
    if (!r.misfits.empty()) {
      for (const BandMisfit& b : r.misfits.front().misfit.bands) bands.push_back(b.band);
      break;
    }
  write_file_atomically(table, [&](std::ostream& s) {
    s << std::setprecision(8);
    if (!bands.empty()) {
      s << "#";
      for (std::size_t b = 0; b < bands.size(); ++b)
        s << " band" << b + 1 << " = " << bands[b].omega_min / (2.0 * kPi) << "-" << bands[b].omega_max / (2.0 * kPi) << " Hz;";
      s << " residual and amplitude ratio of the DFT bins in the band, measured_share its share of the measured variance\n";
    }
    s << "run,gauge,mode,heading_deg,nrmse,correlation,amplitude_ratio,period_ratio,measured_rms,simulated_rms";
    for (std::size_t b = 1; b <= bands.size(); ++b)
      s << ",band" << b << "_residual,band" << b << "_amplitude_ratio,band" << b << "_measured_share";
    s << '\n';
    auto rows = [&](const RunReplay& r, double heading, const std::vector<ModeMisfit>& misfits) {
      for (const ModeMisfit& m : misfits) {
        s << stem(r.file) << ',' << r.gauge << ',' << to_string(m.mode) << ',' << heading << ',' << m.misfit.nrmse << ','
          << m.misfit.correlation << ',' << m.misfit.amplitude_ratio << ',' << m.misfit.period_ratio << ',' << m.misfit.measured_rms << ','
          << m.misfit.simulated_rms;
        for (const BandMisfit& b : m.misfit.bands) s << ',' << b.residual << ',' << b.amplitude_ratio << ',' << b.measured_share;
        s << '\n';
      }
    };
    for (const RunReplay& r : replays) {
      rows(r, r.heading_deg, r.misfits);
      for (const HeadingReplay& h : r.spread) rows(r, h.heading_deg, h.misfits);
    }
  });
  files.push_back(table);
  for (std::size_t i = 0; i < replays.size(); ++i) {
    const RunReplay& r = replays[i];
    const Record& record = e.runs[i].record;
    const Eigen::VectorXd t = record.time();
    const std::filesystem::path csv = folder / ("replay_" + stem(r.file) + ".csv");
    write_file_atomically(csv, [&](std::ostream& s) {
      s << "t_s";
      for (const ModeMisfit& m : r.misfits) s << ",measured_" << column_name(m.mode) << ",simulated_" << column_name(m.mode);
      s << '\n' << std::setprecision(8);
      for (Eigen::Index k = 0; k < t.size(); ++k) {
        s << t[k];
        for (const ModeMisfit& m : r.misfits)
          s << ',' << record.motion(m.mode)[k] * display_scale(m.mode) << ',' << r.replay.motions(k, index(m.mode)) * display_scale(m.mode);
        s << '\n';
      }
    });
    files.push_back(csv);
    rao::PlotFigure figure;
    figure.title = stem(r.file) + ": measured and replayed from gauge " + r.gauge;
    figure.columns = 2;
    const std::vector<double> time(t.data(), t.data() + t.size());
    // The record replayed from first (the seed's Figure 5), then the motions (its Figures 6-7).
    rao::PlotPanel wave;
    wave.title = "elevation at gauge " + r.gauge;
    wave.x_label = "t (s)";
    wave.y_label = r.gauge + "_m";
    const Eigen::VectorXd& eta = record.gauge(r.gauge);
    wave.curves.push_back({"measured", time, std::vector<double>(eta.data(), eta.data() + eta.size()), false});
    figure.panels.push_back(wave);
    for (const ModeMisfit& m : r.misfits) {
      rao::PlotPanel panel;
      std::ostringstream title;
      title << to_string(m.mode) << " (NRMSE " << std::setprecision(2) << m.misfit.nrmse << ")";
      panel.title = title.str();
      panel.x_label = "t (s)";
      panel.y_label = column_name(m.mode);
      auto series = [&](const Eigen::VectorXd& v) {
        std::vector<double> y(v.data(), v.data() + v.size());
        for (double& value : y) value *= display_scale(m.mode);
        return y;
      };
      panel.curves.push_back({"measured", time, series(record.motion(m.mode)), false});
      std::ostringstream label;
      label << "simulated, " << r.heading_deg << " deg";
      panel.curves.push_back({label.str(), time, series(r.replay.motions.col(index(m.mode))), false});
      for (const HeadingReplay& h : r.spread) {
        std::ostringstream other;
        other << "simulated, " << h.heading_deg << " deg";
        panel.curves.push_back({other.str(), time, series(h.replay.motions.col(index(m.mode))), true});
      }
      figure.panels.push_back(panel);
    }
    const std::filesystem::path svg = folder / ("replay_" + stem(r.file) + ".svg");
    rao::write_svg(figure, svg);
    files.push_back(svg);
  }
  return files;
}

}  // namespace hydrobem::experiments
