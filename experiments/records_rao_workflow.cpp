#include "experiments/records_rao_workflow.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "experiments/replay_workflow.hpp"
#include "experiments/spectral.hpp"
#include "rao/plots.hpp"

namespace hydrobem::experiments {
namespace {

constexpr double kPi = std::numbers::pi;

double display_scale(Mode mode) { return is_rotation(mode) ? 180.0 / kPi : 1.0; }
std::string display_unit(Mode mode) { return is_rotation(mode) ? "deg/m" : "m/m"; }
double degrees(std::complex<double> z) { return std::arg(z) * 180.0 / kPi; }

// The modes a mode list means when empty: every rotational mode the first run measured, then heave,
// yaw, sway, surge.
std::vector<Mode> measured_modes(const Experiment& e, const std::vector<Mode>& modes) {
  if (!modes.empty()) return modes;
  std::vector<Mode> out;
  for (Mode m : {Mode::Roll, Mode::Pitch, Mode::Heave, Mode::Yaw, Mode::Sway, Mode::Surge})
    if (e.runs.front().record.has(m)) out.push_back(m);
  return out;
}

// f in [f_min, f_max], the edges widened by rounding (a bin k / (N dt) computed through rad/s).
bool inside(const SpectrumBand& b, double f) {
  const double slack = 1e-9 * b.f_max_hz;
  return f >= b.f_min_hz - slack && f <= b.f_max_hz + slack;
}

void require_runs(const Experiment& e) {
  if (e.runs.empty()) throw InputError((e.folder / "experiment.toml").string(), 0, "runs", "the experiment has no [[runs]]");
}

}  // namespace

void RecordsRaoWorkflowOptions::validate() const {
  peaks.validate();
  welch.validate();
  if (!(heading_range_deg >= 0.0)) throw InputError("", 0, "heading_range_deg", "must be >= 0, is " + std::to_string(heading_range_deg));
  if (!(heading_step_deg > 0.0)) throw InputError("", 0, "heading_step_deg", "must be > 0, is " + std::to_string(heading_step_deg));
}

RecordsRaoOutcome estimate_raos_from_records(const ShipModel& ship, const Experiment& e, const RecordsRaoWorkflowOptions& options) {
  options.validate();
  require_runs(e);
  const std::vector<Mode> modes = measured_modes(e, options.modes);
  const double g = ship.hydrodynamics->table.g, depth = ship.hydrodynamics->table.depth;
  RecordsRaoOutcome out;
  out.nominal_heading_deg = heading_of_run(e.runs.front(), options.heading_deg);
  for (Mode mode : modes) {
    ModeRaoEstimate estimate;
    estimate.mode = mode;
    std::vector<RaoRecord> records;
    for (const Run& run : e.runs) {
      std::string gauge_name;
      RaoRecord r{gauge_of_run(e, run, options.gauge, gauge_name), heading_of_run(run, options.heading_deg), run.record.motion(mode)};
      estimate.peaks.emplace_back(run.record.file.stem().string(), peak_rao(r, g, depth, options.peaks));
      records.push_back(std::move(r));
    }
    estimate.h1 = cross_spectral_rao(records, g, depth, options.welch);
    for (double offset = -options.heading_range_deg; offset <= options.heading_range_deg + 1e-9; offset += options.heading_step_deg) {
      const double heading = out.nominal_heading_deg + offset;
      std::vector<std::complex<double>> values;
      for (double w : estimate.h1.omega)
        values.push_back(w <= ship.hydrodynamics->excitation->omega_max() ? ship.rao(w, heading, options.radiation)[index(mode)]
                                                                          : std::complex<double>(0.0, 0.0));
      estimate.headings_deg.push_back(heading);
      estimate.computed.push_back(std::move(values));
    }
    out.modes.push_back(std::move(estimate));
  }
  return out;
}

std::vector<std::filesystem::path> write_records_raos(const RecordsRaoOutcome& out, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> files;
  for (const ModeRaoEstimate& m : out.modes) {
    const double scale = display_scale(m.mode);
    const std::string name = to_string(m.mode);
    const std::filesystem::path peaks = folder / ("rao_peaks_" + name + ".csv");
    write_file_atomically(peaks, [&](std::ostream& s) {
      s << "run,omega_rad_s,f_hz,wave_amplitude_m,rao_" << display_unit(m.mode) << ",phase_deg,re,im\n" << std::setprecision(8);
      for (const auto& [run, list] : m.peaks)
        for (const PeakRao& p : list)
          s << run << ',' << p.omega << ',' << p.omega / (2.0 * kPi) << ',' << p.wave_amplitude << ',' << std::abs(p.rao) * scale << ','
            << degrees(p.rao) << ',' << p.rao.real() * scale << ',' << p.rao.imag() * scale << '\n';
    });
    files.push_back(peaks);
    const CrossSpectralRao& h = m.h1;
    const std::filesystem::path table = folder / ("rao_h1_" + name + ".csv");
    write_file_atomically(table, [&](std::ostream& s) {
      s << "omega_rad_s,h1_" << display_unit(m.mode) << ",phase_deg,coherence,h1_lower,h1_upper,phase_error_deg";
      for (double heading : m.headings_deg) s << ",computed_" << heading << "_deg";
      s << '\n' << std::setprecision(8);
      for (std::size_t k = 0; k < h.omega.size(); ++k) {
        s << h.omega[k] << ',' << std::abs(h.h1[k]) * scale << ',' << degrees(h.h1[k]) << ',' << h.coherence[k] << ',' << h.gain_lower[k] * scale
          << ',' << h.gain_upper[k] * scale << ',' << h.phase_error[k] * 180.0 / kPi;
        for (const auto& computed : m.computed) s << ',' << std::abs(computed[k]) * scale;
        s << '\n';
      }
    });
    files.push_back(table);

    rao::PlotPanel panel;
    panel.title = name + " RAO from records (" + std::to_string(h.segments) + " pooled segments)";
    panel.x_label = "omega (rad/s)";
    panel.y_label = "|RAO| (" + display_unit(m.mode) + ")";
    auto gains = [&](const std::vector<double>& v) {
      std::vector<double> y = v;
      for (double& value : y) value *= scale;
      return y;
    };
    std::vector<double> h1_gain;
    for (const auto& z : h.h1) h1_gain.push_back(std::abs(z));
    panel.curves.push_back({"H1, pooled", h.omega, gains(h1_gain), false});
    panel.curves.push_back({"H1 95% interval", h.omega, gains(h.gain_lower), true});
    panel.curves.push_back({"", h.omega, gains(h.gain_upper), true});
    // The peaks as "+" markers: two short strokes each, separated by gaps (NaN breaks a curve).
    rao::PlotCurve markers{"10 largest DFT peaks, per run", {}, {}, false};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double top = 0.0;
    for (double v : h1_gain) top = std::max(top, v * scale);
    const double dx = 0.005 * (h.omega.empty() ? 1.0 : h.omega.back()), dy = 0.02 * top;
    for (const auto& [run, list] : m.peaks)
      for (const PeakRao& p : list) {
        const double y = std::abs(p.rao) * scale;
        markers.x.insert(markers.x.end(), {p.omega - dx, p.omega + dx, p.omega, p.omega, p.omega});
        markers.y.insert(markers.y.end(), {y, y, nan, y - dy, y + dy});
        markers.x.push_back(p.omega), markers.y.push_back(nan);
      }
    panel.curves.push_back(markers);
    for (std::size_t i = 0; i < m.headings_deg.size(); ++i) {
      std::vector<double> y;
      for (const auto& z : m.computed[i]) y.push_back(std::abs(z) * scale);
      std::ostringstream label;
      label << "computed, " << m.headings_deg[i] << " deg";
      panel.curves.push_back({label.str(), h.omega, y, std::abs(m.headings_deg[i] - out.nominal_heading_deg) > 1e-9});
    }
    rao::PlotFigure figure;
    figure.title = "RAOs from records against the computed RAOs";
    figure.columns = 1;
    figure.panels.push_back(panel);
    const std::filesystem::path svg = folder / ("rao_" + name + ".svg");
    rao::write_svg(figure, svg);
    files.push_back(svg);
  }
  return files;
}

std::vector<SpectrumBand> bands_from_edges(const std::vector<double>& edges_hz, const std::string& field) {
  auto fail = [&](const std::string& value, const std::string& rule) {
    throw InputError("", 0, field, "value " + value + ": " + rule);
  };
  auto text = [](double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  };
  if (edges_hz.size() < 2) {
    fail(edges_hz.empty() ? "none" : text(edges_hz.front()), "give at least two edges (Hz), the ends of one band, e.g. 0,1.5,5");
  }
  std::vector<SpectrumBand> bands;
  for (std::size_t i = 0; i < edges_hz.size(); ++i) {
    if (!(std::isfinite(edges_hz[i]) && edges_hz[i] >= 0.0)) fail(text(edges_hz[i]), "an edge must be a frequency >= 0 Hz");
    if (i == 0) continue;
    if (!(edges_hz[i] > edges_hz[i - 1])) {
      fail(text(edges_hz[i]), "the edges must ascend, and it follows " + text(edges_hz[i - 1]));
    }
    bands.push_back({edges_hz[i - 1], edges_hz[i]});
  }
  return bands;
}

void AmplitudeSpectraOptions::validate() const {
  require_option(!bands.empty(), "bands", 0.0, "at least one frequency band");
  for (const SpectrumBand& b : bands) {
    require_option(b.f_min_hz >= 0.0, "bands.f_min_hz", b.f_min_hz, "must be >= 0");
    require_option(b.f_max_hz > b.f_min_hz, "bands.f_max_hz", b.f_max_hz, "must exceed the band's f_min_hz");
  }
}

std::vector<ChannelSpectra> amplitude_spectra(const Experiment& e, const AmplitudeSpectraOptions& options) {
  options.validate();
  require_runs(e);
  auto in_band = [&](double f) {
    for (const SpectrumBand& b : options.bands)
      if (inside(b, f)) return true;
    return false;
  };
  // The amplitude spectrum (experiments/spectral.hpp) of x minus its mean, k >= 1, on the bins
  // inside the bands.
  auto spectrum = [&](const std::string& run, const Eigen::VectorXd& x, double step) {
    const Eigen::Index n = x.size();
    const std::vector<double> a = amplitude_spectrum(x.array() - x.mean());
    RunSpectrum s{run, {}, {}};
    for (std::size_t k = 1; k < a.size(); ++k) {
      const double f = bin_frequency(static_cast<Eigen::Index>(k), n, step) / (2.0 * kPi);
      if (!in_band(f)) continue;
      s.frequency_hz.push_back(f);
      s.amplitude.push_back(a[k]);
    }
    return s;
  };
  std::vector<ChannelSpectra> out;
  ChannelSpectra gauge;
  for (const Run& run : e.runs) {
    std::string name;
    const GaugeRecord g = gauge_of_run(e, run, options.gauge, name);
    if (gauge.channel.empty()) gauge.channel = name;
    gauge.runs.push_back(spectrum(run.record.file.stem().string(), g.elevation, g.step));
  }
  out.push_back(std::move(gauge));
  for (Mode mode : measured_modes(e, options.modes)) {
    ChannelSpectra c{to_string(mode), mode, {}};
    for (const Run& run : e.runs) c.runs.push_back(spectrum(run.record.file.stem().string(), run.record.motion(mode), run.record.step));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::filesystem::path> write_amplitude_spectra(const std::vector<ChannelSpectra>& spectra, const std::vector<SpectrumBand>& bands,
                                                           const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> files;
  for (const ChannelSpectra& c : spectra) {
    const double scale = c.mode ? display_scale(*c.mode) : 1.0;
    const std::string unit = c.mode && is_rotation(*c.mode) ? "deg" : "m";
    const std::string what = c.mode ? c.channel : "elevation at gauge " + c.channel;
    const std::filesystem::path csv = folder / ("spectrum_" + c.channel + ".csv");
    write_file_atomically(csv, [&](std::ostream& s) {
      s << "# amplitude spectrum of the " << what << ": 2 |DFT| / N (|DFT| / N at Nyquist) of the whole record, mean removed, no window\n"
        << "run,f_hz,amplitude_" << unit << '\n' << std::setprecision(8);
      for (const RunSpectrum& r : c.runs)
        for (std::size_t k = 0; k < r.frequency_hz.size(); ++k) s << r.run << ',' << r.frequency_hz[k] << ',' << r.amplitude[k] * scale << '\n';
    });
    files.push_back(csv);
    rao::PlotFigure figure;
    figure.title = "Amplitude spectrum of the " + what;
    figure.columns = 1;
    for (const SpectrumBand& b : bands) {
      rao::PlotPanel panel;
      std::ostringstream title;
      title << b.f_min_hz << " Hz to " << b.f_max_hz << " Hz";
      panel.title = title.str();
      panel.x_label = "f (Hz)";
      panel.y_label = "amplitude (" + unit + ")";
      for (const RunSpectrum& r : c.runs) {
        rao::PlotCurve curve{r.run, {}, {}, false};
        for (std::size_t k = 0; k < r.frequency_hz.size(); ++k)
          if (inside(b, r.frequency_hz[k])) {
            curve.x.push_back(r.frequency_hz[k]);
            curve.y.push_back(r.amplitude[k] * scale);
          }
        panel.curves.push_back(std::move(curve));
      }
      figure.panels.push_back(std::move(panel));
    }
    const std::filesystem::path svg = folder / ("spectrum_" + c.channel + ".svg");
    rao::write_svg(figure, svg);
    files.push_back(svg);
  }
  return files;
}

}  // namespace hydrobem::experiments
